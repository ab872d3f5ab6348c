# The CMake package: one export set per component, each in its own targets
# file, loaded only when its component is asked for, so that a consumer of
# find_package(f111sim COMPONENTS core) searches for Eigen alone (and fmt,
# only as a link dependency of a static core). The config file
# (cmake/f111simConfig.cmake.in) reads the table built here: each
# component's targets file, the components it needs and the packages it
# needs, with their find_package arguments.
#
#   component  target(s)                       needs          packages (static build: + link-only ones)
#   core       f111sim::core                   -              Eigen3 (+ fmt)
#   full       f111sim::f111sim                core           nlohmann_json (+ fmt, OpenMP)
#   tune       f111sim::tune                   full           (+ fmt, NLopt)
#   c          f111sim::c (the C++ inside)     -              -
#   c_static   f111sim::c_static               full           (+ fmt)
set(F111_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/f111sim)
set(F111_PACKAGE_TABLE "")
set(F111_PACKAGE_COMPONENTS "")

# f111_package_component(<component> TARGETS ... [NEEDS component...]
#                        [PACKAGES name...] [STATIC_PACKAGES name...])
function(f111_package_component component)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "TARGETS;NEEDS;PACKAGES;STATIC_PACKAGES")
  set(packages ${arg_PACKAGES})
  if(NOT BUILD_SHARED_LIBS)
    list(APPEND packages ${arg_STATIC_PACKAGES})
  endif()
  install(TARGETS ${arg_TARGETS} EXPORT f111sim-${component}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT f111sim-${component} NAMESPACE f111sim:: FILE f111sim-${component}-targets.cmake
    DESTINATION ${F111_PACKAGE_DIR})
  set(names "")
  foreach(target ${arg_TARGETS})
    get_target_property(name ${target} EXPORT_NAME)
    if(NOT name)
      set(name ${target})
    endif()
    list(APPEND names f111sim::${name})
  endforeach()
  string(APPEND F111_PACKAGE_TABLE
    "set(_f111sim_${component}_targets \"${names}\")\n"
    "set(_f111sim_${component}_needs \"${arg_NEEDS}\")\n"
    "set(_f111sim_${component}_packages \"${packages}\")\n")
  set(F111_PACKAGE_TABLE "${F111_PACKAGE_TABLE}" PARENT_SCOPE)
  set(F111_PACKAGE_COMPONENTS ${F111_PACKAGE_COMPONENTS} ${component} PARENT_SCOPE)
endfunction()

# find_package arguments of every package a component may need.
string(APPEND F111_PACKAGE_TABLE
  "set(_f111sim_Eigen3_arguments \"3.3;NO_MODULE\")\n"
  "set(_f111sim_fmt_arguments \"\")\n"
  "set(_f111sim_nlohmann_json_arguments \"3.2\")\n"
  "set(_f111sim_OpenMP_arguments \"\")\n"
  "set(_f111sim_NLopt_arguments \"\")\n")

f111_package_component(core TARGETS f111sim_core PACKAGES Eigen3 STATIC_PACKAGES fmt)
f111_package_component(full TARGETS f111sim NEEDS core PACKAGES nlohmann_json
  STATIC_PACKAGES fmt OpenMP)
if(TARGET f111sim_tune)
  f111_package_component(tune TARGETS f111sim_tune NEEDS full STATIC_PACKAGES fmt NLopt)
endif()
if(TARGET f111sim_c)
  f111_package_component(c TARGETS f111sim_c)
  f111_package_component(c_static TARGETS f111sim_c_static NEEDS full STATIC_PACKAGES fmt)
endif()

include(CMakePackageConfigHelpers)
# f111sim_DATA_DIR is computed from the config file's own location
# (PACKAGE_PREFIX_DIR), so it follows a moved prefix.
configure_package_config_file(cmake/f111simConfig.cmake.in
  ${PROJECT_BINARY_DIR}/f111simConfig.cmake
  INSTALL_DESTINATION ${F111_PACKAGE_DIR}
  PATH_VARS F111_INSTALL_DATADIR)
# A 0.x minor release may change the API (semantic versioning's 0.y rule).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(F111_VERSION_COMPATIBILITY SameMinorVersion)
else()
  set(F111_VERSION_COMPATIBILITY SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/f111simConfigVersion.cmake
  COMPATIBILITY ${F111_VERSION_COMPATIBILITY})
install(FILES ${PROJECT_BINARY_DIR}/f111simConfig.cmake ${PROJECT_BINARY_DIR}/f111simConfigVersion.cmake
  DESTINATION ${F111_PACKAGE_DIR})
