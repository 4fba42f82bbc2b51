// Eigen views of the generic conventions of euler.hpp, for double precision.
#pragma once

#include <cmath>

#include "ominus/euler.hpp"
#include "ominus/pose.hpp"

namespace ominus::detail {

inline Rotation to_eigen(const Matrix3<double>& R) {
  Rotation M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = R[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return M;
}

inline Matrix3<double> to_array(const Rotation& M) {
  Matrix3<double> R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = M(i, j);
  return R;
}

// R of the angles of a pose.
inline Rotation rotation_of(const Pose& t) { return to_eigen(rotation_from_euler(t[kRoll], t[kPitch], t[kYaw])); }

// Geodesic angle between two rotations, accurate also for tiny angles
// (atan2 of the skew and symmetric parts, not acos of the trace).
inline double rotation_distance(const Rotation& A, const Rotation& B) {
  const Rotation D = A.transpose() * B;
  const Eigen::Vector3d axis_sin(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
  return std::atan2(0.5 * axis_sin.norm(), 0.5 * (D.trace() - 1));
}

}  // namespace ominus::detail
