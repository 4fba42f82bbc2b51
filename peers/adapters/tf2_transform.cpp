// tf2 (ROS): Matrix3x3::setRPY(roll, pitch, yaw) about the fixed x, y, z
// axes, R = Rz(yaw) Ry(pitch) Rx(roll), ours (tf2_conventions_test.cpp checks
// it); Transform::inverse() (R^T, R^T (-p)); Matrix3x3::getRPY, which is
// getEulerYPR: pitch = -asin(r31), roll and yaw by atan2 of r32, r33 and r21,
// r11 each divided by cos(pitch), and where |r31| >= 1 a branch that sets yaw
// to 0 and roll to atan2(r32, r33).  tf2Scalar is double.  No Jacobian: a
// value-only peer.
#include <tf2/LinearMath/Transform.h>

#include "ominus/nonfinite.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

PoseResult tf2_transform_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);  // our contract; tf2 has none
  tf2::Matrix3x3 basis;
  basis.setRPY(t[kRoll], t[kPitch], t[kYaw]);
  const tf2::Transform inverse = tf2::Transform(basis, tf2::Vector3(t[kX], t[kY], t[kZ])).inverse();
  double roll = 0, pitch = 0, yaw = 0;
  inverse.getBasis().getRPY(roll, pitch, yaw);
  const tf2::Vector3& p = inverse.getOrigin();
  return value_only_result(pose_of(p.x(), p.y(), p.z(), roll, pitch, yaw), J_inv_t);
}

}  // namespace

extern const Implementation tf2_transform;
const Implementation tf2_transform{.name = "tf2_transform",
                                   .summary = "tf2 Transform::inverse, angles by Matrix3x3::getRPY (value only)",
                                   .inverse = tf2_transform_inverse,
                                   .accuracy = kPeerClaim,
                                   .has_jacobian = false};

}  // namespace ominus::peer
