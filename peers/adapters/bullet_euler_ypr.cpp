// Bullet (double): btTransform::inverse() (R^T, R^T (-p)), angles by
// btMatrix3x3::getEulerYPR(yaw, pitch, roll): yaw = atan2(r21, r11), pitch =
// asin(-r31), roll = atan2(r32, r33), and where pitch comes out as exactly
// +-pi/2 both roll and yaw moved by pi.  Its comment says yaw about y, pitch
// about x, roll about z; the angles are about z, y, x
// (bullet_conventions_test.cpp).  No Jacobian: a value-only peer.
#include "bullet_transform.hpp"
#include "ominus/nonfinite.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

PoseResult bullet_euler_ypr_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);  // our contract; Bullet has none
  const btTransform inverse = bullet_inverse(t);
  btScalar yaw = 0, pitch = 0, roll = 0;
  inverse.getBasis().getEulerYPR(yaw, pitch, roll);
  const btVector3& p = inverse.getOrigin();
  return value_only_result(pose_of(p.x(), p.y(), p.z(), roll, pitch, yaw), J_inv_t);
}

}  // namespace

extern const Implementation bullet_euler_ypr;
const Implementation bullet_euler_ypr{
    .name = "bullet_euler_ypr",
    .summary = "Bullet (double) btTransform::inverse, angles by btMatrix3x3::getEulerYPR (value only)",
    .inverse = bullet_euler_ypr_inverse,
    .accuracy = kPeerClaim,
    .has_jacobian = false};

}  // namespace ominus::peer
