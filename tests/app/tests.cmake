# The f111sim command-line contract (tests/app/cli_test.sh).
set(F111_CLI_CASES atmosphere_json atmosphere_tas atmosphere_text atmosphere_out_of_range
  atmosphere_negative atmosphere_both_speeds atmosphere_missing_altitude atmosphere_not_a_number
  no_subcommand unknown_subcommand help version trim_json trim_text trim_mass_out_of_range
  trim_sweep_out_of_range trim_insufficient_thrust trim_lift_limit trim_missing_speed
  trim_unknown_database trim_negative_drag_index
  validate_valid validate_every_manoeuvre_type validate_all_problems validate_ill_formed_manoeuvre
  validate_syntax_error validate_missing_file validate_no_file validate_schema
  run_rejects_invalid_scenario)
foreach(cli_case ${F111_CLI_CASES})
  add_test(NAME "app: cli ${cli_case}"
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli_test.sh $<TARGET_FILE:f111sim_app> ${cli_case})
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/examples.cmake)
