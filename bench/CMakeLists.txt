# Benchmarks (Google Benchmark, Debian libbenchmark-dev): never part of the pass/fail suite.
# bench/run-bench builds the `bench` preset and compares with the PyTorch peer.
if(WIN32 AND CMAKE_CROSSCOMPILING)
  include(windows/GoogleBenchmark)  # no MinGW package in Debian: built from Debian's sources
else()
  find_package(benchmark REQUIRED)
endif()

add_library(handloco_bench_data_lib STATIC bench_data.cpp)
target_link_libraries(handloco_bench_data_lib PUBLIC handloco::core)
target_include_directories(handloco_bench_data_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
handloco_warnings(handloco_bench_data_lib)

add_executable(handloco_bench_data make_bench_data.cpp)
target_link_libraries(handloco_bench_data PRIVATE handloco_bench_data_lib)
handloco_warnings(handloco_bench_data)

add_executable(handloco_bench bench_main.cpp)
target_link_libraries(handloco_bench PRIVATE handloco_bench_data_lib benchmark::benchmark)
handloco_warnings(handloco_bench)

# Collision with a map: the point index's build and the per-frame query on 10 M points (bench/README.md).
add_executable(handloco_bench_collision bench_collision.cpp)
target_link_libraries(handloco_bench_collision PRIVATE handloco::core benchmark::benchmark)
handloco_warnings(handloco_bench_collision)
