// Forward-mode dual numbers: a value and its N partial derivatives, over any
// real scalar S.  Used by the oracle (S = 113-bit float) so that its
// derivatives come from the chain rule applied by the machine, independently
// of any hand-derived Jacobian.
#pragma once

#include <array>
#include <cmath>

#include "ominus/euler.hpp"

namespace ominus::detail {

template <class S, int N>
struct Dual {
  S value{};
  std::array<S, N> d{};  // d[i] = d value / d input_i

  Dual() = default;
  Dual(const S& v) : value(v) {}  // NOLINT: constants convert implicitly
  Dual(int v) : value(v) {}       // NOLINT: for literals such as 2 * pi

  static Dual variable(const S& v, int index) {
    Dual x(v);
    x.d[static_cast<std::size_t>(index)] = S(1);
    return x;
  }
};

namespace dual_detail {
// result.d = a * x.d + b * y.d, the chain rule of a binary operation.
template <class S, int N>
Dual<S, N> chain(const S& value, const S& a, const Dual<S, N>& x, const S& b, const Dual<S, N>& y) {
  Dual<S, N> r(value);
  for (int i = 0; i < N; ++i) r.d[i] = a * x.d[i] + b * y.d[i];
  return r;
}
template <class S, int N>
Dual<S, N> chain(const S& value, const S& a, const Dual<S, N>& x) {
  Dual<S, N> r(value);
  for (int i = 0; i < N; ++i) r.d[i] = a * x.d[i];
  return r;
}
}  // namespace dual_detail

template <class S, int N>
Dual<S, N> operator+(const Dual<S, N>& x, const Dual<S, N>& y) {
  return dual_detail::chain(x.value + y.value, S(1), x, S(1), y);
}
template <class S, int N>
Dual<S, N> operator-(const Dual<S, N>& x, const Dual<S, N>& y) {
  return dual_detail::chain(x.value - y.value, S(1), x, S(-1), y);
}
template <class S, int N>
Dual<S, N> operator-(const Dual<S, N>& x) {
  return dual_detail::chain(-x.value, S(-1), x);
}
template <class S, int N>
Dual<S, N> operator*(const Dual<S, N>& x, const Dual<S, N>& y) {
  return dual_detail::chain(x.value * y.value, y.value, x, x.value, y);
}
template <class S, int N>
Dual<S, N> operator/(const Dual<S, N>& x, const Dual<S, N>& y) {
  const S q = x.value / y.value;
  return dual_detail::chain(q, S(1) / y.value, x, -q / y.value, y);
}
template <class S, int N>
Dual<S, N> operator*(int k, const Dual<S, N>& x) {
  return dual_detail::chain(S(k) * x.value, S(k), x);
}

template <class S, int N>
Dual<S, N> sin(const Dual<S, N>& x) {
  using std::cos;
  using std::sin;
  return dual_detail::chain(S(sin(x.value)), S(cos(x.value)), x);
}
template <class S, int N>
Dual<S, N> cos(const Dual<S, N>& x) {
  using std::cos;
  using std::sin;
  return dual_detail::chain(S(cos(x.value)), S(-sin(x.value)), x);
}
// d sqrt(u) = du / (2 sqrt(u)); infinite at u = 0, where callers report a singular status.
template <class S, int N>
Dual<S, N> sqrt(const Dual<S, N>& x) {
  using std::sqrt;
  const S r = sqrt(x.value);
  return dual_detail::chain(r, S(1) / (2 * r), x);
}
// Eq. 2 of the paper (docs/design.md §4.2): d atan2(y, x) = (x dy - y dx) / (x^2 + y^2).
template <class S, int N>
Dual<S, N> atan2(const Dual<S, N>& y, const Dual<S, N>& x) {
  using std::atan2;
  const S r2 = x.value * x.value + y.value * y.value;
  return dual_detail::chain(S(atan2(y.value, x.value)), x.value / r2, y, -y.value / r2, x);
}

template <class S, int N>
struct ScalarTraits<Dual<S, N>> {
  static Dual<S, N> pi() { return Dual<S, N>(ScalarTraits<S>::pi()); }
  static const S& value(const Dual<S, N>& x) { return ScalarTraits<S>::value(x.value); }
};

}  // namespace ominus::detail
