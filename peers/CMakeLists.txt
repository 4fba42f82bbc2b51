# The peers: implementations of (-)t from other libraries, each built when its
# Debian package is found (scripts/setup installs them for the main job).
find_package(mrpt-poses QUIET)      # libmrpt-poses-dev: target mrpt::poses
find_package(Ceres 2.1 QUIET)       # libceres-dev: only its headers (Jet, rotation.h) are used
find_package(orocos_kdl QUIET)      # liborocos-kdl-dev: variables, no imported target

set(peer_names)
set(peer_sources)
set(peer_conventions_tests)
set(peer_libraries)
if(mrpt-poses_FOUND)
  list(APPEND peer_names mrpt_cpose3d mrpt_pdf_gaussian)
  list(APPEND peer_sources mrpt_cpose3d.cpp mrpt_pdf_gaussian.cpp)
  list(APPEND peer_conventions_tests mrpt_conventions_test.cpp)
  list(APPEND peer_libraries "MRPT ${mrpt-poses_VERSION}")
endif()
if(Ceres_FOUND)
  list(APPEND peer_names ceres_jet_value ceres_rotation)
  list(APPEND peer_sources ceres_jet_value.cpp ceres_rotation.cpp)
  list(APPEND peer_conventions_tests ceres_conventions_test.cpp)
  list(APPEND peer_libraries "Ceres ${Ceres_VERSION}")
endif()
if(orocos_kdl_FOUND)
  list(APPEND peer_names kdl_frame)
  list(APPEND peer_sources kdl_frame.cpp)
  list(APPEND peer_conventions_tests kdl_conventions_test.cpp)
  list(APPEND peer_libraries "Orocos KDL ${orocos_kdl_VERSION}")
endif()

if(NOT peer_names)
  message(STATUS "ominus peers: none found (install libmrpt-poses-dev, libceres-dev, liborocos-kdl-dev)")
  return()
endif()
string(JOIN ", " peer_names_text ${peer_names})
message(STATUS "ominus peers: ${peer_names_text}")

# peers.list: one OMINUS_PEER(name) line per peer built (peers.cpp's registry).
list(TRANSFORM peer_names PREPEND "OMINUS_PEER(" OUTPUT_VARIABLE peer_lines)
list(TRANSFORM peer_lines APPEND ")\n")
string(JOIN "" peer_list ${peer_lines})
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/peers.list CONTENT "${peer_list}")
string(JOIN ", " peer_libraries_text ${peer_libraries})

add_library(ominus_peers peers.cpp jacobian_from_covariance.cpp ${peer_sources})
target_include_directories(ominus_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(ominus_peers PRIVATE OMINUS_PEER_LIBRARIES="${peer_libraries_text}")
target_link_libraries(ominus_peers PUBLIC ominus_core PRIVATE ominus_warnings)
if(mrpt-poses_FOUND)
  target_link_libraries(ominus_peers PRIVATE mrpt::poses)
endif()
if(Ceres_FOUND)
  # Header-only use: Ceres's include directories, not its static library and solvers; glog for
  # the DCHECKs of ceres/rotation.h, which builds without NDEBUG (the sanitize preset) keep.
  target_include_directories(ominus_peers SYSTEM PRIVATE $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(ominus_peers PRIVATE glog::glog)
endif()
if(orocos_kdl_FOUND)
  target_include_directories(ominus_peers SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(ominus_peers PRIVATE ${orocos_kdl_LIBRARIES})
endif()

if(NOT OMINUS_BUILD_TESTS)
  return()
endif()
find_package(GTest REQUIRED)
include(GoogleTest)

# Every property on every peer: records findings, fails only when the harness does.
add_executable(ominus_peers_test peers_test.cpp)
target_link_libraries(ominus_peers_test PRIVATE ominus_peers ominus_props GTest::gtest GTest::gtest_main ominus_warnings)
gtest_discover_tests(ominus_peers_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS peers)

# Each library's conventions, checked numerically; the Jacobian recovery from J Sigma J^T.
add_executable(ominus_peers_conventions_test jacobian_from_covariance_test.cpp ${peer_conventions_tests})
target_link_libraries(ominus_peers_conventions_test
                      PRIVATE ominus_peers ominus_oracle GTest::gtest GTest::gtest_main ominus_warnings)
if(mrpt-poses_FOUND)
  target_link_libraries(ominus_peers_conventions_test PRIVATE mrpt::poses)
endif()
if(Ceres_FOUND)
  target_include_directories(ominus_peers_conventions_test SYSTEM PRIVATE
                             $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(ominus_peers_conventions_test PRIVATE glog::glog)
endif()
if(orocos_kdl_FOUND)
  target_include_directories(ominus_peers_conventions_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(ominus_peers_conventions_test PRIVATE ${orocos_kdl_LIBRARIES})
endif()
gtest_discover_tests(ominus_peers_conventions_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS peers)
