# find_package(f111sim) from an installed tree keeps working.
add_test(NAME "install: consumer project builds and runs against the installed library"
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/install_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("install: consumer project builds and runs against the installed library"
  PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "tas_mps 237.7")
