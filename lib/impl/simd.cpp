// `simd`: analytic's formulas on vectors of poses (simd_kernel.hpp), at the
// widest level the CPU supports (simd_dispatch.cpp).  The batch entry moves
// the poses into structure-of-arrays blocks, runs the kernel, and moves the
// results back; the scalar entry runs the same kernel on rows of one pose, so
// that every property, which calls the scalar entry, checks the vector code.
#include <algorithm>
#include <span>

#include "ominus/implementation.hpp"
#include "ominus/simd.hpp"

namespace ominus::impl {
namespace {

namespace lanes = ::ominus::simd;

constexpr std::size_t kBlock = 64;

// One block of poses as rows, kStride apart: 64 + 8 doubles, so that the 49
// rows of one pose do not fall into the same cache sets; each row starts on a
// cache line (Rows::kAlignment).
struct alignas(lanes::Rows::kAlignment) Block {
  static constexpr std::size_t kStride = kBlock + 8;
  double t[6][kStride];
  double pose[6][kStride];
  double cos_pitch[kBlock];
  Status status[kBlock];
  double J[36][kStride];

  lanes::InverseRows rows(bool with_jacobian) {
    lanes::InverseRows r{};
    for (std::size_t k = 0; k < 6; ++k) {
      r.t[k] = t[k];
      r.pose[k] = pose[k];
    }
    r.cos_pitch = cos_pitch;
    r.status = status;
    if (with_jacobian)
      for (std::size_t k = 0; k < 36; ++k) r.J[k] = J[k];
    return r;
  }
};

void simd_inverse_batch(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) {
  const bool with_jacobian = !J_inv_t.empty();
  Block block;
  for (std::size_t start = 0; start < poses.size(); start += kBlock) {
    const std::size_t n = std::min(kBlock, poses.size() - start);
    for (std::size_t i = 0; i < n; ++i)
      for (Eigen::Index k = 0; k < 6; ++k) block.t[k][i] = poses[start + i][k];
    lanes::inverse_rows(block.rows(with_jacobian), n);
    for (std::size_t i = 0; i < n; ++i) {
      PoseResult& result = out[start + i];
      for (Eigen::Index k = 0; k < 6; ++k) result.pose[k] = block.pose[k][i];
      result.cos_pitch = block.cos_pitch[i];
      result.status = block.status[i];
      if (!with_jacobian) continue;
      Jacobian& J = J_inv_t[start + i];
      for (Eigen::Index r = 0; r < 6; ++r)
        for (Eigen::Index c = 0; c < 6; ++c) J(r, c) = block.J[6 * r + c][i];
    }
  }
}

// One pose in rows of length one: the kernel's first lane, the others padding.
PoseResult simd_inverse(const Pose& t, Jacobian* J_inv_t) {
  double input[6], pose[6], J[36];
  PoseResult result;
  lanes::InverseRows rows{};
  for (std::size_t k = 0; k < 6; ++k) {
    input[k] = t[static_cast<Eigen::Index>(k)];
    rows.t[k] = &input[k];
    rows.pose[k] = &pose[k];
  }
  rows.cos_pitch = &result.cos_pitch;
  rows.status = &result.status;
  if (J_inv_t != nullptr)
    for (std::size_t k = 0; k < 36; ++k) rows.J[k] = &J[k];
  lanes::inverse_rows(rows, 1);
  for (std::size_t k = 0; k < 6; ++k) result.pose[static_cast<Eigen::Index>(k)] = pose[k];
  if (J_inv_t != nullptr) *J_inv_t = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(J);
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
