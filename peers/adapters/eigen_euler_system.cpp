// Eigen 3.4 unsupported/Eigen/EulerAngles: EulerAngles<double,
// EulerSystemZYX>(yaw, pitch, roll) is R = Rz(yaw) Ry(pitch) Rx(roll) (ours,
// eigen_conventions_test.cpp); Isometry3d::inverse(); the angles of R^T by
// EulerAngles' constructor from a matrix: pitch = atan2(-r31, an average of
// cos(pitch) from four entries), roll and yaw each by its own atan2 of r32,
// r33 and r21, r11, and where that cos(pitch) <= 4 eps a branch that sets roll
// to 0.  Its ranges are ours: [-pi, pi] x [-pi/2, pi/2] x [-pi, pi].  No
// Jacobian: a value-only peer.
#include <unsupported/Eigen/EulerAngles>

#include "eigen_isometry.hpp"
#include "ominus/nonfinite.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

PoseResult eigen_euler_system_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);  // our contract; Eigen has none
  const Eigen::Matrix3d R = Eigen::EulerAnglesZYXd(t[kYaw], t[kPitch], t[kRoll]).toRotationMatrix();
  const Eigen::Isometry3d inverse = eigen_inverse(t, R);
  const Eigen::EulerAnglesZYXd angles(inverse.linear());
  const Eigen::Vector3d p = inverse.translation();
  return value_only_result(pose_of(p.x(), p.y(), p.z(), angles.gamma(), angles.beta(), angles.alpha()), J_inv_t);
}

}  // namespace

extern const Implementation eigen_euler_system;
const Implementation eigen_euler_system{
    .name = "eigen_euler_system",
    .summary = "Eigen Isometry3d::inverse, angles by unsupported EulerAngles<double, EulerSystemZYX> (value only)",
    .inverse = eigen_euler_system_inverse,
    .accuracy = kPeerClaim,
    .has_jacobian = false};

}  // namespace ominus::peer
