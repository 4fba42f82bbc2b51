// Compounding t1 (+) t2 = (R1 p2 + p1, angles of R1 R2) with its Jacobians
// J1 = d/dt1 and J2 = d/dt2: the recommended implementation's (+), accurate to
// a few ulps at any distance to the output's gimbal lock.
#pragma once

#include <span>

#include "ominus/export.hpp"
#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"

namespace ominus {

// status is singular when the result is at gimbal lock, where the angle rows
// of J1 and J2 do not exist (they are then NaN).
OMINUS_API PoseResult compose(const Pose& t1, const Pose& t2, Jacobian* J_compose_t1 = nullptr,
                              Jacobian* J_compose_t2 = nullptr);

// The same for poses in any Euler-angle sequence (ominus/sequence.hpp): t1, t2
// and the result in that sequence, r.cos_pitch the result's distance to lock
// (|cos a2| for Tait-Bryan angles, |sin a2| for proper Euler ones), with the
// same accuracy and contract (docs/design.md §12).  For kXyz it is the call
// above.  Throws std::invalid_argument for a Sequence that is not valid().
OMINUS_API PoseResult compose(const Pose& t1, const Pose& t2, Sequence sequence, Jacobian* J_compose_t1 = nullptr,
                              Jacobian* J_compose_t2 = nullptr);

// The recommended batch (+) (the `simd` implementation: AVX-512, AVX2 or one
// lane, chosen at run time; bit-identical to `compose` pair by pair):
// out[i] = t1[i] (+) t2[i]; J_compose_t1 and J_compose_t2 each empty (not
// wanted) or as long as t1.
OMINUS_API void compose_many(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                             std::span<Jacobian> J_compose_t1 = {}, std::span<Jacobian> J_compose_t2 = {});

}  // namespace ominus
