// (-)t the way a Ceres user writes it with ceres/rotation.h, differentiated by
// Jet<double, 6>: R from EulerAnglesToRotationMatrix (degrees; its "pitch,
// roll, yaw" are rotations about x, y, z, R = Rz Ry Rx: our roll, pitch, yaw),
// the quaternion of R by RotationMatrixToQuaternion, inverted by conjugation;
// p' = -UnitQuaternionRotatePoint(q*, p) and R' = QuaternionToRotation(q*).
// Ceres 2.1 has no rotation matrix -> Euler angles: R' -> angles is ours
// (euler.hpp's euler_from_rotation).
#include <ceres/rotation.h>

#include <numbers>

#include "ceres_jet.hpp"
#include "ominus/nonfinite.hpp"
#include "peer.hpp"

using ominus::detail::euler_from_rotation;
using ominus::detail::EulerAngles;

namespace ominus::peer {
namespace {

template <class S>
PoseOf<S> inverse_by_ceres_rotation(const PoseOf<S>& t) {
  const S degrees_per_radian(180 / std::numbers::pi);
  const S euler_degrees[3] = {t[kRoll] * degrees_per_radian, t[kPitch] * degrees_per_radian,
                              t[kYaw] * degrees_per_radian};
  S R[9];  // row-major
  ceres::EulerAnglesToRotationMatrix(euler_degrees, 3, R);
  S q[4];
  // Mind the layouts: EulerAnglesToRotationMatrix(euler, 3, R) writes row-major, the T* form of
  // RotationMatrixToQuaternion reads column-major; the adapter says which.
  ceres::RotationMatrixToQuaternion(ceres::RowMajorAdapter3x3<const S>(R), q);
  const S q_inverse[4] = {q[0], -q[1], -q[2], -q[3]};
  const S p[3] = {t[kX], t[kY], t[kZ]};
  S p_rotated[3];
  ceres::UnitQuaternionRotatePoint(q_inverse, p, p_rotated);
  S R_inverse[9];
  ceres::QuaternionToRotation(q_inverse, R_inverse);  // row-major
  Matrix3<S> R_prime;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) R_prime[i][j] = R_inverse[3 * i + j];
  const EulerAngles<S> e = euler_from_rotation(R_prime);
  return {-p_rotated[0], -p_rotated[1], -p_rotated[2], e.roll, e.pitch, e.yaw};
}

PoseResult ceres_rotation_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  return peer_result(inverse_with_jets([](const auto& pose) { return inverse_by_ceres_rotation(pose); }, t, J_inv_t));
}

}  // namespace

extern const Implementation ceres_rotation;
const Implementation ceres_rotation{
    .name = "ceres_rotation",
    .summary = "ceres/rotation.h (Euler in degrees -> R -> quaternion, conjugated), differentiated by Jet<double, 6>",
    .inverse = ceres_rotation_inverse,
    .accuracy = kPeerClaim};

}  // namespace ominus::peer
