// `simd`: analytic's formulas for (-)t and (+) on vectors of poses
// (simd_kernel.hpp, simd_compose_kernel.hpp), at the
// widest level the CPU supports (simd_dispatch.cpp).  The batch entry hands
// the spans to the kernels as records (simd_records.hpp), which move each
// vector of poses into rows and the results and J back by transposes in
// registers, and stream a big batch's results and J past the caches.  The
// scalar entry is analytic's, which at every level gives what the kernel
// gives for one lane (vector_math.hpp) at half the cost of a batch of one;
// the catalogue checks the batch entry by batch_entry_matches_oracle
// (props/properties.cpp), props/simd_test.cpp bit for bit against the scalar
// entry.
#include <array>
#include <bit>
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include "ominus/compose.hpp"
#include "ominus/compose_near_lock.hpp"
#include "ominus/implementation.hpp"
#include "ominus/ominus.hpp"
#include "ominus/simd.hpp"
#include "ominus/simd_records.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::impl {
PoseResult analytic_inverse(const Pose& t, Jacobian* J_inv_t);                            // analytic.cpp
PoseResult analytic_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2);  // analytic.cpp
namespace {

namespace lanes = ::ominus::detail::simd;

// The spans as the kernels' records (simd_records.hpp): a Pose is its 6
// entries, a Jacobian its 36 (column-major), a PoseResult 8 words: pose,
// cos_pitch, and the status in the low byte of the last (little-endian),
// padding after it.
static_assert(sizeof(Pose) == 6 * sizeof(double) && sizeof(Jacobian) == 36 * sizeof(double) && !Jacobian::IsRowMajor);
static_assert(std::is_standard_layout_v<PoseResult> && sizeof(PoseResult) == lanes::kResultWords * sizeof(double) &&
              offsetof(PoseResult, pose) == 0 && offsetof(PoseResult, cos_pitch) == sizeof(Pose) &&
              offsetof(PoseResult, status) == sizeof(Pose) + sizeof(double) && sizeof(Status) == 1 &&
              std::endian::native == std::endian::little);

const double* words_of(std::span<const Pose> poses) { return reinterpret_cast<const double*>(poses.data()); }
double* words_of(std::span<PoseResult> out) { return reinterpret_cast<double*>(out.data()); }
double* words_of(std::span<Jacobian> J) { return J.empty() ? nullptr : reinterpret_cast<double*>(J.data()); }

void simd_inverse_batch(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) {
  if (poses.empty()) return;
  lanes::inverse_records({words_of(poses), words_of(out), words_of(J_inv_t)}, poses.size());
}

void simd_compose_batch(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                        std::span<Jacobian> J1, std::span<Jacobian> J2) {
  if (t1.empty()) return;
  lanes::compose_records({words_of(t1), words_of(t2), words_of(out), words_of(J1), words_of(J2)}, t1.size());
}

// The spans in another sequence: through rows (simd::inverse_rows and
// compose_rows with the sequence), which take the sequence's D; the poses
// are copied into rows and the results back, as a caller with poses in
// records would.
std::array<std::vector<double>, 6> rows_of(std::span<const Pose> poses) {
  std::array<std::vector<double>, 6> rows;
  for (std::size_t k = 0; k < 6; ++k) {
    rows[k].resize(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) rows[k][i] = poses[i][static_cast<Eigen::Index>(k)];
  }
  return rows;
}

// Rows for a result: pose, cos_pitch, status, and J's 36 when asked for.
struct ResultRows {
  ResultRows(std::size_t n, bool with_J) : pose(6, std::vector<double>(n)), cos_pitch(n), status(n) {
    if (with_J) J.assign(36, std::vector<double>(n));
  }
  std::array<double*, 36> J_pointers() {
    std::array<double*, 36> p{};
    for (std::size_t k = 0; k < J.size(); ++k) p[k] = J[k].data();
    return p;
  }
  std::array<double*, 6> pose_pointers() {
    std::array<double*, 6> p{};
    for (std::size_t k = 0; k < 6; ++k) p[k] = pose[k].data();
    return p;
  }
  void store(std::span<PoseResult> out, std::span<Jacobian> J_out) const {
    for (std::size_t i = 0; i < out.size(); ++i) {
      for (std::size_t k = 0; k < 6; ++k) out[i].pose[static_cast<Eigen::Index>(k)] = pose[k][i];
      out[i].cos_pitch = cos_pitch[i];
      out[i].status = status[i];
    }
    store_jacobian(J_out);
  }
  void store_jacobian(std::span<Jacobian> J_out) const {
    for (std::size_t i = 0; i < J_out.size(); ++i)
      for (std::size_t k = 0; k < 36; ++k)
        J_out[i](static_cast<Eigen::Index>(k / 6), static_cast<Eigen::Index>(k % 6)) = J[k][i];
  }
  std::vector<std::vector<double>> pose;
  std::vector<double> cos_pitch;
  std::vector<Status> status;
  std::vector<std::vector<double>> J;
};

std::array<const double*, 6> const_pointers(const std::array<std::vector<double>, 6>& rows) {
  std::array<const double*, 6> p{};
  for (std::size_t k = 0; k < 6; ++k) p[k] = rows[k].data();
  return p;
}

void simd_inverse_batch_in(std::span<const Pose> poses, Sequence sequence, std::span<PoseResult> out,
                           std::span<Jacobian> J_inv_t) {
  if (poses.empty()) return;
  const auto in = rows_of(poses);
  ResultRows result(poses.size(), !J_inv_t.empty());
  ominus::simd::inverse_rows(
      {const_pointers(in), result.pose_pointers(), result.cos_pitch.data(), result.status.data(), result.J_pointers()},
      poses.size(), sequence);
  result.store(out, J_inv_t);
}

void simd_compose_batch_in(std::span<const Pose> t1, std::span<const Pose> t2, Sequence sequence,
                           std::span<PoseResult> out, std::span<Jacobian> J1, std::span<Jacobian> J2) {
  if (t1.empty()) return;
  const auto in1 = rows_of(t1), in2 = rows_of(t2);
  ResultRows result(t1.size(), !J1.empty()), second(t1.size(), !J2.empty());
  ominus::simd::compose_rows({const_pointers(in1), const_pointers(in2), result.pose_pointers(), result.cos_pitch.data(),
                              result.status.data(), result.J_pointers(), second.J_pointers()},
                             t1.size(), sequence);
  result.store(out, J1);
  if (!J2.empty()) second.store_jacobian(J2);
}

}  // namespace

