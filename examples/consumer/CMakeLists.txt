# A project of its own that uses ominus: the library in a program, and
# ominus's properties on the project's own implementation of (-)t, which
# lives in its own library and speaks its own conventions (yaw-pitch-roll,
# degrees).  Built by ominus's tests twice: against an installed ominus
# (find_package) and through FetchContent from a checkout.
cmake_minimum_required(VERSION 3.25)
project(consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
enable_testing()

set(OMINUS_SOURCE_DIR "" CACHE PATH "Take ominus through FetchContent from this checkout instead of find_package")
if(OMINUS_SOURCE_DIR)
  # [fetchcontent]
  include(FetchContent)
  FetchContent_Declare(ominus SOURCE_DIR ${OMINUS_SOURCE_DIR})
  FetchContent_MakeAvailable(ominus)
  # [fetchcontent]
else()
  # [find_package]
  find_package(ominus 0.2 CONFIG REQUIRED)
  # [find_package]
endif()

# [library]
add_executable(relative_pose relative_pose.cpp)
target_link_libraries(relative_pose PRIVATE ominus::ominus)
# [library]
add_test(NAME relative_pose COMMAND relative_pose)
set_tests_properties(relative_pose PROPERTIES PASS_REGULAR_EXPRESSION "agrees with one at a time: true")

# The project's own code: no ominus in it.
add_library(ypr_geometry STATIC ypr_geometry.cpp)
target_include_directories(ypr_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# [checks]
# The adapter: ypr_geometry behind ominus's interface, in its conventions.
add_library(ypr_ominus STATIC ypr_ominus.cpp)
target_link_libraries(ypr_ominus PUBLIC ominus::ominus ypr_geometry)

# One ctest test per property: ypr_checks.<property>__consumer_ypr_degrees.
ominus_add_checks(ypr_checks IMPLEMENTATIONS consumer::ypr_degrees LINK ypr_ominus)
# [checks]

# A deliberately wrong variant (the translation rotated by R instead of R^T): it must fail.
ominus_add_checks(ypr_wrong_checks IMPLEMENTATIONS consumer::ypr_degrees_wrong LINK ypr_ominus EXPECT_FAILURE)

# The wrist code in intrinsic ZYZ: its adapter declares the sequence, and
# its checks judge it in that sequence.
add_library(wrist_geometry STATIC wrist_geometry.cpp)
target_include_directories(wrist_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_library(wrist_ominus STATIC wrist_ominus.cpp)
target_link_libraries(wrist_ominus PUBLIC ominus::ominus wrist_geometry)
ominus_add_checks(wrist_checks IMPLEMENTATIONS consumer::wrist_zyz LINK wrist_ominus)
# ... and read as extrinsic 'zyz', which swaps a1 and a3: it must fail.
ominus_add_checks(wrist_wrong_checks IMPLEMENTATIONS consumer::wrist_zyz_wrong LINK wrist_ominus EXPECT_FAILURE)

# [gate]
# The gate in CI: `ypr_ominus_tool gate --impl consumer_ypr_degrees --baseline ominus-baseline --junit gate.xml`.
ominus_add_tool(ypr_ominus_tool IMPLEMENTATIONS consumer::ypr_degrees LINK ypr_ominus)
# [gate]
add_test(NAME gate
         COMMAND ypr_ominus_tool gate --impl consumer_ypr_degrees --baseline ${CMAKE_CURRENT_SOURCE_DIR}/ominus-baseline
                 --samples 2000 --no-mutation --out gate --junit gate/gate.xml)
set_tests_properties(gate PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=50")
