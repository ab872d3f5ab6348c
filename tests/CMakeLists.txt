find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main shared by every test executable.
add_library(f111_catch_main OBJECT catch_main.cc)
target_link_libraries(f111_catch_main PUBLIC Catch2::Catch2)

# Helpers shared by the tests that fly the full model (tests/support/).
file(GLOB F111_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cc)
add_library(f111_test_support OBJECT ${F111_TEST_SUPPORT_SOURCES})
target_link_libraries(f111_test_support PUBLIC f111sim Catch2::Catch2)
target_compile_definitions(f111_test_support PRIVATE F111_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
f111_set_warnings(f111_test_support)

# One test executable per component folder: tests/<component>/*_test.cc.
file(GLOB F111_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(test_dir ${F111_TEST_DIRS})
  if(IS_DIRECTORY ${test_dir})
    get_filename_component(component ${test_dir} NAME)
    file(GLOB component_tests CONFIGURE_DEPENDS ${test_dir}/*_test.cc)
    if(component_tests)
      set(test_target test_${component})
      add_executable(${test_target} ${component_tests} $<TARGET_OBJECTS:f111_catch_main>
        $<TARGET_OBJECTS:f111_test_support>)
      target_link_libraries(${test_target} PRIVATE f111sim fmt::fmt Catch2::Catch2)
      target_include_directories(${test_target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_compile_definitions(${test_target} PRIVATE
        F111_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        F111_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}")
      f111_set_warnings(${test_target})
      catch_discover_tests(${test_target}
        TEST_PREFIX "${component}: "
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
        PROPERTIES TIMEOUT 300)
    endif()
  endif()
endforeach()

# Script-driven tests (install + consumer build, CLI contract, generator
# reproducibility) live beside the component tests, each component's in
# tests/<component>/tests.cmake.
file(GLOB F111_EXTRA_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(extra_tests ${F111_EXTRA_TEST_FILES})
  include(${extra_tests})
endforeach()
