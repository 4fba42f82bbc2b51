// Orocos KDL: Frame(Rotation::RPY(roll, pitch, yaw), Vector(x, y, z)) -- RPY
// about the fixed x, y, z axes, R = Rz(yaw) Ry(pitch) Rx(roll), ours
// (peers/conventions_test.cpp checks it numerically) -- then Frame::Inverse()
// and Rotation::GetRPY: pitch = atan2(-r31, sqrt(r11^2 + r21^2)), and when
// |pitch| > pi/2 - 1e-12 (its gimbal-lock branch) roll = 0, yaw from r12, r22.
// KDL has no Jacobian of this: a value-only peer.
#include <kdl/frames.hpp>

#include "ominus/nonfinite.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

PoseResult kdl_frame_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);  // our contract; KDL has none
  const KDL::Frame frame(KDL::Rotation::RPY(t[kRoll], t[kPitch], t[kYaw]), KDL::Vector(t[kX], t[kY], t[kZ]));
  const KDL::Frame inverse = frame.Inverse();
  Pose result;
  result.head<3>() << inverse.p.x(), inverse.p.y(), inverse.p.z();
  double roll = 0, pitch = 0, yaw = 0;
  inverse.M.GetRPY(roll, pitch, yaw);
  result.tail<3>() << roll, pitch, yaw;
  no_jacobian(J_inv_t);
  return peer_result(result);
}

}  // namespace

extern const Implementation kdl_frame;
const Implementation kdl_frame{.name = "kdl_frame",
                               .summary = "Orocos KDL Frame::Inverse, angles by Rotation::GetRPY (value only)",
                               .inverse = kdl_frame_inverse,
                               .accuracy = kPeerClaim,
                               .has_jacobian = false};

}  // namespace ominus::peer
