// The entry points of ominus/ominus.hpp: the implementations the reports
// recommend, behind names that do not change when the recommendation does.
#include "ominus/compose.hpp"
#include "ominus/ominus.hpp"

namespace ominus {
namespace impl {
extern const Implementation analytic;
extern const Implementation simd;
}  // namespace impl

PoseResult inverse(const Pose& t, Jacobian* J_inv_t) { return impl::analytic.inverse(t, J_inv_t); }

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
