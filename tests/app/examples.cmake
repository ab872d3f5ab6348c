# Issue 7: every shipped example flown through `f111sim run` (a fixture), then its outputs
# checked against what the report says of it (check_example.py, Debian's python3, standard
# library only). Each example flies in well under a second.
find_program(F111_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(f111_example_python "${F111_SYSTEM_PYTHON}")
if(NOT F111_SYSTEM_PYTHON)
  set(f111_example_python /usr/bin/python3)  # the checks then fail, visibly
endif()
set(F111_EXAMPLES appendix_e table08_throttle_step table09_accel_decel table10_pushover_pullup
  table11_pullup table12_level_turn_g table13_level_turn_alpha table14_altitude_change
  table15_dive_climb table16_altitude_change_turn table17_hook_turn)
foreach(example ${F111_EXAMPLES})
  set(scenario ${PROJECT_SOURCE_DIR}/data/scenarios/${example}.json)
  set(out_dir ${PROJECT_BINARY_DIR}/examples/${example})
  # Flies into a fresh folder and checks the summary and files it wrote.
  add_test(NAME "app: example ${example} flies"
    COMMAND ${f111_example_python} ${CMAKE_CURRENT_LIST_DIR}/check_run_outputs.py
      $<TARGET_FILE:f111sim_app> ${scenario} ${out_dir})
  set_tests_properties("app: example ${example} flies" PROPERTIES
    FIXTURES_SETUP f111_example_${example} TIMEOUT 120)
  add_test(NAME "app: example ${example} meets the report"
    COMMAND ${f111_example_python} ${CMAKE_CURRENT_LIST_DIR}/check_example.py ${example}
      ${out_dir} ${scenario})
  set_tests_properties("app: example ${example} meets the report" PROPERTIES
    FIXTURES_REQUIRED f111_example_${example} TIMEOUT 60)
endforeach()

# §UNITS: Appendix E with British console units prints lb, kn, lbf and nmi; its files are the
# SI run's.
add_test(NAME "app: example appendix_e with British console units"
  COMMAND ${f111_example_python} ${CMAKE_CURRENT_LIST_DIR}/check_example.py --british
    $<TARGET_FILE:f111sim_app> ${PROJECT_SOURCE_DIR}/data/scenarios/appendix_e.json
    ${PROJECT_BINARY_DIR}/examples/appendix_e ${PROJECT_BINARY_DIR}/examples/appendix_e_british)
set_tests_properties("app: example appendix_e with British console units" PROPERTIES
  FIXTURES_REQUIRED f111_example_appendix_e TIMEOUT 60)
