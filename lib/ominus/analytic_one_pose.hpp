// analytic's (-)t and t1 (+) t2 of one finite 'xyz' pose (lib/impl/analytic.cpp's
// steps), J's entries to the put(row, column, value) that sink(J) returns for
// a given J: a sequence's one-pose entry stores them in the sequence's slots,
// signed (sequence_reduction.hpp's JacobianInSequence), so that J is written
// once.  analytic.cpp keeps its own copy of the steps: routing its entries
// through these changes how the compiler schedules them, and their
// instructions are held fixed.
#pragma once

#include "ominus/compose_form.hpp"
#include "ominus/compose_near_lock.hpp"
#include "ominus/inverse_jacobian.hpp"
#include "ominus/inverse_value.hpp"
#include "ominus/pose.hpp"

namespace ominus::detail {

// Eq. 3 of the paper: p' = -R^T p and the angles of R^T (inverse_value.hpp's
// steps).  Eqs. 6-7 (inverse_jacobian.hpp, docs/design.md §5.4) need c' but
// not the angles: before the atan2s, so that J's work fills the wait on
// their chain rather than keeping the next pose's start out of the core's
// window.  Math: the transcendentals' policy (transcendentals.hpp).
template <class Math, class Sink>
PoseResult analytic_inverse_of(const Pose& t, Jacobian* J_inv_t, Sink&& sink) {
  const auto [roll, pitch, yaw] = Math::sin_cos_of(t[kRoll], t[kPitch], t[kYaw]);
  const RotationEntries R = rotation_entries<Math>(t[kRoll], t[kYaw], roll, pitch, yaw);
  const double cos_pitch = cos_pitch_of_inverse(R);
  const Vector3<double> translation = inverse_translation_of(R, t[kX], t[kY], t[kZ]);
  if (J_inv_t != nullptr)
    inverse_jacobian(R, roll, pitch, yaw, cos_pitch, t[kX], t[kY], t[kZ], translation[1], translation[2],
                     sink(J_inv_t));
  return pose_result(translation, inverse_angles<Math>(R, cos_pitch));
}

// (+) with the output angles and J's angle rows accurate at any distance to
// the output's lock (compose_near_lock.hpp).
template <class Math, class Sink>
PoseResult analytic_compose_of(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2, Sink&& sink) {
  return compose_closed_form_of<Math>(t1, t2, J1, J2, accurate_compose_output<Math>, sink);
}

}  // namespace ominus::detail
