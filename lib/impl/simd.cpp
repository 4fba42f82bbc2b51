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
#include <bit>
#include <cstddef>
#include <span>
#include <type_traits>

#include "ominus/compose_near_lock.hpp"
#include "ominus/implementation.hpp"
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
    .compose_batch = simd_compose_batch};

}  // namespace ominus::impl
