// What the oracle's tests measure it with, in 100-digit arithmetic that shares
// nothing with the oracle: significant digits of agreement, Jacobians by
// central differences, Frobenius norms.
#pragma once

#include <array>
#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cstddef>

#include "ominus/oracle_jet.hpp"

namespace ominus::oracle_validation {

using detail::PoseOf;
using detail::oracle::JacobianOf;
using detail::oracle::Real;
using detail::oracle::Wide;  // cpp_bin_float_100

// The oracle's J(-), J1(+), J2(+) agree with central differences to this many digits.
inline constexpr double kRequiredDigits = 25;

// Relative agreement in significant digits: -log10(|a - b| / |b|).
inline double digits(const Wide& difference, const Wide& scale) {
  if (difference == 0) return 100;
  return -static_cast<double>(log10(difference / scale));
}

template <std::size_t N>
std::array<Wide, N> widen(const std::array<Real, N>& a) {
  std::array<Wide, N> w;
  for (std::size_t i = 0; i < N; ++i) w[i] = Wide(a[i]);
  return w;
}

inline PoseOf<Wide> widen_pose(const Pose& t) {
  PoseOf<Wide> w;
  for (int i = 0; i < 6; ++i) w[static_cast<std::size_t>(i)] = Wide(t[i]);
  return w;
}

// d f / d t by central differences, step h: truncation error O(h^2 f''') and
// rounding O(1e-100 / h); h = 1e-30 leaves both far below 1e-40.  An output
// angle that crosses the cut at +-pi between t - h and t + h is differenced
// on the branch through t (a jump of 2 pi is no derivative).
template <class F>
JacobianOf<Wide> central_differences(F f, const PoseOf<Wide>& t) {
  const Wide h("1e-30");
  const Wide pi = boost::math::constants::pi<Wide>();
  JacobianOf<Wide> J;
  for (std::size_t j = 0; j < 6; ++j) {
    PoseOf<Wide> plus = t, minus = t;
    plus[j] += h;
    minus[j] -= h;
    const PoseOf<Wide> fp = f(plus), fm = f(minus);
    for (std::size_t i = 0; i < 6; ++i) {
      Wide step = fp[i] - fm[i];
      if (i >= 3 && step > pi) step -= 2 * pi;
      if (i >= 3 && step < -pi) step += 2 * pi;
      J[i][j] = step / (2 * h);
    }
  }
  return J;
}

inline Wide frobenius(const JacobianOf<Wide>& A) {
  Wide s = 0;
  for (const auto& row : A)
    for (const Wide& x : row) s += x * x;
  return sqrt(s);
}

template <class R>
Wide frobenius_difference(const JacobianOf<R>& A, const JacobianOf<Wide>& B) {
  Wide s = 0;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < 6; ++j) {
      const Wide d = Wide(A[i][j]) - B[i][j];
      s += d * d;
    }
  return sqrt(s);
}

}  // namespace ominus::oracle_validation
