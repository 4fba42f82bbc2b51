// What every peer adapter shares: the claim it is held to, and the result of
// a pose computed by another library, in our conventions.
#pragma once

#include <limits>

#include "ominus/euler.hpp"
#include "ominus/implementation.hpp"
#include "ominus/nonfinite.hpp"

namespace ominus::peer {

// The internals (lib/ominus/) that the adapters share.
using detail::all_finite;
using detail::cos_pitch_of;
using detail::invalid_input_result;
using detail::Matrix3;
using detail::rotation_from_euler;

// The claim every peer is judged by: what we would demand of any
// implementation of (-)t, namely that it does at least as well as the seed's
// closed form (lib/impl/reference.cpp): rotation within 16 u / c', J within
// 8 u / c'^2 by output block, for c' >= 1e-7.  Not the peer's own promise
// (none of the libraries states one): the point is to judge it.
inline constexpr AccuracyClaim kPeerClaim = kClosedFormClaim;
// And for (+), the closed form's claim for t1 (+) t2 (lib/impl/reference.cpp):
// rotation 32 u / c', J1 and J2 32 u / c' by output block, for c' >= 1e-7.
inline constexpr AccuracyClaim kPeerComposeClaim = kClosedFormComposeClaim;

// The result of a peer's output pose ((-)t or t1 (+) t2).  The libraries report no status and no
// distance to lock: the status is ok (a peer that hands out a non-finite J
// says nothing about it, and the singularity contract judges that), and c' is
// |(n'_x, n'_y)| of the rotation of the returned angles.  The pose is taken
// as the library returns it, not made canonical.
inline PoseResult peer_result(const Pose& pose) {
  const Matrix3<double> R = rotation_from_euler(pose[kRoll], pose[kPitch], pose[kYaw]);
  return {pose, cos_pitch_of(R), Status::ok};
}

// A value-only peer asked for J: it has none to give (Implementation::has_jacobian).
inline void no_jacobian(Jacobian* J_inv_t) {
  if (J_inv_t != nullptr) J_inv_t->setConstant(std::numeric_limits<double>::quiet_NaN());
}

// A pose from a library's translation and angles, in our order.
inline Pose pose_of(double x, double y, double z, double roll, double pitch, double yaw) {
  Pose t;
  t << x, y, z, roll, pitch, yaw;
  return t;
}

// The result of a value-only peer: its pose, and J (when asked) all NaN.
inline PoseResult value_only_result(const Pose& inverse, Jacobian* J_inv_t) {
  no_jacobian(J_inv_t);
  return peer_result(inverse);
}

// Non-finite input to (+): our contract's result, J1 and J2 (when asked) all
// NaN, without calling the library (none of them defines one).
inline PoseResult invalid_compose_input_result(Jacobian* J1, Jacobian* J2) {
  if (J2 != nullptr) invalid_input_result(J2);
  return invalid_input_result(J1);
}

// The result of a value-only peer's (+): its pose, and J1, J2 (when asked) all NaN.
inline PoseResult value_only_compose_result(const Pose& composed, Jacobian* J1, Jacobian* J2) {
  no_jacobian(J1);
  no_jacobian(J2);
  return peer_result(composed);
}

}  // namespace ominus::peer
