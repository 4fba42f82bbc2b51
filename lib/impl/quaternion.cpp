// (-)t through unit quaternions: q = qz(phi) qy(theta) qx(psi) from the
// half-angle sines and cosines; the inverse rotation is the conjugate q*,
// p' = -(q* p q) = -R(q*) p, and the output angles are the standard ZYX
// extraction from q* = (W, X, Y, Z), i.e. from entries of R' = R(q*) = R^T:
//   psi'   = atan2(R'_21, R'_22),  R'_21 = 2 (W X + Y Z),  R'_22 = 1 - 2 (X^2 + Y^2)
//   theta' = atan2(s, c'),         s = -R'_20 = 2 (W Y - Z X),  c' = |(R'_00, R'_10)|
//   phi'   = atan2(R'_10, R'_00),  R'_10 = 2 (W Z + X Y),  R'_00 = 1 - 2 (Y^2 + Z^2)
// with the four atan2 arguments evaluated in factored form (see
// HalfAngleFactors).  J by the chain rule through the quaternion maps:
// dq/d(psi, theta, phi), the conjugation, d(angles')/dq* and d(q* p q)/dq*.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ominus/angular_rates.hpp"
#include "ominus/euler.hpp"
#include "ominus/implementation.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/quaternion_math.hpp"

namespace ominus::impl {
namespace {
using namespace quaternion_math;

using QuaternionJacobian = Eigen::Matrix<double, 4, 3>;  // d(w, x, y, z) / d(psi, theta, phi)
using Gradient = Eigen::Matrix<double, 1, 4>;            // d(scalar) / d(w, x, y, z)

// The same map on derivatives: d(q*) = (dq)*.
QuaternionJacobian conjugate(QuaternionJacobian dq) {
  dq.bottomRows<3>() *= -1;
  return dq;
}

// dq/d(psi, theta, phi): q i / 2, qz (d qy / d theta) qx, k q / 2.
QuaternionJacobian euler_derivative(const Quaternion& q, SinCos r, SinCos p, SinCos y) {
  QuaternionJacobian d;
  d << -q.x, -y.c * p.s * r.c + y.s * p.c * r.s, -q.z,  //
      q.w, -y.c * p.s * r.s - y.s * p.c * r.c, -q.y,    //
      q.z, y.c * p.c * r.c - y.s * p.s * r.s, q.x,      //
      -q.y, -y.s * p.s * r.c - y.c * p.c * r.s, q.w;
  return d / 2;
}

// d(q v q*)/dq for fixed v, columns w, x, y, z: the derivative of
// (w^2 - |u|^2) v + 2 (u.v) u + 2 w u x v; along the unit sphere it is that
// of the rotation.
Eigen::Matrix<double, 3, 4> rotate_derivative(const Quaternion& q, const Eigen::Vector3d& v) {
  const Eigen::Vector3d u(q.x, q.y, q.z);
  Eigen::Matrix<double, 3, 4> d;
  d.col(0) = q.w * v + u.cross(v);
  d.rightCols<3>() = u.dot(v) * Eigen::Matrix3d::Identity() + u * v.transpose() - v * u.transpose() - q.w * skew(v);
  return 2 * d;
}

// d(arg a)/dQ for a = re + i im with gradients d_re, d_im.
Gradient arg_gradient(Complex a, const Gradient& d_re, const Gradient& d_im) {
  const double m = std::hypot(a.re, a.im);
  return ((a.re / m) * d_im - (a.im / m) * d_re) / m;
}

PoseResult quaternion_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  const SinCos r = half_angle(t[kRoll]), p = half_angle(t[kPitch]), y = half_angle(t[kYaw]);
  const Quaternion q = normalized(from_euler(r, p, y));
  const Quaternion qi = conjugate(q);  // the inverse rotation
  const Rotation Ri = matrix_of(qi);   // R' = R^T
  const HalfAngleFactors f = half_angle_factors(qi);
  const Eigen::Vector3d position = t.head<3>();
  const QuaternionAngles angles = angles_of(qi, f, Ri);
  const double cos_pitch = angles.cos_pitch;
  PoseResult result;
  result.pose.head<3>() = -(Ri * position);
  result.pose[kRoll] = angles.roll;
  result.pose[kPitch] = angles.pitch;
  result.pose[kYaw] = angles.yaw;
  result.cos_pitch = cos_pitch;
  result.status = cos_pitch > 0 ? Status::ok : Status::singular;
  if (J_inv_t == nullptr) return result;

