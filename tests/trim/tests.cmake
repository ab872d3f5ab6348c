# docs/trim.md holds the envelope the code computes.
add_test(NAME "trim: docs envelope table matches the computed trims"
  COMMAND trim_envelope --check ${PROJECT_SOURCE_DIR}/docs/trim.md ${PROJECT_SOURCE_DIR}/data)
set_tests_properties("trim: docs envelope table matches the computed trims" PROPERTIES TIMEOUT 300)

# docs/trim.md holds the envelope of the steady motions (turns, pull-up,
# climb, sideslip) the code computes, every trimmed point at rest.
add_test(NAME "trim: docs steady-motion envelope table matches the computed trims"
  COMMAND steady_trim_envelope --check ${PROJECT_SOURCE_DIR}/docs/trim.md ${PROJECT_SOURCE_DIR}/data)
set_tests_properties("trim: docs steady-motion envelope table matches the computed trims"
  PROPERTIES TIMEOUT 300)
