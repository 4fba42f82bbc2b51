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
// psi +- phi is formed exactly (two-sum) before its sine is taken.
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
// sin and cos of (s + e) where s + e is exactly x + y (Knuth's two-sum).
inline SinCos sincos_of_exact_sum(double x, double y) {
  const double s = x + y;
  const double y_virtual = s - x;
  const double e = (x - (s - y_virtual)) + (y - y_virtual);
  const double ss = std::sin(s), cs = std::cos(s);
  if (e == 0) return {ss, cs};
  const double se = std::sin(e), ce = std::cos(e);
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
