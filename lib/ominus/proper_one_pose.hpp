// (-)t and t1 (+) t2 of one finite pose of the proper-Euler core 'zyz'
// (proper_inverse_core.hpp, proper_compose.hpp) as a PoseResult, J's entries
// to the put(row, column, value) that sink(J) returns, as analytic_one_pose.hpp
// does for 'xyz': the one-pose entries of every proper-Euler sequence store
// them straight into the sequence's slots.
#pragma once

#include "ominus/pose.hpp"
#include "ominus/proper_compose.hpp"
#include "ominus/proper_inverse_core.hpp"

namespace ominus::detail {

template <class Math, class Sink>
PoseResult proper_core_inverse_of(const Pose& t, Jacobian* J_inv_t, Sink&& sink) {
  const PoseOf<double> input{t[0], t[1], t[2], t[3], t[4], t[5]};
  const ProperInverseOf<double> core = J_inv_t != nullptr
                                           ? proper_inverse_of<Math, true>(input, sink(J_inv_t))
                                           : proper_inverse_of<Math, false>(input, [](int, int, double) {});
  PoseResult r;
  r.pose << core.pose[0], core.pose[1], core.pose[2], core.pose[3], core.pose[4], core.pose[5];
  r.cos_pitch = core.cos_pitch;
  r.status = core.cos_pitch > 0 ? Status::ok : Status::singular;
  return r;
}

// A J not given has sink(nullptr), whose put is never called.
template <class Math, class Sink>
PoseResult proper_core_compose_of(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2, Sink&& sink) {
  const PoseOf<double> a{t1[0], t1[1], t1[2], t1[3], t1[4], t1[5]}, b{t2[0], t2[1], t2[2], t2[3], t2[4], t2[5]};
  const ProperComposeOf<double> core = proper_compose_of<Math>(a, b, J1 != nullptr, J2 != nullptr, sink(J1), sink(J2));
  PoseResult r;
  r.pose << core.pose[0], core.pose[1], core.pose[2], core.pose[3], core.pose[4], core.pose[5];
  r.cos_pitch = core.cos_pitch;
  r.status = core.cos_pitch > 0 ? Status::ok : Status::singular;
  return r;
}

}  // namespace ominus::detail
