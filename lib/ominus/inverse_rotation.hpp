// The entries of R = Rz(phi) Ry(theta) Rx(psi), computed so that the ones that
// vanish at the output's gimbal lock (n_x, o_x, a_y, a_z: those that decide the
// output angles and cos(theta')) keep a small *relative* error there.
//
// The plain products (eq. 8 of the paper; docs/design.md §5) cancel: next to lock o_x = c_phi s_theta s_psi -
// s_phi c_psi is a difference of O(1) terms, so its absolute error u becomes a
// relative error u / c' (c' = cos(theta')).  The output is at lock only on two
// families of inputs (a = R e_z = +-e_x needs c_psi c_theta = 0):
//   theta = +-pi/2 with phi -+ psi = 0 or pi, or psi = +-pi/2 with phi = +-pi/2.
// Rewritten with P = (1 + s_theta)/2, M = (1 - s_theta)/2 and the sines and
// cosines of psi +- phi,
//   o_x =  P S-  - M S+        o_y = P C-  + M C+
//   a_x =  P C-  - M C+        a_y = -P S- - M S+
// (S+- = sin(psi +- phi), C+- = cos(psi +- phi)), each small entry is a sum of
// two products that are both small on either family, and each product is
// accurate to a few ulps: the smaller of P, M is c_theta^2 / (4 * larger), and
// psi +- phi is formed exactly (two-sum) and reduced modulo pi in
// double-double before its sine is taken.
#pragma once

#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>

#include "ominus/angular_rates.hpp"
#include "ominus/lanes.hpp"
#include "ominus/transcendentals.hpp"

