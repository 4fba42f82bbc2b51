// Sines, cosines and atan2s of up to four arguments in one 4-lane vector call
// (AVX2 + FMA, SLEEF's u10 functions: within 1 ulp, as glibc's), for code
// that computes a few of them for one pose, and the FourLanes policy of
// transcendentals.hpp that puts them through those calls three at a time (the
// one-pose (-) and (+) of analytic.cpp, the benchmarks' chain floor).  The
// vector calls are defined in lib/impl/simd_avx2.cpp, with the kernel's
// lane-by-lane sine and cosine, so that one pose gives what it gives as one
// lane of simd's batch.  Callable only where available() is true; a caller
// keeps the plain path (glibc) for the other case, chosen per call by that
// one predictable branch.
#pragma once

#include <immintrin.h>

#include <array>

#include "ominus/angular_rates.hpp"
#include "ominus/simd.hpp"

namespace ominus::detail::vector_math {

// True when the SIMD level is not scalar: the CPU has AVX2 and FMA (every
// AVX-512F CPU has both) and OMINUS_SIMD_LEVEL or simd::use_level did not
// force the plain path.  Compiled for the baseline: it makes the choice.
inline bool available() { return simd::active_level() != simd::Level::scalar; }

}  // namespace ominus::detail::vector_math

// Everything below compiled for AVX2 + FMA wherever this header is included,
// so that a function compiled for the same target (analytic.cpp's one-pose
// entries) takes the policy's functions inlined and passes the vector calls
// their arguments in registers (sin_cos_4's two results come back in memory,
// as SLEEF's do: 64 bytes).  FourLanes and its helper have internal linkage:
// a copy compiled for another target (in a kernel file built for AVX-512, say)
// never stands in for this one.
#pragma GCC push_options
#pragma GCC target("avx2,fma")

namespace ominus::detail::vector_math {

struct SinCosLanes {
  __m256d s, c;
};

// sin and cos of 4 lanes: SLEEF for |a| < 8, glibc for the others, lane by
// lane (SLEEF would switch the whole vector to another reduction).  Hidden:
// called within the library only, directly rather than through the PLT.
[[gnu::visibility("hidden")]] SinCosLanes sin_cos_4(__m256d angles);
// atan2(y, x) of each lane, in one vector call.
[[gnu::visibility("hidden")]] __m256d atan2_4(__m256d y, __m256d x);

namespace {
inline std::array<double, 3> first_three(__m256d lanes) {
  const __m128d low = _mm256_castpd256_pd128(lanes), high = _mm256_extractf128_pd(lanes, 1);
  return {_mm_cvtsd_f64(low), _mm_cvtsd_f64(_mm_unpackhi_pd(low, low)), _mm_cvtsd_f64(high)};
}
inline std::array<double, 4> all_four(__m256d lanes) {
  const __m128d low = _mm256_castpd256_pd128(lanes), high = _mm256_extractf128_pd(lanes, 1);
  return {_mm_cvtsd_f64(low), _mm_cvtsd_f64(_mm_unpackhi_pd(low, low)), _mm_cvtsd_f64(high),
          _mm_cvtsd_f64(_mm_unpackhi_pd(high, high))};
}
}  // namespace

}  // namespace ominus::detail::vector_math

namespace ominus::detail {
namespace {

// The transcendentals of transcendentals.hpp for one pose in double: the
// three of a kind in one call, the fourth lane idle.  The single sine-cosine
// pairs of the rare cancellation-free form (inverse_rotation.hpp) take one
// call each, so that every value is the one the batch kernel's lane gives.
struct FourLanes {
  static SinCos sin_cos_of(double angle) {
    const vector_math::SinCosLanes r = vector_math::sin_cos_4(_mm256_set_pd(0.0, 0.0, 0.0, angle));
    return {_mm256_cvtsd_f64(r.s), _mm256_cvtsd_f64(r.c)};
  }
  static std::array<SinCos, 3> sin_cos_of(double a, double b, double c) {
    const vector_math::SinCosLanes r = vector_math::sin_cos_4(_mm256_setr_pd(a, b, c, 0.0));
    const std::array<double, 3> s = vector_math::first_three(r.s), co = vector_math::first_three(r.c);
    return {SinCos{s[0], co[0]}, SinCos{s[1], co[1]}, SinCos{s[2], co[2]}};
  }
  // Four in one call, every lane used: for one pose of the proper-Euler
  // core's (+), whose eight pairs take two calls (proper_compose.hpp).
  static std::array<SinCos, 4> sin_cos_of(double a, double b, double c, double d) {
    const vector_math::SinCosLanes r = vector_math::sin_cos_4(_mm256_setr_pd(a, b, c, d));
    const std::array<double, 4> s = vector_math::all_four(r.s), co = vector_math::all_four(r.c);
    return {SinCos{s[0], co[0]}, SinCos{s[1], co[1]}, SinCos{s[2], co[2]}, SinCos{s[3], co[3]}};
  }
  static std::array<double, 3> atan2_of(const std::array<double, 3>& y, const std::array<double, 3>& x) {
    return vector_math::first_three(
        vector_math::atan2_4(_mm256_setr_pd(y[0], y[1], y[2], 0.0), _mm256_setr_pd(x[0], x[1], x[2], 1.0)));
  }
};
}  // namespace

}  // namespace ominus::detail

#pragma GCC pop_options
