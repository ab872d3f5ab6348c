# The tree stays clean under the repo's .clang-format.
add_test(NAME "format: every C++ file is clang-formatted"
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
