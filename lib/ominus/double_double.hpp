// Double-double numbers: a value as the unevaluated sum hi + lo of two
// doubles (~106 bits), from error-free sums (TwoSum) and products (FMA where
// the target has it, else Dekker's split).  Addition is the "sloppy" one: its
// error is ~2^-106 of the operands' magnitudes, not of the result's, which is
// all compose_near_lock needs (sums of O(1) products that are accurate in absolute
// terms); it costs half of the accurate one.
#pragma once

#include <cmath>

namespace ominus::detail {

struct DoubleDouble {
  double hi = 0, lo = 0;

  explicit operator double() const { return hi + lo; }
};

// s + e = a + b exactly.
inline DoubleDouble two_sum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
// The same when |a| >= |b| (or a == 0).
inline DoubleDouble fast_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}
// p + e = a * b exactly (barring underflow).
inline DoubleDouble two_product(double a, double b) {
  const double p = a * b;
#ifdef __FMA__
  return {p, __builtin_fma(a, b, -p)};
#else
  const auto split = [](double x) {
    const double t = 134217729.0 * x;  // 2^27 + 1
    const double high = t - (t - x);
    return DoubleDouble{high, x - high};
  };
  const DoubleDouble x = split(a), y = split(b);
  return {p, ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo};
#endif
}

inline DoubleDouble operator-(const DoubleDouble& a) { return {-a.hi, -a.lo}; }
inline DoubleDouble operator+(const DoubleDouble& a, const DoubleDouble& b) {
  const DoubleDouble s = two_sum(a.hi, b.hi);
  return fast_two_sum(s.hi, s.lo + (a.lo + b.lo));
}
inline DoubleDouble operator-(const DoubleDouble& a, const DoubleDouble& b) { return a + -b; }
inline DoubleDouble operator*(const DoubleDouble& a, const DoubleDouble& b) {
  const DoubleDouble p = two_product(a.hi, b.hi);
  return fast_two_sum(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

// sin x and cos x for |x| <= kDoubleDoubleSinCosRange, each within ~2^-72
// (absolute) of the exact values: x = k/64 + h, |h| <= 1/128 exactly, the
// sine and cosine of k/64 from a table (113-bit sincosq, rounded to
// double-double once) and those of h from short series (double_double_sin_cos.cpp).
inline constexpr double kDoubleDoubleSinCosRange = 4;
struct DoubleDoubleSinCos {
  DoubleDouble s, c;
};
DoubleDoubleSinCos double_double_sin_cos(double x);

}  // namespace ominus::detail
