// `simd`: analytic's formulas on vectors of poses (simd_kernel.hpp), at the
// widest level the CPU supports (simd_dispatch.cpp).  The batch entry moves
// each vector of poses into rows, runs the kernel, and moves the results back
// (J transposed in simd_kernel.hpp).  The scalar entry is analytic's, which
// at every level gives what the kernel gives for one lane (vector_math.hpp) at
// half the cost of a batch of one; the catalogue checks the batch entry by
// batch_entry_matches_oracle (props/properties.cpp), props/simd_test.cpp
// bit for bit against the scalar entry.
#include <algorithm>
#include <span>

#include "ominus/implementation.hpp"
#include "ominus/simd.hpp"

namespace ominus::impl {
PoseResult analytic_inverse(const Pose& t, Jacobian* J_inv_t);  // analytic.cpp
namespace {

namespace lanes = ::ominus::simd;

constexpr std::size_t kLanes = lanes::kMaxLanes;

// Up to one vector of poses as rows (each a cache line at AVX-512); only the
// first n lanes are ever read, so nothing is zeroed (for one pose, the scalar
// entry, zeroing would double the time).
struct alignas(64) Block {
  double t[6][kLanes], pose[6][kLanes], cos_pitch[kLanes], J[36][kLanes];
  Status status[kLanes];
};

// Poses through the kernel one vector at a time: into rows, the kernel, and
// back; J by jacobians_from_rows.
void inverse_in_vectors(const Pose* poses, PoseResult* out, Jacobian* J, std::size_t count) {
  Block block;
  lanes::InverseRows rows{};
  for (std::size_t k = 0; k < 6; ++k) {
    rows.t[k] = block.t[k];
    rows.pose[k] = block.pose[k];
  }
  rows.cos_pitch = block.cos_pitch;
  rows.status = block.status;
  if (J != nullptr)
    for (std::size_t k = 0; k < 36; ++k) rows.J[k] = block.J[k];
  for (std::size_t start = 0; start < count; start += kLanes) {
    const std::size_t n = std::min(kLanes, count - start);
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < 6; ++k) block.t[k][j] = poses[start + j][static_cast<Eigen::Index>(k)];
    lanes::inverse_rows(rows, n);
    for (std::size_t j = 0; j < n; ++j) {
      PoseResult& result = out[start + j];
      for (std::size_t k = 0; k < 6; ++k) result.pose[static_cast<Eigen::Index>(k)] = block.pose[k][j];
      result.cos_pitch = block.cos_pitch[j];
      result.status = block.status[j];
    }
    if (J == nullptr) continue;
    double* matrices[kLanes];
    for (std::size_t j = 0; j < n; ++j) matrices[j] = J[start + j].data();
    lanes::jacobians_from_rows(&block.J[0][0], matrices, n);
  }
}

void simd_inverse_batch(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) {
  inverse_in_vectors(poses.data(), out.data(), J_inv_t.empty() ? nullptr : J_inv_t.data(), poses.size());
}

}  // namespace

extern const Implementation simd;
const Implementation simd{
    "simd",
    "analytic's closed form on SIMD lanes (AVX-512, AVX2 or one lane, chosen at run time; SLEEF 1-ulp functions)",
    analytic_inverse,
    // analytic's formulas with sin, cos and atan2 within 1 ulp (SLEEF u10)
    // instead of glibc's: the same few ulps at any c'.
    {.rotation_ulps = 16, .rotation_lock_power = 0, .jacobian_ulps = 32, .jacobian_lock_power = 0, .min_cos_pitch = 0},
    simd_inverse_batch};

}  // namespace ominus::impl
