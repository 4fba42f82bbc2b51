// Forward-mode automatic differentiation (Eigen's AutoDiffScalar, six
// directions) through the plain value function of euler.hpp: the Jacobian is
// the exact derivative of the floating-point computation of (-)t as the
// definition writes it, so it inherits that computation's conditioning next
// to gimbal lock.
#include <Eigen/Core>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "ominus/euler.hpp"
#include "ominus/implementation.hpp"
#include "ominus/nonfinite.hpp"

namespace ominus {

using AutoDiff = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;

template <>
struct ScalarTraits<AutoDiff> {
  static AutoDiff pi() { return AutoDiff(ScalarTraits<double>::pi()); }
  static double value(const AutoDiff& x) { return x.value(); }
};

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

}  // namespace

extern const Implementation autodiff;
const Implementation autodiff{"autodiff",
                              "forward-mode AD (Eigen AutoDiffScalar) through the plain value function",
                              autodiff_inverse,
                              // The plain value function's small entries (n_x, o_x, a_y, a_z) carry an
                              // absolute error ~u, i.e. ~u/c' relative: the angles, and through the
                              // exact chain rule of atan2 and sqrt the Jacobian, inherit it (reports/
                              // accuracy.md: errors track u/c', as the conditioning allows).  Below
                              // c' ~ 1e-12 that bound says nothing useful.
                              {.rotation_ulps = 16,
                               .rotation_lock_power = 1,
                               .jacobian_ulps = 32,
                               .jacobian_lock_power = 1,
                               .min_cos_pitch = 1e-12}};

}  // namespace impl
}  // namespace ominus
