# The Python package f111sim (docs/python.md): python/f111sim/*.py and the
# compiled module _f111sim (python/_f111sim/*.cc) over the full library.
# In the build tree the package is assembled in <build>/python/f111sim, so
# that PYTHONPATH=<build>/python imports it (the tests do); `cmake --install`
# puts it in F111_PYTHON_INSTALL_DIR under the prefix. python/f111plot (the
# plots) is installed by cmake/plot.cmake.
# Debian's python3 by default: its NumPy, pandas and pytest are the
# packages scripts/setup-deps.sh installs (a pyenv or venv python on PATH
# would not have them).
set(f111_python_guess "")
if(EXISTS /usr/bin/python3)
  set(f111_python_guess /usr/bin/python3)
endif()
set(F111_PYTHON "${f111_python_guess}" CACHE FILEPATH
  "The Python the package is built for and tested with (empty: the first on PATH)")
if(F111_PYTHON)
  set(Python3_EXECUTABLE ${F111_PYTHON})
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
set(f111_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(f111_python_default ON)
endif()
option(F111_BUILD_PYTHON "Build the Python package f111sim (needs pybind11-dev, python3-dev)"
  ${f111_python_default})
if(NOT F111_BUILD_PYTHON)
  message(STATUS "Python package f111sim not built (pybind11 or Python 3 not found)")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

# Relative to the prefix. Debian's own layout is lib/python3/dist-packages;
# the library's libdir is used so that a multiarch prefix keeps its Python
# beside its libraries (docs/python.md says how to set PYTHONPATH).
set(F111_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
  "Where cmake --install puts the f111sim package, relative to the prefix")

file(GLOB f111_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/_f111sim/*.cc)
# NO_EXTRAS: no link-time optimisation (minutes of linking on CI's 2 cores).
pybind11_add_module(_f111sim NO_EXTRAS ${f111_python_sources})
target_link_libraries(_f111sim PRIVATE f111sim)
f111_set_warnings(_f111sim)
set(f111_python_build_dir ${PROJECT_BINARY_DIR}/python/f111sim)
set_target_properties(_f111sim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${f111_python_build_dir})
# For tests/python/tests.cmake (another directory scope).
set(F111_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The Python of the f111sim package")

# The pure-Python part, copied into the build tree's package at configure
# time (configure_file re-runs when a file changes).
file(GLOB f111_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/f111sim/*.py)
foreach(python_file ${f111_python_files})
  get_filename_component(name ${python_file} NAME)
  configure_file(${python_file} ${f111_python_build_dir}/${name} COPYONLY)
endforeach()

# An installed package finds the installed data relative to itself, so the
# prefix can be moved (f111sim/_paths.py reads this file).
file(RELATIVE_PATH f111_python_data_relative
  ${CMAKE_INSTALL_PREFIX}/${F111_PYTHON_INSTALL_DIR}/f111sim
  ${CMAKE_INSTALL_PREFIX}/${F111_INSTALL_DATADIR})
file(WRITE ${PROJECT_BINARY_DIR}/python/install/_installed.py
  "# Installed with the package (python/CMakeLists.txt): the shipped data relative to it.\n"
  "DATA_DIR_RELATIVE = \"${f111_python_data_relative}\"\n")
# The build tree's package finds the build tree's share/f111sim the same way
# (no absolute path in either).
file(RELATIVE_PATH f111_python_build_data_relative ${f111_python_build_dir}
  ${PROJECT_BINARY_DIR}/${F111_INSTALL_DATADIR})
file(WRITE ${f111_python_build_dir}/_installed.py
  "# Written by python/CMakeLists.txt for the build tree: its data relative to the package.\n"
  "DATA_DIR_RELATIVE = \"${f111_python_build_data_relative}\"\n")

# With BUILD_SHARED_LIBS the module finds libf111sim relative to itself.
file(RELATIVE_PATH f111_python_to_libdir
  ${CMAKE_INSTALL_PREFIX}/${F111_PYTHON_INSTALL_DIR}/f111sim ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(_f111sim PROPERTIES INSTALL_RPATH "$ORIGIN/${f111_python_to_libdir}")
install(TARGETS _f111sim LIBRARY DESTINATION ${F111_PYTHON_INSTALL_DIR}/f111sim)
install(FILES ${f111_python_files} ${PROJECT_BINARY_DIR}/python/install/_installed.py
  DESTINATION ${F111_PYTHON_INSTALL_DIR}/f111sim)
