find_package(benchmark REQUIRED)
add_executable(ominus_bench inverse_bench.cpp markdown_reporter.cpp)
target_link_libraries(ominus_bench PRIVATE ominus_core benchmark::benchmark ominus_warnings)
# A run of every benchmark on 1 and 2 threads, as short as Google Benchmark
# allows: the 2-thread path under ThreadSanitizer (preset tsan).
if(OMINUS_BUILD_TESTS)
  add_test(NAME bench.threads COMMAND ominus_bench --benchmark_min_time=0.001)
  set_tests_properties(bench.threads PROPERTIES LABELS threads)
endif()
