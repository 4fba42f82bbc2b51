// What the properties need to know of a pose's sequence (docs/design.md §12):
// its rotation, its canonical ranges, and its distance to lock, c', which
// generalises cos(theta) (|cos a2| for Tait-Bryan, |sin a2| for proper Euler).
#pragma once

#include <cmath>
#include <numbers>

#include "canonical.hpp"
#include "ominus/pose.hpp"
#include "ominus/rotation.hpp"
#include "ominus/sequence.hpp"
#include "ominus/sequence_reduction.hpp"
#include "ominus/sequence_rotation.hpp"

namespace ominus::props {

inline Rotation rotation_in(const Pose& t, Sequence sequence) {
  return detail::to_eigen(detail::rotation_of(sequence, t[kRoll], t[kPitch], t[kYaw]));
}

// c' of the pose's own angles: what (+) with the identity returns for it.
inline double own_lock_cos(const Pose& t, Sequence sequence) {
  return std::abs(sequence.proper() ? std::sin(t[kPitch]) : std::cos(t[kPitch]));
}

// Whether making the angles canonical negates a2 (cos a2 < 0 for Tait-Bryan,
// sin a2 < 0 for proper Euler): d canonical(t) / dt is then diag(1, 1, 1, 1, -1, 1).
inline bool canonical_negates_a2(const Pose& t, Sequence sequence) {
  return sequence.proper() ? std::sin(t[kPitch]) < 0 : std::cos(t[kPitch]) < 0;
}

// The rotation of t in its core's axes (P R P^T, docs/design.md §12.4), where
// c' is read off two entries: lock_cos_of for a pose of rotation R, and
// inverse_lock_cos_of for (-) of it.
inline Rotation core_rotation(const Pose& t, Sequence sequence) {
  const detail::SequenceReduction r = detail::reduction_of(sequence);
  const Pose core = detail::to_core(r, t);
  return rotation_in(core, detail::core_of(r));
}
// 'xyz': |(R e_x)_xy| = cos(theta); 'zyz': |(R e_z)_xy| = sin(a2).
inline double lock_cos_of(const Rotation& core, Sequence sequence) {
  return sequence.proper() ? core.col(2).head<2>().norm() : core.col(0).head<2>().norm();
}
inline double inverse_lock_cos_of(const Rotation& core, Sequence sequence) {
  return sequence.proper() ? core.row(2).head<2>().norm() : core.row(0).head<2>().norm();
}

}  // namespace ominus::props
