# Trims on the database built into the library, with no data folder at all,
# asking the package for the lean core alone: only Eigen is searched (and
# fmt, as a link dependency, where the core is a static library):
#   cmake -S examples/builtin_database -B build-builtin -DCMAKE_PREFIX_PATH=<f111sim prefix>
#   cmake --build build-builtin && build-builtin/builtin_database [windtunnel|flighttest]
# Against a shared-library prefix it builds with fmt's and nlohmann_json's
# packages hidden and runs with the prefix's share/f111sim deleted
# (tests/install/shared_install.sh).
cmake_minimum_required(VERSION 3.20)
project(builtin_database LANGUAGES CXX)

find_package(f111sim 0.1 REQUIRED COMPONENTS core)

add_executable(builtin_database main.cc)
target_link_libraries(builtin_database PRIVATE f111sim::core)
