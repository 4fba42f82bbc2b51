// Eigen 3.4 (Eigen/Geometry): R = AngleAxis(yaw, z) AngleAxis(pitch, y)
// AngleAxis(roll, x), Isometry3d::inverse(), and MatrixBase::eulerAngles(2, 1,
// 0) of R^T: [yaw, pitch, roll] with that same product (ours), in the ranges
// Eigen documents, [0, pi] x [-pi, pi] x [-pi, pi] (eigen_conventions_test.cpp):
// yaw is never negative, and where it would be Eigen returns the other
// solution (yaw + pi, pi - pitch, roll + pi), whose pitch lies outside
// [-pi/2, pi/2].  The angles are taken as Eigen returns them: the rotation is
// judged, and so is what a user who assumes canonical angles gets
// (reports/peers.md).  No Jacobian: a value-only peer.
#include <Eigen/Geometry>

#include "eigen_isometry.hpp"
#include "ominus/nonfinite.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

PoseResult eigen_euler_angles_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);  // our contract; Eigen has none
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(t[kYaw], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(t[kPitch], Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(t[kRoll], Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Isometry3d inverse = eigen_inverse(t, R);
  const Eigen::Vector3d ypr = inverse.linear().eulerAngles(2, 1, 0);
  const Eigen::Vector3d p = inverse.translation();
  return value_only_result(pose_of(p.x(), p.y(), p.z(), ypr[2], ypr[1], ypr[0]), J_inv_t);
}

}  // namespace

extern const Implementation eigen_euler_angles;
const Implementation eigen_euler_angles{
    .name = "eigen_euler_angles",
    .summary = "Eigen Isometry3d::inverse, angles by eulerAngles(2, 1, 0), yaw in [0, pi] (value only)",
    .inverse = eigen_euler_angles_inverse,
    .accuracy = kPeerClaim,
    .has_jacobian = false};

}  // namespace ominus::peer
