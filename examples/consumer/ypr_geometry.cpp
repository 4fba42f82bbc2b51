#include "ypr_geometry.hpp"

#include <cmath>
#include <numbers>

namespace ypr {
namespace {

constexpr double kRadians = std::numbers::pi / 180;

struct Matrix {
  double m[3][3];
};

Matrix rotation(const Pose& t) {
  const double cy = std::cos(t.yaw * kRadians), sy = std::sin(t.yaw * kRadians);
  const double cp = std::cos(t.pitch * kRadians), sp = std::sin(t.pitch * kRadians);
  const double cr = std::cos(t.roll * kRadians), sr = std::sin(t.roll * kRadians);
  return {{{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
           {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
           {-sp, cp * sr, cp * cr}}};
}

// atan2 returns -180 degrees for (-0, x < 0): the same angle as 180, which is the canonical one.
double canonical(double degrees) { return degrees <= -180 ? degrees + 360 : degrees; }

Pose inverse_of(const Pose& t, bool transpose_translation) {
  const Matrix R = rotation(t);
  Matrix Rt;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Rt.m[i][j] = R.m[j][i];
  const Matrix& M = transpose_translation ? Rt : R;
  Pose out;
  out.x = -(M.m[0][0] * t.x + M.m[0][1] * t.y + M.m[0][2] * t.z);
  out.y = -(M.m[1][0] * t.x + M.m[1][1] * t.y + M.m[1][2] * t.z);
  out.z = -(M.m[2][0] * t.x + M.m[2][1] * t.y + M.m[2][2] * t.z);
  out.yaw = canonical(std::atan2(Rt.m[1][0], Rt.m[0][0]) / kRadians);
  out.pitch = std::atan2(-Rt.m[2][0], std::hypot(Rt.m[0][0], Rt.m[1][0])) / kRadians;
  out.roll = canonical(std::atan2(Rt.m[2][1], Rt.m[2][2]) / kRadians);
  return out;
}

}  // namespace

Pose inverse(const Pose& t) { return inverse_of(t, true); }
Pose inverse_with_unrotated_bug(const Pose& t) { return inverse_of(t, false); }

}  // namespace ypr
