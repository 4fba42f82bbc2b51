// (-)t of the proper-Euler core, extrinsic 'zyz' (docs/design.md §12.8), with
// J(-): every proper-Euler sequence's (-) through the reduction D.
#pragma once

#include "ominus/pose.hpp"

namespace ominus::detail {

// R^T of Rz(a3) Ry(a2) Rz(a1) is Rz(pi - a1) Ry(a2) Rz(-a3 - pi): the output
// angles need no matrix entry, and J's angle block is constant.  c' = |sin a2|;
// singular exactly at a2 = 0, the one double whose sine is 0.
PoseResult proper_core_inverse(const Pose& t, Jacobian* J_inv_t);

}  // namespace ominus::detail
