find_package(nlohmann_json 3.10 REQUIRED)  # reads Google Benchmark's JSON for the gate

add_library(ominus_cli_lib csv.cpp csv_reader.cpp eval.cpp report.cpp report_format.cpp accuracy.cpp errata.cpp
  gate.cpp baseline.cpp bench_results.cpp summary.cpp speed_plot.cpp
  sweep.cpp approaches.cpp plot.cpp progress.cpp)
target_include_directories(ominus_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ominus_cli_lib PUBLIC ominus_core ominus_oracle ominus_props
                      PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11 ominus_warnings)

add_executable(ominus main.cpp)
target_link_libraries(ominus PRIVATE ominus_cli_lib CLI11::CLI11 ominus_warnings)

if(OMINUS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(ominus_sweep_test sweep_test.cpp)
  target_link_libraries(ominus_sweep_test PRIVATE ominus_cli_lib GTest::gtest GTest::gtest_main ominus_warnings)
  gtest_discover_tests(ominus_sweep_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

  # The tool end to end: a small sweep, and an unknown implementation refused by name.
  add_test(NAME cli.sweep_small
           COMMAND ominus sweep --impl analytic,reference --approach input_lock --from 1e-2 --to 1e-6 --no-plots
                   --out ${CMAKE_CURRENT_BINARY_DIR}/sweep-small)
  set_tests_properties(cli.sweep_small PROPERTIES PASS_REGULAR_EXPRESSION "rows in .*sweep.csv" LABELS cli)
  add_test(NAME cli.sweep_unknown_impl COMMAND ominus sweep --impl nosuch --out ${CMAKE_CURRENT_BINARY_DIR}/sweep-bad)
  set_tests_properties(cli.sweep_unknown_impl PROPERTIES WILL_FAIL TRUE LABELS cli)
  add_test(NAME cli.sweep_unknown_impl_message
           COMMAND sh -c "$<TARGET_FILE:ominus> sweep --impl nosuch --out ${CMAKE_CURRENT_BINARY_DIR}/sweep-bad 2>&1")
  set_tests_properties(cli.sweep_unknown_impl_message PROPERTIES
                       PASS_REGULAR_EXPRESSION "unknown implementation 'nosuch' \\(registered: reference" LABELS cli)
endif()
if(TARGET ominus_peers)  # `ominus peers`: only when a peer was built
  target_sources(ominus PRIVATE peers_report.cpp)
  target_link_libraries(ominus PRIVATE ominus_peers)
  target_compile_definitions(ominus PRIVATE OMINUS_WITH_PEERS)
endif()
