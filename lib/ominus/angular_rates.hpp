// Maps between Euler-angle rates and angular velocity for R = Rz(phi) Ry(theta) Rx(psi):
//   space frame: omega_s = E_s(angles) * d(angles)/dt,  dR = [omega_s]x R
//   body frame:  omega_b = E_b(angles) * d(angles)/dt,  dR = R [omega_b]x
// with E_b = R^T E_s and det E_s = det E_b = cos(theta).  Derivation:
// omega_s = phi' e_z + theta' Rz e_y + psi' Rz Ry e_x.
#pragma once

#include <cmath>

#include "ominus/pose.hpp"

namespace ominus::detail {

// A sine and cosine of one angle; S is double or a vector of lanes (simd_*.hpp).
template <class S>
struct SinCosOf {
  S s, c;
};
using SinCos = SinCosOf<double>;

inline SinCos sin_cos(double angle) { return {std::sin(angle), std::cos(angle)}; }

// Columns: d/dpsi, d/dtheta, d/dphi.
inline Eigen::Matrix3d euler_rates_to_space_velocity(SinCos pitch, SinCos yaw) {
  Eigen::Matrix3d E;
  E << yaw.c * pitch.c, -yaw.s, 0,  //
      yaw.s * pitch.c, yaw.c, 0,    //
      -pitch.s, 0, 1;
  return E;
}

inline Eigen::Matrix3d euler_rates_to_body_velocity(SinCos roll, SinCos pitch) {
  Eigen::Matrix3d E;
  E << 1, 0, -pitch.s,              //
      0, roll.c, roll.s * pitch.c,  //
      0, -roll.s, roll.c * pitch.c;
  return E;
}

// The inverses, with the common factor 1/cos(theta) left to the caller
// (returned: cos(theta) * E^-1), so that the caller decides what lock means.
inline Eigen::Matrix3d space_velocity_to_euler_rates_scaled(SinCos pitch, SinCos yaw) {
  Eigen::Matrix3d M;
  M << yaw.c, yaw.s, 0,                      //
      -yaw.s * pitch.c, yaw.c * pitch.c, 0,  //
      yaw.c * pitch.s, yaw.s * pitch.s, pitch.c;
  return M;
}

inline Eigen::Matrix3d body_velocity_to_euler_rates_scaled(SinCos roll, SinCos pitch) {
  Eigen::Matrix3d M;
  M << pitch.c, roll.s * pitch.s, roll.c * pitch.s,  //
      0, roll.c * pitch.c, -roll.s * pitch.c,        //
      0, roll.s, roll.c;
  return M;
}

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(),  //
      v.z(), 0, -v.x(),   //
      -v.y(), v.x(), 0;
  return S;
}

}  // namespace ominus::detail
