find_package(benchmark QUIET)
# Every bench/*_bench.cpp is one benchmark program (Google Benchmark where it is installed).
if(benchmark_FOUND)
  file(GLOB ISOCURATE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
  foreach(bench_source ${ISOCURATE_BENCHES})
    get_filename_component(bench_name ${bench_source} NAME_WE)
    add_executable(${bench_name} ${bench_source})
    target_link_libraries(${bench_name} PRIVATE isocurate_lib benchmark::benchmark)
    target_compile_definitions(${bench_name} PRIVATE
      ISOCURATE_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  endforeach()
endif()
