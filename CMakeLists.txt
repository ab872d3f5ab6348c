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
# BUILD_SHARED_LIBS (default OFF: static libraries) builds libf111sim_core,
# libf111sim and libf111sim_tune as versioned shared libraries
# (docs/embedding.md, "Shared libraries").
option(BUILD_SHARED_LIBS "Build the f111sim libraries as shared libraries" OFF)

include(GNUInstallDirs)
include(cmake/CompilerWarnings.cmake)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
# No source or build path in what is compiled (__FILE__, debug information),
# so that installed files are the same whichever folders they were built in
# (tests/install/check_no_tree_paths.py).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options("-ffile-prefix-map=${PROJECT_SOURCE_DIR}/=" "-ffile-prefix-map=${PROJECT_BINARY_DIR}/=")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
# Batch runs fly their cases in parallel (src/batch, docs/batch.md).
find_package(OpenMP REQUIRED)
# f111sim::tune (src/tune, docs/tuning.md) searches gains with NLopt's
# derivative-free optimisers; only it links NLopt.
find_package(NLopt REQUIRED)

# One component a folder. The lean core (physics, trim, control, manoeuvres,
# tracks, the flight loop) goes into f111sim::core, whose public headers
# include neither nlohmann/json nor fmt and whose link interface has no
# OpenMP; the JSON-facing edges (scenario, io, batch) go into
# f111sim::f111sim, which links the core publicly (docs/embedding.md).
# io/sample.h is part of the flight loop's interface (sim/flight.h), so its
# source is in the core.
set(F111_CORE_COMPONENTS atmosphere environment common geo database fcs airframe aircraft trim control manoeuvre
  track sim)
set(F111_CORE_EXTRA_SOURCES ${PROJECT_SOURCE_DIR}/src/io/sample.cc)
# Components that are libraries of their own on top of the full one, not
# part of it: the C API (cmake/c_api.cmake) and the FMU (cmake/fmu.cmake).
set(F111_SEPARATE_COMPONENTS c_api fmu tune)
# F111_COMPONENTS (a list of folder names, empty = all) narrows the build to
# some components, for working on one while another is half-written.
set(F111_COMPONENTS "" CACHE STRING "Components to build (empty = all)")
file(GLOB F111_ALL_COMPONENT_DIRS LIST_DIRECTORIES true RELATIVE ${PROJECT_SOURCE_DIR}/src
  CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*)
