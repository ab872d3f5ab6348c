# docs/trim.md holds the envelope the code computes.
add_test(NAME "trim: docs envelope table matches the computed trims"
  COMMAND trim_envelope --check ${PROJECT_SOURCE_DIR}/docs/trim.md ${PROJECT_SOURCE_DIR}/data)
set_tests_properties("trim: docs envelope table matches the computed trims" PROPERTIES TIMEOUT 300)

# docs/trim.md holds the envelope of the steady motions (turns, pull-up,
# climb, sideslip) the code computes, every trimmed point at rest.
add_test(NAME "trim: docs steady-motion envelope table matches the computed trims"
  COMMAND steady_trim_envelope --check ${PROJECT_SOURCE_DIR}/docs/trim.md ${PROJECT_SOURCE_DIR}/data)
set_tests_properties("trim: docs steady-motion envelope table matches the computed trims"
  PROPERTIES TIMEOUT 300)

# The command-line contract of the general trim and of f111sim linearize.
set(F111_STEADY_CLI_CASES trim_turn_3g trim_turn_text trim_pullup_2g trim_sideslip_5 trim_climb
  trim_pedal_limit trim_two_motions trim_bank_out_of_range linearize_json linearize_text
  linearize_bad_states linearize_untrimmable)
foreach(cli_case ${F111_STEADY_CLI_CASES})
  add_test(NAME "trim: cli ${cli_case}"
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli_steady_test.sh $<TARGET_FILE:f111sim_app> ${cli_case})
endforeach()
