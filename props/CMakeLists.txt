find_package(rapidcheck REQUIRED)  # Debian: targets rapidcheck, rapidcheck_gtest (no namespace)

# The property harness: generators, error model, subjects, mutants, catalogue.
add_library(ominus_props
  generators.cpp
  error_model.cpp
  mutants.cpp
  properties.cpp
  extreme_inputs.cpp
  check.cpp
  mutation.cpp
)
target_include_directories(ominus_props PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ominus_props PUBLIC ominus_core ominus_oracle rapidcheck PRIVATE ominus_warnings)

if(NOT OMINUS_BUILD_TESTS)
  return()
endif()
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ominus_props_test
  properties_test.cpp
  mutants_rejected_test.cpp
)
target_link_libraries(ominus_props_test PRIVATE ominus_props GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_props_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS props)

add_executable(ominus_oracle_test oracle_test.cpp)
target_link_libraries(ominus_oracle_test PRIVATE ominus_oracle GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_oracle_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS oracle)

add_executable(ominus_conventions_test conventions_test.cpp)
target_link_libraries(ominus_conventions_test PRIVATE ominus_core GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_conventions_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS conventions)

add_executable(ominus_cli_test cli_test.cpp)
target_link_libraries(ominus_cli_test PRIVATE ominus_cli_lib GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# The installed tool itself, end to end.
add_test(NAME cli.list COMMAND ominus list)
set_tests_properties(cli.list PROPERTIES PASS_REGULAR_EXPRESSION "^reference\n" LABELS cli)
add_test(NAME cli.eval_bad_line_exit_status
         COMMAND sh -c "printf 'x,y,z,psi,theta,phi\\n1,2,3,0,0,0\\nbad\\n' | $<TARGET_FILE:ominus> eval --impl reference")
set_tests_properties(cli.eval_bad_line_exit_status PROPERTIES WILL_FAIL TRUE LABELS cli)
add_test(NAME cli.help COMMAND ominus eval --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "--jacobian" LABELS cli)

add_executable(ominus_mutation_test mutation_test.cpp)
target_link_libraries(ominus_mutation_test PRIVATE ominus_props GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_mutation_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mutation)

# The CSV reader on bad input: properties over random bytes and corrupted
# files, and one example per kind of bad input.
add_executable(ominus_csv_reader_test csv_reader_test.cpp)
target_link_libraries(ominus_csv_reader_test PRIVATE ominus_cli_lib rapidcheck_gtest GTest::gtest GTest::gtest_main
                      ominus_warnings)
gtest_discover_tests(ominus_csv_reader_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# Every implementation from two threads at once (also under ThreadSanitizer:
# preset tsan, which builds only this and the benchmarks).
find_package(Threads REQUIRED)
add_executable(ominus_threads_test threads_test.cpp)
target_link_libraries(ominus_threads_test PRIVATE ominus_core Threads::Threads GTest::gtest GTest::gtest_main
                      ominus_warnings)
gtest_discover_tests(ominus_threads_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS threads)

# Reproducibility: a failure prints its seed and a reproduce string that
# replays it (replay_demo fails on a mutant on purpose; only the script runs it).
add_executable(ominus_replay_demo replay_demo.cpp)
target_link_libraries(ominus_replay_demo PRIVATE ominus_props GTest::gtest GTest::gtest_main ominus_warnings)
add_test(NAME props.failure_prints_seed_and_replays
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.sh $<TARGET_FILE:ominus_replay_demo>)
set_tests_properties(props.failure_prints_seed_and_replays PROPERTIES LABELS props)

# Soak runs split across machines (scripts/soak): two GoogleTest shards of
# the property catalogue together run every test exactly once.
add_test(NAME props.two_shards_run_every_test_once
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sharding_test.sh $<TARGET_FILE:ominus_props_test> *PropertyHolds*)
set_tests_properties(props.two_shards_run_every_test_once PROPERTIES LABELS props)

add_executable(ominus_gate_test gate_test.cpp)
target_link_libraries(ominus_gate_test PRIVATE ominus_cli_lib GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_gate_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gate)

# The whole gate against the committed baseline: green on unchanged code, red
# on an injected sign error in one Jacobian entry (d psi' / d theta of analytic).
# (500 poses and 30 cases a property: enough to see both, quick under the sanitizers.)
set(gate_run $<TARGET_FILE:ominus> gate --baseline ${PROJECT_SOURCE_DIR}/reports/baseline --samples 500 --no-mutation)
add_test(NAME gate.unchanged_passes COMMAND ${gate_run} --out gate-unchanged)
add_test(NAME gate.catches_injected_sign_error
         COMMAND sh -c "! \"$0\" \"$@\" --out gate-injected --inject analytic=analytic_sign_J45 && grep -q 'analytic, .*Jacobian error' gate-injected/gate.md"
                 ${gate_run})
set_tests_properties(gate.unchanged_passes gate.catches_injected_sign_error PROPERTIES LABELS gate
                     ENVIRONMENT "RC_PARAMS=max_success=30")

# The SIMD implementation at every level the CPU supports; and the whole
# catalogue on it once more at AVX2 (the best level runs in ominus_props_test).
add_executable(ominus_simd_test simd_test.cpp)
target_link_libraries(ominus_simd_test PRIVATE ominus_props rapidcheck_gtest GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_simd_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS simd)
add_test(NAME simd.properties_avx2 COMMAND ominus_props_test --gtest_filter=*__simd)
set_tests_properties(simd.properties_avx2 PROPERTIES ENVIRONMENT OMINUS_SIMD_LEVEL=avx2 LABELS simd)
