// MRPT's CPose3D::inverse: R^T and -R^T p from its rotation matrix, the angles
// by CPose3D::getYawPitchRoll (pitch = atan2(-r31, hypot(r11, r21)); roll and
// yaw by atan2, with a branch that sets roll to 0 at lock).  MRPT gives no
// Jacobian of the inverse of a CPose3D: a value-only peer.
#include "mrpt_order.hpp"
#include "ominus/nonfinite.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

PoseResult mrpt_cpose3d_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);  // our contract; MRPT has none
  mrpt::poses::CPose3D pose = to_mrpt(t);
  pose.inverse();
  no_jacobian(J_inv_t);
  return peer_result(from_mrpt(pose));
}

}  // namespace

extern const Implementation mrpt_cpose3d;
const Implementation mrpt_cpose3d{.name = "mrpt_cpose3d",
                                  .summary = "MRPT CPose3D::inverse, angles by getYawPitchRoll (value only)",
                                  .inverse = mrpt_cpose3d_inverse,
                                  .accuracy = kPeerClaim,
                                  .has_jacobian = false};

}  // namespace ominus::peer
