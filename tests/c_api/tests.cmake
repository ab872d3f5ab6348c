# The C API's unit tests (c_api_test.cc, in test_c_api) link its static
# library; and examples/c_trim_and_fly is built here too, as strict C99
# against the build tree's libf111sim_c.so, and run (the install test builds
# it again against a moved install).
if(NOT TARGET f111sim_c)
  return()
endif()
target_link_libraries(test_c_api PRIVATE f111sim_c_static)

add_executable(c_trim_and_fly_in_build ${PROJECT_SOURCE_DIR}/examples/c_trim_and_fly/c_trim_and_fly.c)
set_target_properties(c_trim_and_fly_in_build PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
target_compile_options(c_trim_and_fly_in_build PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(c_trim_and_fly_in_build PRIVATE f111sim_c m)
add_test(NAME "c_api: the C99 example trims and flies through libf111sim_c.so"
  COMMAND c_trim_and_fly_in_build ${PROJECT_SOURCE_DIR}/data)

# The shared library's ABI is the header's functions: nothing of the C++
# library inside it is exported (src/c_api/f111sim_c.map), and every
# function the header declares is.
add_test(NAME "c_api: libf111sim_c.so exports exactly the functions f111sim.h declares"
  COMMAND bash -c [=[
    set -euo pipefail
    exported="$(nm -D --defined-only "$1" | awk '{print $3}' | sort)"
    declared="$(grep -oE 'F111SIM_API [^(]*\bf111sim_[a-z_0-9]+\(' "$2" |
      grep -oE 'f111sim_[a-z_0-9]+' | sort)"
    if [ "$exported" != "$declared" ]; then
      diff <(echo "$exported") <(echo "$declared") || true
      echo "FAILED: exported (<) and declared (>) differ"; exit 1
    fi
    echo "$(echo "$exported" | wc -l) functions exported, all declared in f111sim.h"
  ]=] check $<TARGET_FILE:f111sim_c> ${PROJECT_SOURCE_DIR}/include/f111sim.h)
