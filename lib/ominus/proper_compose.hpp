// t1 (+) t2 of the proper-Euler core, extrinsic 'zyz' (docs/design.md §13):
// t = [x y z a1 a2 a3], R = Rz(a3) Ry(a2) Rz(a1), with J1 = d/dt1 and
// J2 = d/dt2, accurate at every distance c' = sin(a2') to the output's lock.
//
// With t1's angles (a1, b1, g1) and t2's (a2, b2, g2),
//   R3 = Rz(g1) M Rz(a2),   M = Ry(b1) Rz(d) Ry(b2),   d = a1 + g2,
// and the outer rotations keep the lengths that vanish at lock: the third
// column of R3 is Rz(g1) M e_z, its third row e_z^T M Rz(a2).  M's four
// entries that decide the output (M_xz, M_yz, M_zx, M_zy, each O(c')) are
// written as sums of products that are each O(c') on every lock family, of
// factors taken accurately relative to themselves (docs/design.md §13.3): no extended
// precision, at any c' down to the smallest double.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "ominus/euler.hpp"
#include "ominus/inverse_rotation.hpp"
#include "ominus/lanes.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/pose.hpp"
#include "ominus/proper_euler.hpp"
#include "ominus/sequence.hpp"
#include "ominus/simd.hpp"
#include "ominus/transcendentals.hpp"

