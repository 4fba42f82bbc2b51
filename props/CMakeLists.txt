find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)  # Debian: targets rapidcheck, rapidcheck_gtest (no namespace)
include(GoogleTest)

# The property harness: generators, error model, subjects, mutants, catalogue.
add_library(ominus_props
  generators.cpp
  error_model.cpp
  mutants.cpp
  properties.cpp
  check.cpp
)
target_include_directories(ominus_props PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ominus_props PUBLIC ominus_core ominus_oracle rapidcheck PRIVATE ominus_warnings)

add_executable(ominus_props_test
  properties_test.cpp
  mutants_rejected_test.cpp
)
target_link_libraries(ominus_props_test PRIVATE ominus_props GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_props_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS props)

add_executable(ominus_oracle_test oracle_test.cpp)
target_link_libraries(ominus_oracle_test PRIVATE ominus_oracle GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_oracle_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS oracle)
