# A separate project that links f111sim the way another simulation would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<f111sim install prefix>
cmake_minimum_required(VERSION 3.20)
project(f111sim_consumer LANGUAGES CXX)

find_package(f111sim REQUIRED)

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE f111sim::f111sim)
