// (-)t of the proper-Euler core 'zyz' (docs/design.md §12.8), written once over
// the scalar type S (double for one pose, a vector of lanes in the SIMD
// kernels) and the transcendentals' policy Math (transcendentals.hpp), so
// that one pose and each lane of a batch give the same bits at every level.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "ominus/euler.hpp"
#include "ominus/lanes.hpp"
#include "ominus/proper_euler.hpp"
#include "ominus/transcendentals.hpp"

namespace ominus::detail {

template <class S>
struct ProperInverseOf {
  std::array<S, 6> pose;
  S cos_pitch;  // |sin a2|: 0 exactly at lock
};

// R^T of Rz(a3) Ry(a2) Rz(a1) is Rz(pi - a1) Ry(a2) Rz(-a3 - pi): the output
// angles need no matrix entry, and J's angle block is constant.  An input a2
// in (-pi, 0) is (a1 + pi, -a2, a3 + pi); with sigma its sign, a2' = |a2|,
// a3' = pi - a1 and a1' = -a3 - pi, or -a1 and -a3 (+0 for -0).  At lock
// R^T = Rz(-(a1 + a3)): the rule a3' = 0 (docs/design.md §12.3).  For finite
// t only: the caller gives non-finite input its NaNs.  put(row, column,
// value) receives every entry of J(-) when kWithJacobian.
template <class Math, bool kWithJacobian, class S, class Put>
ProperInverseOf<S> proper_inverse_of(const std::array<S, 6>& t, Put&& put) {
  using std::abs;
  const S x = t[0], y = t[1], z = t[2];
  const auto [a1, a2, a3] = Math::sin_cos_of(t[3], t[4], t[5]);
  const S s1 = a1.s, c1 = a1.c, s2 = a2.s, c2 = a2.c, s3 = a3.s, c3 = a3.c;
  const Matrix3<S> R = proper_rotation_from_sines_cosines(s1, c1, s2, c2, s3, c3);
  ProperInverseOf<S> r;
  for (std::size_t j = 0; j < 3; ++j) r.pose[j] = -(R[0][j] * x + R[1][j] * y + R[2][j] * z);

  const S sigma = select(s2 < 0.0, S(-1.0), S(1.0));
  const auto at_lock = s2 == 0.0;
  r.cos_pitch = abs(s2);
  const std::array<S, 3> angle =
      Math::atan2_of(std::array<S, 3>{r.cos_pitch, select(at_lock, -(s1 * c3 + c1 * s3), sigma * s3), sigma * s1},
                     std::array<S, 3>{c2, select(at_lock, c1 * c3 - s1 * s3, -sigma * c3), -sigma * c1});
  r.pose[3] = canonical_angle(angle[1]) + 0.0;
  r.pose[4] = angle[0] + 0.0;
  r.pose[5] = select(at_lock, S(0.0), canonical_angle(angle[2]) + 0.0);

  if constexpr (kWithJacobian) {
    const S px = r.pose[0], py = r.pose[1];
    // w = Ry(a2)^T Rz(a3)^T p, whose x and z the a2 column needs.
    const S u1 = c3 * x + s3 * y;
    const S wx = c2 * u1 - s2 * z, wz = s2 * u1 + c2 * z;
    // The loops unrolled, so that the row and column a sink receives are
    // constants (a sequence's one-pose entry folds its places and signs).
    for (std::size_t j = 0; j < 3; ++j) {
      const int row = static_cast<int>(j);
#pragma GCC unroll 3
      for (std::size_t i = 0; i < 3; ++i) put(row, static_cast<int>(i), -R[i][j]);
      put(row, 5, R[1][j] * x - R[0][j] * y);  // R^T (e_z x p)
    }
    put(0, 3, py), put(1, 3, -px), put(2, 3, S(0.0));         // p' x e_z
    put(0, 4, c1 * wz), put(1, 4, -s1 * wz), put(2, 4, -wx);  // Rz(a1)^T (e_y x w)
#pragma GCC unroll 3
    for (int row = 3; row < 6; ++row)
#pragma GCC unroll 3
      for (int column = 0; column < 3; ++column) put(row, column, S(0.0));
    const S nan(std::numeric_limits<double>::quiet_NaN());
    const S minus_one = select(at_lock, nan, S(-1.0)), zero = select(at_lock, nan, S(0.0));
    put(3, 3, zero), put(3, 4, zero), put(3, 5, minus_one);
    put(4, 3, zero), put(4, 4, select(at_lock, nan, sigma)), put(4, 5, zero);
    put(5, 3, minus_one), put(5, 4, zero), put(5, 5, zero);
  }
  return r;
}

}  // namespace ominus::detail
