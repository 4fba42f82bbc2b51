#include "angle_ranges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "canonical.hpp"
#include "sequence_terms.hpp"

namespace ominus::peer {
namespace {

// Farther from lock than this, the canonical angles of the exact output are
// unique and far from any branch cut's ambiguity in the other angles (c' in
// the peer's sequence: |cos a2| for Tait-Bryan, |sin a2| for proper Euler).
constexpr double kUniqueAnglesCosPitch = 1e-3;

// Next to +-pi a rounding error moves a canonical angle across the cut, by 2 pi.
bool next_to_the_cut(double angle) { return std::abs(angle) > std::numbers::pi - 1e-9; }

}  // namespace

AngleRanges angle_ranges(const Implementation& implementation, std::span<const Pose> inputs,
                         std::span<const Pose> canonical_outputs) {
  AngleRanges ranges;
  const Sequence sequence = implementation.sequence;
  ranges.min.fill(std::numeric_limits<double>::infinity());
  ranges.max.fill(-std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const PoseResult r = implementation.inverse(inputs[i], nullptr);
    if (!r.pose.allFinite()) continue;
    ++ranges.cases;
    if (!props::has_canonical_angles(r.pose, sequence)) {
      ++ranges.non_canonical;
      // atan2(-0.0, x < 0) is -pi, the end of (-pi, pi] that is left out: the same rotation as +pi.
      Pose at_plus_pi = r.pose;
      for (const int a : {kRoll, kYaw})
        if (at_plus_pi[a] == -std::numbers::pi) at_plus_pi[a] = std::numbers::pi;
      if (props::has_canonical_angles(at_plus_pi, sequence)) ++ranges.minus_pi;
    }
    for (int a = 0; a < 3; ++a) {
      ranges.min[a] = std::min(ranges.min[a], r.pose[kRoll + a]);
      ranges.max[a] = std::max(ranges.max[a], r.pose[kRoll + a]);
    }
    const Pose& exact = canonical_outputs[i];
    if (props::own_lock_cos(exact, sequence) < kUniqueAnglesCosPitch || next_to_the_cut(exact[kRoll]) ||
        next_to_the_cut(exact[kYaw]))
      continue;
    const double difference = (r.pose.tail<3>() - exact.tail<3>()).cwiseAbs().maxCoeff();
    if (difference > ranges.max_angle_difference) {
      ranges.max_angle_difference = difference;
      ranges.worst_input = inputs[i];
    }
  }
  return ranges;
}

}  // namespace ominus::peer
