#include "error_model.hpp"

#include <algorithm>
#include <limits>

#include "ominus/rotation.hpp"

namespace ominus::props {

double rotation_error(const Pose& a, const Pose& b) { return rotation_distance(rotation_of(a), rotation_of(b)); }

double translation_error(const Pose& a, const Pose& b, double scale) {
  return (a.head<3>() - b.head<3>()).norm() / std::max(scale, std::numeric_limits<double>::min());
}

double relative_frobenius_error(const Jacobian& J, const Jacobian& J_ref) { return (J - J_ref).norm() / J_ref.norm(); }

}  // namespace ominus::props
