# Install to a temporary prefix, move the prefix, then build and run every
# CMake project in examples/ (and a pkg-config consumer) against it with the
# source and build trees out of reach (install_examples.sh). The script's
# exit status decides; 77 means it could not hide the trees here.
add_test(NAME "install: examples build and run against a moved install with the trees hidden"
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/install_examples.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("install: examples build and run against a moved install with the trees hidden"
  PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# The shared-library form, built from the source alone in a temporary folder
# (nothing of this build reused; the compiler launcher, ccache here, only if
# this build has one): SONAMEs and RUNPATHs, no tree path in any installed
# file, a core-only consumer of a moved prefix with its data deleted and
# fmt's and nlohmann_json's packages hidden, the component errors
# (shared_install.sh). RUN_SERIAL: it builds on every core.
add_test(NAME "install: shared libraries: a core-only consumer trims on the built-in database in a moved prefix without data or fmt"
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/shared_install.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
    "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties("install: shared libraries: a core-only consumer trims on the built-in database in a moved prefix without data or fmt"
  PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# The core's public headers pull in neither nlohmann/json nor fmt: a
# translation unit including every one of them is preprocessed with -M and
# its dependency list searched (check_core_headers.cmake; a control run with
# io/table_json.h added must be caught).
get_target_property(f111_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
string(REPLACE ";" "|" f111_eigen_includes "${f111_eigen_includes}")
string(REPLACE ";" "|" f111_core_components "${F111_CORE_COMPONENTS}")
add_test(NAME "install: core public headers include neither nlohmann/json nor fmt"
  COMMAND ${CMAKE_COMMAND}
    -DCXX=${CMAKE_CXX_COMPILER}
    "-DINCLUDES=${PROJECT_SOURCE_DIR}/include|${PROJECT_BINARY_DIR}/include|${f111_eigen_includes}"
    "-DHEADER_ROOT=${PROJECT_SOURCE_DIR}/include/f111"
    "-DCOMPONENTS=${f111_core_components}"
    "-DEXTRA_HEADERS=io/sample.h|version.h"
    -DWORK=${PROJECT_BINARY_DIR}/core_header_check
    -P ${CMAKE_CURRENT_LIST_DIR}/check_core_headers.cmake)
