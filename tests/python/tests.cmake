# The Python package f111sim (python/, docs/python.md): its test suite
# against the build tree's package and CLI, and the installed package from
# a moved prefix (Appendix E to the CLI's numbers, and examples/python).
if(NOT TARGET _f111sim)
  return()
endif()
if(NOT TARGET f111sim_app)
  message(WARNING "python tests: the f111sim app is not built; they compare against it")
  return()
endif()

add_test(NAME "python: f111sim package tests"
  COMMAND ${F111_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/run_tests.py)
set_tests_properties("python: f111sim package tests" PROPERTIES TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;F111SIM_CLI=$<TARGET_FILE:f111sim_app>;F111SIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")

foreach(mode appendix_e example)
  add_test(NAME "python: installed package in a moved prefix (${mode})"
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/installed_python.sh ${mode} ${PROJECT_BINARY_DIR}
      ${PROJECT_SOURCE_DIR} ${F111_PYTHON_EXECUTABLE} ${F111_PYTHON_INSTALL_DIR}
      $<TARGET_FILE:f111sim_app>)
  set_tests_properties("python: installed package in a moved prefix (${mode})" PROPERTIES
    TIMEOUT 600)
endforeach()
