// urdfdom_headers (urdf_model/pose.h): Rotation::setFromRPY(roll, pitch, yaw)
// builds the unit quaternion of R = Rz(yaw) Ry(pitch) Rx(roll) (ours,
// urdf_conventions_test.cpp); the inverse is GetInverse() (the conjugate over
// the squared norm), which also rotates -p (Rotation * Vector3 is q v q^-1);
// getRPY reads the angles off the quaternion: pitch = asin(-2(xz - wy)), roll
// and yaw by atan2 of quaternion products, and where |sin(pitch)| >= 0.99999
// a branch that sets pitch to +-pi/2, roll to 0 and yaw from x and y.  urdf
// has no Pose inverse of its own (Pose is a plain struct).  No Jacobian: a
// value-only peer.
#include <urdf_model/pose.h>

#include "ominus/nonfinite.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

PoseResult urdf_rotation_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);  // our contract; urdf has none
  urdf::Rotation rotation;
  rotation.setFromRPY(t[kRoll], t[kPitch], t[kYaw]);
  const urdf::Rotation inverse = rotation.GetInverse();
  const urdf::Vector3 p = inverse * urdf::Vector3(-t[kX], -t[kY], -t[kZ]);
  double roll = 0, pitch = 0, yaw = 0;
  inverse.getRPY(roll, pitch, yaw);
  return value_only_result(pose_of(p.x, p.y, p.z, roll, pitch, yaw), J_inv_t);
}

}  // namespace

extern const Implementation urdf_rotation;
const Implementation urdf_rotation{
    .name = "urdf_rotation",
    .summary = "urdfdom_headers Rotation::GetInverse (also on the translation), angles by getRPY (value only)",
    .inverse = urdf_rotation_inverse,
    .accuracy = kPeerClaim,
    .has_jacobian = false};

}  // namespace ominus::peer
