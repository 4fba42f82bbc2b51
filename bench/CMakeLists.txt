find_package(benchmark REQUIRED)
add_executable(ominus_bench inverse_bench.cpp markdown_reporter.cpp)
target_link_libraries(ominus_bench PRIVATE ominus_core benchmark::benchmark ominus_warnings)
if(TARGET ominus_peers)  # the peers, benchmarked like the registry
  target_link_libraries(ominus_bench PRIVATE ominus_peers)
  target_compile_definitions(ominus_bench PRIVATE OMINUS_WITH_PEERS)
endif()
