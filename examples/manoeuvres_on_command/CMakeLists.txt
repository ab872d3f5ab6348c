# Manoeuvres on command, with no JSON: a host flies a 90 deg level turn at
# 3 g, aborts it at t = 10 s into a pull-up, then commands an altitude
# change, all on one f111::Flight it clocks itself.
#   cmake -S examples/manoeuvres_on_command -B build-moc -DCMAKE_PREFIX_PATH=<f111sim prefix>
cmake_minimum_required(VERSION 3.20)
project(f111sim_manoeuvres_on_command LANGUAGES CXX)

find_package(f111sim REQUIRED)

add_executable(manoeuvres_on_command main.cc)
target_link_libraries(manoeuvres_on_command PRIVATE f111sim::core)
# The installed data folder, as the package found it (follows a moved prefix).
target_compile_definitions(manoeuvres_on_command PRIVATE F111SIM_DATA_DIR="${f111sim_DATA_DIR}")
