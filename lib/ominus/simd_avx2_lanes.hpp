// The lane type of the SIMD kernels at one level: 4 lanes of AVX2 + FMA, with SLEEF's
// sine, cosine and atan2 (lib/impl/simd_avx2.cpp has the level's comments).
// Included only by the files compiled for that level (simd_avx2*.cpp), each of
// which gets its own copy with internal linkage.
#pragma once

#include <immintrin.h>
#include <sleef.h>

#include "ominus/simd_kernel.hpp"

namespace ominus::detail::simd {
namespace {

struct Mask {
  __m256d lanes;  // all ones or all zeros per lane
};

struct Vec {
  __m256d v;
  Vec() = default;
  Vec(double x) : v(_mm256_set1_pd(x)) {}  // NOLINT(google-explicit-constructor): constants in formulas
  explicit Vec(__m256d x) : v(x) {}

  friend Vec operator+(Vec a, Vec b) { return Vec(_mm256_add_pd(a.v, b.v)); }
  friend Vec operator-(Vec a, Vec b) { return Vec(_mm256_sub_pd(a.v, b.v)); }
  friend Vec operator*(Vec a, Vec b) { return Vec(_mm256_mul_pd(a.v, b.v)); }
  friend Vec operator/(Vec a, Vec b) { return Vec(_mm256_div_pd(a.v, b.v)); }
  // Flips the sign bit, as -x does (0 - x would lose the sign of zero).
  friend Vec operator-(Vec a) { return Vec(_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))); }
  Vec& operator+=(Vec b) { return *this = *this + b; }

  friend Mask operator<(Vec a, Vec b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
  friend Mask operator<=(Vec a, Vec b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)}; }
  friend Mask operator>(Vec a, Vec b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
  friend Mask operator>=(Vec a, Vec b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)}; }
  friend Mask operator==(Vec a, Vec b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)}; }
  friend Mask operator!=(Vec a, Vec b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)}; }

  friend Vec select(Mask m, Vec if_true, Vec if_false) { return Vec(_mm256_blendv_pd(if_false.v, if_true.v, m.lanes)); }
  friend Vec abs(Vec a) { return Vec(_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)); }
  friend Vec sqrt(Vec a) { return Vec(_mm256_sqrt_pd(a.v)); }
  friend Vec atan2(Vec y, Vec x) { return Vec(Sleef_atan2d4_u10avx2(y.v, x.v)); }
  friend Vec canonical_angle(Vec angle) { return canonical_angle_of_lanes(angle); }
};

unsigned lane_bits(Mask m) { return static_cast<unsigned>(_mm256_movemask_pd(m.lanes)); }
bool all_lanes(Mask m) { return lane_bits(m) == 0xF; }
[[maybe_unused]] bool any_lane(Mask m) { return lane_bits(m) != 0; }

}  // namespace

template <>
struct Lanes<Vec> {
  static constexpr std::size_t count = 4;
  static __m256i first(std::size_t n) {
    return _mm256_cmpgt_epi64(_mm256_set1_epi64x(static_cast<long long>(n)), _mm256_setr_epi64x(0, 1, 2, 3));
  }
  static Vec load(const double* row, std::size_t n) {
    return Vec(n == count ? _mm256_loadu_pd(row) : _mm256_maskload_pd(row, first(n)));
  }
  static void store(double* row, Vec value, std::size_t n) {
    if (n == count)
      _mm256_storeu_pd(row, value.v);
    else
      _mm256_maskstore_pd(row, first(n), value.v);
  }
  static void store_to_matrix(double* out, Vec value, std::size_t n) { store(out, value, n); }
  // The first n (even) doubles past the caches, as at AVX-512: 128-bit streams.
  static void stream(double* out, Vec value, std::size_t n) {
    _mm_stream_pd(out, _mm256_castpd256_pd128(value.v));
    if (n > 2) _mm_stream_pd(out + 2, _mm256_extractf128_pd(value.v, 1));
  }
  static void fence() { _mm_sfence(); }
  static unsigned bits(Mask m) { return lane_bits(m); }
  // rows[a] lane b -> rows[b] lane a: pairs within 128 bits, then the halves.
  static void transpose(std::array<Vec, count>& rows) {
    const __m256d t0 = _mm256_unpacklo_pd(rows[0].v, rows[1].v), t1 = _mm256_unpackhi_pd(rows[0].v, rows[1].v);
    const __m256d t2 = _mm256_unpacklo_pd(rows[2].v, rows[3].v), t3 = _mm256_unpackhi_pd(rows[2].v, rows[3].v);
    rows[0] = Vec(_mm256_permute2f128_pd(t0, t2, 0x20));
    rows[1] = Vec(_mm256_permute2f128_pd(t1, t3, 0x20));
    rows[2] = Vec(_mm256_permute2f128_pd(t0, t2, 0x31));
    rows[3] = Vec(_mm256_permute2f128_pd(t1, t3, 0x31));
  }
};

namespace {
// Found by argument-dependent lookup from the formulas; defined after Lanes<Vec>,
// which it uses.
SinCosOf<Vec> sin_cos(Vec a) {
  return sin_cos_lane_by_lane(a, [](Vec x) {
    const Sleef___m256d_2 sc = Sleef_sincosd4_u10avx2(x.v);
    return SinCosOf<Vec>{Vec(sc.x), Vec(sc.y)};
  });
}
}  // namespace

}  // namespace ominus::detail::simd
