// The oracle's jets, generic in the real type (ominus/oracle.hpp has the
// double-precision entry points): (-)t, J(-), t1 (+) t2, J1(+), J2(+) evaluated in 113-bit floating
// point (boost::multiprecision::float128), with derivatives by forward-mode
// dual numbers through the value functions of euler.hpp.  It shares no
// hand-derived Jacobian with any implementation: its only inputs are the
// definitions of docs/design.md §1 and the chain rule (docs/design.md §7).
//
// Next to gimbal lock the entries of R that vanish there are differences of
// O(1) products, so 113 bits leave them a relative accuracy of ~1e-34 / c'.
// Where c' < kWideBelowCosPitch the double-precision entry points therefore
// evaluate again in 332 bits (cpp_bin_float_100), which keeps 1e-20 relative
// accuracy down to c' ~ 1e-80, far below anything doubles reach.
#pragma once

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/float128.hpp>

#include "ominus/dual.hpp"
#include "ominus/euler.hpp"
#include "ominus/oracle.hpp"
#include "ominus/pose.hpp"
#include "ominus/proper_euler.hpp"

namespace ominus::detail::oracle {

using Real = boost::multiprecision::float128;
using Wide = boost::multiprecision::cpp_bin_float_100;
inline constexpr double kWideBelowCosPitch = 1e-14;

template <class R>
using JacobianOf = std::array<std::array<R, 6>, 6>;  // [output][input]

template <class R>
struct InverseJet {
  PoseOf<R> pose;
  JacobianOf<R> J_inv_t;
  R cos_pitch;
};

template <class R>
struct ComposeJet {
  PoseOf<R> pose;
  JacobianOf<R> J_compose_t1, J_compose_t2;
  R cos_pitch;
};

// Generic in the real type R so that the oracle can be validated against
// itself in higher precision (see lib/tests/oracle_test.cpp).  proper: the
// core 'zyz' (proper_euler.hpp, docs/design.md §12.8) instead of 'xyz'.
template <class R>
InverseJet<R> inverse_jet(const PoseOf<R>& t, bool proper = false) {
  using D = Dual<R, 6>;
  PoseOf<D> td;
  for (int i = 0; i < 6; ++i) td[static_cast<std::size_t>(i)] = D::variable(t[static_cast<std::size_t>(i)], i);
  const PoseOf<D> out = proper ? proper_inverse_value(td) : inverse_value(td);
  InverseJet<R> jet;
  for (std::size_t i = 0; i < 6; ++i) {
    jet.pose[i] = out[i].value;
    jet.J_inv_t[i] = out[i].d;
  }
  // Not cos(theta'): next to lock that would inherit theta''s absolute error.
  jet.cos_pitch = proper ? proper_lock_distance_of(transpose(rotation_of(kZyz, t[3], t[4], t[5])))
                         : cos_pitch_of(transpose(rotation_from_euler(t[3], t[4], t[5])));
  return jet;
}

template <class R>
ComposeJet<R> compose_jet(const PoseOf<R>& t1, const PoseOf<R>& t2, bool proper = false) {
  using D = Dual<R, 12>;
  PoseOf<D> d1, d2;
  for (int i = 0; i < 6; ++i) {
    d1[static_cast<std::size_t>(i)] = D::variable(t1[static_cast<std::size_t>(i)], i);
    d2[static_cast<std::size_t>(i)] = D::variable(t2[static_cast<std::size_t>(i)], 6 + i);
  }
  const PoseOf<D> out = proper ? proper_compose_value(d1, d2) : compose_value(d1, d2);
  ComposeJet<R> jet;
  for (std::size_t i = 0; i < 6; ++i) {
    jet.pose[i] = out[i].value;
    for (std::size_t j = 0; j < 6; ++j) {
      jet.J_compose_t1[i][j] = out[i].d[j];
      jet.J_compose_t2[i][j] = out[i].d[6 + j];
    }
  }
  jet.cos_pitch =
      proper
          ? proper_lock_distance_of(
                multiply(rotation_of(kZyz, t1[3], t1[4], t1[5]), rotation_of(kZyz, t2[3], t2[4], t2[5])))
          : cos_pitch_of(multiply(rotation_from_euler(t1[3], t1[4], t1[5]), rotation_from_euler(t2[3], t2[4], t2[5])));
  return jet;
}

// A double-precision pose in R.
template <class R>
PoseOf<R> widen(const Pose& t) {
  PoseOf<R> r;
  for (int i = 0; i < 6; ++i) r[static_cast<std::size_t>(i)] = R(t[i]);
  return r;
}

// Always 113 bits.  Inline, as the whole header: its users (the oracle, its
// test) instantiate it themselves.
inline InverseJet<Real> inverse_jet(const Pose& t, bool proper = false) { return inverse_jet(widen<Real>(t), proper); }
inline ComposeJet<Real> compose_jet(const Pose& t1, const Pose& t2, bool proper = false) {
  return compose_jet(widen<Real>(t1), widen<Real>(t2), proper);
}

}  // namespace ominus::detail::oracle
