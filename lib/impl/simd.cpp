// `simd`: analytic's formulas on vectors of poses (simd_kernel.hpp), at the
// widest level the CPU supports (simd_dispatch.cpp).  The batch entry moves
// each vector of poses into rows, runs the kernel, and moves the results back
// (simd_kernel.hpp); the scalar entry is a batch of one, so that every
// property, which calls the scalar entry, checks the vector code.
#include <span>

#include "ominus/implementation.hpp"
#include "ominus/simd.hpp"

namespace ominus::impl {
namespace {

namespace lanes = ::ominus::simd;

void simd_inverse_batch(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) {
  lanes::inverse_poses(poses.data(), out.data(), J_inv_t.empty() ? nullptr : J_inv_t.data(), poses.size());
}

// One pose: the kernel's first lane, the others padding.
PoseResult simd_inverse(const Pose& t, Jacobian* J_inv_t) {
  PoseResult result;
  lanes::inverse_poses(&t, &result, J_inv_t, 1);
  return result;
}

}  // namespace

extern const Implementation simd;
const Implementation simd{
    "simd",
    "analytic's closed form on SIMD lanes (AVX-512, AVX2 or one lane, chosen at run time; SLEEF 1-ulp functions)",
    simd_inverse,
    // analytic's formulas with sin, cos and atan2 within 1 ulp (SLEEF u10)
    // instead of glibc's: the same few ulps at any c'.
    {.rotation_ulps = 16, .rotation_lock_power = 0, .jacobian_ulps = 32, .jacobian_lock_power = 0, .min_cos_pitch = 0},
    simd_inverse_batch};

}  // namespace ominus::impl
