// What the two Eigen peers share: t as an Eigen::Isometry3d with a rotation
// the peer built with Eigen, inverted by Eigen (Transform::inverse, which for
// an isometry is R^T and -R^T p).
#pragma once

#include <Eigen/Geometry>

#include "ominus/pose.hpp"

namespace ominus::peer {

inline Eigen::Isometry3d eigen_inverse(const Pose& t, const Eigen::Matrix3d& R) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = t.head<3>();
  return T.inverse();
}

}  // namespace ominus::peer
