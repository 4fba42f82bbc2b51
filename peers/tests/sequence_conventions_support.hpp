// A peer's declared sequence, checked numerically: its (-)t, read in the
// sequence it declares, against the oracle's in that sequence.  The check
// must also tell a wrong declaration: the tests run it on a sibling sequence
// (the same axes about fixed instead of moving axes, or reversed) and expect
// it to disagree.
#pragma once

#include <algorithm>
#include <string>

#include "conventions_test_support.hpp"
#include "ominus/oracle.hpp"
#include "ominus/rotation.hpp"
#include "ominus/sequence_rotation.hpp"

namespace ominus::peer {

inline Rotation rotation_in(const Pose& t, Sequence sequence) {
  return detail::to_eigen(detail::rotation_of(sequence, t[kRoll], t[kPitch], t[kYaw]));
}

// max of |R_peer - R_exact|_F and |p_peer - p_exact| / (1 + |p|), both read in `declared`.
inline double disagreement_in(const Implementation& peer, Sequence declared, const Pose& t) {
  const Pose returned = peer.inverse(t, nullptr).pose;
  const Pose exact = oracle::inverse(t, declared).pose;
  const double rotation = (rotation_in(returned, declared) - rotation_in(exact, declared)).norm();
  const double translation = (returned.head<3>() - exact.head<3>()).norm() / (1 + t.head<3>().norm());
  return std::max(rotation, translation);
}

// The generic test poses, whose a1, a2, a3 differ, so that a swapped order or the wrong axes show.
inline void expect_declared_sequence_holds(const Implementation& peer, Sequence wrong) {
  double worst_wrong = 0;
  for (const Pose& t : generic_test_poses()) {
    EXPECT_LE(disagreement_in(peer, peer.sequence, t), 64 * kU) << peer.name << " at " << t.transpose();
    worst_wrong = std::max(worst_wrong, disagreement_in(peer, wrong, t));
  }
  EXPECT_GT(worst_wrong, 1e-3) << peer.name << ": declared as '" << name_of(wrong) << "' it would pass too";
}

// The sibling declarations a mistake would give: the other of intrinsic and extrinsic with the same axes and
// angle order, and the reversed axes (intrinsic 'ZYX' is extrinsic 'xyz' with the angles reversed).
inline Sequence flipped(Sequence s) { return {s.axes, !s.intrinsic}; }
inline Sequence reversed(Sequence s) { return {{s.axes[2], s.axes[1], s.axes[0]}, s.intrinsic}; }

}  // namespace ominus::peer
