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
