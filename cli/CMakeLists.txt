find_package(nlohmann_json 3.10 REQUIRED)  # reads Google Benchmark's JSON for the gate

add_library(ominus_cli_lib csv.cpp csv_reader.cpp eval.cpp report.cpp report_format.cpp accuracy.cpp errata.cpp
  gate.cpp baseline.cpp bench_results.cpp summary.cpp)
target_include_directories(ominus_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ominus_cli_lib PUBLIC ominus_core ominus_oracle ominus_props PRIVATE nlohmann_json::nlohmann_json ominus_warnings)

add_executable(ominus main.cpp)
target_link_libraries(ominus PRIVATE ominus_cli_lib CLI11::CLI11 ominus_warnings)
