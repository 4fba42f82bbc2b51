// The output of t1 (+) t2 as accurate as its rounding allows at any distance
// to the output's lock.
//
// Next to lock the entries of R3 = R1 R2 that decide roll3, yaw3 and c3 (n3x,
// n3y, o3z, a3z) are O(c3) but sums of O(1) products of R1's and R2's entries:
// in double they carry absolute errors ~u, relative ~u / c3.  Where the double
// estimate of c3 is small they are therefore evaluated again from the input
// angles with more bits (compose_near_lock.cpp; only the factor M of
// R3 = Rz(yaw1) M Rx(roll2) needs them, from four of the six angles): in
// double-double, whose absolute error ~2^-72 leaves them accurate to u / 16 down to c3 ~ 2^-16, and below
// that in 113-bit floating point, absolute error ~1e-34, accurate to u down to
// c3 ~ 1e-18 (1 - |a_x| ~ 1e-36).  The angles are then atan2 of the
// rounded entries, and J's sines and cosines are ratios of entries, never
// sines and cosines of rounded angles (whose cos(theta3) is off by u / c3, and
// whose sin(yaw3 - yaw1) is off by u where it should be O(c3)).
#pragma once

#include <array>
#include <cmath>

#include "ominus/compose_form.hpp"
#include "ominus/implementation.hpp"

namespace ominus::detail {

// c3 (double estimate) below which the entries are evaluated again
// (docs/design.md §6.4).  Above it the double entries' rotation error, which
// grows as u / c3, stays within the claim; few random pairs fall below it.
inline constexpr double kComposeExtendedBelowCosPitch = 0.25;
// c3 (double-double estimate) below which the 113-bit entries are used; and
// for angles beyond the double-double table (|angle| > 4).
inline constexpr double kComposeQuadBelowCosPitch = 0x1p-16;

// What this output achieves (analytic's (+) claim, and simd's, the same
// arithmetic): a few ulps down to c' = 1e-17 (1 - |a_x| ~ 5e-35), where the
// 113-bit entries' absolute error ~1e-34 is still ~u of c' squared; two
// doubles' pitches can sum to within ~1e-33 of pi/2, below that reach.
inline constexpr AccuracyClaim kAccurateComposeClaim{
    .rotation_ulps = 16, .rotation_lock_power = 0, .jacobian_ulps = 32, .jacobian_lock_power = 0, .min_cos_pitch = 1e-17};

// What the output is taken from: n3z, and the rest relative to c3.
template <class S>
struct OutputEntriesOf {
  S nx, ny, nz, oz, az;     // first column n3 and third row (n3z, o3z, a3z) of R3
  S cos_pitch;              // c3 = |(n3x, n3y)| = |(o3z, a3z)|
  SinCosOf<S> yaw_from_yaw1;    // sin, cos of yaw3 - yaw1: (n3y, n3x) rotated by -yaw1, / c3
  SinCosOf<S> roll_from_roll2;  // sin, cos of roll3 - roll2: (o3z, a3z) rotated by -roll2, / c3
};
using OutputEntries = OutputEntriesOf<double>;

// Those of R3 = R1 R2 as the closed form formed them, in S (double or a
// vector of lanes): accurate where c3 is not small.
template <class S>
OutputEntriesOf<S> output_entries_of(const ComposeProductsOf<S>& f) {
  using std::sqrt;
  const S x = f.R3[0][0], y = f.R3[1][0], o = f.R3[2][1], a = f.R3[2][2];
  const SinCosOf<S> yaw1 = f.a1.yaw, roll2 = f.a2.roll;
  const S c = sqrt(x * x + y * y), c_roll = sqrt(o * o + a * a);
  return {x,
          y,
          f.R3[2][0],
          o,
          a,
          c,
          {(yaw1.c * y - yaw1.s * x) / c, (yaw1.c * x + yaw1.s * y) / c},
          {(roll2.c * o - roll2.s * a) / c_roll, (roll2.c * a + roll2.s * o) / c_roll}};
}

// Those of R1 R2, what cancels in double-double or 113 bits, from the input
// angles (roll, pitch, yaw of t1, then of t2) and the double sines and
// cosines of yaw1 and roll2 (compose_near_lock.cpp).
OutputEntries extended_output_entries(const EulerAngles<double>& angles1, const EulerAngles<double>& angles2,
                                      SinCos yaw1, SinCos roll2);

// The output's three atan2 through Math (transcendentals.hpp), in one call.
template <class Math = OneAtATime, class S>
ComposeOutputOf<S> compose_output_from_entries(const OutputEntriesOf<S>& e) {
  const S c = e.cos_pitch;
  const auto [roll, pitch, yaw] = Math::atan2_of(std::array<S, 3>{e.oz, -e.nz, e.ny}, std::array<S, 3>{e.az, c, e.nx});
  return {{canonical_angle(roll), pitch, canonical_angle(yaw)}, {-e.nz, c}, e.yaw_from_yaw1, e.roll_from_roll2, c};
}

inline EulerAngles<double> angles_of(const Pose& t) { return {t[kRoll], t[kPitch], t[kYaw]}; }

// The output of the recommended (+) for one pose: the double entries, or
// where c3 is small the extended ones.
template <class Math = OneAtATime>
ComposeOutput accurate_compose_output(const Pose& t1, const Pose& t2, const ComposeProducts& f) {
  OutputEntries e = output_entries_of(f);
  if (e.cos_pitch < kComposeExtendedBelowCosPitch)
    e = extended_output_entries(angles_of(t1), angles_of(t2), f.a1.yaw, f.a2.roll);
  return compose_output_from_entries<Math>(e);
}

}  // namespace ominus::detail
