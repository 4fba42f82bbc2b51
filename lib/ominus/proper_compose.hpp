// t1 (+) t2 of the proper-Euler core, extrinsic 'zyz' (docs/design.md §13):
// t = [x y z a1 a2 a3], R = Rz(a3) Ry(a2) Rz(a1), with J1 = d/dt1 and
// J2 = d/dt2, accurate at every distance c' = sin(a2') to the output's lock.
//
// With t1's angles (a1, b1, g1) and t2's (a2, b2, g2),
//   R3 = Rz(g1) M Rz(a2),   M = Ry(b1) Rz(d) Ry(b2),   d = a1 + g2,
// and the outer rotations keep the lengths that vanish at lock: the third
// column of R3 is Rz(g1) M e_z, its third row e_z^T M Rz(a2).  M's four
// entries that decide the output (M_xz, M_yz, M_zx, M_zy, each O(c')) are
// written as sums of products that are each O(c') on every lock family, of
// factors taken accurately relative to themselves (docs/design.md §13.3): no extended
// precision, at any c' down to the smallest double.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ominus/euler.hpp"
#include "ominus/inverse_rotation.hpp"
#include "ominus/lanes.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/pose.hpp"
#include "ominus/proper_euler.hpp"
#include "ominus/transcendentals.hpp"

namespace ominus::detail {

// What the output angles and J's angle rows are taken from (docs/design.md §13.3).
template <class S>
struct ProperLockEntriesOf {
  S xz, yz, zx, zy, zz;  // of M = Ry(b1) Rz(d) Ry(b2)
  SinCosOf<S> d, b1, b2;
};

// With C^2 = cos^2(d / 2) = (1 + cos d) / 2 and S^2 = sin^2(d / 2) = (1 - cos d) / 2,
//   M_xz =  C^2 sin(b1 + b2) + S^2 sin(b1 - b2),   M_yz = sin d sin b2,
//  -M_zx =  C^2 sin(b1 + b2) - S^2 sin(b1 - b2),   M_zy = sin d sin b1,
//   M_zz =  C^2 cos(b1 + b2) + S^2 cos(b1 - b2).
// Both terms of M_xz are (M_xz -+ M_zx) / 2, so each is at most c': the sums
// do not cancel beyond c'.  d = a1 + g2 and b1 +- b2 are formed exactly and
// reduced modulo pi (sincos_of_exact_sum), so their sines are accurate
// relative to themselves next to a multiple of pi, where lock is; C^2 and
// S^2 are halves_of(cos d, sin d), as P and M of rotation_entries.
template <class Math = OneAtATime, class S>
ProperLockEntriesOf<S> proper_lock_entries(const S& a1, const S& b1, const S& g2, const S& b2) {
  const SinCosOf<S> d = rotation_detail::sincos_of_exact_sum<Math>(a1, g2);
  const SinCosOf<S> sum = rotation_detail::sincos_of_exact_sum<Math>(b1, b2);
  const SinCosOf<S> difference = rotation_detail::sincos_of_exact_sum<Math>(b1, -b2);
  const SinCosOf<S> sb1 = Math::sin_cos_of(b1), sb2 = Math::sin_cos_of(b2);
  const auto [C2, S2] = rotation_detail::halves_of(d.c, d.s);
  return {C2 * sum.s + S2 * difference.s,
          d.s * sb2.s,
          -(C2 * sum.s - S2 * difference.s),
          d.s * sb1.s,
          C2 * sum.c + S2 * difference.c,
          d,
          sb1,
          sb2};
}

namespace proper_compose_detail {

inline double nan() { return std::numeric_limits<double>::quiet_NaN(); }

// The rotation about z at exact lock, where M = Ry(0 or pi) Rz(m1) and R3's
// top-left block is Rz(g1) M Rz(a2) restricted to x, y (docs/design.md §13.2):
// atan2 of its (y, x) and (y, y) entries in either case.
inline double angle_at_lock(const ProperLockEntriesOf<double>& e, SinCos g1, SinCos a2) {
  const double cos_d = e.d.c, sin_d = e.d.s;
  // M's top-left block: Ry(b1) Rz(d) Ry(b2) restricted to x, y.
  const double xx = e.b1.c * cos_d * e.b2.c - e.b1.s * e.b2.s, xy = -e.b1.c * sin_d;
  const double yx = sin_d * e.b2.c, yy = cos_d;
  // Rows by Rz(g1), then columns by Rz(a2): only row y is needed.
  const double ryx = g1.s * xx + g1.c * yx, ryy = g1.s * xy + g1.c * yy;
  return canonical_angle(std::atan2(ryx * a2.c + ryy * a2.s, ryy * a2.c - ryx * a2.s));
}

}  // namespace proper_compose_detail

// t1 (+) t2 for core 'zyz' poses (any finite angles), the Jacobians if asked
// for.  Status singular where c' = 0 (J's angle rows NaN there, a3' = 0 and
// a1' the rotation about z: docs/design.md §12.3); invalid_input with NaN
// outputs for non-finite input.
inline PoseResult proper_core_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  using proper_compose_detail::nan;
  if (!all_finite(t1) || !all_finite(t2)) {
    if (J2 != nullptr) invalid_input_result(J2);
    return invalid_input_result(J1);
  }
  const SinCos g1 = sin_cos(t1[5]), a2 = sin_cos(t2[3]);
  const ProperLockEntriesOf<double> e = proper_lock_entries(t1[3], t1[4], t2[5], t2[4]);

