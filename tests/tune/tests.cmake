# The tuner's unit tests (tune_test.cc, in test_tune) link its library.
target_link_libraries(test_tune PRIVATE f111sim_tune)

# Issue 26: f111sim tune on a small grid, its schedule checked against the issue's targets at
# the conditions it tuned (about a minute on two cores).
if(TARGET f111sim_app)
  add_test(NAME "tune: the small grid's schedule meets the targets"
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/check_small_tune.py
      $<TARGET_FILE:f111sim_app> ${PROJECT_BINARY_DIR}/tune_small)
  set_tests_properties("tune: the small grid's schedule meets the targets" PROPERTIES
    TIMEOUT 300)
endif()

# Issue 26: the shipped tuned schedules (data/gains/tuned_*.json) meet every target of
# Appendix E and the report's ten examples (tools/gain_evaluation.py --quick, about 20 runs).
# The full battery with the held-out conditions is docs/gain_evaluation.md's command.
if(TARGET f111sim_app)
  add_test(NAME "tune: the shipped tuned schedules fly the report's examples as it says"
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/gain_evaluation.py
      --app $<TARGET_FILE:f111sim_app> --data-dir ${PROJECT_SOURCE_DIR}/data --quick
      --gains tuned --check tuned --work ${PROJECT_BINARY_DIR}/gain_evaluation_quick --jobs 2)
  set_tests_properties("tune: the shipped tuned schedules fly the report's examples as it says"
    PROPERTIES TIMEOUT 300)
endif()
