# The published scenario schema (docs/scenario.schema.json) and the C++
# validator agree on the fixtures and on the shipped data/scenarios/
# (tests/scenario/check_schema.py). Debian's python3-jsonschema is only
# visible to the system interpreter, hence /usr/bin/python3.
add_test(NAME "scenario: schema and validator agree on fixtures and shipped scenarios"
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/check_schema.py ${PROJECT_SOURCE_DIR}
    $<TARGET_FILE:f111sim_app>)
