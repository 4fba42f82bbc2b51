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

using namespace ominus::detail;  // lib's internals (lib/ominus/)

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

// d(angles of Q)/dQ along the unit sphere: psi = arg A - arg B,
// phi = arg A + arg B (atan2 derivatives), theta = asin(s) with
// d asin(s) = ds / c.
Eigen::Matrix<double, 3, 4> angle_gradient(const Quaternion& Q, const HalfAngleFactors& f, double cos_pitch) {
  const Gradient d_arg_A = arg_gradient(f.A, Gradient(1, 0, -1, 0), Gradient(0, 1, 0, 1));
  const Gradient d_arg_B = arg_gradient(f.B, Gradient(1, 0, 1, 0), Gradient(0, -1, 0, 1));
  const Gradient d_s = 2 * Gradient(Q.y, -Q.z, Q.w, -Q.x);
  Eigen::Matrix<double, 3, 4> d_angles;
  d_angles.row(0) = d_arg_A - d_arg_B;
  d_angles.row(1) = d_s / cos_pitch;
  d_angles.row(2) = d_arg_A + d_arg_B;
  return d_angles;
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

  // d(angles')/dq* (dq*/d(angles) lies along the unit sphere).
  J.block<3, 3>(3, 3) = angle_gradient(qi, f, cos_pitch) * dqi;
  return result;
}

// d(p q)/dp and d(p q)/dq as 4x4 matrices on (w, x, y, z).
Eigen::Matrix4d derivative_by_left_factor(const Quaternion& q) {  // d(p q)/dp
  Eigen::Matrix4d M;
  M << q.w, -q.x, -q.y, -q.z,  //
      q.x, q.w, q.z, -q.y,     //
      q.y, -q.z, q.w, q.x,     //
      q.z, q.y, -q.x, q.w;
  return M;
}
Eigen::Matrix4d derivative_by_right_factor(const Quaternion& p) {  // d(p q)/dq
  Eigen::Matrix4d M;
  M << p.w, -p.x, -p.y, -p.z,  //
      p.x, p.w, -p.z, p.y,     //
      p.y, p.z, p.w, -p.x,     //
      p.z, -p.y, p.x, p.w;
  return M;
}

// (+) through the product q3 = q1 q2: p3 = R(q1) p2 + p1, the angles of q3
// by the same extraction as (-)t's.  J by the chain rule: d(q1 v q1*)/dq1
// for the translation rows, d(angles of q3)/dq3 times d q3 / d q1 (right
// multiplication by q2) or d q3 / d q2 (left multiplication by q1) times
// d q / d(angles) for the angle rows.
PoseResult quaternion_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  if (!all_finite(t1) || !all_finite(t2)) {
    if (J2 != nullptr) invalid_input_result(J2);
    return invalid_input_result(J1);
  }
  const SinCos r1 = half_angle(t1[kRoll]), p1 = half_angle(t1[kPitch]), y1 = half_angle(t1[kYaw]);
  const SinCos r2 = half_angle(t2[kRoll]), p2 = half_angle(t2[kPitch]), y2 = half_angle(t2[kYaw]);
  const Quaternion q1 = normalized(from_euler(r1, p1, y1)), q2 = normalized(from_euler(r2, p2, y2));
  const Quaternion q3 = normalized(multiply(q1, q2));
  const Rotation R1 = matrix_of(q1);
  const HalfAngleFactors f = half_angle_factors(q3);
  const QuaternionAngles angles = angles_of(q3, f, matrix_of(q3));
  const Eigen::Vector3d position2 = t2.head<3>();
  PoseResult result;
  result.pose.head<3>() = R1 * position2 + t1.head<3>();
  result.pose[kRoll] = angles.roll;
  result.pose[kPitch] = angles.pitch;
  result.pose[kYaw] = angles.yaw;
  result.cos_pitch = angles.cos_pitch;
  result.status = angles.cos_pitch > 0 ? Status::ok : Status::singular;
  if (J1 == nullptr && J2 == nullptr) return result;

  const QuaternionJacobian dq1 = euler_derivative(q1, r1, p1, y1), dq2 = euler_derivative(q2, r2, p2, y2);
  const Eigen::Matrix<double, 3, 4> d_angles =
      result.status == Status::ok ? angle_gradient(q3, f, angles.cos_pitch)
                                  : Eigen::Matrix<double, 3, 4>::Constant(std::numeric_limits<double>::quiet_NaN());
  if (J1 != nullptr) {
    Jacobian& J = *J1;
    J.setZero();
    J.block<3, 3>(0, 0).setIdentity();
    J.block<3, 3>(0, 3) = rotate_derivative(q1, position2) * dq1;
    J.block<3, 3>(3, 3) = d_angles * derivative_by_left_factor(q2) * dq1;
  }
  if (J2 != nullptr) {
    Jacobian& J = *J2;
    J.setZero();
    J.block<3, 3>(0, 0) = R1;
    J.block<3, 3>(3, 3) = d_angles * derivative_by_right_factor(q1) * dq2;
  }
  return result;
}

// Rotation: q carries a few ulps from the half-angle products; A and B keep
// the errors of psi' and phi' correlated next to lock, so the rotation error
// does not grow there.
// Jacobian: the chain rule sums O(1/c') terms (d arg A, d arg B, with A
// known to an absolute u only, a relative u/c'), so the angle rows carry an
// absolute error ~u/c'^2 (psi', phi') and ~u/c' (theta'): a row-relative
// error ~u/c', flat over every decade of c'.  Rows that nearly vanish (the
// input next to its own lock with psi or phi next to +-pi/2: entries that are
// products of small cosines, which q does not resolve) keep that absolute
// error, so the row-relative error has a 1/X tail, and the constant is set by
// that tail; exact coincidences (psi = theta = fl(pi/2)) exceed any constant.
// The status turns singular only where c' rounds to 0.  The measured errors
// by decade of c' are in reports/accuracy.md.
constexpr AccuracyClaim kAccuracy{.rotation_ulps = 32,
                                  .rotation_lock_power = 0,
                                  .jacobian_ulps = 8e6,
                                  .jacobian_lock_power = 1,
                                  .min_cos_pitch = 1e-14};

// (+).  Rotation: q3's errors move roll3 and yaw3 together, as for (-), so
// the rotation error does not grow next to lock.  Jacobian: d(angles)/dq3 is
// O(1/c3) with a relative error u/c3 (A or B small, known to an absolute u),
// so the angle rows carry an absolute error ~u/c3^2; where the angle block is
// O(1) (an input at its own lock, which the pairs whose pitches sum to
// +-pi/2 always have) that is its relative error.  The claim holds where it
// says something (c3 >= 1e-7, as kClosedFormClaim's), with a margin over the
// errors of reports/accuracy.md.
constexpr AccuracyClaim kComposeAccuracy{.rotation_ulps = 32,
                                         .rotation_lock_power = 0,
                                         .jacobian_ulps = 32,
                                         .jacobian_lock_power = 2,
                                         .min_cos_pitch = 1e-7};

}  // namespace

extern const Implementation quaternion;
const Implementation quaternion{
    .name = "quaternion",
    .summary = "unit quaternions: conjugate or product, rotate, standard ZYX extraction, chain-rule Jacobians",
    .inverse = quaternion_inverse,
    .accuracy = kAccuracy,
    .compose = quaternion_compose,
    .compose_accuracy = kComposeAccuracy};

}  // namespace ominus::impl
