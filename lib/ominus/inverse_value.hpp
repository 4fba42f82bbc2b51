// The value of (-)t in double precision, as accurate as R's entries allow:
// R's entries without cancellation next to the output's gimbal lock
// (inverse_rotation.hpp), the angles of R^T from them (near_lock_angles.hpp), and
// p' = -R^T p (eq. 3 of the paper, docs/design.md §1.2).  Written once for the implementations that share it.
#pragma once

#include <array>
#include <cmath>

#include "ominus/inverse_rotation.hpp"
#include "ominus/near_lock_angles.hpp"
#include "ominus/pose.hpp"
#include "ominus/transcendentals.hpp"

namespace ominus::detail {

// Eq. 3 of the paper (docs/design.md §1.2): p' = -R^T p, whose components are -n.p, -o.p, -a.p.
template <class S>
Vector3<S> inverse_translation_of(const RotationEntriesOf<S>& e, const S& x, const S& y, const S& z) {
  return {-(e.nx * x + e.ny * y + e.nz * z), -(e.ox * x + e.oy * y + e.oz * z), -(e.ax * x + e.ay * y + e.az * z)};
}

inline Translation inverse_translation(const RotationEntries& e, double x, double y, double z) {
  const Vector3<double> p = inverse_translation_of(e, x, y, z);
  return {p[0], p[1], p[2]};
}

// (-)t with what it was computed from, for callers that go on to J(-).
struct InverseValue {
  SinCos roll, pitch, yaw;  // of t's angles
  RotationEntries R;        // R = [n o a] of t
  InverseAngles angles;     // psi', theta', phi' and c' = cos(theta')
  Vector3<double> translation;  // p' of (-)t
};

// (-)t from t and the sines and cosines of its angles (a caller that varies one
// angle computes only that pair again).
// (Each member is initialised once, from its value: a value-initialised
// InverseValue filled in afterwards was zeroed first, a measurable cost.)
// Math: how sines, cosines and atan2s are taken (transcendentals.hpp).
template <class Math = OneAtATime>
InverseValue evaluate_inverse(const Pose& t, SinCos roll, SinCos pitch, SinCos yaw) {
  const RotationEntries R = rotation_entries<Math>(t[kRoll], t[kYaw], roll, pitch, yaw);
  return {roll, pitch, yaw, R, inverse_angles<Math>(R), inverse_translation_of(R, t[kX], t[kY], t[kZ])};
}

// The result an implementation returns for this value: singular exactly where
// c' is 0 (there the angle rows of J(-) do not exist).  Written entry by entry
// into the caller's result: a Pose assembled elsewhere and copied in was
// stored as single doubles and reloaded in pairs, which stalls the load.
inline PoseResult pose_result(const Vector3<double>& translation, const InverseAngles& angles) {
  PoseResult r;
  r.pose << translation[0], translation[1], translation[2], angles.roll, angles.pitch, angles.yaw;
  r.cos_pitch = angles.cos_pitch;
  r.status = angles.cos_pitch > 0 ? Status::ok : Status::singular;
  return r;
}

inline PoseResult pose_result(const InverseValue& v) { return pose_result(v.translation, v.angles); }

// The three sine-cosine pairs together (transcendentals.hpp).
template <class Math = OneAtATime>
InverseValue evaluate_inverse(const Pose& t) {
  const std::array<SinCos, 3> angle = Math::sin_cos_of(t[kRoll], t[kPitch], t[kYaw]);
  return evaluate_inverse<Math>(t, angle[0], angle[1], angle[2]);
}

}  // namespace ominus::detail
