// The double-double tier of analytic's (+) next to the output's lock
// (lib/compose_near_lock.cpp) rests on two primitives: error-free products, and
// sin and cos within ~2^-72 of the exact values.  Both against 113-bit
// libquadmath; and the bound is shown to fail on plain double sin and cos.
#include <gtest/gtest.h>
#include <quadmath.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdint>

#include "ominus/double_double.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus {
namespace {

constexpr double kSinCosBound = 0x1p-70;  // what compose_near_lock.hpp's threshold assumes, with margin

// Uniform over the table's range, and next to its points k/64 (where the
// remainder h changes sign) and next to 0.
rc::Gen<double> angle_in_range() {
  const auto uniform = rc::gen::map(rc::gen::inRange<std::int64_t>(0, std::int64_t{1} << 53), [](std::int64_t k) {
    return kDoubleDoubleSinCosRange * (2 * std::ldexp(static_cast<double>(k), -53) - 1);
  });
  const auto near_table_point = rc::gen::apply(
      [](int k, int exponent, bool below) { return k / 64.0 + (below ? -1 : 1) * std::ldexp(1.0, exponent); },
      rc::gen::inRange(-255, 256), rc::gen::inRange(-60, -7), rc::gen::arbitrary<bool>());
  const auto tiny = rc::gen::map(rc::gen::inRange(-1074, -7), [](int e) { return std::ldexp(1.0, e); });
  return rc::gen::oneOf(uniform, near_table_point, tiny);
}

double error_of(const DoubleDouble& v, __float128 exact) {
  return static_cast<double>(fabsq((static_cast<__float128>(v.hi) + v.lo) - exact));
}

RC_GTEST_PROP(DoubleDouble, SinCosWithinItsBound, ()) {
  const double x = *angle_in_range();
  const DoubleDoubleSinCos v = double_double_sin_cos(x);
  __float128 s, c;
  sincosq(x, &s, &c);
  RC_LOG() << "x = " << x << ": errors " << error_of(v.s, s) << ", " << error_of(v.c, c) << "\n";
  RC_ASSERT(error_of(v.s, s) <= kSinCosBound);
  RC_ASSERT(error_of(v.c, c) <= kSinCosBound);
}

// The bound says something: glibc's correctly rounded doubles exceed it.
TEST(DoubleDouble, PlainDoublesMissTheBound) {
  int missed = 0;
  for (int k = 1; k <= 100; ++k) {
    const double x = k / 25.0 - 2;
    __float128 s, c;
    sincosq(x, &s, &c);
    missed += error_of({std::sin(x), 0}, s) > kSinCosBound || error_of({std::cos(x), 0}, c) > kSinCosBound;
  }
  EXPECT_GE(missed, 95);
}

RC_GTEST_PROP(DoubleDouble, ProductsAreExact, (double a, double b)) {
  RC_PRE(std::isfinite(a) && std::isfinite(b) && std::abs(a) < 1e150 && std::abs(b) < 1e150);
  RC_PRE(std::abs(a * b) > 1e-290 || a * b == 0);  // no underflow
  const DoubleDouble p = two_product(a, b);
  RC_ASSERT(static_cast<__float128>(p.hi) + p.lo == static_cast<__float128>(a) * b);
}

RC_GTEST_PROP(DoubleDouble, SumsAreExact, (double a, double b)) {
  RC_PRE(std::isfinite(a) && std::isfinite(b) && std::isfinite(a + b));
  const DoubleDouble s = two_sum(a, b);
  RC_ASSERT(static_cast<__float128>(s.hi) + s.lo == static_cast<__float128>(a) + b);
}

}  // namespace
}  // namespace ominus
