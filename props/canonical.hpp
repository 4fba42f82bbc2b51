// The canonical output angles of each sequence (docs/design.md §1.5, §12.3),
// as one predicate the contract properties share.
#pragma once

#include <numbers>

#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"

namespace ominus::props {

// a1, a3 in (-pi, pi]; a2 in [-pi/2, pi/2] (Tait-Bryan: theta for 'xyz') or
// [0, pi] (proper Euler); false for NaN.
inline bool has_canonical_angles(const Pose& t, Sequence sequence = kXyz) {
  constexpr double pi = std::numbers::pi;
  const double low = sequence.proper() ? 0 : -pi / 2, high = sequence.proper() ? pi : pi / 2;
  return t[kRoll] > -pi && t[kRoll] <= pi && t[kYaw] > -pi && t[kYaw] <= pi && t[kPitch] >= low && t[kPitch] <= high;
}

}  // namespace ominus::props
