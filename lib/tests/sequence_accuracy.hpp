// What the tests of ⊖ and ⊕ in every sequence measure against the oracle
// (docs/design.md §3.3): the geodesic angle between two rotations, J's error by
// output block, and the canonical ranges of docs/design.md §12.3.
#pragma once

#include <algorithm>
#include <boost/multiprecision/float128.hpp>
#include <numbers>
#include <string>

#include "ominus/pose.hpp"
#include "ominus/sequence_rotation.hpp"

namespace ominus::detail {

inline constexpr double kUnitRoundoff = 0x1p-53;

// Between the rotations of two poses' angles, in 113 bits from the definition:
// 2 asin(|Ra - Rb|_F / sqrt(8)).
inline double rotation_error(Sequence s, const Pose& a, const Pose& b) {
  using Real = boost::multiprecision::float128;
  const Matrix3<Real> Ra = rotation_of(s, Real(a[3]), Real(a[4]), Real(a[5]));
  const Matrix3<Real> Rb = rotation_of(s, Real(b[3]), Real(b[4]), Real(b[5]));
  Real sum = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) sum += (Ra[i][j] - Rb[i][j]) * (Ra[i][j] - Rb[i][j]);
  return static_cast<double>(2 * asin(sqrt(sum / 8)));
}

// max |J - J_exact| over the rows [row, row + 3), relative to those rows of J_exact.
inline double block_error(const Jacobian& J, const Jacobian& exact, int row) {
  const double scale = exact.middleRows<3>(row).cwiseAbs().maxCoeff();
  return (J.middleRows<3>(row) - exact.middleRows<3>(row)).cwiseAbs().maxCoeff() / std::max(scale, 1e-300);
}

inline bool canonical(Sequence s, const Pose& t) {
  constexpr double pi = std::numbers::pi;
  const bool a2_in_range = s.proper() ? (0 <= t[4] && t[4] <= pi) : (-pi / 2 <= t[4] && t[4] <= pi / 2);
  return a2_in_range && -pi < t[3] && t[3] <= pi && -pi < t[5] && t[5] <= pi;
}

// A pose for a failure message.
inline std::string text_of(const Pose& t) {
  std::string text;
  for (int i = 0; i < 6; ++i) text += std::to_string(t[i]) + " ";
  return text;
}

}  // namespace ominus::detail
