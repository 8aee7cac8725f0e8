# Google Benchmark targets for the CPU kernels of the method (retarget/): two-bone IK, FABRIK by
# chain length, cusp extraction, vectorization, grid mapping. Items per second are the kernels'
# throughput on this machine; `crowd bench` measures whole crowd frames.
#   build/release/benchmarks/crowd_microbench [--benchmark_filter=Fabrik]
find_package(benchmark REQUIRED)
add_executable(crowd_microbench kernels_bench.cpp)
target_link_libraries(crowd_microbench PRIVATE crowd_retarget benchmark::benchmark crowd_warnings)
# The acquisition (acquire/) on 50 frames of 1280x720, stage by stage.
#   build/release/benchmarks/crowd_acquire_bench
add_executable(crowd_acquire_bench acquire_bench.cpp)
target_link_libraries(crowd_acquire_bench PRIVATE crowd_acquire crowd_opencv benchmark::benchmark crowd_warnings)
# Smoke: every benchmark runs (a few iterations each); never a timing assertion.
if(CROWD_BUILD_TESTS)
  add_test(NAME bench.microbench_smoke
           COMMAND crowd_microbench --benchmark_min_time=0.001 --benchmark_out_format=json
                   --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/microbench.json)
  add_test(NAME bench.acquire_bench_smoke
           COMMAND crowd_acquire_bench --benchmark_min_time=0.001 --benchmark_out_format=json
                   --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/acquire_bench.json)
endif()
