# Report-style plots (scripts/f111sim-plot, python/f111plot): every shipped
# scenario is flown once (a fixture) and plotted; the package's functions have
# their own unittest suite. Debian's python3 with matplotlib is required
# (scripts/setup-deps.sh installs it): without it these tests fail, they are
# not skipped.
find_program(F111_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(f111_plot_python "${F111_SYSTEM_PYTHON}")
if(NOT F111_SYSTEM_PYTHON)
  set(f111_plot_python /usr/bin/python3)
  message(WARNING "plot tests: /usr/bin/python3 not found; run scripts/setup-deps.sh")
else()
  execute_process(COMMAND ${F111_SYSTEM_PYTHON} -c "import matplotlib, numpy"
    RESULT_VARIABLE f111_matplotlib_missing OUTPUT_QUIET ERROR_QUIET)
  if(f111_matplotlib_missing)
    message(WARNING "plot tests: ${F111_SYSTEM_PYTHON} cannot import matplotlib; "
      "run scripts/setup-deps.sh (python3-matplotlib) or the plot tests fail")
  endif()
endif()

set(f111_plot_env "PYTHONPATH=${PROJECT_SOURCE_DIR}/python" "MPLBACKEND=Agg")

add_test(NAME "plot: /usr/bin/python3 imports matplotlib and numpy"
  COMMAND ${f111_plot_python} -c "import matplotlib, numpy; print(matplotlib.__version__)")

add_test(NAME "plot: f111plot unit tests"
  COMMAND ${f111_plot_python} -m unittest discover -s ${CMAKE_CURRENT_LIST_DIR} -p "test_*.py" -v)
set_tests_properties("plot: f111plot unit tests" PROPERTIES ENVIRONMENT "${f111_plot_env}"
  TIMEOUT 300)

if(NOT TARGET f111sim_app)
  return()
endif()
file(GLOB f111_plot_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenarios/*.json)
foreach(scenario ${f111_plot_scenarios})
  get_filename_component(name ${scenario} NAME_WE)
  set(run_dir ${PROJECT_BINARY_DIR}/plot_runs/${name})
  add_test(NAME "plot: fly ${name}"
    COMMAND ${f111_plot_python} ${PROJECT_SOURCE_DIR}/tests/app/check_run_outputs.py
      $<TARGET_FILE:f111sim_app> ${scenario} ${run_dir})
  set_tests_properties("plot: fly ${name}" PROPERTIES FIXTURES_SETUP plot_run_${name}
    TIMEOUT 300)
  add_test(NAME "plot: ${name} renders PNG and SVG"
    COMMAND ${f111_plot_python} ${CMAKE_CURRENT_LIST_DIR}/check_scenario_plot.py
      ${PROJECT_SOURCE_DIR} ${run_dir} ${PROJECT_BINARY_DIR}/plot_figures)
  set_tests_properties("plot: ${name} renders PNG and SVG" PROPERTIES
    FIXTURES_REQUIRED plot_run_${name} ENVIRONMENT "${f111_plot_env}" TIMEOUT 120)
endforeach()

# The installed script finds the installed package (cmake/plot.cmake).
add_test(NAME "plot: installed f111sim-plot plots a run"
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/installed_plot.sh ${PROJECT_BINARY_DIR}
    ${PROJECT_BINARY_DIR}/plot_runs/appendix_e)
set_tests_properties("plot: installed f111sim-plot plots a run" PROPERTIES
  FIXTURES_REQUIRED plot_run_appendix_e TIMEOUT 600)
