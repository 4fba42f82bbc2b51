// The SIMD kernel on 4 lanes of AVX2, with SLEEF's avx2 functions (sin, cos,
// atan2 within 1 ulp; they use FMA, so this level needs AVX2 and FMA).
// Compiled with -mavx2 -mfma and called only when the CPU has both
// (simd_dispatch.cpp); everything here but the entry points (and
// vector_math.hpp's sin_cos_4 and atan2_4) has internal linkage.
#include <immintrin.h>
#include <sleef.h>

#include "ominus/simd_compose_kernel.hpp"
#include "ominus/simd_kernel.hpp"
#include "ominus/simd_record_moves.hpp"
#include "ominus/vector_math.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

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
