# Four aircraft flown in lock-step by a host-written pilot, one shared const
# model, one thread per aircraft; checks the threaded run is bit-identical to
# a serial one (exit status 1 if not). Links only the lean core.
#   cmake -S examples/lockstep_pilots -B build-lockstep -DCMAKE_PREFIX_PATH=<f111sim prefix>
#   cmake --build build-lockstep && build-lockstep/lockstep_pilots [data_dir]
cmake_minimum_required(VERSION 3.20)
project(lockstep_pilots LANGUAGES CXX)

find_package(f111sim 0.1 REQUIRED)
find_package(Threads REQUIRED)

add_executable(lockstep_pilots main.cc)
target_link_libraries(lockstep_pilots PRIVATE f111sim::core Threads::Threads)
target_compile_features(lockstep_pilots PRIVATE cxx_std_20)
target_compile_definitions(lockstep_pilots PRIVATE F111SIM_DATA_DIR="${f111sim_DATA_DIR}")
