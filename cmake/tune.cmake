# f111sim::tune: the report's tuning method (§3.3) as a library (docs/tuning.md),
# used by `f111sim tune`. It links the full library and, privately, NLopt.
file(GLOB F111_TUNE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tune/*.cc)
add_library(f111sim_tune ${F111_TUNE_SOURCES})
add_library(f111sim::tune ALIAS f111sim_tune)
set_target_properties(f111sim_tune PROPERTIES EXPORT_NAME tune)
f111_library_properties(f111sim_tune)
target_link_libraries(f111sim_tune PUBLIC f111sim PRIVATE fmt::fmt NLopt::nlopt)
f111_set_warnings(f111sim_tune)
