# The C API (include/f111sim.h, src/c_api/, docs/c_api.md) as two libraries
# built from the same objects:
#   f111sim::c         libf111sim_c.so, a shared library whose only exported
#                      symbols are the f111sim_* functions (the C ABI; the
#                      C++ library is linked into it and hidden)
#   f111sim::c_static  libf111sim_c.a, for linking into another shared
#                      object (the FMU) or a static program
# The objects are position independent (the whole library is, see
# CMakeLists.txt), so the static one links into shared objects.
enable_language(C)
file(GLOB F111_C_API_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/c_api/*.cc)
add_library(f111sim_c_objects OBJECT ${F111_C_API_SOURCES})
set_target_properties(f111sim_c_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(f111sim_c_objects PRIVATE f111sim fmt::fmt)
f111_set_warnings(f111sim_c_objects)

set(F111_C_API_INTERFACE_INCLUDES
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_library(f111sim_c SHARED $<TARGET_OBJECTS:f111sim_c_objects>)
add_library(f111sim::c ALIAS f111sim_c)
target_include_directories(f111sim_c INTERFACE ${F111_C_API_INTERFACE_INCLUDES})
target_link_libraries(f111sim_c PRIVATE f111sim fmt::fmt)
set_target_properties(f111sim_c PROPERTIES EXPORT_NAME c
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  # A shared build's libf111sim.so lies beside it.
  INSTALL_RPATH "$ORIGIN")
# Only the C functions leave the shared object: the C++ library inside it
# (and its templates) can neither clash with a host's own copy nor become
# part of the ABI.
set(F111_C_API_VERSION_SCRIPT ${PROJECT_SOURCE_DIR}/src/c_api/f111sim_c.map)
target_link_options(f111sim_c PRIVATE "LINKER:--version-script=${F111_C_API_VERSION_SCRIPT}"
  "LINKER:--no-undefined")
set_property(TARGET f111sim_c APPEND PROPERTY LINK_DEPENDS ${F111_C_API_VERSION_SCRIPT})

add_library(f111sim_c_static STATIC $<TARGET_OBJECTS:f111sim_c_objects>)
add_library(f111sim::c_static ALIAS f111sim_c_static)
target_include_directories(f111sim_c_static INTERFACE ${F111_C_API_INTERFACE_INCLUDES})
target_link_libraries(f111sim_c_static PRIVATE f111sim fmt::fmt)
set_target_properties(f111sim_c_static PROPERTIES EXPORT_NAME c_static OUTPUT_NAME f111sim_c)

set(F111_C_API_TARGETS f111sim_c f111sim_c_static)
