// Bullet (double): btTransform::inverse() (R^T, R^T (-p)), angles by
// btMatrix3x3::getEulerZYX(yaw, pitch, roll): pitch = -asin(r31), roll and yaw
// by atan2 of r32, r33 and r21, r11 each divided by cos(pitch), and where
// |r31| >= 1 a branch that sets yaw to 0 and roll to +-pi/2 + atan2(r11, r13).
// No Jacobian: a value-only peer.
#include "bullet_transform.hpp"
#include "ominus/nonfinite.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

PoseResult bullet_euler_zyx_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);  // our contract; Bullet has none
  const btTransform inverse = bullet_inverse(t);
  btScalar yaw = 0, pitch = 0, roll = 0;
  inverse.getBasis().getEulerZYX(yaw, pitch, roll);
  const btVector3& p = inverse.getOrigin();
  return value_only_result(pose_of(p.x(), p.y(), p.z(), roll, pitch, yaw), J_inv_t);
}

}  // namespace

extern const Implementation bullet_euler_zyx;
const Implementation bullet_euler_zyx{
    .name = "bullet_euler_zyx",
    .summary = "Bullet (double) btTransform::inverse, angles by btMatrix3x3::getEulerZYX (value only)",
    .inverse = bullet_euler_zyx_inverse,
    .accuracy = kPeerClaim,
    .has_jacobian = false};

}  // namespace ominus::peer