set(F111_CORE_SOURCES "")
set(F111_FULL_SOURCES "")
foreach(component ${F111_ALL_COMPONENT_DIRS})
  if(NOT IS_DIRECTORY ${PROJECT_SOURCE_DIR}/src/${component})
    continue()
  endif()
  if(F111_COMPONENTS AND NOT component IN_LIST F111_COMPONENTS)
    continue()
  endif()
  if(component IN_LIST F111_SEPARATE_COMPONENTS)
    continue()
  endif()
  file(GLOB component_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${component}/*.cc)
  if(component IN_LIST F111_CORE_COMPONENTS)
    list(APPEND F111_CORE_SOURCES ${component_sources})
  else()
    list(APPEND F111_FULL_SOURCES ${component_sources})
  endif()
endforeach()
foreach(extra ${F111_CORE_EXTRA_SOURCES})
  if(extra IN_LIST F111_FULL_SOURCES)
    list(REMOVE_ITEM F111_FULL_SOURCES ${extra})
    list(APPEND F111_CORE_SOURCES ${extra})
  endif()
endforeach()

# The shipped data folder. The library looks for it relative to itself and
# to the running executable (F111_DATA_RELATIVE_TO_*), so a moved prefix
# keeps working (src/common/data_path.cc). The build tree is laid out as an
# install is: bin/, lib/ and share/f111sim, a link to the source tree's
# data/, so that its binaries find the data the same way and nothing
# compiled names the source or build tree.
set(F111_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/f111sim)
file(RELATIVE_PATH F111_DATA_RELATIVE_TO_BINDIR /prefix/${CMAKE_INSTALL_BINDIR}
  /prefix/${F111_INSTALL_DATADIR})
file(RELATIVE_PATH F111_DATA_RELATIVE_TO_LIBDIR /prefix/${CMAKE_INSTALL_LIBDIR}
  /prefix/${F111_INSTALL_DATADIR})
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${PROJECT_BINARY_DIR}/${F111_INSTALL_DATADIR} SYMBOLIC)
# Its bin/ holds the plot scripts, as an install's does (batch and tune runs
# look for them beside the executable: src/batch/plots.cc).
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
foreach(f111_plot_entry f111sim-plot f111sim-plot-study f111sim-plot-turbulence f111sim-plot-gains)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scripts/${f111_plot_entry}
    ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/${f111_plot_entry} SYMBOLIC)
endforeach()
# The install layout and the version (no path: not installed, but compiled
# into installed binaries), and the installed version header.
configure_file(cmake/build_config.h.in ${PROJECT_BINARY_DIR}/include/f111/build_config.h @ONLY)
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/include/f111/version.h @ONLY)

# The shipped database compiled into the core (AircraftDatabase::builtin).
include(cmake/builtin_database.cmake)
if("${PROJECT_SOURCE_DIR}/src/database/builtin_database.cc" IN_LIST F111_CORE_SOURCES)
  list(APPEND F111_CORE_SOURCES ${F111_BUILTIN_DATABASE_SOURCE})
endif()

# A shared library is versioned (0.x: the ABI may change with the minor
# version, so the SONAME is libf111sim_core.so.0.1) and finds the f111sim
# libraries it needs beside itself, wherever the prefix is moved.
set(F111_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
if(PROJECT_VERSION_MAJOR GREATER 0)
  set(F111_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
function(f111_library_properties target)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON
    VERSION ${PROJECT_VERSION} SOVERSION ${F111_SOVERSION} INSTALL_RPATH "$ORIGIN")
endfunction()

add_library(f111sim_core ${F111_CORE_SOURCES})
add_library(f111sim::core ALIAS f111sim_core)
set_target_properties(f111sim_core PROPERTIES EXPORT_NAME core)
f111_library_properties(f111sim_core)
target_include_directories(f111sim_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(f111sim_core PUBLIC Eigen3::Eigen)
# PRIVATE: a static core carries fmt as $<LINK_ONLY:fmt::fmt> only, so no
# include path or define (FMT_SHARED) reaches a consumer, and a shared core
# carries nothing. nlohmann_json is header-only: nothing to link, so it is
# not exported at all and a core consumer need not have it.
target_link_libraries(f111sim_core PRIVATE fmt::fmt $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
  ${CMAKE_DL_LIBS})
target_compile_features(f111sim_core PUBLIC cxx_std_20)
f111_set_warnings(f111sim_core)

if(NOT F111_FULL_SOURCES)
  # F111_COMPONENTS named core components only: the full target is empty.
  file(WRITE ${PROJECT_BINARY_DIR}/f111sim_no_full_components.cc
    "// F111_COMPONENTS selects no component of the full library.\n")
  set(F111_FULL_SOURCES ${PROJECT_BINARY_DIR}/f111sim_no_full_components.cc)
endif()
add_library(f111sim ${F111_FULL_SOURCES})
add_library(f111sim::f111sim ALIAS f111sim)
f111_library_properties(f111sim)
target_link_libraries(f111sim PUBLIC f111sim_core nlohmann_json::nlohmann_json)
# Batch runs fly their cases in parallel (src/batch, docs/batch.md).
target_link_libraries(f111sim PRIVATE fmt::fmt OpenMP::OpenMP_CXX)
f111_set_warnings(f111sim)

# The report's controller tuning (§3.3) on any plant: f111sim::tune, its own
# library so that only a program that tunes links NLopt.
if(NOT F111_COMPONENTS)
  include(cmake/tune.cmake)
endif()

if(F111_BUILD_APP)
  find_package(CLI11 REQUIRED)
  file(GLOB F111_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/f111sim/*.cc)
  add_executable(f111sim_app ${F111_APP_SOURCES})
  set_target_properties(f111sim_app PROPERTIES OUTPUT_NAME f111sim)
  target_link_libraries(f111sim_app PRIVATE f111sim f111sim_tune fmt::fmt CLI11::CLI11)
  # A shared build's installed app finds the libraries beside it, wherever the
  # prefix is moved.
  file(RELATIVE_PATH f111_libdir_from_bindir /prefix/${CMAKE_INSTALL_BINDIR}
    /prefix/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(f111sim_app PROPERTIES INSTALL_RPATH "$ORIGIN/${f111_libdir_from_bindir}")
  f111_set_warnings(f111sim_app)
endif()

# Developer tools (database generator, documentation tables).
file(GLOB F111_TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/*.cc)
foreach(tool_source ${F111_TOOL_SOURCES})
  get_filename_component(tool_name ${tool_source} NAME_WE)
  add_executable(${tool_name} ${tool_source})
  target_link_libraries(${tool_name} PRIVATE f111sim fmt::fmt)
  f111_set_warnings(${tool_name})
endforeach()
if(TARGET gen_database)
  # A developer tool, never installed: it writes the source tree's data by default.
  target_compile_definitions(gen_database PRIVATE F111_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

# The C API (f111sim::c, include/f111sim.h) and the FMI 2.0 co-simulation
# FMU written on it (docs/c_api.md, docs/fmu.md).
if(NOT F111_COMPONENTS)
  include(cmake/c_api.cmake)
  include(cmake/fmu.cmake)
endif()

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

# Installation; the find_package(f111sim) package, one export set per
# component (cmake/package.cmake).
install(DIRECTORY include/f111 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(F111_C_API_TARGETS)
  install(FILES include/f111sim.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
install(FILES ${PROJECT_BINARY_DIR}/include/f111/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/f111)
install(DIRECTORY data/ DESTINATION ${F111_INSTALL_DATADIR})
include(cmake/plot.cmake)
if(F111_BUILD_APP)
  install(TARGETS f111sim_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
include(cmake/package.cmake)
include(cmake/pkgconfig.cmake)

# Installed documentation, the man page and the paths --help names (issue 28).
include(cmake/docs.cmake)
