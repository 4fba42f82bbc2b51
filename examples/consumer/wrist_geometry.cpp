#include "wrist_geometry.hpp"

#include <cmath>
#include <numbers>

namespace wrist {
namespace {

struct Matrix {
  double m[3][3];
};

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c.m[i][j] += a.m[i][k] * b.m[k][j];
  return c;
}

Matrix about_z(double a) { return {{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}}; }
Matrix about_y(double a) { return {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}}; }

// atan2 returns -pi for (-0, x < 0): the same angle as pi, which is the canonical one.
double canonical(double a) { return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a; }

// Z-Y-Z angles of R: beta in [0, pi]; at beta = 0 or pi only alpha +- gamma
// is defined, and gamma = 0.
void angles_of(const Matrix& R, double& alpha, double& beta, double& gamma) {
  const double s = std::hypot(R.m[0][2], R.m[1][2]);
  beta = std::atan2(s, R.m[2][2]);
  if (s == 0) {
    alpha = canonical(std::atan2(R.m[2][2] > 0 ? R.m[1][0] : -R.m[1][0], R.m[1][1]));
    gamma = 0;
    return;
  }
  alpha = canonical(std::atan2(R.m[1][2], R.m[0][2]));
  gamma = canonical(std::atan2(R.m[2][1], -R.m[2][0]));
}

Pose inverse_of(const Pose& t, bool intrinsic) {
  const double first = intrinsic ? t.alpha : t.gamma, last = intrinsic ? t.gamma : t.alpha;
  const Matrix R = multiply(multiply(about_z(first), about_y(t.beta)), about_z(last));
  Matrix Rt;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Rt.m[i][j] = R.m[j][i];
  Pose out;
  out.x = -(Rt.m[0][0] * t.x + Rt.m[0][1] * t.y + Rt.m[0][2] * t.z);
  out.y = -(Rt.m[1][0] * t.x + Rt.m[1][1] * t.y + Rt.m[1][2] * t.z);
  out.z = -(Rt.m[2][0] * t.x + Rt.m[2][1] * t.y + Rt.m[2][2] * t.z);
  double a = 0, b = 0, g = 0;
  angles_of(Rt, a, b, g);
  out.alpha = intrinsic ? a : g;
  out.beta = b;
  out.gamma = intrinsic ? g : a;
  return out;
}

}  // namespace

Pose inverse(const Pose& t) { return inverse_of(t, true); }
Pose inverse_read_as_extrinsic(const Pose& t) { return inverse_of(t, false); }

}  // namespace wrist
