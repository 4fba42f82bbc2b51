// sin and cos of a double in double-double, cheaply: from a table at
// multiples of 1/64 and series in the remainder h, |h| <= 1/128, where only
// the first terms need more than double (design in double_double.hpp).
// Terms of the series, with h^2 = hh + hl exactly:
//   sin h = h + ps,  ps = h^3 (-1/6 + h^2/120 - h^4/5040 + h^6/362880)   |ps| < 2^-23
//   cos h = 1 - hh/2 - hl/2 + pc,  pc = h^4 (1/24 - h^2/720 + ...)       |pc| < 2^-32
// truncated where the next term is below 2^-100; the double rounding of ps
// and pc costs ~2^-76.  Then
//   sin x = S0 + C0 sin h + S0 (cos h - 1),  cos x = C0 - S0 sin h + C0 (cos h - 1)
// with S0, C0 the table's, the large products exact (two_product) and the
// rest in double: within ~2^-74 of the exact values.
#include <quadmath.h>

#include <array>
#include <cmath>

#include "ominus/double_double.hpp"

namespace ominus::detail {
namespace {

constexpr int kPerUnit = 64;
constexpr int kLast = static_cast<int>(kDoubleDoubleSinCosRange) * kPerUnit;

using Table = std::array<DoubleDoubleSinCos, 2 * kLast + 1>;

DoubleDouble rounded(__float128 v) {
  const double hi = static_cast<double>(v);
  return {hi, static_cast<double>(v - hi)};
}

const Table& table() {
  static const Table values = [] {
    Table t;
    for (int k = -kLast; k <= kLast; ++k) {
      __float128 s, c;
      sincosq(static_cast<__float128>(k) / kPerUnit, &s, &c);
      t[static_cast<std::size_t>(k + kLast)] = {rounded(s), rounded(c)};
    }
    return t;
  }();
  return values;
}

}  // namespace

DoubleDoubleSinCos double_double_sin_cos(double x) {
  const double k = std::nearbyint(x * kPerUnit);  // x * 64 is exact
  // Exact: x and k/64 lie within 1/128 of each other on x's grid.
  const double h = x - k / kPerUnit;
  const DoubleDoubleSinCos& at = table()[static_cast<std::size_t>(static_cast<int>(k) + kLast)];
  const DoubleDouble S0 = at.s, C0 = at.c;
  const DoubleDouble h2 = two_product(h, h);
  const double hh = h2.hi, hl = h2.lo;
  const double ps = h * hh * (-1.0 / 6 + hh * (1.0 / 120 + hh * (-1.0 / 5040 + hh * (1.0 / 362880))));
  const double pc = hh * hh * (1.0 / 24 + hh * (-1.0 / 720 + hh * (1.0 / 40320 + hh * (-1.0 / 3628800))));
  const double half_hh = -0.5 * hh;  // exact
  const double cos_h_rest = pc - 0.5 * hl;
  const DoubleDouble s = S0 + two_product(C0.hi, h) + two_product(S0.hi, half_hh) +
                         DoubleDouble{C0.lo * h + C0.hi * ps + S0.lo * half_hh + S0.hi * cos_h_rest, 0};
  const DoubleDouble c = C0 - two_product(S0.hi, h) + two_product(C0.hi, half_hh) +
                         DoubleDouble{-S0.lo * h - S0.hi * ps + C0.lo * half_hh + C0.hi * cos_h_rest, 0};
  return {s, c};
}

}  // namespace ominus::detail
