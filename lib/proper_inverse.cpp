// (-)t of the proper-Euler core 'zyz' (docs/design.md §12.8) for one pose: the
// formulas of proper_inverse_core.hpp with the transcendentals of the active
// SIMD level, so that one pose gives what its lane of simd's batch gives.
#include "ominus/proper_inverse.hpp"

#include "ominus/nonfinite.hpp"
#include "ominus/proper_one_pose.hpp"
#include "ominus/vector_math.hpp"

namespace ominus::detail {
namespace {

template <class Math>
PoseResult proper_core_inverse_with(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  return proper_core_inverse_of<Math>(
      t, J_inv_t, [](Jacobian* J) { return [J](int row, int column, double v) { (*J)(row, column) = v; }; });
}

// The FourLanes path compiled for AVX2 + FMA as one function (no contraction
// into fma: lib/CMakeLists.txt's one-pose flags, as the kernels'), called
// only where vector_math::available().
[[gnu::target("avx2,fma"), gnu::flatten, gnu::optimize("no-tree-slp-vectorize")]] PoseResult
proper_core_inverse_in_four_lanes(const Pose& t, Jacobian* J_inv_t) {
  return proper_core_inverse_with<FourLanes>(t, J_inv_t);
}

}  // namespace

PoseResult proper_core_inverse(const Pose& t, Jacobian* J_inv_t) {
  return vector_math::available() ? proper_core_inverse_in_four_lanes(t, J_inv_t)
                                  : proper_core_inverse_with<OneAtATime>(t, J_inv_t);
}

}  // namespace ominus::detail