extern const Implementation simd;
const Implementation simd{
    .name = "simd",
    .summary =
        "analytic's closed form on SIMD lanes (AVX-512, AVX2 or one lane, chosen at run time; SLEEF 1-ulp "
        "functions)",
    .inverse = analytic_inverse,
    // analytic's formulas with sin, cos and atan2 within 1 ulp (SLEEF u10)
    // instead of glibc's: the same few ulps at any c'.
    .accuracy = {.rotation_ulps = 16,
                 .rotation_lock_power = 0,
                 .jacobian_ulps = 32,
                 .jacobian_lock_power = 0,
                 .min_cos_pitch = 0},
    .inverse_batch = simd_inverse_batch,
    .compose = analytic_compose,
    .compose_accuracy = kAccurateComposeClaim,
    .compose_batch = simd_compose_batch,
    // In every sequence: the recommended one-pose entries (the same bits as
    // a lane), and the rows in the sequence for the batches.
    .inverse_in_sequence = static_cast<SequenceInverseFunction>(ominus::inverse),
    .compose_in_sequence = static_cast<SequenceComposeFunction>(ominus::compose),
    .inverse_batch_in_sequence = simd_inverse_batch_in,
    .compose_batch_in_sequence = simd_compose_batch_in};

}  // namespace ominus::impl