namespace ominus::detail {

// What the output angles and J's angle rows are taken from (docs/design.md §13.3).
template <class S>
struct ProperLockEntriesOf {
  S xz, yz, zx, zy, zz;  // of M = Ry(b1) Rz(d) Ry(b2)
  SinCosOf<S> d, b1, b2;
};

// With C^2 = cos^2(d / 2) = (1 + cos d) / 2 and S^2 = sin^2(d / 2) = (1 - cos d) / 2,
//   M_xz =  C^2 sin(b1 + b2) + S^2 sin(b1 - b2),   M_yz = sin d sin b2,
//  -M_zx =  C^2 sin(b1 + b2) - S^2 sin(b1 - b2),   M_zy = sin d sin b1,
//   M_zz =  C^2 cos(b1 + b2) + S^2 cos(b1 - b2).
// Both terms of M_xz are (M_xz -+ M_zx) / 2, so each is at most c': the sums
// do not cancel beyond c'.  d = a1 + g2 and b1 +- b2 are formed exactly and
// reduced modulo pi (sincos_of_exact_sum_wide), so their sines are accurate
// relative to themselves next to a multiple of pi, where lock is; C^2 and
// S^2 are halves_of(cos d, sin d), as P and M of rotation_entries.
template <class S>
ProperLockEntriesOf<S> proper_lock_entries_from(const SinCosOf<S>& d, const SinCosOf<S>& sum,
                                                const SinCosOf<S>& difference, const SinCosOf<S>& sb1,
                                                const SinCosOf<S>& sb2) {
  const auto [C2, S2] = rotation_detail::halves_of(d.c, d.s);
  return {C2 * sum.s + S2 * difference.s,
          d.s * sb2.s,
          -(C2 * sum.s - S2 * difference.s),
          d.s * sb1.s,
          C2 * sum.c + S2 * difference.c,
          d,
          sb1,
          sb2};
}
template <class Math = OneAtATime, class S>
ProperLockEntriesOf<S> proper_lock_entries(const S& a1, const S& b1, const S& g2, const S& b2) {
  const SinCosOf<S> d = rotation_detail::sincos_of_exact_sum_wide<Math>(a1, g2);
  const SinCosOf<S> sum = rotation_detail::sincos_of_exact_sum_wide<Math>(b1, b2);
  const SinCosOf<S> difference = rotation_detail::sincos_of_exact_sum_wide<Math>(b1, -b2);
  const SinCosOf<S> sb1 = Math::sin_cos_of(b1), sb2 = Math::sin_cos_of(b2);
  return proper_lock_entries_from(d, sum, difference, sb1, sb2);
}

// What (+) starts from: the sines and cosines of t1's g1, a1 and t2's a2,
// and the lock entries.
template <class S>
struct ProperComposeSinesOf {
  SinCosOf<S> g1, a2, a1;
  ProperLockEntriesOf<S> e;
};

// A Math that takes four sine-cosine pairs in one call (vector_math.hpp's FourLanes).
template <class Math>
concept TakesFourSinCos = requires(double a) {
  Math::sin_cos_of(a, a, a, a);
};

// For one pose with such a Math, the eight pairs in two calls rather than
// six: t1's three angles with b1, then b2 with the rests of the three exact
// sums, where all three sums are below 2^30 (where sincos_of_exact_sum_wide
// is the rest's sine and cosine turned by k pi).  Each lane's result depends
// on its own argument only (sin_cos_lane_by_lane), so the values are those of
// proper_lock_entries; elsewhere, and on lanes, proper_lock_entries itself.
template <class Math, class S>
ProperComposeSinesOf<S> proper_compose_sines(const PoseOf<S>& t1, const PoseOf<S>& t2) {
  if constexpr (TakesFourSinCos<Math> && std::is_same_v<S, double>) {
    using rotation_detail::rest_of_exact_sum, rotation_detail::turned_by_k_pi, std::abs;
    const auto d = rest_of_exact_sum(t1[3], t2[5]);
    const auto sum = rest_of_exact_sum(t1[4], t2[4]), difference = rest_of_exact_sum(t1[4], -t2[4]);
    if (abs(d.sum.value) < 0x1p30 && abs(sum.sum.value) < 0x1p30 && abs(difference.sum.value) < 0x1p30) {
      const auto [g1, a2, a1, b1] = Math::sin_cos_of(t1[5], t2[3], t1[3], t1[4]);
      const auto [b2, of_d, of_sum, of_difference] = Math::sin_cos_of(t2[4], d.rest, sum.rest, difference.rest);
      return {g1, a2, a1,
              proper_lock_entries_from(turned_by_k_pi(of_d, d.k_odd), turned_by_k_pi(of_sum, sum.k_odd),
                                       turned_by_k_pi(of_difference, difference.k_odd), b1, b2)};
    }
  }
  const auto [g1, a2, a1] = Math::sin_cos_of(t1[5], t2[3], t1[3]);
  return {g1, a2, a1, proper_lock_entries<Math>(t1[3], t1[4], t2[5], t2[4])};
}

namespace proper_compose_detail {

// The rotation about z at exact lock, where M = Ry(0 or pi) Rz(m1) and R3's
// top-left block is Rz(g1) M Rz(a2) restricted to x, y (docs/design.md §13.2):
// the (y, x) and (y, y) entries whose atan2 is the angle, in either case.
template <class S>
std::array<S, 2> lock_angle_arguments(const ProperLockEntriesOf<S>& e, const SinCosOf<S>& g1, const SinCosOf<S>& a2) {
  const S cos_d = e.d.c, sin_d = e.d.s;
  // M's top-left block: Ry(b1) Rz(d) Ry(b2) restricted to x, y.
  const S xx = e.b1.c * cos_d * e.b2.c - e.b1.s * e.b2.s, xy = -e.b1.c * sin_d;
  const S yx = sin_d * e.b2.c, yy = cos_d;
  // Rows by Rz(g1), then columns by Rz(a2): only row y is needed.
  const S ryx = g1.s * xx + g1.c * yx, ryy = g1.s * xy + g1.c * yy;
  return {ryx * a2.c + ryy * a2.s, ryy * a2.c - ryx * a2.s};
}

// |(x, y)| of two entries of a rotation (at most 1 in magnitude), to within
// an ulp at any size: scaled by 2^600 (exactly) when both are below 2^-500,
// so that their squares never underflow.  The same arithmetic on double and on
// lanes (glibc's hypot has no vector form), so one pair gives its lane's bits.
template <class S>
S length_of(const S& x, const S& y) {
  using std::abs;
  using std::sqrt;
  const S larger = select(abs(x) > abs(y), abs(x), abs(y));
  const auto small = larger < 0x1p-500;
  const S scale = select(small, S(0x1p600), S(1.0));
  const S xs = x * scale, ys = y * scale;
  // Times 2^-600 rather than over 2^600: the same exact quotient, so the same
  // rounding, without a division.
  return sqrt(xs * xs + ys * ys) * select(small, S(0x1p-600), S(1.0));
}

}  // namespace proper_compose_detail

template <class S>
struct ProperComposeOf {
  PoseOf<S> pose;
  S cos_pitch;  // sin(a2'), clamped to 1: 0 exactly at lock
};

// t1 (+) t2 of core 'zyz' poses over S (double, or a vector of lanes in the
// SIMD kernels) and the transcendentals' policy Math, for finite input only
// (the caller gives non-finite input its NaNs).  put1(row, column, value)
// receives every entry of J1 when with_J1, put2 J2's when with_J2; at lock
// (c' = 0) their angle rows are NaN, a3' = 0 and a1' the rotation about z
// (docs/design.md §12.3).
template <class Math, class S, class Put1, class Put2>
ProperComposeOf<S> proper_compose_of(const PoseOf<S>& t1, const PoseOf<S>& t2, bool with_J1, bool with_J2, Put1&& put1,
                                     Put2&& put2) {
  const ProperComposeSinesOf<S> sines = proper_compose_sines<Math>(t1, t2);
  const SinCosOf<S>&g1 = sines.g1, &a2 = sines.a2, &a1 = sines.a1;
  const ProperLockEntriesOf<S>& e = sines.e;

  // R3's third column Rz(g1) M e_z and third row e_z^T M Rz(a2), rotated in
  // double: errors ~u of their lengths c', angles off by ~u.
  const S column_x = g1.c * e.xz - g1.s * e.yz, column_y = g1.s * e.xz + g1.c * e.yz;
  const S row_x = e.zx * a2.c + e.zy * a2.s, row_y = e.zy * a2.c - e.zx * a2.s;
  const S c_column = proper_compose_detail::length_of(e.xz, e.yz);
  const S c_row = proper_compose_detail::length_of(e.zx, e.zy);
  const auto at_lock = c_column == 0.0;
  const std::array<S, 2> lock = proper_compose_detail::lock_angle_arguments(e, g1, a2);

  const Matrix3<S> R1 = proper_rotation_from_sines_cosines(a1.s, a1.c, e.b1.s, e.b1.c, g1.s, g1.c);
  const Vector3<S> v = multiply(R1, Vector3<S>{t2[0], t2[1], t2[2]});
  const std::array<S, 3> angle = Math::atan2_of(std::array<S, 3>{c_column, select(at_lock, lock[0], row_y), column_y},
                                                std::array<S, 3>{e.zz, select(at_lock, lock[1], -row_x), column_x});
  ProperComposeOf<S> r;
  r.pose = {v[0] + t1[0], v[1] + t1[1], v[2] + t1[2]};
  r.pose[3] = canonical_angle(angle[1]);
  r.pose[4] = angle[0];
  r.pose[5] = select(at_lock, S(0.0), canonical_angle(angle[2]));
  r.cos_pitch = select(c_column > 1.0, S(1.0), c_column);  // sin(a2') (docs/design.md §13.1); can round past 1
  if (!with_J1 && !with_J2) return r;

  // J's angle rows (docs/design.md §13.4): m3 = a3' - g1 and m1 = a1' - a2
  // are the angles of M's third column and row, their sines and cosines
  // ratios of the entries; cos a2' is M_zz.
  const S nan(std::numeric_limits<double>::quiet_NaN());
  const S inv_c = select(at_lock, nan, 1 / c_column), cos_a2 = e.zz;
  const S s3 = e.yz / c_column, c3 = e.xz / c_column;  // of m3
  const S s1 = e.zy / c_row, c1 = -e.zx / c_row;       // of m1
  // The angle rows' entries, NaN at lock.
  const auto angle_entry = [&](const S& value) { return select(at_lock, nan, value); };
  const S zero(0.0), one(1.0);
  if (with_J1) {
    // d p3 / d angles1 = [e_k] x v over the columns of E_s(t1): R1 e_z,
    // Rz(g1) e_y = (-sin g1, cos g1, 0), e_z.
    const S ax = R1[0][2], ay = R1[1][2], az = R1[2][2];
    const std::array<std::array<S, 6>, 6> J{{
        {one, zero, zero, ay * v[2] - az * v[1], g1.c * v[2], -v[1]},
        {zero, one, zero, az * v[0] - ax * v[2], g1.s * v[2], v[0]},
        {zero, zero, one, ax * v[1] - ay * v[0], -(g1.s * v[1]) - g1.c * v[0], zero},
        {zero, zero, zero, c3 * e.b1.s * inv_c, s3 * inv_c, zero},
        {zero, zero, zero, -s3 * e.b1.s, c3, zero},
        {zero, zero, zero, e.b1.c - cos_a2 * (c3 * e.b1.s * inv_c), -cos_a2 * (s3 * inv_c), one},
    }};
    // Unrolled, so that the row and column a sink receives are constants (a
    // sequence's one-pose entry folds its places and signs).
#pragma GCC unroll 6
    for (int row = 0; row < 6; ++row)
#pragma GCC unroll 6
      for (int column = 0; column < 6; ++column) {
        const S& value = J[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)];
        put1(row, column, row < 3 ? value : angle_entry(value));
      }
  }
  if (with_J2) {
    const std::array<std::array<S, 3>, 3> J{{
        {one, -cos_a2 * (s1 * inv_c), e.b2.c - cos_a2 * (c1 * e.b2.s * inv_c)},
        {zero, c1, -s1 * e.b2.s},
        {zero, s1 * inv_c, c1 * e.b2.s * inv_c},
    }};
    // Unrolled, as J1's.
#pragma GCC unroll 6
    for (int row = 0; row < 6; ++row)
#pragma GCC unroll 6
      for (int column = 0; column < 6; ++column) {
        const auto r_ = static_cast<std::size_t>(row), c_ = static_cast<std::size_t>(column);
        if (row < 3)
          put2(row, column, column < 3 ? R1[r_][c_] : zero);
        else
          put2(row, column, angle_entry(column < 3 ? zero : J[r_ - 3][c_ - 3]));
      }
  }
  return r;
}

