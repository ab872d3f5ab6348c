# Documentation beyond the checkout (issue 28): what an installed, moved
# prefix carries (docs, man page, $schema, --help's paths), and the
# checkout's own references (examples/README.md, $schema).
if(TARGET f111sim_app)
  add_test(NAME "docs: a moved install carries the docs, the man page and the schema its scenarios name"
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/installed_docs.sh ${PROJECT_BINARY_DIR}
      ${PROJECT_SOURCE_DIR})
  set_tests_properties(
    "docs: a moved install carries the docs, the man page and the schema its scenarios name"
    PROPERTIES TIMEOUT 300)
endif()
add_test(NAME "docs: examples/README.md lists every example; every \$schema in the checkout resolves"
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_checkout_docs.sh ${PROJECT_SOURCE_DIR})
