// Generators of poses for the properties.  Reals are made from integers so that
// RapidCheck shrinks them toward the simplest value: translations and free
// angles toward 0, distances to gimbal lock toward the lock itself.
#pragma once

#include <rapidcheck.h>

#include <string>
#include <utility>

#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"
#include "show.hpp"

namespace ominus::props {

// Uniform in [-half_width, half_width], shrinking toward 0.
rc::Gen<double> symmetric_real(double half_width);

// 10^-e with e uniform in [lo, hi], shrinking toward 10^-hi (the smallest).
rc::Gen<double> log_uniform_small(double lo, double hi);

// The parts the pose shapes are made of: +1 or -1 (shrinking toward +1); a
// small offset, 0 or +-10^-e with e in [1, 17]; three symmetric_real
// components; a pose from its parts.
rc::Gen<double> sign();
rc::Gen<double> offset();
rc::Gen<Eigen::Vector3d> translation(double half_width);
Pose make_pose(const Eigen::Vector3d& p, double a1, double a2, double a3);

// The largest |pitch| of a generic pose, input and output.
inline constexpr double kGenericMaxPitch = 1.3;

// A pose whose input pitch and output pitch are both at most 1.3 rad in
// magnitude (cos >= 0.27): generic, far from gimbal lock on either side.
// Translation components in [-10, 10], roll and yaw in [-pi, pi].
rc::Gen<Pose> generic_pose();

// A pose whose output (-)t is next to gimbal lock: output pitch
// +-(pi/2 - delta), delta log-uniform in [1e-17, 0.3] (1 - |a_x| from 5e-2 down
// to what doubles can express), both poles, output roll and yaw at random
// (every direction of approach); the input angles are those of R'^T.
rc::Gen<Pose> output_near_lock_pose();

// Inputs on the two families whose output is at lock (inverse_rotation.hpp),
// as closely as doubles allow, pushed off by a log-uniform amount (or none):
// theta = +-pi/2 with phi -+ psi in {0, pi}, and psi = +-pi/2 with phi = +-pi/2.
rc::Gen<Pose> output_lock_family_pose();

// The input at its own lock: theta = +-pi/2 as a double, or within 1e-12 of it.
rc::Gen<Pose> input_lock_pose();

// Angles of 1e-10 rad and below: next to the identity rotation.
rc::Gen<Pose> tiny_angle_pose();

// The weighted mix every property draws from, with translations of every
// scale (1e-300 to 1e12, and 0) and angles wrapped by multiples of 2 pi.
rc::Gen<Pose> any_pose();

// A pair (t1, t2) for (+), concentrated on the lock of t1 (+) t2: output
// pitch +-(pi/2 - delta), delta log-uniform in [1e-17, 0.3] (1 - |a_x| from
// 5e-2 down to what one rounded angle expresses), both poles, from every
// direction (the output's roll and yaw and t1 at random, t2 the angles of
// R1^T R3); pitches summing to +-pi/2 with c3 log-uniform down to 1e-18,
// approached along pitch, roll and yaw; inputs at their
// own lock (the other also at lock, generic or tiny); near-inverse pairs
// t (+) ((-)t + small); generic and tiny pairs; translations of every scale
// (0, 1e-300 to 1e150) and angles wrapped by multiples of 2 pi (up to 6e12 rad).
rc::Gen<std::pair<Pose, Pose>> compose_pair();

// The shapes a core's poses are drawn from, and the mix of them (the weights
// and rescaling of any_pose(), for the proper-Euler core's shapes too).
struct PoseShapes {
  rc::Gen<Pose> output_lock_family, output_near_lock, generic, input_lock, tiny_angle;
};
rc::Gen<Pose> mixed_poses(const PoseShapes& shapes);

using PosePair = std::pair<Pose, Pose>;
struct PairShapes {
  rc::Gen<PosePair> output_near_lock, sum_at_lock, input_lock, generic, tiny_angle, near_inverse;
};
// The weights and rescaling of compose_pair() (near-inverse pairs keep their translations).
rc::Gen<PosePair> mixed_pairs(const PairShapes& shapes);
// One pose at its own lock, the other at lock, generic or tiny, either way round.
rc::Gen<PosePair> input_lock_pair(const rc::Gen<Pose>& at_lock, const rc::Gen<Pose>& generic);
rc::Gen<PosePair> pair_of(const rc::Gen<Pose>& gen);

// The same in any sequence (docs/design.md §12): the shapes of its core
// ('xyz' above, or 'zyz': proper_generators.hpp), through the exact
// reduction D, so that each family of the core's lock is one of the
// sequence's.  For kXyz, the generators above.
rc::Gen<Pose> any_pose(Sequence sequence);
rc::Gen<PosePair> compose_pair(Sequence sequence);
rc::Gen<Pose> generic_pose(Sequence sequence);
rc::Gen<Pose> input_lock_pose(Sequence sequence);

// 1 - |a_x| of the output, its distance to gimbal lock, from c' = cos(theta'):
// 1 - |sin| = c'^2 / (1 + |sin|), without cancellation.
double lock_distance(double cos_pitch);

// "1-|a_x| in [1e-5, 1e-4)", for RC_CLASSIFY / RC_TAG: one tag per decade.
std::string lock_decade_tag(double cos_pitch);

}  // namespace ominus::props
