// The shapes of poses in the proper-Euler core, extrinsic 'zyz'
// (R = Rz(a3) Ry(a2) Rz(a1), docs/design.md §12.8 and §13), for the
// generators of every proper-Euler sequence (generators.hpp).  Its lock has
// two values of a2, 0 and pi; (-)t keeps |sin a2|, so the output is next to
// lock exactly where the input is.
#pragma once

#include "generators.hpp"

namespace ominus::props::proper {

// a2 with |sin a2| >= sin(0.27) (either sign, outside the canonical range
// half the time), a1 and a3 in [-pi, pi].
rc::Gen<Pose> generic_pose();
// a2 = 0 +- delta or fl(pi) +- delta, delta log-uniform in [1e-17, 0.3] (and
// the negative twins, which canonicalise to the same lock), a1 and a3 at random.
rc::Gen<Pose> near_lock_pose();
// a2 = 0, fl(pi) or -fl(pi), pushed off by offset(): the lock itself (a2 = 0
// exactly, or as close as a double comes to pi) and next to it.
rc::Gen<Pose> lock_family_pose();
// a2 = 0 or +-fl(pi) exactly, or within 1e-12.
rc::Gen<Pose> input_lock_pose();

PoseShapes pose_shapes();
PairShapes pair_shapes();

}  // namespace ominus::props::proper
