// Unit quaternions in the ZYX convention, shared by the quaternion
// implementation and the quaternion adapter: q from Euler angles by
// half-angle products, R(q), and the angles of q extracted so that the
// rotation stays accurate next to gimbal lock.
#pragma once

#include <algorithm>
#include <cmath>

#include "ominus/angular_rates.hpp"
#include "ominus/euler.hpp"
#include "ominus/pose.hpp"

namespace ominus::detail::quaternion_math {

// w + x i + y j + z k.
struct Quaternion {
  double w, x, y, z;
};

inline Quaternion conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }

// The Hamilton product: R(p q) = R(p) R(q).
inline Quaternion multiply(const Quaternion& p, const Quaternion& q) {
  return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z, p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
          p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x, p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}


// The products of half-angle sines and cosines leave |q| = 1 only to a few
// ulps; R(q) below assumes |q| = 1, so the scale error would reach p'.
inline Quaternion normalized(const Quaternion& q) {
  const double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / norm, q.x / norm, q.y / norm, q.z / norm};
}

inline SinCos half_angle(double angle) { return {std::sin(angle / 2), std::cos(angle / 2)}; }

// q = qz(phi) qy(theta) qx(psi) from the half-angle sines and cosines
// (r of psi / 2, p of theta / 2, y of phi / 2).
inline Quaternion from_euler(SinCos r, SinCos p, SinCos y) {
  return {y.c * p.c * r.c + y.s * p.s * r.s, y.c * p.c * r.s - y.s * p.s * r.c, y.c * p.s * r.c + y.s * p.c * r.s,
          y.s * p.c * r.c - y.c * p.s * r.s};
}

// The rotation matrix of a unit quaternion: R(q) v = q v q*.
inline Rotation matrix_of(const Quaternion& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  Rotation R;
  R << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return R;
}

// The atan2 arguments of psi' and phi' in factored form: with
//   A = (W - Y) + i (X + Z),  B = (W + Y) + i (Z - X)
// (|A| = cos(theta'/2) - sin(theta'/2), |B| = cos(theta'/2) + sin(theta'/2)),
//   R'_00 + i R'_10 = A B,   R'_22 + i R'_21 = A conj(B),
// so phi' = arg A + arg B and psi' = arg A - arg B.  Next to theta' = +pi/2
// A is small and only its absolute error is small, but that error moves psi'
// and phi' together, which is the combination the rotation does not see
// there (and likewise B next to -pi/2): the rotation stays accurate.
struct Complex {
  double re, im;
};

inline Complex multiply(Complex a, Complex b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }

inline Complex conjugate(Complex a) { return {a.re, -a.im}; }

inline double arg(Complex a) { return std::atan2(a.im, a.re); }

struct HalfAngleFactors {
  Complex A, B;
};

inline HalfAngleFactors half_angle_factors(const Quaternion& Q) { return {{Q.w - Q.y, Q.x + Q.z}, {Q.w + Q.y, Q.z - Q.x}}; }


struct QuaternionAngles {
  double roll, pitch, yaw;
  double cos_pitch;  // c' = |(R_00, R_10)|, at most 1
};

// The canonical angles of a unit quaternion Q, with R = R(Q): theta from
// s = -R_20 = 2 (W Y - Z X), psi and phi from the half-angle factors.
inline QuaternionAngles angles_of(const Quaternion& Q, const HalfAngleFactors& f, const Rotation& R) {
  const Complex yaw_args = multiply(f.A, f.B);              // R_00 + i R_10
  const Complex roll_args = multiply(f.A, conjugate(f.B));  // R_22 + i R_21
  // c' = |(R_00, R_10)| can exceed 1 by an ulp.
  const double cos_pitch = std::min(1.0, std::hypot(yaw_args.re, yaw_args.im));
  const double s = 2 * (Q.w * Q.y - Q.z * Q.x);
  QuaternionAngles a;
  a.pitch = std::atan2(s, cos_pitch);
  if (cos_pitch == 0) {
    // At lock only psi -+ phi is determined: take phi = 0; then
    // R = Ry(+-pi/2) Rx(psi) has R_11 = cos(psi), R_12 = -sin(psi),
    // both O(1) there.
    a.roll = canonical_angle(std::atan2(-R(1, 2), R(1, 1)));
    a.yaw = 0;
  } else {
    a.roll = canonical_angle(arg(roll_args));
    a.yaw = canonical_angle(arg(yaw_args));
  }
  a.cos_pitch = cos_pitch;
  return a;
}

}  // namespace ominus::detail::quaternion_math
