// Ceres's forward-mode dual number Jet<double, 6> as a scalar of our generic
// code (lib/ominus/euler.hpp), and (-)t differentiated with it: one Jet per
// input coordinate, J's rows read off the output Jets.
#pragma once

#include <ceres/jet.h>

#include "ominus/euler.hpp"
#include "ominus/pose.hpp"

namespace ominus {

namespace peer {
using Jet = ceres::Jet<double, 6>;
}  // namespace peer

template <>
struct ScalarTraits<peer::Jet> {
  static peer::Jet pi() { return peer::Jet(ScalarTraits<double>::pi()); }
  static double value(const peer::Jet& x) { return x.a; }
};

namespace peer {

// The value of `inverse` (any PoseOf<S> -> PoseOf<S>) at t, and its Jacobian by Jets when J_inv_t is not null.
template <class Inverse>
Pose inverse_with_jets(Inverse inverse, const Pose& t, Jacobian* J_inv_t) {
  Pose value;
  if (J_inv_t == nullptr) {
    const PoseOf<double> out = inverse(PoseOf<double>{t[0], t[1], t[2], t[3], t[4], t[5]});
    for (int i = 0; i < 6; ++i) value[i] = out[static_cast<std::size_t>(i)];
    return value;
  }
  PoseOf<Jet> in;
  for (int i = 0; i < 6; ++i) in[static_cast<std::size_t>(i)] = Jet(t[i], i);
  const PoseOf<Jet> out = inverse(in);
  for (int i = 0; i < 6; ++i) {
    value[i] = out[static_cast<std::size_t>(i)].a;
    J_inv_t->row(i) = out[static_cast<std::size_t>(i)].v.transpose();
  }
  return value;
}

}  // namespace peer
}  // namespace ominus
