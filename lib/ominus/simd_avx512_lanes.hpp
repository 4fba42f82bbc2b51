// The lane type of the SIMD kernels at one level: 8 lanes of AVX-512F, with SLEEF's
// sine, cosine and atan2 (lib/impl/simd_avx512.cpp has the level's comments).
// Included only by the files compiled for that level (simd_avx512*.cpp), each of
// which gets its own copy with internal linkage.
#pragma once

#include <immintrin.h>
#include <sleef.h>

#include "ominus/simd_kernel.hpp"

namespace ominus::detail::simd {
namespace {

struct Mask {
  __mmask8 bits;
};

struct Vec {
  __m512d v;
  Vec() = default;
  Vec(double x) : v(_mm512_set1_pd(x)) {}  // NOLINT(google-explicit-constructor): constants in formulas
  explicit Vec(__m512d x) : v(x) {}

  friend Vec operator+(Vec a, Vec b) { return Vec(_mm512_add_pd(a.v, b.v)); }
  friend Vec operator-(Vec a, Vec b) { return Vec(_mm512_sub_pd(a.v, b.v)); }
  friend Vec operator*(Vec a, Vec b) { return Vec(_mm512_mul_pd(a.v, b.v)); }
  friend Vec operator/(Vec a, Vec b) { return Vec(_mm512_div_pd(a.v, b.v)); }
  // Flips the sign bit, as -x does (0 - x would lose the sign of zero).
  friend Vec operator-(Vec a) {
    return Vec(_mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(a.v), _mm512_set1_epi64(INT64_MIN))));
  }
  Vec& operator+=(Vec b) { return *this = *this + b; }

  friend Mask operator<(Vec a, Vec b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)}; }
  friend Mask operator<=(Vec a, Vec b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LE_OQ)}; }
  friend Mask operator>(Vec a, Vec b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)}; }
  friend Mask operator>=(Vec a, Vec b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ)}; }
  friend Mask operator==(Vec a, Vec b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_EQ_OQ)}; }
  friend Mask operator!=(Vec a, Vec b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_NEQ_UQ)}; }

  friend Vec select(Mask m, Vec if_true, Vec if_false) {
    return Vec(_mm512_mask_blend_pd(m.bits, if_false.v, if_true.v));
  }
  friend Vec abs(Vec a) { return Vec(_mm512_abs_pd(a.v)); }
  // The zero-masked form: _mm512_sqrt_pd starts from an undefined register,
  // which GCC 12 reports as used uninitialized.
  friend Vec sqrt(Vec a) { return Vec(_mm512_maskz_sqrt_pd(0xFF, a.v)); }
  friend Vec atan2(Vec y, Vec x) { return Vec(Sleef_atan2d8_u10avx512f(y.v, x.v)); }
  friend Vec canonical_angle(Vec angle) { return canonical_angle_of_lanes(angle); }
};

bool all_lanes(Mask m) { return m.bits == 0xFF; }
[[maybe_unused]] bool any_lane(Mask m) { return m.bits != 0; }

}  // namespace

template <>
struct Lanes<Vec> {
  static constexpr std::size_t count = 8;
  static __mmask8 first(std::size_t n) { return static_cast<__mmask8>((1u << n) - 1); }
  static Vec load(const double* row, std::size_t n) {
    return Vec(n == count ? _mm512_loadu_pd(row) : _mm512_maskz_loadu_pd(first(n), row));
  }
  static void store(double* row, Vec value, std::size_t n) {
    if (n == count)
      _mm512_storeu_pd(row, value.v);
    else
      _mm512_mask_storeu_pd(row, first(n), value.v);
  }
  // Into a matrix (16-byte aligned at best): two 256-bit halves, of which
  // fewer cross a cache line than 512-bit stores do.  (Zero-masked
  // extracts: the plain ones, and the cast, start from an undefined register.)
  static void store_to_matrix(double* out, Vec value, std::size_t n) {
    const __m256d low = _mm512_maskz_extractf64x4_pd(0xF, value.v, 0);
    const __m256d high = _mm512_maskz_extractf64x4_pd(0xF, value.v, 1);
    if (n == count) {
      _mm256_storeu_pd(out, low);
      _mm256_storeu_pd(out + 4, high);
    } else {
      _mm512_mask_storeu_pd(out, first(n), value.v);
    }
  }
  // The first n (even) doubles past the caches, for a destination 16-byte
  // aligned (every pair of entries of a Jacobian or PoseResult is; 32 bytes
  // are not): 128-bit streams, which the write-combining buffers join into
  // whole lines.
  static void stream(double* out, Vec value, std::size_t n) {
    const __m256d half[2] = {_mm512_maskz_extractf64x4_pd(0xF, value.v, 0),
                             _mm512_maskz_extractf64x4_pd(0xF, value.v, 1)};
    for (std::size_t k = 0; k < n; k += 2) {
      const __m256d h = half[k / 4];
      _mm_stream_pd(out + k, k % 4 == 0 ? _mm256_castpd256_pd128(h) : _mm256_extractf128_pd(h, 1));
    }
  }
  static void fence() { _mm_sfence(); }
  static unsigned bits(Mask m) { return m.bits; }
  // rows[a] lane b -> rows[b] lane a: pairs within 128 bits, then 128-bit
  // lanes within 256, then the 256-bit halves.  (Zero-masked forms, as for
  // sqrt: the plain ones start from an undefined register.)
  static void transpose(std::array<Vec, count>& rows) {
    __m512d t[8], u[8];
    for (int k = 0; k < 4; ++k) {
      t[2 * k] = _mm512_maskz_unpacklo_pd(0xFF, rows[2 * k].v, rows[2 * k + 1].v);
      t[2 * k + 1] = _mm512_maskz_unpackhi_pd(0xFF, rows[2 * k].v, rows[2 * k + 1].v);
    }
    const __m512i even = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13),
                  odd = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
    for (int h = 0; h < 2; ++h)
      for (int k = 0; k < 2; ++k) {
        u[4 * h + k] = _mm512_permutex2var_pd(t[4 * h + k], even, t[4 * h + k + 2]);
        u[4 * h + k + 2] = _mm512_permutex2var_pd(t[4 * h + k], odd, t[4 * h + k + 2]);
      }
    for (int k = 0; k < 4; ++k) {
      rows[k] = Vec(_mm512_maskz_shuffle_f64x2(0xFF, u[k], u[k + 4], 0x44));
      rows[k + 4] = Vec(_mm512_maskz_shuffle_f64x2(0xFF, u[k], u[k + 4], 0xEE));
    }
  }
};

namespace {
// Found by argument-dependent lookup from the formulas; defined after Lanes<Vec>,
// which it uses.
SinCosOf<Vec> sin_cos(Vec a) {
  return sin_cos_lane_by_lane(a, [](Vec x) {
    const Sleef___m512d_2 sc = Sleef_sincosd8_u10avx512f(x.v);
    return SinCosOf<Vec>{Vec(sc.x), Vec(sc.y)};
  });
}
}  // namespace

}  // namespace ominus::detail::simd