  // R3's third column Rz(g1) M e_z and third row e_z^T M Rz(a2), rotated in
  // double: errors ~u of their lengths c', angles off by ~u.
  const double column_x = g1.c * e.xz - g1.s * e.yz, column_y = g1.s * e.xz + g1.c * e.yz;
  const double row_x = e.zx * a2.c + e.zy * a2.s, row_y = e.zy * a2.c - e.zx * a2.s;
  const double c_column = std::hypot(e.xz, e.yz), c_row = std::hypot(e.zx, e.zy);  // no underflow of squares
  const bool at_lock = !(c_column > 0);

  const SinCos a1 = sin_cos(t1[3]);  // b1's and g1's are e.b1 and g1
  const Matrix3<double> R1 = proper_rotation_from_sines_cosines(a1.s, a1.c, e.b1.s, e.b1.c, g1.s, g1.c);
  const Vector3<double> v = multiply(R1, Vector3<double>{t2[0], t2[1], t2[2]});
  PoseResult r;
  r.pose << v[0] + t1[0], v[1] + t1[1], v[2] + t1[2], 0.0, std::atan2(c_column, e.zz), 0.0;
  if (at_lock) {
    r.pose[3] = proper_compose_detail::angle_at_lock(e, g1, a2);
  } else {
    r.pose[3] = canonical_angle(std::atan2(row_y, -row_x));
    r.pose[5] = canonical_angle(std::atan2(column_y, column_x));
  }
  r.cos_pitch = std::min(c_column, 1.0);  // sin(a2') (docs/design.md §13.1); hypot can round past 1
  r.status = at_lock ? Status::singular : Status::ok;
  if (J1 == nullptr && J2 == nullptr) return r;

  // J's angle rows (docs/design.md §13.4): m3 = a3' - g1 and m1 = a1' - a2
  // are the angles of M's third column and row, their sines and cosines
  // ratios of the entries; cos a2' is M_zz.
  const double inv_c = at_lock ? nan() : 1 / c_column, cos_a2 = e.zz;
  const double s3 = e.yz / c_column, c3 = e.xz / c_column;  // of m3
  const double s1 = e.zy / c_row, c1 = -e.zx / c_row;       // of m1
  if (J1 != nullptr) {
    Jacobian& J = *J1;
    J.setZero();
    J.topLeftCorner<3, 3>().setIdentity();
    // d p3 / d angles1 = [e_k] x v over the columns of E_s(t1): R1 e_z,
    // Rz(g1) e_y = (-sin g1, cos g1, 0), e_z.
    const double ax = R1[0][2], ay = R1[1][2], az = R1[2][2];
    J(0, 3) = ay * v[2] - az * v[1], J(1, 3) = az * v[0] - ax * v[2], J(2, 3) = ax * v[1] - ay * v[0];
    J(0, 4) = g1.c * v[2], J(1, 4) = g1.s * v[2], J(2, 4) = -(g1.s * v[1]) - g1.c * v[0];
    J(0, 5) = -v[1], J(1, 5) = v[0];
    J(3, 3) = c3 * e.b1.s * inv_c, J(3, 4) = s3 * inv_c;
    J(4, 3) = -s3 * e.b1.s, J(4, 4) = c3;
    J(5, 3) = e.b1.c - cos_a2 * (c3 * e.b1.s * inv_c), J(5, 4) = -cos_a2 * (s3 * inv_c), J(5, 5) = 1;
    if (at_lock) J.bottomRows<3>().setConstant(nan());
  }
  if (J2 != nullptr) {
    Jacobian& J = *J2;
    J.setZero();
    for (int row = 0; row < 3; ++row)
      for (int column = 0; column < 3; ++column)
        J(row, column) = R1[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)];
    J(3, 3) = 1, J(3, 4) = -cos_a2 * (s1 * inv_c), J(3, 5) = e.b2.c - cos_a2 * (c1 * e.b2.s * inv_c);
    J(4, 4) = c1, J(4, 5) = -s1 * e.b2.s;
    J(5, 4) = s1 * inv_c, J(5, 5) = c1 * e.b2.s * inv_c;
    if (at_lock) J.bottomRows<3>().setConstant(nan());
  }
  return r;
}

}  // namespace ominus::detail
