# docs/atmosphere.md must hold the departure table that the code computes.
add_test(NAME "atmosphere: docs table matches the computed departures"
  COMMAND atmosphere_report --check ${PROJECT_SOURCE_DIR}/docs/atmosphere.md)
