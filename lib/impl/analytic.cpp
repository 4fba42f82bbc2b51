// The recommended implementation of (-) and (+).  (-): eqs. 3-7 of the paper (corrected; docs/design.md §5),
// with R's vanishing entries computed without cancellation next to the
// output's gimbal lock (inverse_rotation.hpp), c'^2 = n_x^2 + o_x^2 instead of
// 1 - a_x^2, one sine-cosine pair per angle and one division.
#include "ominus/compose.hpp"
#include "ominus/compose_near_lock.hpp"
#include "ominus/implementation.hpp"
#include "ominus/inverse_jacobian.hpp"
#include "ominus/inverse_value.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/ominus.hpp"
#include "ominus/vector_math.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::impl {
namespace {

template <class Math>
PoseResult inverse_with(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  // Eq. 3: p' = -R^T p; the angles of R^T (inverse_value.hpp's steps).
  const auto [roll, pitch, yaw] = Math::sin_cos_of(t[kRoll], t[kPitch], t[kYaw]);
  const RotationEntries R = rotation_entries<Math>(t[kRoll], t[kYaw], roll, pitch, yaw);
  const double cos_pitch = cos_pitch_of_inverse(R);
  const Vector3<double> translation = inverse_translation_of(R, t[kX], t[kY], t[kZ]);
  // Eqs. 6-7 of the paper (inverse_jacobian.hpp, docs/design.md §5.4), which need c' but not the angles: before
  // the atan2s, so that J's work fills the wait on their chain rather than
  // keeping the next pose's start out of the core's window.
  if (J_inv_t != nullptr) {
    Jacobian& J = *J_inv_t;
    inverse_jacobian(R, roll, pitch, yaw, cos_pitch, t[kX], t[kY], t[kZ], translation[1], translation[2],
                     [&J](int row, int column, double value) { J(row, column) = value; });
  }
  return pose_result(translation, inverse_angles<Math>(R, cos_pitch));
}

// (+) with the output angles and J's angle rows accurate at any distance to
// the output's lock (compose_near_lock.hpp); its six sine-cosine pairs in two
// 4-lane calls and its three atan2 in one where the CPU allows, as for (-)t.
template <class Math>
PoseResult analytic_compose_with(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  return compose_closed_form<Math>(t1, t2, J1, J2, accurate_compose_output<Math>);
}

// The FourLanes paths compiled for AVX2 + FMA as one function each, every
// helper inlined, so that the vector calls of vector_math.hpp take their
// arguments from registers (-ffp-contract=off for this file: no fma that the
// plain path or simd's batch lane would not have).  Called only where
// vector_math::available().
[[gnu::target("avx2,fma"), gnu::flatten]] PoseResult inverse_in_four_lanes(const Pose& t, Jacobian* J_inv_t) {
  return inverse_with<FourLanes>(t, J_inv_t);
}
[[gnu::target("avx2,fma"), gnu::flatten]] PoseResult compose_in_four_lanes(const Pose& t1, const Pose& t2, Jacobian* J1,
                                                                           Jacobian* J2) {
  return analytic_compose_with<FourLanes>(t1, t2, J1, J2);
}

}  // namespace

// Also simd's scalar (+) entry, which gives what one lane of its batch gives.
PoseResult analytic_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2);
PoseResult analytic_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  return vector_math::available() ? compose_in_four_lanes(t1, t2, J1, J2)
                                  : analytic_compose_with<OneAtATime>(t1, t2, J1, J2);
}

// The three sine-cosine pairs in one 4-lane call and the three atan2s in
// another where the CPU has AVX2 and FMA (vector_math.hpp), 1 ulp as glibc's;
// glibc's one at a time otherwise or when OMINUS_SIMD_LEVEL=scalar.  The
// same values as one lane of simd's batch at either level.  Also simd's
// scalar entry.
PoseResult analytic_inverse(const Pose& t, Jacobian* J_inv_t);
PoseResult analytic_inverse(const Pose& t, Jacobian* J_inv_t) {
  return vector_math::available() ? inverse_in_four_lanes(t, J_inv_t) : inverse_with<OneAtATime>(t, J_inv_t);
}

extern const Implementation analytic;
const Implementation analytic{.name = "analytic",
                              .summary = "closed form, cancellation-free next to gimbal lock (recommended)",
                              .inverse = analytic_inverse,
                              // Every entry is a short sum of accurate products: a few ulps, at any c'.
                              .accuracy = {.rotation_ulps = 16,
                                           .rotation_lock_power = 0,
                                           .jacobian_ulps = 32,
                                           .jacobian_lock_power = 0,
                                           .min_cos_pitch = 0},
                              .compose = analytic_compose,
                              .compose_accuracy = kAccurateComposeClaim,
                              // The recommended entries in every sequence: the exact reduction to this
                              // code's 'xyz' or to the 'zyz' core (docs/design.md §12.5), under the same claims.
                              .inverse_in_sequence = static_cast<SequenceInverseFunction>(ominus::inverse),
                              .compose_in_sequence = static_cast<SequenceComposeFunction>(ominus::compose)};

}  // namespace ominus::impl
