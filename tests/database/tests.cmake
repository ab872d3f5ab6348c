# The committed database files must be exactly what tools/gen_database.cc
# generates (docs/database.md, "Regenerating").
add_test(NAME "database: committed files match the generator"
  COMMAND gen_database --check ${PROJECT_SOURCE_DIR}/data/database)

# docs/database.md holds the Appendix E table (printed, before, now) that
# tools/appendix_e_table.py computes by flying the shipped scenario (issue 14).
find_program(F111_DATABASE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT F111_DATABASE_PYTHON)
  set(F111_DATABASE_PYTHON /usr/bin/python3)  # the check then fails, visibly
endif()
add_test(NAME "database: Appendix E table in docs/database.md is current"
  COMMAND ${F111_DATABASE_PYTHON} ${PROJECT_SOURCE_DIR}/tools/appendix_e_table.py
    $<TARGET_FILE:f111sim_app> ${PROJECT_SOURCE_DIR}/data/scenarios/appendix_e.json
    ${PROJECT_BINARY_DIR}/appendix_e_table --check ${PROJECT_SOURCE_DIR}/docs/database.md)
set_tests_properties("database: Appendix E table in docs/database.md is current" PROPERTIES
  TIMEOUT 120)
