# Each bench/*_bench.cc is its own Google Benchmark executable.
file(GLOB F111_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(bench_source ${F111_BENCH_SOURCES})
  get_filename_component(bench_name ${bench_source} NAME_WE)
  add_executable(${bench_name} ${bench_source})
  target_link_libraries(${bench_name} PRIVATE f111sim benchmark::benchmark benchmark::benchmark_main)
  f111_set_warnings(${bench_name})
endforeach()
