// The entry points of ominus/ominus.hpp: the implementations the reports
// recommend, behind names that do not change when the recommendation does.
#include <stdexcept>

#include "ominus/compose.hpp"
#include "ominus/ominus.hpp"
#include "ominus/proper_inverse.hpp"
#include "ominus/sequence_reduction.hpp"

namespace ominus {
namespace impl {
extern const Implementation analytic;
extern const Implementation simd;
}  // namespace impl

PoseResult inverse(const Pose& t, Jacobian* J_inv_t) { return impl::analytic.inverse(t, J_inv_t); }

// Through the exact reduction to the sequence's core (docs/design.md §12.5):
// analytic's 'xyz' for Tait-Bryan angles, the 'zyz' core for proper Euler ones.
PoseResult inverse(const Pose& t, Sequence sequence, Jacobian* J_inv_t) {
  if (sequence == kXyz) return inverse(t, J_inv_t);
  if (!sequence.valid()) throw std::invalid_argument("ominus::inverse: not an Euler-angle sequence");
  const detail::SequenceReduction reduction = detail::reduction_of(sequence);
  Jacobian J_core;
  Jacobian* const J = J_inv_t != nullptr ? &J_core : nullptr;
  const Pose core = detail::to_core(reduction, t);
  PoseResult r = reduction.proper ? detail::proper_core_inverse(core, J) : inverse(core, J);
  r.pose = detail::from_core(reduction, r.pose);
  if (J_inv_t != nullptr) *J_inv_t = detail::jacobian_from_core(reduction, J_core);
  return r;
}

PoseResult compose(const Pose& t1, const Pose& t2, Jacobian* J_compose_t1, Jacobian* J_compose_t2) {
  return impl::analytic.compose(t1, t2, J_compose_t1, J_compose_t2);
}

void inverse_many(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) {
  impl::simd.inverse_many(poses, out, J_inv_t);
}

void compose_many(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                  std::span<Jacobian> J_compose_t1, std::span<Jacobian> J_compose_t2) {
  impl::simd.compose_many(t1, t2, out, J_compose_t1, J_compose_t2);
}

}  // namespace ominus
