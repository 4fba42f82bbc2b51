find_package(benchmark REQUIRED)
add_executable(ominus_bench main.cpp registration.cpp inputs.cpp inverse_bench.cpp compose_bench.cpp big_batch_bench.cpp
                            markdown_reporter.cpp)
target_link_libraries(ominus_bench PRIVATE ominus_core benchmark::benchmark ominus_warnings)
# A run of every benchmark on 1 and 2 threads, as short as Google Benchmark
# allows: the 2-thread path under ThreadSanitizer (preset tsan).  Not the
# 10^6-pose ones: 0.4 GB under TSan's shadow memory, for the same batch
# entries on disjoint halves that the others run.
if(OMINUS_BUILD_TESTS)
  add_test(NAME bench.threads COMMAND ominus_bench --benchmark_min_time=0.001 "--benchmark_filter=-^big/|^floor/memory")
  set_tests_properties(bench.threads PROPERTIES LABELS threads)
endif()

# The flags the library was built with, for reports/bench.md.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}" build_flags)
string(APPEND build_flags " (${CMAKE_BUILD_TYPE})")
get_property(simd_kernel_flags GLOBAL PROPERTY OMINUS_SIMD_KERNEL_FLAGS)
target_compile_definitions(ominus_bench PRIVATE "OMINUS_BUILD_FLAGS=\"${build_flags}\""
                                                "OMINUS_SIMD_KERNEL_FLAGS=\"${simd_kernel_flags}\"")

# The speed gate on real benchmarks: 5 unchanged reruns pass, an injected
# 30 % slowdown of one implementation fails (main preset: benchmarks are built).
if(OMINUS_BUILD_TESTS)
  add_test(NAME gate.speed_catches_slowdown_not_noise
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gate_speed_test.sh $<TARGET_FILE:ominus> $<TARGET_FILE:ominus_bench>
                   ${PROJECT_SOURCE_DIR}/reports/baseline/accuracy.csv ${CMAKE_CURRENT_BINARY_DIR}/gate-speed)
  set_tests_properties(gate.speed_catches_slowdown_not_noise PROPERTIES LABELS gate RUN_SERIAL TRUE)
endif()
if(TARGET ominus_peers)  # the peers, benchmarked like the registry
  target_link_libraries(ominus_bench PRIVATE ominus_peers)
  target_compile_definitions(ominus_bench PRIVATE OMINUS_WITH_PEERS)
endif()
