cmake_minimum_required(VERSION 3.25)
project(ominus VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Property-based verification and benchmarks for 6-DOF pose inverse compounding")

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

# Inside another project (add_subdirectory, FetchContent) only what a
# consumer links is built: the libraries, and none of the tests, benchmarks
# or peers unless asked for.
option(OMINUS_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(OMINUS_BUILD_BENCHMARKS "Build the benchmarks (bench/)" ${PROJECT_IS_TOP_LEVEL})
option(OMINUS_WITH_PEERS "Build the peers (peers/): every one whose library is found" ${PROJECT_IS_TOP_LEVEL})
option(OMINUS_BUILD_VERIFY "Build ominus::verify, ominus::cli and the tool (needs RapidCheck, GoogleTest, CLI11, nlohmann-json)" ON)
option(OMINUS_BUILD_PYTHON "Build the Python module (python/) when Python's headers and pybind11 are found" ${PROJECT_IS_TOP_LEVEL})
option(OMINUS_INSTALL "Install rules and the CMake package" ${PROJECT_IS_TOP_LEVEL})
option(OMINUS_TEST_PIP "Test `pip install --no-build-isolation .` (it builds ominus again: the main job's)" OFF)
option(OMINUS_TEST_BRING_YOUR_OWN "Test an out-of-tree implementation in a second build (examples/)" OFF)
option(OMINUS_SHARED_LIBS "ominus::ominus and ominus::oracle as shared libraries (their private dependencies stay off a consumer's link line)" ON)
if(OMINUS_SHARED_LIBS)
  set(OMINUS_LIBRARY_TYPE SHARED)
else()
  set(OMINUS_LIBRARY_TYPE STATIC)
endif()
set(exclude_unless_linked)
if(NOT PROJECT_IS_TOP_LEVEL)
  set(exclude_unless_linked EXCLUDE_FROM_ALL)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")  # FindSLEEF.cmake

# Warnings on our own targets only (a build requirement: exported as link-only, so empty for a consumer).
add_library(ominus_warnings INTERFACE)
target_compile_options(ominus_warnings INTERFACE $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic -Wconversion -Wshadow>)

# The fuzz preset builds the CSV reader's fuzz target and nothing else.
option(OMINUS_FUZZ_ONLY "Build only the libFuzzer target of the CSV reader (fuzz/; needs clang)" OFF)
if(OMINUS_FUZZ_ONLY)
  enable_testing()
  add_subdirectory(fuzz)
  return()
endif()

# Every dependency is a Debian package (scripts/setup installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)  # Multiprecision (the oracle), Math constants: build-only
# libquadmath (float128 under Boost.Multiprecision) ships with g++ itself.

# Source paths in assertion messages (and so in reports) relative to the tree.
add_compile_options(-fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)

if(OMINUS_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(lib ${exclude_unless_linked})
if(OMINUS_BUILD_VERIFY AND (OMINUS_BUILD_PYTHON OR OMINUS_WITH_PEERS))
  include(cmake/OminusPython.cmake)  # the module's interpreter, and the Python peers'
endif()
if(OMINUS_BUILD_VERIFY)
  add_subdirectory(props ${exclude_unless_linked})  # the property harness; its tests when OMINUS_BUILD_TESTS
  if(OMINUS_WITH_PEERS)
    add_subdirectory(peers)  # defines ominus_peers when a peer library is found
  endif()
  add_subdirectory(verify ${exclude_unless_linked})
  add_subdirectory(cli ${exclude_unless_linked})
  if(OMINUS_BUILD_PYTHON)
    add_subdirectory(python)  # the module, its install rules and its pytest suites
  endif()
  # Their public headers, next to the library's in include/ominus/.
  target_sources(ominus_verify PUBLIC FILE_SET HEADERS BASE_DIRS include FILES include/ominus/verify.hpp)
  target_sources(ominus_cli PUBLIC FILE_SET HEADERS BASE_DIRS include FILES include/ominus/tool.hpp)
endif()
if(OMINUS_BUILD_BENCHMARKS OR OMINUS_BUILD_TESTS)
  add_subdirectory(bench)  # without benchmarks: the instruction-count driver and its test
endif()
if(OMINUS_BUILD_TESTS AND OMINUS_TEST_BRING_YOUR_OWN)
  add_subdirectory(examples)
endif()

# ominus_add_checks / ominus_add_tool, for this build and for consumers.
include(cmake/OminusChecks.cmake)
if(OMINUS_INSTALL)
  include(cmake/Install.cmake)
endif()
if(OMINUS_BUILD_TESTS AND OMINUS_BUILD_VERIFY)
  add_subdirectory(tests)  # the consumer's view: install, find_package, FetchContent, the .deb, the names
endif()
