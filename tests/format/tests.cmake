# The tree stays clean under the repo's .clang-format. Without clang-format
# the check cannot run: the script exits 77 and CTest reports the test as
# skipped (not passed).
add_test(NAME "format: every C++ file is clang-formatted"
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("format: every C++ file is clang-formatted" PROPERTIES SKIP_RETURN_CODE 77)
