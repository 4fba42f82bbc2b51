#include "error_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ominus/rotation.hpp"

namespace ominus::props {

double rotation_error(const Pose& a, const Pose& b) { return rotation_distance(rotation_of(a), rotation_of(b)); }

double translation_error(const Pose& a, const Pose& b, double scale) {
  return (a.head<3>() - b.head<3>()).norm() / std::max(scale, std::numeric_limits<double>::min());
}

double relative_frobenius_error(const Jacobian& J, const Jacobian& J_ref) { return (J - J_ref).norm() / J_ref.norm(); }

double relative_row_error(const Jacobian& J, const Jacobian& J_ref, double translation_norm) {
  double worst = 0;
  for (int i = 0; i < 6; ++i) {
    const double scale = i < 3 ? std::max(J_ref.row(i).norm(), 1 + translation_norm) : J_ref.row(i).norm();
    const double e = (J.row(i) - J_ref.row(i)).norm() / scale;
    if (std::isnan(e)) return e;
    worst = std::max(worst, e);
  }
  return worst;
}

double jacobian_condition(const Pose& t, double cos_pitch) {
  return (1 + std::abs(t[kRoll]) + std::abs(t[kPitch]) + std::abs(t[kYaw])) / cos_pitch;
}

}  // namespace ominus::props
