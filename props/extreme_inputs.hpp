// The contract at the edges of the doubles: NaN, +-inf, subnormals, +-0,
// angles of 1e300 rad and translations of 1e300 (design notes §2; README,
// "Conventions").
#pragma once

#include <rapidcheck.h>

#include "ominus/pose.hpp"
#include "subject.hpp"

namespace ominus::props {

// The largest translation component for which (-)t is representable: the
// output translation -R^T p has components up to sqrt(3) |p|_inf, and the
// translation rows of J up to 3 |p|_inf.  Beyond it outputs may overflow to
// +-inf (IEEE arithmetic, not flagged by the status).
inline constexpr double kMaxTranslation = 1e307;

// Each component drawn from {ordinary, +-0, subnormal, +-1e300 scale,
// +-kMaxTranslation scale, NaN, +-inf}, independently: about a third of the
// poses are finite.
rc::Gen<Pose> extreme_pose();

// For every pose of extreme_pose(): non-finite input gives invalid_input with
// every output NaN; finite input gives ok or singular, a finite canonical
// pose, cos_pitch in [0, 1], and a finite J when the status is ok.
void extreme_inputs_follow_the_contract(const Subject& s);

}  // namespace ominus::props
