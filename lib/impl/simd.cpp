// `simd`: analytic's formulas for (-)t and (+) on vectors of poses
// (simd_kernel.hpp, simd_compose_kernel.hpp), at the
// widest level the CPU supports (simd_dispatch.cpp).  The batch entry moves
// each vector of poses into rows, runs the kernel, and moves the results back
// (J transposed in simd_kernel.hpp).  The scalar entry is analytic's, which
// at every level gives what the kernel gives for one lane (vector_math.hpp) at
// half the cost of a batch of one; the catalogue checks the batch entry by
// batch_entry_matches_oracle (props/properties.cpp), props/simd_test.cpp
// bit for bit against the scalar entry.
#include <algorithm>
#include <span>

#include "ominus/compose_lock.hpp"
#include "ominus/implementation.hpp"
#include "ominus/simd.hpp"

namespace ominus::impl {
PoseResult analytic_inverse(const Pose& t, Jacobian* J_inv_t);                                // analytic.cpp
PoseResult analytic_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2);  // analytic.cpp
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
struct alignas(64) ComposeBlock {
  double t1[6][kLanes], t2[6][kLanes], pose[6][kLanes], cos_pitch[kLanes], J1[36][kLanes], J2[36][kLanes];
  Status status[kLanes];
};

// Lanes 0 .. n-1 of the result rows to out[0 .. n-1].
void results_from_rows(const double (&pose)[6][kLanes], const double* cos_pitch, const Status* status, PoseResult* out,
                       std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) {
    PoseResult& result = out[j];
    for (std::size_t k = 0; k < 6; ++k) result.pose[static_cast<Eigen::Index>(k)] = pose[k][j];
    result.cos_pitch = cos_pitch[j];
    result.status = status[j];
  }
}

// Lanes 0 .. n-1 of J's rows to J[0 .. n-1].
void jacobians_to(const double (&rows)[36][kLanes], Jacobian* J, std::size_t n) {
  double* matrices[kLanes];
  for (std::size_t j = 0; j < n; ++j) matrices[j] = J[j].data();
  lanes::jacobians_from_rows(&rows[0][0], matrices, n);
}

// Poses 0 .. n-1 into lanes of rows.
void poses_to_rows(const Pose* poses, double (&rows)[6][kLanes], std::size_t n) {
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = 0; k < 6; ++k) rows[k][j] = poses[j][static_cast<Eigen::Index>(k)];
}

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
    poses_to_rows(poses + start, block.t, n);
    lanes::inverse_rows(rows, n);
    results_from_rows(block.pose, block.cos_pitch, block.status, out + start, n);
    if (J != nullptr) jacobians_to(block.J, J + start, n);
  }
}

// The same for (+).
void compose_in_vectors(const Pose* t1, const Pose* t2, PoseResult* out, Jacobian* J1, Jacobian* J2,
                        std::size_t count) {
  ComposeBlock block;
  lanes::ComposeRows rows{};
  for (std::size_t k = 0; k < 6; ++k) {
    rows.t1[k] = block.t1[k];
    rows.t2[k] = block.t2[k];
    rows.pose[k] = block.pose[k];
  }
  rows.cos_pitch = block.cos_pitch;
  rows.status = block.status;
  for (std::size_t k = 0; k < 36; ++k) {
    if (J1 != nullptr) rows.J1[k] = block.J1[k];
    if (J2 != nullptr) rows.J2[k] = block.J2[k];
  }
  for (std::size_t start = 0; start < count; start += kLanes) {
    const std::size_t n = std::min(kLanes, count - start);
    poses_to_rows(t1 + start, block.t1, n);
    poses_to_rows(t2 + start, block.t2, n);
    lanes::compose_rows(rows, n);
    results_from_rows(block.pose, block.cos_pitch, block.status, out + start, n);
    if (J1 != nullptr) jacobians_to(block.J1, J1 + start, n);
    if (J2 != nullptr) jacobians_to(block.J2, J2 + start, n);
  }
}

void simd_inverse_batch(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) {
  inverse_in_vectors(poses.data(), out.data(), J_inv_t.empty() ? nullptr : J_inv_t.data(), poses.size());
}

void simd_compose_batch(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                        std::span<Jacobian> J1, std::span<Jacobian> J2) {
  compose_in_vectors(t1.data(), t2.data(), out.data(), J1.empty() ? nullptr : J1.data(),
                     J2.empty() ? nullptr : J2.data(), t1.size());
}

}  // namespace

extern const Implementation simd;
const Implementation simd{
    .name = "simd",
    .summary = "analytic's closed form on SIMD lanes (AVX-512, AVX2 or one lane, chosen at run time; SLEEF 1-ulp "
               "functions)",
    .inverse = analytic_inverse,
    // analytic's formulas with sin, cos and atan2 within 1 ulp (SLEEF u10)
    // instead of glibc's: the same few ulps at any c'.
    .accuracy = {.rotation_ulps = 16, .rotation_lock_power = 0, .jacobian_ulps = 32, .jacobian_lock_power = 0, .min_cos_pitch = 0},
    .inverse_batch = simd_inverse_batch,
    .compose = analytic_compose,
    .compose_accuracy = kAccurateComposeClaim,
    .compose_batch = simd_compose_batch};

}  // namespace ominus::impl
