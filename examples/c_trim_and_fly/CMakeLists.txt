# Trims and flies the aircraft through the C API (include/f111sim.h) from a
# C99 program, linking only f111sim::c (a shared library with the C++
# library inside it), asking the package for that component alone:
#   cmake -S examples/c_trim_and_fly -B build-c -DCMAKE_PREFIX_PATH=<f111sim prefix>
#   cmake --build build-c && build-c/c_trim_and_fly [data_dir]
cmake_minimum_required(VERSION 3.20)
project(c_trim_and_fly LANGUAGES C)

find_package(f111sim 0.1 REQUIRED COMPONENTS c)

add_executable(c_trim_and_fly c_trim_and_fly.c)
set_target_properties(c_trim_and_fly PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
# The header is strict C99: the example is its check.
target_compile_options(c_trim_and_fly PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(c_trim_and_fly PRIVATE f111sim::c m)
# The installed data folder, as the package found it (follows a moved prefix).
target_compile_definitions(c_trim_and_fly PRIVATE F111SIM_DATA_DIR="${f111sim_DATA_DIR}")
