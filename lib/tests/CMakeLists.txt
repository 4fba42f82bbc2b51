# The tests of lib/ alone: the oracle, the double-double primitives, the
# convention adapters' arithmetic, the Euler-angle sequences, every
# implementation from two threads.
# (The SIMD kernels' and the adapters' tests run the property harness: props/.)
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)  # Debian: targets rapidcheck, rapidcheck_gtest (no namespace)
include(GoogleTest)

add_executable(ominus_oracle_test oracle_test.cpp)
target_link_libraries(ominus_oracle_test PRIVATE ominus_oracle ominus_internal Boost::headers quadmath GTest::gtest
                                                 GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_oracle_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS oracle)

# The double-double primitives of analytic's (+) next to lock, against libquadmath.
add_executable(ominus_double_double_test double_double_test.cpp)
target_link_libraries(ominus_double_double_test PRIVATE ominus_core ominus_internal_objects rapidcheck_gtest GTest::gtest
                                                        GTest::gtest_main quadmath ominus_warnings)
gtest_discover_tests(ominus_double_double_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS oracle)

add_executable(ominus_conventions_test conventions_test.cpp)
target_link_libraries(ominus_conventions_test PRIVATE ominus_core ominus_internal_objects GTest::gtest GTest::gtest_main
                                                      ominus_warnings)
gtest_discover_tests(ominus_conventions_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS conventions)

# The Euler-angle sequences: names, definitions, the exact reduction to the two cores.
add_executable(ominus_sequence_test sequence_test.cpp)
target_link_libraries(ominus_sequence_test PRIVATE ominus_core ominus_internal Boost::headers rapidcheck_gtest
                                                   GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_sequence_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sequence)

# ominus::inverse in every sequence against the oracle in that sequence.
add_executable(ominus_sequence_inverse_test sequence_inverse_test.cpp)
target_link_libraries(ominus_sequence_inverse_test PRIVATE ominus_oracle ominus_internal Boost::headers quadmath
                                                           GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_sequence_inverse_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sequence)

# (+) of the proper-Euler core 'zyz' against its definition in 100 digits, by decade of c'.
add_executable(ominus_proper_compose_test proper_compose_test.cpp)
target_link_libraries(ominus_proper_compose_test PRIVATE ominus_core ominus_internal Boost::headers rapidcheck_gtest
                                                         GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_proper_compose_test DISCOVERY_TIMEOUT 120 PROPERTIES LABELS sequence)

# ominus::compose in every sequence against the oracle in that sequence.
add_executable(ominus_sequence_compose_test sequence_compose_test.cpp)
target_link_libraries(ominus_sequence_compose_test PRIVATE ominus_oracle ominus_internal Boost::headers quadmath
                                                           GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_sequence_compose_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sequence)

# Every implementation from two threads at once (also under ThreadSanitizer:
# preset tsan, which builds only this and the benchmarks).
find_package(Threads REQUIRED)
add_executable(ominus_threads_test threads_test.cpp)
target_link_libraries(ominus_threads_test PRIVATE ominus_core Threads::Threads GTest::gtest GTest::gtest_main
                      ominus_warnings)
gtest_discover_tests(ominus_threads_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS threads)
