// How close to gimbal lock a peer's rotation stays right: a sweep over the
// output's distance to lock 1 - |a_x| on a log grid, from 1e-1 down to what
// doubles express (~1e-32), in a few directions of approach and at both
// poles, each point's rotation against the oracle; for (-)t in the peer's own
// sequence (Tait-Bryan: 1 - |sin a2|, a2 -> +-pi/2; proper Euler:
// 1 - |cos a2|, a2 -> 0 and a2 -> pi), and for (+) with the lock of t1 (+) t2.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "ominus/implementation.hpp"

namespace ominus::peer {

// The tolerance of "safe": the rotation within 1e-12 rad of the exact one.
inline constexpr double kSafeRotationError = 1e-12;

struct NearLockSweepPoint {
  int decade;  // of the grid: the output was made at 1 - |a_x| = 10^-decade (1 - |cos a2| for proper Euler)
  Pose input;  // t, or t1 of (+)
  std::optional<Pose> second_input;  // t2 of (+)
  double distance;                   // 1 - |a_x| of the exact output (the oracle's c')
  double rotation_error;             // geodesic angle to the oracle's rotation [rad]; NaN if the pose is not finite
};

struct NearLockSweep {
  std::vector<NearLockSweepPoint> points;  // by decade, then pole and direction
  // The smallest grid distance down to which every point, from 1e-1 on, is
  // within kSafeRotationError (none when not even 1e-1 is), and the worst
  // error at any point closer to lock than that (NaN if one is not finite; 0
  // when there is none).
  std::optional<double> safe_down_to;
  double worst_below = 0;
  std::optional<std::size_t> first_unsafe;  // the farthest point outside the tolerance
  std::size_t worst = 0;                    // the point of the largest error (a NaN one first)
};

NearLockSweep sweep_lock(const Implementation& implementation);

// The same for its (+) (implementation.compose, not null): each direction of
// approach from its own generic t1, t2 the angles of R1^T R3 for the output R3.
// In 'xyz' only: no peer in another sequence has a (+) of its own.
NearLockSweep sweep_compose_lock(const Implementation& implementation);

}  // namespace ominus::peer
