# Linearisation about trim across the envelope: every short-period, Dutch-roll
# and roll mode stable, and docs/fcs.md holds the computed table.
add_test(NAME "aircraft: modes stable across the envelope and documented"
  COMMAND mode_table --check ${PROJECT_SOURCE_DIR}/docs/fcs.md ${PROJECT_SOURCE_DIR}/data)
set_tests_properties("aircraft: modes stable across the envelope and documented" PROPERTIES TIMEOUT 300)
