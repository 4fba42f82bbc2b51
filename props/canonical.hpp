// The canonical output angles of the conventions (docs/design.md §1.5), as one
// predicate the contract properties share.
#pragma once

#include <numbers>

#include "ominus/pose.hpp"

namespace ominus::props {

// psi, phi in (-pi, pi], theta in [-pi/2, pi/2] (false for NaN).
inline bool has_canonical_angles(const Pose& t) {
  constexpr double pi = std::numbers::pi;
  return t[kRoll] > -pi && t[kRoll] <= pi && t[kYaw] > -pi && t[kYaw] <= pi && t[kPitch] >= -pi / 2 &&
         t[kPitch] <= pi / 2;
}

}  // namespace ominus::props
