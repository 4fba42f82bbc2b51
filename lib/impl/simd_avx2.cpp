// The SIMD kernel on 4 lanes of AVX2, with SLEEF's avx2 functions (sin, cos,
// atan2 within 1 ulp; they use FMA, so this level needs AVX2 and FMA).
// Compiled with -mavx2 -mfma and called only when the CPU has both
// (simd_dispatch.cpp); everything here but the entry points (and
// vector_math.hpp's sin_cos_4 and atan2_4) has internal linkage.
#include <immintrin.h>
#include <sleef.h>

#include "ominus/simd_avx2_lanes.hpp"
#include "ominus/simd_compose_kernel.hpp"
#include "ominus/simd_kernel.hpp"
#include "ominus/simd_record_moves.hpp"
#include "ominus/vector_math.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::detail::simd {

void inverse_rows_avx2(const InverseRows& rows, std::size_t count) { inverse_rows_with<Vec>(rows, count); }

void compose_rows_avx2(const ComposeRows& rows, std::size_t count) { compose_rows_with<Vec>(rows, count); }

void inverse_records_avx2(const InverseRecords& records, std::size_t count) {
  inverse_records_with<Vec>(records, count);
}

void compose_records_avx2(const ComposeRecords& records, std::size_t count) {
  compose_records_with<Vec>(records, count);
}

void transcendental_floor_avx2(const std::array<const double*, 3>& angles, double* out, std::size_t count) {
  transcendental_floor_with<Vec>(angles, out, count);
}

void compose_transcendental_floor_avx2(const std::array<const double*, 6>& angles, double* out, std::size_t count) {
  transcendental_floor_with<Vec>(angles, out, count);
}

}  // namespace ominus::detail::simd

// vector_math.hpp: one pose's few values through the kernel's functions.
namespace ominus::detail::vector_math {

namespace {
// The rare vector, a lane at 8 or more: its own function, so that the common
// one needs no stack frame for the lanes' arrays.
[[gnu::noinline]] SinCosLanes sin_cos_4_lane_by_lane(__m256d angles) {
  const SinCosOf<simd::Vec> r = sin_cos(simd::Vec(angles));
  return {r.s.v, r.c.v};
}
}  // namespace

SinCosLanes sin_cos_4(__m256d angles) {
  if (!simd::all_lanes(abs(simd::Vec(angles)) < simd::kSleefOrdinaryBelow)) [[unlikely]]
    return sin_cos_4_lane_by_lane(angles);
  const Sleef___m256d_2 r = Sleef_sincosd4_u10avx2(angles);
  return {r.x, r.y};
}

__m256d atan2_4(__m256d y, __m256d x) { return Sleef_atan2d4_u10avx2(y, x); }

}  // namespace ominus::detail::vector_math
