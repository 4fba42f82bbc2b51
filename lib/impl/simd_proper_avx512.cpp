// The proper-Euler core's kernels (simd_proper_kernel.hpp) on the lanes of
// AVX-512F, compiled as simd_avx512.cpp is and called only where the CPU has
// them (simd_dispatch.cpp).  A file of their own, so that the 'xyz' kernels'
// file, and the code the compiler makes of it, stay as they are.
#include "ominus/simd_avx512_lanes.hpp"
#include "ominus/simd_proper_kernel.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::detail::simd {

void proper_inverse_rows_avx512(const InverseRows& rows, std::size_t count) {
  proper_inverse_rows_with<Vec>(rows, count);
}

void proper_compose_rows_avx512(const ComposeRows& rows, std::size_t count) {
  proper_compose_rows_with<Vec>(rows, count);
}

}  // namespace ominus::detail::simd
