// The exact reduction of every Euler-angle sequence to one of two cores
// (docs/design.md §12.4-12.7): extrinsic 'xyz' for Tait-Bryan, extrinsic 'zyz'
// for proper Euler.  A signed permutation D of the 6-vector takes a pose of
// sequence s to a pose of its core with the same rotation up to a fixed change
// of axes P (det P = +1):
//
//   core translation c = translation_sign[c] * p[axis_of[c]]       (P p)
//   core angle c       = angle_sign[c] * a[angle_slot[c]]
//   R_s(a) = P^T R_core(core angles) P
//
// so that (-)_s = D^-1 (-)_core D, (+)_s = D^-1 (+)_core (D x D) and J_s = D^-1 J_core D,
// exactly: D only moves entries and flips signs (docs/design.md §12.5).
#pragma once

#include <array>

#include "ominus/euler.hpp"
#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"

namespace ominus::detail {

struct SequenceReduction {
  bool proper;                          // core extrinsic 'zyz'; else extrinsic 'xyz'
  std::array<int, 3> axis_of;           // P: core axis c is +-(sequence axis axis_of[c])
  std::array<int, 3> translation_sign;  // ... with this sign
  std::array<int, 3> angle_slot;        // core angle c is +-(sequence angle angle_slot[c])
  std::array<int, 3> angle_sign;        // ... with this sign
  friend constexpr bool operator==(const SequenceReduction&, const SequenceReduction&) = default;
};

// +1 if (p0, p1, p2) is an even permutation of (0, 1, 2), -1 if odd.
constexpr int parity_of(int p0, int p1) { return (p1 - p0 + 3) % 3 == 1 ? 1 : -1; }

// docs/design.md §12.4.  Intrinsic 'IJK' (a1, a2, a3) is extrinsic 'kji'
// (a3, a2, a1).  Extrinsic Tait-Bryan 'ijk': P e_i = e_x, P e_j = +-e_y,
// P e_k = e_z, the sign that of the permutation (i, j, k), so det P = +1;
// only a2 changes sign, and [-pi/2, pi/2] maps onto itself.  Extrinsic
// proper 'iji', m the third axis: P e_m = +-e_x, P e_j = e_y, P e_i = e_z;
// the sign goes to the translation only, no angle changes sign.
constexpr SequenceReduction reduction_of(Sequence sequence) {
  const std::array<Axis, 3> a = sequence.axes;
  const int first = static_cast<int>(sequence.intrinsic ? a[2] : a[0]);
  const int middle = static_cast<int>(a[1]);
  const int last = static_cast<int>(sequence.intrinsic ? a[0] : a[2]);
  const std::array<int, 3> slot = sequence.intrinsic ? std::array{2, 1, 0} : std::array{0, 1, 2};
  if (sequence.proper()) {
    const int other = 3 - first - middle;
    return {true, {other, middle, first}, {parity_of(other, middle), 1, 1}, slot, {1, 1, 1}};
  }
  const int parity = parity_of(first, middle);
  return {false, {first, middle, last}, {1, parity, 1}, slot, {1, parity, 1}};
}

constexpr Sequence core_of(const SequenceReduction& reduction) { return reduction.proper ? kZyz : kXyz; }

// det P, +1 for every sequence (checked at compile time in sequence.cpp).
constexpr int determinant_of(const SequenceReduction& r) {
  const std::array<int, 3>& c = r.axis_of;
  return parity_of(c[0], c[1]) * r.translation_sign[0] * r.translation_sign[1] * r.translation_sign[2];
}

// -angle, canonical (docs/design.md §12.6): a negated angle in (-pi, pi] lies in
// [-pi, pi), so -pi becomes pi (the same angle), and -0 becomes +0.  Nothing
// else moves, so an angle of any size is negated exactly.
template <class S>
S negated_angle(const S& angle) {
  using T = ScalarTraits<S>;
  const S negated = -angle;
  if (T::value(negated) == -T::value(T::pi())) return negated + (T::pi() + T::pi());
  if (T::value(negated) == 0) return negated + S(0);  // -0 + 0 = +0; a derivative is kept
  return negated;
}

template <class S>
S signed_angle(int sign, const S& angle) {
  return sign < 0 ? negated_angle(angle) : angle;
}

// D t: a pose of the sequence as a pose of its core.
template <class S>
PoseOf<S> to_core(const SequenceReduction& r, const PoseOf<S>& t) {
  PoseOf<S> core;
  for (std::size_t c = 0; c < 3; ++c) {
    const std::size_t axis = static_cast<std::size_t>(r.axis_of[c]);
    const std::size_t slot = static_cast<std::size_t>(r.angle_slot[c]);
    core[c] = r.translation_sign[c] < 0 ? -t[axis] : t[axis];
    core[3 + c] = signed_angle(r.angle_sign[c], t[3 + slot]);
  }
  return core;
}

// D^-1 u: a pose of the core as a pose of the sequence.
template <class S>
PoseOf<S> from_core(const SequenceReduction& r, const PoseOf<S>& core) {
  PoseOf<S> t;
  for (std::size_t c = 0; c < 3; ++c) {
    const std::size_t axis = static_cast<std::size_t>(r.axis_of[c]);
    const std::size_t slot = static_cast<std::size_t>(r.angle_slot[c]);
    t[axis] = r.translation_sign[c] < 0 ? -core[c] : core[c];
    t[3 + slot] = signed_angle(r.angle_sign[c], core[3 + c]);
  }
  return t;
}

inline PoseOf<double> as_array(const Pose& t) { return {t[0], t[1], t[2], t[3], t[4], t[5]}; }
inline Pose as_pose(const PoseOf<double>& t) {
  Pose pose;
  pose << t[0], t[1], t[2], t[3], t[4], t[5];
  return pose;
}
inline Pose to_core(const SequenceReduction& r, const Pose& t) { return as_pose(to_core(r, as_array(t))); }
inline Pose from_core(const SequenceReduction& r, const Pose& core) { return as_pose(from_core(r, as_array(core))); }

// Component c of the core's 6-vector is sign_of(c) * component slot_of(c) of the sequence's.
constexpr int slot_of(const SequenceReduction& r, int c) {
  return c < 3 ? r.axis_of[static_cast<std::size_t>(c)] : 3 + r.angle_slot[static_cast<std::size_t>(c - 3)];
}
constexpr int sign_of(const SequenceReduction& r, int c) {
  return c < 3 ? r.translation_sign[static_cast<std::size_t>(c)] : r.angle_sign[static_cast<std::size_t>(c - 3)];
}

// J_s = D^-1 J_core D (D^-1 = D^T), for J(-), J1(+) and J2(+) alike: entries
// moved, signs flipped, into J (not J_core itself).
inline void jacobian_from_core(const SequenceReduction& r, const Jacobian& J_core, Jacobian& J) {
  std::array<int, 6> slot{}, sign{};
  for (int c = 0; c < 6; ++c)
    slot[static_cast<std::size_t>(c)] = slot_of(r, c), sign[static_cast<std::size_t>(c)] = sign_of(r, c);
  for (int column = 0; column < 6; ++column) {
    const std::size_t k = static_cast<std::size_t>(column);
    for (int row = 0; row < 6; ++row) {
      const double entry = J_core(row, column);
      J(slot[static_cast<std::size_t>(row)], slot[k]) =
          sign[static_cast<std::size_t>(row)] * sign[k] < 0 ? -entry : entry;
    }
  }
}

// The same map as a sink for a core's put(row, column, value): each entry of
// J_core stored once, signed, at its place in J_s, so that a one-pose entry
// writes J once (no J_core to copy from).  Places and signs are tables built
// at compile time: constants where the core's loops are unrolled, and a
// load each, not index arithmetic on the reduction, where they are not.
template <SequenceReduction kReduction>
struct JacobianInSequence {
  // Entry (row, column) of J_core, at 6 row + column: its index in J_s's
  // column-major storage, and whether D flips its sign.
  static constexpr std::array<int, 36> kPlace = [] {
    std::array<int, 36> place{};
    for (int k = 0; k < 36; ++k)
      place[static_cast<std::size_t>(k)] = 6 * slot_of(kReduction, k % 6) + slot_of(kReduction, k / 6);
    return place;
  }();
  static constexpr std::array<bool, 36> kFlipped = [] {
    std::array<bool, 36> flipped{};
    for (int k = 0; k < 36; ++k)
      flipped[static_cast<std::size_t>(k)] = sign_of(kReduction, k / 6) * sign_of(kReduction, k % 6) < 0;
    return flipped;
  }();
  Jacobian* J;
  void operator()(int row, int column, double value) const {
    const auto k = static_cast<std::size_t>(6 * row + column);
    J->data()[kPlace[k]] = kFlipped[k] ? -value : value;
  }
};
// The sink a core takes (analytic_one_pose.hpp, proper_one_pose.hpp): J -> its put.
template <SequenceReduction kReduction>
inline constexpr auto in_sequence = [](Jacobian* J) { return JacobianInSequence<kReduction>{J}; };

inline Jacobian jacobian_from_core(const SequenceReduction& r, const Jacobian& J_core) {
  Jacobian J;
  jacobian_from_core(r, J_core, J);
  return J;
}

}  // namespace ominus::detail
