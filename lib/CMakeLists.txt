# The implementations, the shared conventions, and the oracle.
add_library(ominus_core
  registry.cpp
  compose.cpp
  impl/reference.cpp
  impl/analytic.cpp
  impl/autodiff.cpp
  impl/kinematic.cpp
  impl/numeric.cpp
  impl/quaternion.cpp
)
target_include_directories(ominus_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ominus_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE ominus_warnings)

# The oracle is not a competitor: a separate library, linked by the
# properties, the reports and the command-line tool.
add_library(ominus_oracle oracle.cpp)
target_link_libraries(ominus_oracle PUBLIC ominus_core quadmath PRIVATE ominus_warnings)
