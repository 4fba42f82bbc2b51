// The entries of R = Rz(phi) Ry(theta) Rx(psi), computed so that the ones that
// vanish at the output's gimbal lock (n_x, o_x, a_y, a_z: those that decide the
// output angles and cos(theta')) keep a small *relative* error there.
//
// The plain products (eq. 8) cancel: next to lock o_x = c_phi s_theta s_psi -
// s_phi c_psi is a difference of O(1) terms, so its absolute error u becomes a
// relative error u / c' (c' = cos(theta')).  The output is at lock only on two
// families of inputs (a = R e_z = +-e_x needs c_psi c_theta = 0):
//   theta = +-pi/2 with phi -+ psi = 0 or pi, or psi = +-pi/2 with phi = +-pi/2.
// Rewritten with P = (1 + s_theta)/2, M = (1 - s_theta)/2 and the sines and
// cosines of psi +- phi,
//   o_x =  P S-  - M S+        o_y = P C-  + M C+
//   a_x =  P C-  - M C+        a_y = -P S- - M S+
// (S+- = sin(psi +- phi), C+- = cos(psi +- phi)), each small entry is a sum of
// two products that are both small on either family, and each product is
// accurate to a few ulps: the smaller of P, M is c_theta^2 / (4 * larger), and
// psi +- phi is formed exactly (two-sum) and reduced modulo pi in
// double-double before its sine is taken.
#pragma once

#include <cmath>

#include "ominus/angular_rates.hpp"

namespace ominus {

struct RotationEntries {
  double nx, ny, nz;  // first column n
  double ox, oy, oz;  // second column o
  double ax, ay, az;  // third column a
};

// |a_x| above which the cancellation-free form is used (c' < 0.44: the plain
// products would lose more than a factor 2.3 there).
inline constexpr double kNearLockAx = 0.9;

namespace rotation_detail {
// pi = kPi[0] + ... + kPi[4] to 149 bits (Cody-Waite).  The first four have 23
// significant bits, so k * kPi[i] is exact for |k| < 2^30 without an fma.
inline constexpr double kPi[5] = {0x1.921fb4p+1, 0x1.4442dp-23, 0x1.846988p-47, 0x1.8cc518p-71, -0x1.fc8f8cbb5bf6cp-96};

struct Sum {
  double value, error;  // value + error = a + b exactly (Knuth's two-sum)
};
inline Sum two_sum(double a, double b) {
  const double s = a + b, b_virtual = s - a;
  return {s, (a - (s - b_virtual)) + (b - b_virtual)};
}

// sin and cos of x + y, accurate relative to the result even where it
// vanishes (x + y next to a multiple of pi, which is where gimbal lock is).
// x + y = s + e exactly; s = k pi + r with s - k kPi[0] exact (Sterbenz), the
// other products exact but the last, and the small rest summed with
// compensation, so r carries an error ~u |r| + u^2 |k| 1e-28 at most.  For
// |x + y| >= 2^30 the sum's rounding e enters as sin(s) cos(e) + cos(s) sin(e),
// whose cancellation costs u^2 |x + y| absolute.  Where x + y overflows, the
// angle-addition formula: absolute errors of a few u (no accuracy is claimed
// for angles beyond 2^50 rad anyway).
inline SinCos sincos_of_exact_sum(double x, double y) {
  const Sum sum = two_sum(x, y);
  if (std::abs(sum.value) < 0x1p30) {
    constexpr double kRound = 0x1.8p52;  // adding and subtracting it rounds to an integer
    const double k = (sum.value * (1 / kPi[0]) + kRound) - kRound;
    double r = sum.value - k * kPi[0], compensation = 0;
    for (const double term : {-k * kPi[1], -k * kPi[2], -k * kPi[3], -k * kPi[4], sum.error}) {
      const Sum step = two_sum(r, term);
      r = step.value;
      compensation += step.error;
    }
    r += compensation;
    const double sign = (static_cast<long long>(k) & 1) == 0 ? 1.0 : -1.0;
    return {sign * std::sin(r), sign * std::cos(r)};
  }
  if (!std::isfinite(sum.value)) {  // x + y overflows (both near the largest double): angle addition
    const double sx = std::sin(x), cx = std::cos(x), sy = std::sin(y), cy = std::cos(y);
    return {sx * cy + cx * sy, cx * cy - sx * sy};
  }
  const double ss = std::sin(sum.value), cs = std::cos(sum.value);
  const double se = std::sin(sum.error), ce = std::cos(sum.error);
  return {ss * ce + cs * se, cs * ce - ss * se};
}
}  // namespace rotation_detail

// R's entries from the angles and their sines and cosines.
inline RotationEntries rotation_entries(double roll, double yaw, SinCos r, SinCos p, SinCos y) {
  RotationEntries e;
  e.nx = y.c * p.c;
  e.ny = y.s * p.c;
  e.nz = -p.s;
  e.oz = p.c * r.s;
  e.az = p.c * r.c;
  e.ax = y.c * p.s * r.c + y.s * r.s;
  if (std::abs(e.ax) <= kNearLockAx) {
    e.ox = y.c * p.s * r.s - y.s * r.c;
    e.oy = y.s * p.s * r.s + y.c * r.c;
    e.ay = y.s * p.s * r.c - y.c * r.s;
    return e;
  }
  const SinCos plus = rotation_detail::sincos_of_exact_sum(roll, yaw);
  const SinCos minus = rotation_detail::sincos_of_exact_sum(roll, -yaw);
  const double c2 = p.c * p.c;
  const double P = p.s >= 0 ? (1 + p.s) / 2 : c2 / (2 * (1 - p.s));
  const double M = p.s >= 0 ? c2 / (2 * (1 + p.s)) : (1 - p.s) / 2;
  e.ox = P * minus.s - M * plus.s;
  e.oy = P * minus.c + M * plus.c;
  e.ax = P * minus.c - M * plus.c;
  e.ay = -P * minus.s - M * plus.s;
  return e;
}

}  // namespace ominus
