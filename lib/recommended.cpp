// The entry points of ominus/ominus.hpp: the implementations the reports
// recommend, behind names that do not change when the recommendation does.
#include <stdexcept>
#include <string>

#include "ominus/compose.hpp"
#include "ominus/ominus.hpp"
#include "ominus/proper_compose.hpp"
#include "ominus/proper_inverse.hpp"
#include "ominus/sequence_reduction.hpp"

namespace ominus {
namespace impl {
extern const Implementation analytic;
extern const Implementation simd;
}  // namespace impl

namespace {
detail::SequenceReduction reduction_checked(Sequence sequence, const char* function) {
  if (!sequence.valid()) throw std::invalid_argument(std::string(function) + ": not an Euler-angle sequence");
  return detail::reduction_of(sequence);
}
}  // namespace

PoseResult inverse(const Pose& t, Jacobian* J_inv_t) { return impl::analytic.inverse(t, J_inv_t); }

// Through the exact reduction to the sequence's core (docs/design.md §12.5):
// analytic's 'xyz' for Tait-Bryan angles, the 'zyz' core for proper Euler ones.
PoseResult inverse(const Pose& t, Sequence sequence, Jacobian* J_inv_t) {
  if (sequence == kXyz) return inverse(t, J_inv_t);
  const detail::SequenceReduction reduction = reduction_checked(sequence, "ominus::inverse");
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

PoseResult compose(const Pose& t1, const Pose& t2, Sequence sequence, Jacobian* J_compose_t1, Jacobian* J_compose_t2) {
  if (sequence == kXyz) return compose(t1, t2, J_compose_t1, J_compose_t2);
  const detail::SequenceReduction reduction = reduction_checked(sequence, "ominus::compose");
  Jacobian J1_core, J2_core;
  Jacobian* const J1 = J_compose_t1 != nullptr ? &J1_core : nullptr;
  Jacobian* const J2 = J_compose_t2 != nullptr ? &J2_core : nullptr;
  const Pose core1 = detail::to_core(reduction, t1), core2 = detail::to_core(reduction, t2);
  PoseResult r = reduction.proper ? detail::proper_core_compose(core1, core2, J1, J2) : compose(core1, core2, J1, J2);
  r.pose = detail::from_core(reduction, r.pose);
  if (J1 != nullptr) *J_compose_t1 = detail::jacobian_from_core(reduction, J1_core);
  if (J2 != nullptr) *J_compose_t2 = detail::jacobian_from_core(reduction, J2_core);
  return r;
}

void inverse_many(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) {
  impl::simd.inverse_many(poses, out, J_inv_t);
}

void compose_many(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                  std::span<Jacobian> J_compose_t1, std::span<Jacobian> J_compose_t2) {
  impl::simd.compose_many(t1, t2, out, J_compose_t1, J_compose_t2);
}

}  // namespace ominus
