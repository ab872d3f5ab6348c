# The §7 velocity bleed-off study (docs/velocity_bleed_off.md): the matrix is
# flown once into the build folder (a fixture), the study's table and
# Figures 30-32 are made from it (a second fixture), and the report's trends
# are asserted on the table. The study's Python has its own unittest suite.
# Debian's python3 with matplotlib is required (scripts/setup-deps.sh).
find_program(F111_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(f111_study_python "${F111_SYSTEM_PYTHON}")
if(NOT F111_SYSTEM_PYTHON)
  set(f111_study_python /usr/bin/python3)
endif()
set(f111_study_env "PYTHONPATH=${PROJECT_SOURCE_DIR}/python" "MPLBACKEND=Agg")

add_test(NAME "batch: study.py unit tests"
  COMMAND ${f111_study_python} -m unittest discover -s ${CMAKE_CURRENT_LIST_DIR}
    -p "study_test.py" -v)
set_tests_properties("batch: study.py unit tests" PROPERTIES ENVIRONMENT "${f111_study_env}"
  TIMEOUT 120)

if(NOT TARGET f111sim_app)
  return()
endif()
set(f111_study_out ${PROJECT_BINARY_DIR}/studies/velocity_bleed_off)
add_test(NAME "batch: fly the velocity bleed-off matrix"
  COMMAND ${CMAKE_COMMAND} -E env
    $<TARGET_FILE:f111sim_app> batch ${PROJECT_SOURCE_DIR}/data/studies/velocity_bleed_off.json
    --out ${f111_study_out} --jobs 2)
set_tests_properties("batch: fly the velocity bleed-off matrix" PROPERTIES
  FIXTURES_SETUP velocity_bleed_off_run TIMEOUT 600)

add_test(NAME "batch: velocity bleed-off table and Figures 30-32"
  COMMAND ${f111_study_python} ${PROJECT_SOURCE_DIR}/scripts/f111sim-plot-study ${f111_study_out})
set_tests_properties("batch: velocity bleed-off table and Figures 30-32" PROPERTIES
  FIXTURES_REQUIRED velocity_bleed_off_run FIXTURES_SETUP velocity_bleed_off_table
  ENVIRONMENT "${f111_study_env}" TIMEOUT 300)

add_test(NAME "batch: velocity bleed-off trends of the report"
  COMMAND ${f111_study_python} ${CMAKE_CURRENT_LIST_DIR}/velocity_bleed_off_trends.py -v)
set_tests_properties("batch: velocity bleed-off trends of the report" PROPERTIES
  FIXTURES_REQUIRED velocity_bleed_off_table
  ENVIRONMENT "${f111_study_env};F111_STUDY_OUT=${f111_study_out}" TIMEOUT 120)

add_test(NAME "batch: a matrix with a bad pointer exits 2 naming the axis"
  COMMAND bash -c "$<TARGET_FILE:f111sim_app> batch \"$0\" --out \"$1\" 2>&1 | grep -q \"axis 'case': pointer '/aircraft/mas_kg' does not resolve\"; s=(\${PIPESTATUS[@]}); test \${s[0]} = 2 -a \${s[1]} = 0"
    ${CMAKE_CURRENT_LIST_DIR}/bad_pointer_matrix.json ${PROJECT_BINARY_DIR}/studies/bad_pointer)
