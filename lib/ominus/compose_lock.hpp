// The output of t1 (+) t2 as accurate as its rounding allows at any distance
// to the output's lock.
//
// Next to lock the entries of R3 = R1 R2 that decide roll3, yaw3 and c3 (n3x,
// n3y, o3z, a3z) are O(c3) but sums of O(1) products of R1's and R2's entries:
// in double they carry absolute errors ~u, relative ~u / c3.  Where the double
// estimate of c3 is small they are therefore evaluated again from the input
// angles with more bits (compose_lock.cpp): in double-double, whose absolute
// error ~2^-72 leaves them accurate to u / 16 down to c3 ~ 2^-16, and below
// that in 113-bit floating point, absolute error ~1e-34, accurate to u down to
// c3 ~ 1e-18 (1 - |a_x| ~ 1e-36).  The angles are then atan2 of the
// rounded entries, and J's sines and cosines are ratios of entries, never
// sines and cosines of rounded angles (whose cos(theta3) is off by u / c3, and
// whose sin(yaw3 - yaw1) is off by u where it should be O(c3)).
#pragma once

#include <array>
#include <cmath>

#include "ominus/compose_form.hpp"

namespace ominus {

// c3 (double estimate) below which the entries are evaluated again.  Above it
// the double entries' rotation error stays within 13 u (measured: ~2.7 u / c3,
// 18 u at c3 = 0.2); 3.1 % of uniformly random pairs fall below.
inline constexpr double kComposeExtendedBelowCosPitch = 0.25;
// c3 (double-double estimate) below which the 113-bit entries are used; and
// for angles beyond the double-double table (|angle| > 4).
inline constexpr double kComposeQuadBelowCosPitch = 0x1p-16;

// What the output is taken from: n3z, and the rest relative to c3.
struct OutputEntries {
  double nx, ny, nz, oz, az;  // first column n3 and third row (n3z, o3z, a3z) of R3
  double cos_pitch;           // c3 = |(n3x, n3y)| = |(o3z, a3z)|
  SinCos yaw_from_yaw1;       // of yaw3 - yaw1: (cos, sin of yaw1) . (n3x, n3y) / c3
  SinCos roll_from_roll2;     // of roll3 - roll2: (cos, sin of roll2) . (a3z, o3z) / c3
};

// From n3 and the third row in any precision S, and the sines and cosines
// (in S) of yaw1 and roll2.  What cancels (the entries, and the numerators of
// cos and sin of yaw3 - yaw1, roll3 - roll2) is formed in S and rounded once;
// the rest (c3, the divisions) is accurate in double.
template <class S>
OutputEntries output_entries_of(const S& nx, const S& ny, const S& nz, const S& oz, const S& az, const S& s_yaw1,
                                const S& c_yaw1, const S& s_roll2, const S& c_roll2) {
  const auto d = [](const S& x) { return static_cast<double>(x); };
  const double x = d(nx), y = d(ny), o = d(oz), a = d(az);
  const double c = std::sqrt(x * x + y * y), c_roll = std::sqrt(o * o + a * a);
  return {x,
          y,
          d(nz),
          o,
          a,
          c,
          {d(c_yaw1 * ny - s_yaw1 * nx) / c, d(c_yaw1 * nx + s_yaw1 * ny) / c},
          {d(c_roll2 * oz - s_roll2 * az) / c_roll, d(c_roll2 * az + s_roll2 * oz) / c_roll}};
}

// Those of R1 R2, in double-double or 113 bits.
OutputEntries extended_output_entries(const Pose& t1, const Pose& t2);

// The output's three atan2 through Math (transcendentals.hpp), in one call.
template <class Math = OneAtATime>
ComposeOutput accurate_compose_output(const Pose& t1, const Pose& t2, const Rotation& R3, const AngleSinCos& a1,
                                      const AngleSinCos& a2) {
  const SinCos yaw1 = a1.yaw, roll2 = a2.roll;
  OutputEntries e = output_entries_of(R3(0, 0), R3(1, 0), R3(2, 0), R3(2, 1), R3(2, 2), yaw1.s, yaw1.c, roll2.s, roll2.c);
  if (e.cos_pitch < kComposeExtendedBelowCosPitch) e = extended_output_entries(t1, t2);
  const double c = e.cos_pitch;
  const auto [roll, pitch, yaw] =
      Math::atan2_of(std::array<double, 3>{e.oz, -e.nz, e.ny}, std::array<double, 3>{e.az, c, e.nx});
  return {{canonical_angle(roll), pitch, canonical_angle(yaw)}, {-e.nz, c}, e.yaw_from_yaw1, e.roll_from_roll2, c};
}

}  // namespace ominus
