# docs/trim.md holds the envelope the code computes.
add_test(NAME "trim: docs envelope table matches the computed trims"
  COMMAND trim_envelope --check ${PROJECT_SOURCE_DIR}/docs/trim.md ${PROJECT_SOURCE_DIR}/data)
set_tests_properties("trim: docs envelope table matches the computed trims" PROPERTIES TIMEOUT 300)
