// The families of approach to the lock of the proper-Euler core, extrinsic
// 'zyz' (R = Rz(a3) Ry(a2) Rz(a1)): a2 -> 0 and a2 -> pi, for (-)t and for
// t1 (+) t2 (docs/design.md §12.8, §13).  (-)t keeps a2, so the input's own
// lock is the output's: there is no separate input_lock family.
#pragma once

#include <vector>

#include "sweep/approaches.hpp"

namespace ominus::verify {

// output_lock, compose_output_lock, compose_a2_sum, in that order, in 'zyz' poses.
std::vector<Approach> proper_lock_approaches();

}  // namespace ominus::verify
