# The `f111sim track` command-line contract (tests/track/cli_test.sh).
set(F111_TRACK_CLI_CASES check_bad_bank check_bad_time check_wrong_kind check_missing_file
  unknown_kind no_mode from_run from_waypoints)
foreach(cli_case ${F111_TRACK_CLI_CASES})
  add_test(NAME "track: cli ${cli_case}"
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli_test.sh $<TARGET_FILE:f111sim_app> ${cli_case})
endforeach()
