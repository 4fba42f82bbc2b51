// The families of approach to gimbal lock that `ominus sweep` walks, each in
// several directions and at both poles.  A direction maps an angle offset
// delta to a pose at distance ~ 1 - cos(delta) from its lock (exactly, up to
// the rounding of the angles to doubles: the sweep takes the distance from
// the oracle).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"

namespace ominus::verify {

struct ApproachInfo {
  std::string_view name;
  std::string_view description;
};

// One direction of approach: the pose at angle offset delta from the lock,
// or for (+) the pair whose t1 (+) t2 is there.
struct Direction {
  std::string label;  // no commas: it is a CSV field
  std::function<Pose(double delta)> pose_at;
  std::function<std::pair<Pose, Pose>(double delta)> pair_at = nullptr;
};

struct Approach {
  ApproachInfo info;
  bool input_lock;  // the lock is the input's own (its pitch), not the output's
  std::vector<Direction> directions;
  bool compose = false;  // the directions give pairs, and t1 (+) t2 approaches its lock
};

// output_lock, pitch_family, roll_yaw_family, input_lock (of (-)t), then
// compose_output_lock, compose_pitch_sum (of (+)), in that order.
const std::vector<Approach>& lock_approaches();

// The approach of that name, or null.
const Approach* find_approach(std::string_view name);

// The same in a sequence (docs/design.md §12): its core's families ('xyz'
// above, or 'zyz': proper_approaches.hpp), each pose mapped exactly by D^-1.
const std::vector<Approach>& lock_approaches(Sequence sequence);
const Approach* find_approach(std::string_view name, Sequence sequence);

// Every pose of the sweep has the same ordinary translation, all components non-zero.
Pose sweep_pose(double a1, double a2, double a3);
// An angle as a direction's label shows it.
std::string angle_label(double a);

// The angle delta off pi/2 at which 1 - |sin(pi/2 - delta)| = 1 - cos(delta) is d.
double angle_for_distance(double d);

}  // namespace ominus::verify
