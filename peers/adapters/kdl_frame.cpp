// Orocos KDL: Frame(Rotation::RPY(roll, pitch, yaw), Vector(x, y, z)) -- RPY
// about the fixed x, y, z axes, R = Rz(yaw) Ry(pitch) Rx(roll), ours
// (peers/tests/kdl_conventions_test.cpp checks it numerically) -- then Frame::Inverse()
// for (-)t and the Frame product F1 * F2 = (R1 R2, R1 p2 + p1) for (+), the
// angles by Rotation::GetRPY: pitch = atan2(-r31, sqrt(r11^2 + r21^2)), and
// when |pitch| > pi/2 - 1e-12 (its gimbal-lock branch) roll = 0, yaw from r12,
// r22.  KDL has no Jacobian of either: a value-only peer.
#include <kdl/frames.hpp>

#include "ominus/nonfinite.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

KDL::Frame frame_of(const Pose& t) {
  return KDL::Frame(KDL::Rotation::RPY(t[kRoll], t[kPitch], t[kYaw]), KDL::Vector(t[kX], t[kY], t[kZ]));
}

Pose pose_of_frame(const KDL::Frame& frame) {
  double roll = 0, pitch = 0, yaw = 0;
  frame.M.GetRPY(roll, pitch, yaw);
  return pose_of(frame.p.x(), frame.p.y(), frame.p.z(), roll, pitch, yaw);
}

PoseResult kdl_frame_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);  // our contract; KDL has none
  return value_only_result(pose_of_frame(frame_of(t).Inverse()), J_inv_t);
}

PoseResult kdl_frame_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  if (!all_finite(t1) || !all_finite(t2)) return invalid_compose_input_result(J1, J2);
  return value_only_compose_result(pose_of_frame(frame_of(t1) * frame_of(t2)), J1, J2);
}

}  // namespace

extern const Implementation kdl_frame;
const Implementation kdl_frame{
    .name = "kdl_frame",
    .summary = "Orocos KDL Frame::Inverse and Frame product, angles by Rotation::GetRPY (value only)",
    .inverse = kdl_frame_inverse,
    .accuracy = kPeerClaim,
    .has_jacobian = false,
    .compose = kdl_frame_compose,
    .compose_accuracy = kPeerComposeClaim};

}  // namespace ominus::peer