namespace ominus::detail {

// Written once for S = double and for vectors of lanes (simd_*.hpp): branches
// on a lane's value are selects, and a rarely needed form is computed only
// when some lane needs it.
template <class S>
struct RotationEntriesOf {
  S nx, ny, nz;  // first column n
  S ox, oy, oz;  // second column o
  S ax, ay, az;  // third column a
};
using RotationEntries = RotationEntriesOf<double>;

// |a_x| above which the cancellation-free form is used (docs/design.md §5.2).
// Below it the plain products are as accurate as the other entries; above it
// their error grows as u / c'.  A lower threshold sends more poses, and more
// vectors of lanes, down the longer form; a higher one lets the plain products'
// error show in the accuracy by decade of 1 - |a_x|, which judges a change.
inline constexpr double kNearLockAx = 0.97;

namespace rotation_detail {
// pi = kPi[0] + ... + kPi[4] to 149 bits (Cody-Waite).  The first four have 23
// significant bits, so k * kPi[i] is exact for |k| < 2^30 without an fma.
inline constexpr double kPi[5] = {0x1.921fb4p+1, 0x1.4442dp-23, 0x1.846988p-47, 0x1.8cc518p-71, -0x1.fc8f8cbb5bf6cp-96};
inline constexpr double kInversePi = 0x1.45f306dc9c883p-2;  // 1 / pi rounded

template <class S>
struct Sum {
  S value, error;  // value + error = a + b exactly (Knuth's two-sum)
};
template <class S>
Sum<S> two_sum(const S& a, const S& b) {
  const S s = a + b, b_virtual = s - a;
  return {s, (a - (s - b_virtual)) + (b - b_virtual)};
}

// (1 + c) / 2 and (1 - c) / 2 of an angle's cosine c and sine s, each
// accurate relative to itself: the smaller one as s^2 / (2 (1 +- c)), which
// does not cancel (P and M below; cos^2 and sin^2 of a half angle).
template <class S>
struct HalvesOf {
  S plus, minus;  // (1 + c) / 2, (1 - c) / 2
};
template <class S>
HalvesOf<S> halves_of(const S& c, const S& s) {
  const S s2 = s * s;
  const auto positive = c >= 0;
  return {select(positive, (1 + c) / 2, s2 / (2 * (1 - c))), select(positive, s2 / (2 * (1 + c)), (1 - c) / 2)};
}

// sin and cos of x + y, accurate relative to the result even where it
// vanishes (x + y next to a multiple of pi, which is where gimbal lock is).
// x + y = s + e exactly; s = k pi + r, k the integer nearest s / pi (so
// |r| <= pi/2 + a few ulps), with s - k kPi[0] exact (Sterbenz), the
// other products exact but the last, and the small rest summed with
// compensation, so r carries an error ~u |r| + u^2 |k| 1e-28 at most.  For
// |x + y| >= 2^30 the sum's rounding e enters as sin(s) cos(e) + cos(s) sin(e),
// whose cancellation costs u^2 |x + y| absolute.  Where x + y overflows, the
// angle-addition formula: absolute errors of a few u (no accuracy is claimed
// for angles beyond 2^50 rad anyway).
template <class Math, class S>
SinCosOf<S> sincos_of_exact_sum(const S& x, const S& y) {
  using std::abs;
  const Sum<S> sum = two_sum(x, y);
  const auto reducible = abs(sum.value) < 0x1p30;
  // 1 / pi, not 1 / kPi[0]: the two differ by 5e-8 relative, which for
  // |s| > 2^25 would pick a k off by one or more and leave |r| ~ |k| 1.5e-7.
  const S k = round_to_integer(sum.value * kInversePi);
  S r = sum.value - k * kPi[0], compensation = 0;
  for (const S term : {-k * kPi[1], -k * kPi[2], -k * kPi[3], -k * kPi[4], sum.error}) {
    const Sum<S> step = two_sum(r, term);
    r = step.value;
    compensation += step.error;
  }
  r += compensation;
  const auto k_odd = round_to_integer(k * 0.5) != k * 0.5;
  // (r of a lane that is not reducible is not used: 0 spares a vector sine the work.)
  const SinCosOf<S> reduced = Math::sin_cos_of(select(reducible, r, S(0.0)));
  SinCosOf<S> result{select(k_odd, -reduced.s, reduced.s), select(k_odd, -reduced.c, reduced.c)};
  if (all_lanes(reducible)) return result;
  const auto finite_sum = abs(sum.value) <= std::numeric_limits<double>::max();
  const SinCosOf<S> of_value = Math::sin_cos_of(select(finite_sum, sum.value, S(0.0)));
  const SinCosOf<S> of_error = Math::sin_cos_of(select(finite_sum, sum.error, S(0.0)));
  SinCosOf<S> large{of_value.s * of_error.c + of_value.c * of_error.s,
                    of_value.c * of_error.c - of_value.s * of_error.s};
  if (!all_lanes(finite_sum)) {  // x + y overflows (both near the largest double): angle addition
    const SinCosOf<S> of_x = Math::sin_cos_of(x), of_y = Math::sin_cos_of(y);
    large.s = select(finite_sum, large.s, of_x.s * of_y.c + of_x.c * of_y.s);
    large.c = select(finite_sum, large.c, of_x.c * of_y.c - of_x.s * of_y.s);
  }
  result.s = select(reducible, result.s, large.s);
  result.c = select(reducible, result.c, large.c);
  return result;
}
// sincos_of_exact_sum's reduction without the sine, for |s| < 2^30: the rest
// r and whether k is odd, for a caller that takes the sines of several rests
// in one call (the proper-Euler core's (+) on one pose).  sincos_of_exact_sum
// keeps its own copy: it is inlined into the 'xyz' kernels, whose schedule
// moves when it calls this.
template <class S>
struct ExactSumRestOf {
  Sum<S> sum;  // x + y = s + e
  S rest;      // r = s - k pi + e
  decltype(std::declval<S>() != std::declval<S>()) k_odd;
};
template <class S>
ExactSumRestOf<S> rest_of_exact_sum(const S& x, const S& y) {
  const Sum<S> sum = two_sum(x, y);
  const S k = round_to_integer(sum.value * kInversePi);
  S r = sum.value - k * kPi[0], compensation = 0;
  for (const S term : {-k * kPi[1], -k * kPi[2], -k * kPi[3], -k * kPi[4], sum.error}) {
    const Sum<S> step = two_sum(r, term);
    r = step.value;
    compensation += step.error;
  }
  r += compensation;
  return {sum, r, round_to_integer(k * 0.5) != k * 0.5};
}
// sin and cos of x + y = k pi + r from those of r, as sincos_of_exact_sum turns them.
template <class S, class Mask>
SinCosOf<S> turned_by_k_pi(const SinCosOf<S>& reduced, const Mask& k_odd) {
  return {select(k_odd, -reduced.s, reduced.s), select(k_odd, -reduced.c, reduced.c)};
}

// a b = value + error exactly (Dekker's product: no fma, so any lane type).
template <class S>
Sum<S> two_product(const S& a, const S& b) {
  constexpr double kSplit = 0x1p27 + 1;
  const S ca = a * kSplit, cb = b * kSplit;
  const S a_high = ca - (ca - a), b_high = cb - (cb - b);
  const S a_low = a - a_high, b_low = b - b_high;
  const S p = a * b;
  return {p, ((a_high * b_high - p) + a_high * b_low + a_low * b_high) + a_low * b_low};
}

// The small rest r = s - k pi + e of x + y = s + e, summed with compensation.
template <class S>
S compensated_rest(S r, std::initializer_list<S> terms) {
  S compensation = 0;
  for (const S term : terms) {
    const Sum<S> step = two_sum(r, term);
    r = step.value;
    compensation += step.error;
  }
  return r + compensation;
}

// sincos_of_exact_sum, also accurate relative to the result for 2^30 <= |x
// + y| < 2^52, where that one uses angle addition: for the proper-Euler
// core, whose sums of angles include a turn of t2 taken whole.  A function
// of its own, so that the 'xyz' kernels keep their instructions.  In those
// lanes the same reduction, with the products k kPi[i] (no longer exact)
// each split into two doubles (two_product) and twice the terms in the rest.
template <class Math, class S>
SinCosOf<S> sincos_of_exact_sum_wide(const S& x, const S& y) {
  using std::abs;
  SinCosOf<S> result = sincos_of_exact_sum<Math>(x, y);
  const Sum<S> sum = two_sum(x, y);
  // 2^30 <= |s| < 2^52 (the reducible lanes are moved out of the range, not masked: any lane type).
  const auto wide = select(abs(sum.value) < 0x1p30, S(0x1p53), abs(sum.value)) < 0x1p52;
  if (!any_lane(wide)) return result;
  // 0 in the other lanes, where round_to_integer may not round s / pi.
  const S s_wide = select(wide, sum.value, S(0.0));
  const S k = round_to_integer(s_wide * kInversePi);
  const Sum<S> p0 = two_product(k, S(kPi[0])), p1 = two_product(k, S(kPi[1]));
  const Sum<S> p2 = two_product(k, S(kPi[2])), p3 = two_product(k, S(kPi[3]));
  const S r = compensated_rest(s_wide - p0.value, {-p0.error, -p1.value, -p1.error, -p2.value, -p2.error, -p3.value,
                                                   -p3.error, -k * kPi[4], select(wide, sum.error, S(0.0))});
  const auto k_odd = round_to_integer(k * 0.5) != k * 0.5;
  const SinCosOf<S> reduced = Math::sin_cos_of(r);
  result.s = select(wide, select(k_odd, -reduced.s, reduced.s), result.s);
  result.c = select(wide, select(k_odd, -reduced.c, reduced.c), result.c);
  return result;
}
}  // namespace rotation_detail

// R's entries from the angles and their sines and cosines (Math: the
// transcendentals of the rare cancellation-free form).
template <class Math = OneAtATime, class S>
RotationEntriesOf<S> rotation_entries(const S& roll, const S& yaw, SinCosOf<S> r, SinCosOf<S> p, SinCosOf<S> y) {
  using std::abs;
  RotationEntriesOf<S> e;
  e.nx = y.c * p.c;
  e.ny = y.s * p.c;
  e.nz = -p.s;
  e.oz = p.c * r.s;
  e.az = p.c * r.c;
  e.ax = y.c * p.s * r.c + y.s * r.s;
  e.ox = y.c * p.s * r.s - y.s * r.c;
  e.oy = y.s * p.s * r.s + y.c * r.c;
  e.ay = y.s * p.s * r.c - y.c * r.s;
  const auto plain = abs(e.ax) <= kNearLockAx;
  if (all_lanes(plain)) return e;
  const SinCosOf<S> plus = rotation_detail::sincos_of_exact_sum<Math>(roll, yaw);
  const SinCosOf<S> minus = rotation_detail::sincos_of_exact_sum<Math>(roll, -yaw);
  const auto [P, M] = rotation_detail::halves_of(p.s, p.c);
  e.ox = select(plain, e.ox, P * minus.s - M * plus.s);
  e.oy = select(plain, e.oy, P * minus.c + M * plus.c);
  e.ax = select(plain, e.ax, P * minus.c - M * plus.c);
  e.ay = select(plain, e.ay, -P * minus.s - M * plus.s);
  return e;
}

}  // namespace ominus::detail
