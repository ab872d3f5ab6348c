cmake_minimum_required(VERSION 3.20)

project(f111sim
  VERSION 0.1.0
  DESCRIPTION "F-111C flight dynamics and manoeuvre controller library (after DSTO-RR-0129)"
  LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(F111_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(F111_BUILD_TESTS "Build the test suite" ON)
option(F111_BUILD_BENCHMARKS "Build bench/ (needs Google Benchmark)" ON)
option(F111_BUILD_APP "Build the f111sim command-line app" ON)

include(GNUInstallDirs)
include(cmake/CompilerWarnings.cmake)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
# Batch runs fly their cases in parallel (src/batch, docs/batch.md).
find_package(OpenMP REQUIRED)

# One component a folder: src/<component>/*.cc all go into the one library.
# F111_COMPONENTS (a list of folder names, empty = all) narrows the build to
# some components, for working on one while another is half-written.
set(F111_COMPONENTS "" CACHE STRING "Components to build (empty = all)")
if(F111_COMPONENTS)
  set(F111_SOURCES "")
  foreach(component ${F111_COMPONENTS})
    file(GLOB component_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${component}/*.cc)
    list(APPEND F111_SOURCES ${component_sources})
  endforeach()
else()
  file(GLOB F111_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/*.cc)
endif()
add_library(f111sim ${F111_SOURCES})
add_library(f111sim::f111sim ALIAS f111sim)
target_include_directories(f111sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(f111sim PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
target_link_libraries(f111sim PRIVATE OpenMP::OpenMP_CXX)
target_compile_features(f111sim PUBLIC cxx_std_20)
f111_set_warnings(f111sim)
set_target_properties(f111sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The shipped data folder, so the app and tests find the database without
# being told; an installed library uses the installed copy.
set(F111_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/f111sim)
configure_file(cmake/build_config.h.in ${PROJECT_BINARY_DIR}/include/f111/build_config.h @ONLY)

if(F111_BUILD_APP)
  find_package(CLI11 REQUIRED)
  file(GLOB F111_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/f111sim/*.cc)
  add_executable(f111sim_app ${F111_APP_SOURCES})
  set_target_properties(f111sim_app PROPERTIES OUTPUT_NAME f111sim)
  target_link_libraries(f111sim_app PRIVATE f111sim CLI11::CLI11)
  f111_set_warnings(f111sim_app)
endif()

# Developer tools (database generator, documentation tables).
file(GLOB F111_TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/*.cc)
foreach(tool_source ${F111_TOOL_SOURCES})
  get_filename_component(tool_name ${tool_source} NAME_WE)
  add_executable(${tool_name} ${tool_source})
  target_link_libraries(${tool_name} PRIVATE f111sim)
  f111_set_warnings(${tool_name})
endforeach()

add_subdirectory(python)  # the Python package f111sim (python/CMakeLists.txt, docs/python.md)

if(F111_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(F111_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is not built")
  endif()
endif()

# Installation and the find_package(f111sim) config.
install(TARGETS f111sim EXPORT f111simTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/f111 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/f111/build_config.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/f111)
install(DIRECTORY data/ DESTINATION ${F111_INSTALL_DATADIR})
include(cmake/plot.cmake)
if(F111_BUILD_APP)
  install(TARGETS f111sim_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT f111simTargets NAMESPACE f111sim::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/f111sim)

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/f111simConfig.cmake.in
  ${PROJECT_BINARY_DIR}/f111simConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/f111sim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/f111simConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/f111simConfig.cmake ${PROJECT_BINARY_DIR}/f111simConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/f111sim)