// t1 (+) t2 for core 'zyz' poses (any finite angles), the Jacobians if asked
// for; invalid_input with NaN outputs for non-finite input.  At the SIMD
// levels above scalar one pair goes through simd's batch (one lane: the
// kernel's transcendentals, bit for bit what the pair gives in any batch);
// at the scalar level through glibc's.
inline PoseResult proper_core_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  if (!all_finite(t1) || !all_finite(t2)) {
    if (J2 != nullptr) invalid_input_result(J2);
    return invalid_input_result(J1);
  }
  PoseResult r;
  if (::ominus::simd::active_level() != ::ominus::simd::Level::scalar) {
    ::ominus::simd::ComposeRows rows{};
    for (std::size_t k = 0; k < 6; ++k) {
      const auto index = static_cast<Eigen::Index>(k);
      rows.t1[k] = t1.data() + index, rows.t2[k] = t2.data() + index, rows.pose[k] = r.pose.data() + index;
    }
    rows.cos_pitch = &r.cos_pitch;
    rows.status = &r.status;
    for (std::size_t k = 0; k < 36; ++k) {
      const std::size_t column_major = 6 * (k % 6) + k / 6;  // entry (k / 6, k % 6)
      if (J1 != nullptr) rows.J1[k] = J1->data() + column_major;
      if (J2 != nullptr) rows.J2[k] = J2->data() + column_major;
    }
    ::ominus::simd::compose_rows(rows, 1, kZyz);
    return r;
  }
  const PoseOf<double> a{t1[0], t1[1], t1[2], t1[3], t1[4], t1[5]}, b{t2[0], t2[1], t2[2], t2[3], t2[4], t2[5]};
  const auto into = [](Jacobian* J) { return [J](int row, int column, double value) { (*J)(row, column) = value; }; };
  const ProperComposeOf<double> core =
      proper_compose_of<OneAtATime>(a, b, J1 != nullptr, J2 != nullptr, into(J1), into(J2));
  for (Eigen::Index k = 0; k < 6; ++k) r.pose[k] = core.pose[static_cast<std::size_t>(k)];
  r.cos_pitch = core.cos_pitch;
  r.status = core.cos_pitch > 0 ? Status::ok : Status::singular;
  return r;
}

}  // namespace ominus::detail
