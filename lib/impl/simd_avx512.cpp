// The SIMD kernel on 8 lanes of AVX-512F, with SLEEF's avx512f functions
// (sin, cos, atan2 within 1 ulp).  Compiled with -mavx512f -mfma (Eigen, seen
// through pose.hpp, insists on both; every AVX-512 CPU has FMA) and called only
// when the CPU has it (simd_dispatch.cpp); everything here but the entry points has
// internal linkage, so no AVX-512 code can stand in for a baseline function.
#include <immintrin.h>
#include <sleef.h>

#include "ominus/simd_avx512_lanes.hpp"
#include "ominus/simd_compose_kernel.hpp"
#include "ominus/simd_kernel.hpp"
#include "ominus/simd_record_moves.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::detail::simd {

void inverse_rows_avx512(const InverseRows& rows, std::size_t count) { inverse_rows_with<Vec>(rows, count); }

void compose_rows_avx512(const ComposeRows& rows, std::size_t count) { compose_rows_with<Vec>(rows, count); }

void inverse_records_avx512(const InverseRecords& records, std::size_t count) {
  inverse_records_with<Vec>(records, count);
}

void compose_records_avx512(const ComposeRecords& records, std::size_t count) {
  compose_records_with<Vec>(records, count);
}

void transcendental_floor_avx512(const std::array<const double*, 3>& angles, double* out, std::size_t count) {
  transcendental_floor_with<Vec>(angles, out, count);
}

void compose_transcendental_floor_avx512(const std::array<const double*, 6>& angles, double* out, std::size_t count) {
  transcendental_floor_with<Vec>(angles, out, count);
}

}  // namespace ominus::detail::simd
