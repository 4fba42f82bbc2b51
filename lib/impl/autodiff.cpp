// Forward-mode automatic differentiation (Eigen's AutoDiffScalar) through the
// plain value functions of euler.hpp: six directions for (-)t, twelve (t1,
// then t2) for t1 (+) t2.  Each Jacobian is the exact derivative of the
// floating-point computation as the definition writes it, so it inherits that
// computation's conditioning next to the output's gimbal lock.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <unsupported/Eigen/AutoDiff>

#include "ominus/euler.hpp"
#include "ominus/implementation.hpp"
#include "ominus/nonfinite.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus {

template <class Derivatives>
struct detail::ScalarTraits<Eigen::AutoDiffScalar<Derivatives>> {
  using AutoDiff = Eigen::AutoDiffScalar<Derivatives>;
  static AutoDiff pi() { return AutoDiff(ScalarTraits<double>::pi()); }
  static double value(const AutoDiff& x) { return x.value(); }
};

using AutoDiff = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
using AutoDiff12 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 12, 1>>;

namespace impl {
namespace {

PoseResult autodiff_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  PoseOf<AutoDiff> input;
  for (int i = 0; i < 6; ++i) input[static_cast<std::size_t>(i)] = AutoDiff(t[i], 6, i);
  const PoseOf<AutoDiff> output = inverse_value(input);
  PoseResult result;
  for (int i = 0; i < 6; ++i) result.pose[i] = output[static_cast<std::size_t>(i)].value();
  // c' as the value function computes it: |(n_x, o_x)| of R.
  const Matrix3<double> R = rotation_from_euler(t[kRoll], t[kPitch], t[kYaw]);
  result.cos_pitch = cos_pitch_of(transpose(R));
  result.status = result.cos_pitch > 0 ? Status::ok : Status::singular;
  if (J_inv_t != nullptr)
    for (int i = 0; i < 6; ++i) J_inv_t->row(i) = output[static_cast<std::size_t>(i)].derivatives().transpose();
  if (J_inv_t != nullptr && result.status == Status::singular)
    J_inv_t->bottomRightCorner<3, 3>().setConstant(std::numeric_limits<double>::quiet_NaN());
  return result;
}

// Directions 0-5 are t1's coordinates, 6-11 t2's.
PoseResult autodiff_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  if (!all_finite(t1) || !all_finite(t2)) {
    if (J2 != nullptr) invalid_input_result(J2);
    return invalid_input_result(J1);
  }
  PoseOf<AutoDiff12> a, b;
  for (int i = 0; i < 6; ++i) {
    a[static_cast<std::size_t>(i)] = AutoDiff12(t1[i], 12, i);
    b[static_cast<std::size_t>(i)] = AutoDiff12(t2[i], 12, 6 + i);
  }
  const PoseOf<AutoDiff12> output = compose_value(a, b);
  PoseResult result;
  for (int i = 0; i < 6; ++i) result.pose[i] = output[static_cast<std::size_t>(i)].value();
  // c3 = |(n3x, n3y)| = |(o3z, a3z)|: yaw3 and roll3 are atan2 of these
  // pairs, so J exists as computed only where neither rounds to 0 (next to
  // lock either can, alone).  The smaller, as the value function computes it.
  const Matrix3<double> R3 = multiply(rotation_from_euler(t1[kRoll], t1[kPitch], t1[kYaw]),
                                      rotation_from_euler(t2[kRoll], t2[kPitch], t2[kYaw]));
  const double roll_norm = std::sqrt(R3[2][1] * R3[2][1] + R3[2][2] * R3[2][2]);
  result.cos_pitch = std::min({cos_pitch_of(R3), roll_norm, 1.0});  // |n3| can round past 1
  result.status = result.cos_pitch > 0 ? Status::ok : Status::singular;
  for (auto [J, first] : {std::pair{J1, 0}, std::pair{J2, 6}}) {
    if (J == nullptr) continue;
    for (int i = 0; i < 6; ++i) J->row(i) = output[static_cast<std::size_t>(i)].derivatives().segment<6>(first).transpose();
    if (result.status == Status::singular)
      J->bottomRightCorner<3, 3>().setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return result;
}

}  // namespace

extern const Implementation autodiff;
const Implementation autodiff{
    .name = "autodiff",
    .summary = "forward-mode AD (Eigen AutoDiffScalar) through the plain value functions",
    .inverse = autodiff_inverse,
    // The plain value function's small entries (n_x, o_x, a_y, a_z) carry an
    // absolute error ~u, i.e. ~u/c' relative: the angles, and through the
    // exact chain rule of atan2 and sqrt the Jacobian, inherit it (reports/
    // accuracy.md: errors track u/c', as the conditioning allows).  Below
    // c' ~ 1e-12 that bound says nothing useful.
    .accuracy = {.rotation_ulps = 16,
                 .rotation_lock_power = 1,
                 .jacobian_ulps = 32,
                 .jacobian_lock_power = 1,
                 .min_cos_pitch = 1e-12},
    .compose = autodiff_compose,
    // The same: R3's small entries (n3x, n3y, o3z, a3z) carry an absolute
    // error ~u, so roll3, yaw3 and J's angle rows a relative ~u/c3.  Measured
    // against the oracle on 3e5 pairs of the properties' generator: rotation
    // at most 3.2 u/c3, J at most 3.2 u/c3 by output block, in every decade of
    // 1 - |a_x| from 0.1 to 1e-31; the claims are 5 and 10 times that, where
    // they still say something (c3 >= 1e-12, as for (-)).
    .compose_accuracy = {.rotation_ulps = 16,
                         .rotation_lock_power = 1,
                         .jacobian_ulps = 32,
                         .jacobian_lock_power = 1,
                         .min_cos_pitch = 1e-12}};

}  // namespace impl
}  // namespace ominus
