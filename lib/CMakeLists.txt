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
  impl/simd.cpp
  impl/simd_arrays.cpp
  impl/simd_dispatch.cpp
  impl/simd_avx2.cpp
  impl/simd_avx512.cpp
)
target_include_directories(ominus_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ominus_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE ominus_warnings)

# The SIMD kernels: one file per instruction set, compiled for it and called
# only where the CPU has it (simd_dispatch.cpp); SLEEF's 1-ulp vector math.
# No contraction into fma, so that the exact two-sums and the Cody-Waite
# reduction of inverse_rotation.hpp stay exact, as in the scalar build.
find_library(SLEEF_LIBRARY sleef REQUIRED)
find_path(SLEEF_INCLUDE_DIR sleef.h REQUIRED)
target_include_directories(ominus_core PRIVATE ${SLEEF_INCLUDE_DIR})
target_link_libraries(ominus_core PRIVATE ${SLEEF_LIBRARY})
set(simd_avx512_flags -mavx512f -mfma -ffp-contract=off)
set(simd_avx2_flags -mavx2 -mfma -ffp-contract=off)
set_source_files_properties(impl/simd_avx512.cpp PROPERTIES COMPILE_OPTIONS "${simd_avx512_flags}")
set_source_files_properties(impl/simd_avx2.cpp PROPERTIES COMPILE_OPTIONS "${simd_avx2_flags}")
set_source_files_properties(impl/simd_dispatch.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
string(JOIN " " avx512 ${simd_avx512_flags})
string(JOIN " " avx2 ${simd_avx2_flags})
set_property(GLOBAL PROPERTY OMINUS_SIMD_KERNEL_FLAGS "simd_avx512.cpp: ${avx512}, simd_avx2.cpp: ${avx2}")

# The oracle is not a competitor: a separate library, linked by the
# properties, the reports and the command-line tool.
add_library(ominus_oracle oracle.cpp)
target_link_libraries(ominus_oracle PUBLIC ominus_core quadmath PRIVATE ominus_warnings)
