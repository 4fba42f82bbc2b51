// The angles a peer returns, against the canonical ranges of its sequence
// (a1, a3 in (-pi, pi]; a2 in [-pi/2, pi/2] for Tait-Bryan, [0, pi] for
// proper Euler, docs/design.md §12): where a library documents
// ranges of its own, its rotation can be right while a user who takes the
// angles for canonical ones is off by up to 2 pi in an angle.
#pragma once

#include <array>
#include <span>

#include "ominus/implementation.hpp"

namespace ominus::peer {

struct AngleRanges {
  int cases = 0;
  std::array<double, 3> min{}, max{};  // a1, a2, a3 (roll, pitch, yaw in 'xyz') as returned
  int non_canonical = 0;               // poses with an angle outside the canonical ranges
  int minus_pi = 0;                    // of them, those whose only fault is a roll or yaw of exactly -pi
  // Over the cases where the exact output's canonical angles are unique (c'
  // not next to 0): the largest |returned - canonical| of any one angle, what
  // a user who reads the angles as canonical is off by, and where.
  double max_angle_difference = 0;
  Pose worst_input = Pose::Zero();
};

// Over the inputs, with the oracle's canonical output poses, both in the implementation's sequence.
AngleRanges angle_ranges(const Implementation& implementation, std::span<const Pose> inputs,
                         std::span<const Pose> canonical_outputs);

}  // namespace ominus::peer
