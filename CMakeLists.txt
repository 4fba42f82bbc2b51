cmake_minimum_required(VERSION 3.25)
project(ominus VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Property-based verification and benchmarks for 6-DOF pose inverse compounding")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OMINUS_BUILD_TESTS "Build the property suite (props/)" ON)
option(OMINUS_BUILD_BENCHMARKS "Build the benchmarks (bench/)" ON)
option(OMINUS_TEST_BRING_YOUR_OWN "Test an out-of-tree implementation in a second build (examples/)" OFF)
option(OMINUS_WITH_PEERS "Build the peers (peers/): every one whose library is found" ON)

# Warnings on our own targets only.
add_library(ominus_warnings INTERFACE)
target_compile_options(ominus_warnings INTERFACE -Wall -Wextra -Wpedantic -Wconversion -Wshadow)

# The fuzz preset builds the CSV reader's fuzz target and nothing else.
option(OMINUS_FUZZ_ONLY "Build only the libFuzzer target of the CSV reader (fuzz/; needs clang)" OFF)
if(OMINUS_FUZZ_ONLY)
  enable_testing()
  add_subdirectory(fuzz)
  return()
endif()

# Every dependency is a Debian package (scripts/setup installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)          # Multiprecision (the oracle), Math constants
find_package(CLI11 2.1 REQUIRED)           # the command line of `ominus`
# libquadmath (float128 under Boost.Multiprecision) ships with g++ itself.

# Source paths in assertion messages (and so in reports) relative to the tree.
add_compile_options(-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=)

if(OMINUS_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(lib)
add_subdirectory(props)  # the property harness; its tests when OMINUS_BUILD_TESTS
if(OMINUS_WITH_PEERS)
  add_subdirectory(peers)  # defines ominus_peers when a peer library is found
endif()
add_subdirectory(cli)
if(OMINUS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(OMINUS_BUILD_TESTS AND OMINUS_TEST_BRING_YOUR_OWN)
  add_subdirectory(examples)
endif()
