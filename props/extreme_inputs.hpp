// The contract at the edges of the doubles: NaN, +-inf, subnormals, +-0,
// angles of 1e300 rad and translations of 1e300 (docs/design.md §2.1).
#pragma once

#include <rapidcheck.h>

#include <utility>

#include "ominus/pose.hpp"
#include "subject.hpp"

namespace ominus::props {

// The largest translation component for which (-)t and t1 (+) t2 are
// representable: -R^T p has components up to sqrt(3) |p|_inf and the
// translation rows of J(-) up to 3 |p|_inf; R1 p2 + p1 up to
// (sqrt(3) + 1) |p|_inf and those of J1(+) up to sqrt(3) |p2|_inf.  Beyond it
// outputs may overflow to +-inf (IEEE arithmetic, not flagged by the status).
inline constexpr double kMaxTranslation = 1e307;

// Each component drawn from {ordinary, +-0, subnormal, +-1e300 scale,
// +-kMaxTranslation scale, NaN, +-inf}, independently: about a third of the
// poses are finite.
rc::Gen<Pose> extreme_pose();

// Pairs for (+): a third two poses of extreme_pose(), a third two finite ones
// (two independent poses are finite together only one time in six), a third
// two with finite angles and translations of 1e300 up to the largest double,
// where R1 p2 + p1 and J1's translation rows overflow.
rc::Gen<std::pair<Pose, Pose>> extreme_pair();

// For every pose of extreme_pose(): non-finite input gives invalid_input with
// every output NaN; finite input gives ok or singular, a finite canonical
// pose, cos_pitch in [0, 1], and a finite J when the status is ok.
void extreme_inputs_follow_the_contract(const Subject& s);

// The same for t1 (+) t2 on extreme_pair(), with J1 and J2; and J2's
// translation rows, R1 and 0, finite when ok whatever the translations.
void extreme_inputs_follow_the_compose_contract(const Subject& s);

}  // namespace ominus::props
