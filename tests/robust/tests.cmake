# The robustness campaign's fault and regression cases (docs/robustness.md):
# each runs the app against one fault and checks its exit status, message
# and outputs. Faults the environment cannot stage (a tmpfs mount without
# root) are reported as skipped, with the reason, not passed.
if(TARGET f111sim_app)
  set(F111_FAULT_CASES tiny_output_rate tiny_output_rate_batch number_overflow deep_nesting
    file_size_cap nul_byte scenario_not_a_file database_is_directory negative_fuel_flow
    inertia_not_definite track_line_ends batch_out_is_file nan_options waypoint_cap stdout_full
    summary_is_directory full_disk readonly_out sigint_run sigterm_run sigint_batch
    folder_lock sigkill_heals rerun_removes_own sigpipe_run sighup_run output_aliases merge_verifies
    export_checks environment_bounds big_seeds batch_memory dangling_out
    altitude_below_ground track_too_fast error_commits_summary)
  foreach(fault ${F111_FAULT_CASES})
    add_test(NAME "robust: ${fault}"
      COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/fault_cases.sh $<TARGET_FILE:f111sim_app>
        ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/robust ${fault})
    set_tests_properties("robust: ${fault}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endif()
# The black-box input mutation campaign (mutation_campaign.py, docs/robustness.md): 400 mutated
# scenarios and tracks through validate and track --check, every exit by the contract. Seconds;
# the full campaign (--cases 1000 or more) stays an on-demand run.
if(TARGET f111sim_app)
  add_test(NAME "robust: black-box input mutation campaign, 400 cases"
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/mutation_campaign.py
      $<TARGET_FILE:f111sim_app> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/robust/mutation_campaign
      --cases 400 --seed 30)
  set_tests_properties("robust: black-box input mutation campaign, 400 cases" PROPERTIES TIMEOUT 300)
endif()
