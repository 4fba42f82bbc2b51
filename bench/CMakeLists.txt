find_package(benchmark REQUIRED)
add_executable(ominus_bench inverse_bench.cpp markdown_reporter.cpp)
target_link_libraries(ominus_bench PRIVATE ominus_core benchmark::benchmark ominus_warnings)
