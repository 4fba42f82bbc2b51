add_library(ominus_cli_lib csv.cpp eval.cpp report.cpp report_format.cpp accuracy.cpp errata.cpp)
target_include_directories(ominus_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ominus_cli_lib PUBLIC ominus_core ominus_oracle ominus_props PRIVATE ominus_warnings)

add_executable(ominus main.cpp)
target_link_libraries(ominus PRIVATE ominus_cli_lib CLI11::CLI11 ominus_warnings)
if(TARGET ominus_peers)  # `ominus peers`: only when a peer was built
  target_sources(ominus PRIVATE peers_report.cpp)
  target_link_libraries(ominus PRIVATE ominus_peers)
  target_compile_definitions(ominus PRIVATE OMINUS_WITH_PEERS)
endif()
