// Sines, cosines and atan2s of up to four arguments in one 4-lane vector call
// (AVX2 + FMA, SLEEF's u10 functions: within 1 ulp, as glibc's), for code
// that computes a few of them for one pose, and the FourLanes policy of
// transcendentals.hpp that puts (-)t's three and three through them.  Defined
// in lib/impl/simd_avx2.cpp, with the kernel's lane-by-lane sine and cosine,
// so that one pose gives what it gives as one lane of simd's batch.  Callable
// only where available() is true; a caller keeps the plain path (glibc) for
// the other case, chosen per call by that one predictable branch.
#pragma once

#include <array>

#include "ominus/angular_rates.hpp"
#include "ominus/simd.hpp"

namespace ominus::vector_math {

struct Four {
  double lane[4];
};
struct SinCosFour {
  Four s, c;
};

// sin and cos of a0 .. a3: SLEEF for |a| < 8, glibc for the others, lane by
// lane (SLEEF would switch the whole vector to another reduction).
SinCosFour sin_cos_4(double a0, double a1, double a2, double a3);
// atan2(y_k, x_k) for k = 0 .. 3.
Four atan2_4(double y0, double y1, double y2, double y3, double x0, double x1, double x2, double x3);

// True when the SIMD level is not scalar: the CPU has AVX2 and FMA (every
// AVX-512F CPU has both) and OMINUS_SIMD_LEVEL or simd::use_level did not
// force the plain path.
inline bool available() { return simd::active_level() != simd::Level::scalar; }

}  // namespace ominus::vector_math

namespace ominus {

// The transcendentals of transcendentals.hpp for one pose in double: the
// three of a kind in one call, the fourth lane idle.  The single sine-cosine
// pairs of the rare cancellation-free form (inverse_rotation.hpp) take one
// call each, so that every value is the one the batch kernel's lane gives.
struct FourLanes {
  static SinCos sin_cos_of(double angle) {
    const vector_math::SinCosFour r = vector_math::sin_cos_4(angle, 0.0, 0.0, 0.0);
    return {r.s.lane[0], r.c.lane[0]};
  }
  static std::array<SinCos, 3> sin_cos_of(double a, double b, double c) {
    const vector_math::SinCosFour r = vector_math::sin_cos_4(a, b, c, 0.0);
    return {SinCos{r.s.lane[0], r.c.lane[0]}, SinCos{r.s.lane[1], r.c.lane[1]}, SinCos{r.s.lane[2], r.c.lane[2]}};
  }
  static std::array<double, 3> atan2_of(const std::array<double, 3>& y, const std::array<double, 3>& x) {
    const vector_math::Four r = vector_math::atan2_4(y[0], y[1], y[2], 0.0, x[0], x[1], x[2], 1.0);
    return {r.lane[0], r.lane[1], r.lane[2]};
  }
};

}  // namespace ominus