  Jacobian& J = *J_inv_t;
  J.setZero();
  const QuaternionJacobian dqi = conjugate(euler_derivative(q, r, p, y));  // dq*/d(psi, theta, phi)
  J.block<3, 3>(0, 0) = -Ri;
  J.block<3, 3>(0, 3) = -rotate_derivative(qi, position) * dqi;
  if (result.status == Status::singular) {
    J.block<3, 3>(3, 3).setConstant(std::numeric_limits<double>::quiet_NaN());
    return result;
  }

  // d(angles')/dq*: psi' = arg A - arg B, phi' = arg A + arg B (atan2
  // derivatives), theta' = asin(s) with d asin(s) = ds / c' (along the unit
  // sphere, where dq*/d(angles) lies).
  const Gradient d_arg_A = arg_gradient(f.A, Gradient(1, 0, -1, 0), Gradient(0, 1, 0, 1));
  const Gradient d_arg_B = arg_gradient(f.B, Gradient(1, 0, 1, 0), Gradient(0, -1, 0, 1));
  const Gradient d_s = 2 * Gradient(qi.y, -qi.z, qi.w, -qi.x);
  Eigen::Matrix<double, 3, 4> d_angles;
  d_angles.row(0) = d_arg_A - d_arg_B;
  d_angles.row(1) = d_s / cos_pitch;
  d_angles.row(2) = d_arg_A + d_arg_B;
  J.block<3, 3>(3, 3) = d_angles * dqi;
  return result;
}

// Measured against the oracle on 4e6 draws of the property generators
// (any_pose) and 2e5 poses spread over every decade of 1 - |a_x| down to 0.
// Rotation: q carries a few ulps from the half-angle products; A and B keep
// the errors of psi' and phi' correlated next to lock, so the rotation error
// does not grow there: at most 12.4 u at any c'.
// Jacobian: the chain rule sums O(1/c') terms (d arg A, d arg B, with A
// known to an absolute u only, a relative u/c'), so the angle rows carry an
// absolute error ~u/c'^2 (psi', phi') and ~u/c' (theta'): a row-relative
// error ~u/c', median 1.5 u/c', 99 % of draws below 35 u/c', flat over 30
// decades of c'.  Rows that nearly vanish (the input next to its own lock
// with psi or phi next to +-pi/2: entries that are products of small
// cosines, which q does not resolve) keep that absolute error, so the
// row-relative error has a 1/X tail: 1e-3 of draws above 280 u/c', 1e-4
// above 2.7e3 u/c', the worst of 4e6 at 2.3e6 u/c'.  The constant is set by
// that tail; exact coincidences (psi = theta = fl(pi/2)) exceed any
// constant.  The status turns singular (c' rounds to 0) only below c' ~ 1e-15.
// By output block (props/error_model.hpp), on 2e5 draws: median 1.4 u/c',
// 99 % below 13 u/c', 99.9 % below 110 u/c', worst 1.3e5 u/c': the same tail.
constexpr AccuracyClaim kAccuracy{.rotation_ulps = 32,
                                  .rotation_lock_power = 0,
                                  .jacobian_ulps = 8e6,
                                  .jacobian_lock_power = 1,
                                  .min_cos_pitch = 1e-14};

}  // namespace

extern const Implementation quaternion;
const Implementation quaternion{"quaternion",
                                "unit quaternions: conjugate, rotate, standard ZYX extraction, chain-rule Jacobian",
                                quaternion_inverse, kAccuracy};

}  // namespace ominus::impl
