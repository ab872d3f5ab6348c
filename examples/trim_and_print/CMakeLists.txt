# Trims the aircraft at a flight condition and prints the report's trim block,
# linking only the lean core (no JSON library on the compile line):
#   cmake -S examples/trim_and_print -B build-trim -DCMAKE_PREFIX_PATH=<f111sim prefix>
#   cmake --build build-trim && build-trim/trim_and_print [altitude_ft mach [data_dir]]
cmake_minimum_required(VERSION 3.20)
project(trim_and_print LANGUAGES CXX)

find_package(f111sim 0.1 REQUIRED)

add_executable(trim_and_print main.cc)
target_link_libraries(trim_and_print PRIVATE f111sim::core)
# The installed data folder, as the package found it (follows a moved prefix).
target_compile_definitions(trim_and_print PRIVATE F111SIM_DATA_DIR="${f111sim_DATA_DIR}")
