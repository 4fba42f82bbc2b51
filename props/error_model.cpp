#include "error_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ominus/rotation.hpp"
#include "sequence_terms.hpp"

using ominus::detail::rotation_distance;
using ominus::detail::rotation_of;

namespace ominus::props {

double rotation_error(const Pose& a, const Pose& b, Sequence sequence) {
  if (sequence == kXyz) return rotation_distance(rotation_of(a), rotation_of(b));
  return rotation_distance(rotation_in(a, sequence), rotation_in(b, sequence));
}

double translation_error(const Pose& a, const Pose& b, double scale) {
  return (a.head<3>() - b.head<3>()).norm() / std::max(scale, std::numeric_limits<double>::min());
}

double relative_frobenius_error(const Jacobian& J, const Jacobian& J_ref) { return (J - J_ref).norm() / J_ref.norm(); }

double relative_jacobian_error(const Jacobian& J, const Jacobian& J_ref, double translation_norm) {
  const double translation =
      (J.topRows<3>() - J_ref.topRows<3>()).norm() / std::max(J_ref.topRows<3>().norm(), 1 + translation_norm);
  const double angles = (J.bottomRows<3>() - J_ref.bottomRows<3>()).norm() / J_ref.bottomRows<3>().norm();
  if (std::isnan(translation) || std::isnan(angles)) return std::numeric_limits<double>::quiet_NaN();
  return std::max(translation, angles);
}

double jacobian_condition(const Pose& t, double cos_pitch) {
  return (1 + std::abs(t[kRoll]) + std::abs(t[kPitch]) + std::abs(t[kYaw])) / cos_pitch;
}

}  // namespace ominus::props
