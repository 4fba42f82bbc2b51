// Ceres's forward-mode dual number Jet<double, N> as a scalar of our generic
// code (lib/ominus/euler.hpp), and (-)t and (+) differentiated with it: one Jet
// lane per input coordinate, the Jacobians' rows read off the output Jets.
#pragma once

#include <ceres/jet.h>

#include "ominus/euler.hpp"
#include "ominus/pose.hpp"

namespace ominus {

template <int N>
struct detail::ScalarTraits<ceres::Jet<double, N>> {
  static ceres::Jet<double, N> pi() { return ceres::Jet<double, N>(ScalarTraits<double>::pi()); }
  static double value(const ceres::Jet<double, N>& x) { return x.a; }
};

namespace peer {

using detail::PoseOf;

using Jet = ceres::Jet<double, 6>;  // d/dt of (-)t
// d/d(t1, t2) of t1 (+) t2 in one pass: lanes 0-5 t1's, 6-11 t2's.  Faster
// than two Jet<double, 6> passes (one per input), which evaluate the value and
// its sines and cosines twice: 450 against 600 ns per pair, g++ 12 -O3.
using ComposeJet = ceres::Jet<double, 12>;

inline PoseOf<double> as_array(const Pose& t) { return {t[0], t[1], t[2], t[3], t[4], t[5]}; }

inline Pose as_pose(const PoseOf<double>& a) {
  Pose t;
  for (int i = 0; i < 6; ++i) t[i] = a[static_cast<std::size_t>(i)];
  return t;
}

// The value of `inverse` (any PoseOf<S> -> PoseOf<S>) at t, and its Jacobian by Jets when J_inv_t is not null.
template <class Inverse>
Pose inverse_with_jets(Inverse inverse, const Pose& t, Jacobian* J_inv_t) {
  if (J_inv_t == nullptr) return as_pose(inverse(as_array(t)));
  PoseOf<Jet> in;
  for (int i = 0; i < 6; ++i) in[static_cast<std::size_t>(i)] = Jet(t[i], i);
  const PoseOf<Jet> out = inverse(in);
  Pose value;
  for (int i = 0; i < 6; ++i) {
    value[i] = out[static_cast<std::size_t>(i)].a;
    J_inv_t->row(i) = out[static_cast<std::size_t>(i)].v.transpose();
  }
  return value;
}

// The value of `compose` (any (PoseOf<S>, PoseOf<S>) -> PoseOf<S>) at (t1, t2),
// and J1, J2 by Jets when either is asked for.
template <class Compose>
Pose compose_with_jets(Compose compose, const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  if (J1 == nullptr && J2 == nullptr) return as_pose(compose(as_array(t1), as_array(t2)));
  PoseOf<ComposeJet> in1, in2;
  for (int i = 0; i < 6; ++i) {
    in1[static_cast<std::size_t>(i)] = ComposeJet(t1[i], i);
    in2[static_cast<std::size_t>(i)] = ComposeJet(t2[i], 6 + i);
  }
  const PoseOf<ComposeJet> out = compose(in1, in2);
  Pose value;
  for (int i = 0; i < 6; ++i) {
    const ComposeJet& o = out[static_cast<std::size_t>(i)];
    value[i] = o.a;
    if (J1 != nullptr) J1->row(i) = o.v.head<6>().transpose();
    if (J2 != nullptr) J2->row(i) = o.v.tail<6>().transpose();
  }
  return value;
}

}  // namespace peer
}  // namespace ominus
