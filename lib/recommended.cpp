// The entry points of ominus/ominus.hpp: the implementations the reports
// recommend, behind names that do not change when the recommendation does.
#include "ominus/ominus.hpp"

namespace ominus {
namespace impl {
extern const Implementation analytic;
extern const Implementation simd;
}  // namespace impl

PoseResult inverse(const Pose& t, Jacobian* J_inv_t) { return impl::analytic.inverse(t, J_inv_t); }

void inverse_many(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) {
  impl::simd.inverse_many(poses, out, J_inv_t);
}

}  // namespace ominus
