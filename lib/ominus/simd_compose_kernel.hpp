// The (+) kernel of the SIMD implementation: the closed form of
// compose_form.hpp and the output of compose_near_lock.hpp on vectors of pairs,
// written once over the lane type V of simd_kernel.hpp and instantiated per
// instruction set beside the (-)t kernel.  Lanes whose output is near lock
// (c3 < kComposeExtendedBelowCosPitch: a small share of random pairs) get their
// entries in double-double or 113 bits one lane at a time, as analytic does
// for one pair, so that every lane gives what analytic gives for its pair.
#pragma once

#include <array>
#include <cstddef>
#include <limits>

#include "ominus/compose_near_lock.hpp"
#include "ominus/simd_kernel.hpp"

namespace ominus::detail::simd {

using namespace ::ominus::simd;  // the public rows and levels the kernels serve

namespace kernel_detail {

namespace {  // internal linkage, as in simd_kernel.hpp

// The fields of output entries, in one order, for moving them lane by lane.
template <class S>
std::array<S*, 10> fields_of(OutputEntriesOf<S>& e) {
  return {&e.nx, &e.ny, &e.nz, &e.oz, &e.az, &e.cos_pitch, &e.yaw_from_yaw1.s, &e.yaw_from_yaw1.c,
          &e.roll_from_roll2.s, &e.roll_from_roll2.c};
}

}  // namespace

// e, with the lanes whose c3 is small given the extended entries of their pair.
template <class V>
OutputEntriesOf<V> with_extended_entries_near_lock(OutputEntriesOf<V> e, const PoseOf<V>& t1, const PoseOf<V>& t2,
                                                   const ComposeProductsOf<V>& products) {
  using L = Lanes<V>;
  constexpr std::size_t lanes = L::count;
  const unsigned near = L::bits(e.cos_pitch < kComposeExtendedBelowCosPitch);
  if (near == 0) return e;
  double angles[6][lanes], yaw1[2][lanes], roll2[2][lanes], values[10][lanes];
  for (std::size_t k = 0; k < 3; ++k) {
    L::store(angles[k], t1[kRoll + k], lanes);
    L::store(angles[3 + k], t2[kRoll + k], lanes);
  }
  L::store(yaw1[0], products.a1.yaw.s, lanes), L::store(yaw1[1], products.a1.yaw.c, lanes);
  L::store(roll2[0], products.a2.roll.s, lanes), L::store(roll2[1], products.a2.roll.c, lanes);
  const std::array<V*, 10> fields = fields_of(e);
  for (std::size_t f = 0; f < 10; ++f) L::store(values[f], *fields[f], lanes);
  for (std::size_t j = 0; j < lanes; ++j) {
    if (((near >> j) & 1) == 0) continue;
    OutputEntries extended =
        extended_output_entries({angles[0][j], angles[1][j], angles[2][j]}, {angles[3][j], angles[4][j], angles[5][j]},
                                {yaw1[0][j], yaw1[1][j]}, {roll2[0][j], roll2[1][j]});
    const std::array<double*, 10> lane = fields_of(extended);
    for (std::size_t f = 0; f < 10; ++f) values[f][j] = *lane[f];
  }
  for (std::size_t f = 0; f < 10; ++f) *fields[f] = L::load(values[f], lanes);
  return e;
}

// Pairs i .. i+n-1 (n <= Lanes<V>::count), as inverse_lanes: lanes past n are
// zeros in and not stored out.
// kStored: of J1's and J2's rows together (some: whether each J is wanted,
// J1 and J2, then a test per row).
template <class V, StoredRows kStored>
[[gnu::flatten]] void compose_lanes(const ComposeRows& rows, std::size_t i, std::size_t n, bool J1, bool J2) {
  using L = Lanes<V>;
  PoseOf<V> t1, t2;
  for (std::size_t k = 0; k < 6; ++k) {
    t1[k] = L::load(rows.t1[k] + i, n);
    t2[k] = L::load(rows.t2[k] + i, n);
  }
  // 0 in a lane whose twelve inputs are finite, NaN where one is NaN or +-inf.
  V zero_if_finite = t1[0] * 0.0;
  for (std::size_t k = 1; k < 12; ++k) zero_if_finite += (k < 6 ? t1[k] : t2[k - 6]) * 0.0;
  const auto finite = zero_if_finite == 0.0;
  const V nan(std::numeric_limits<double>::quiet_NaN());
  const bool all_finite = all_lanes(finite);
  const auto store = [&](double* row, const V& value) {
    L::store(row + i, all_finite ? value : select(finite, value, nan), n);
  };

  const ComposeProductsOf<V> f = compose_products<OneAtATime>(t1, t2);
  const ComposeOutputOf<V> out =
      compose_output_from_entries<OneAtATime>(with_extended_entries_near_lock(output_entries_of(f), t1, t2, f));
  const std::array<V, 6> pose{f.R1p2[0] + t1[kX], f.R1p2[1] + t1[kY], f.R1p2[2] + t1[kZ],
                              out.angles.roll,    out.angles.pitch,   out.angles.yaw};
  for (std::size_t k = 0; k < 6; ++k) store(rows.pose[k], pose[k]);
  store(rows.cos_pitch, reported_cos_pitch(out.cos_pitch));
  store_statuses<L::count>(rows.status + i, L::bits(finite), L::bits(out.cos_pitch > 0.0), n);
  if constexpr (kStored == StoredRows::every) {
    compose_jacobian_1(f, out, into_rows<kStored>(rows.J1, store));
    compose_jacobian_2(f, out, into_rows<kStored>(rows.J2, store));
  } else if constexpr (kStored == StoredRows::some) {
    if (J1) compose_jacobian_1(f, out, into_rows<kStored>(rows.J1, store));
    if (J2) compose_jacobian_2(f, out, into_rows<kStored>(rows.J2, store));
  }
}

}  // namespace kernel_detail

template <class V>
void compose_rows_with(const ComposeRows& rows, std::size_t count) {
  using kernel_detail::StoredRows;
  const StoredRows J1 = kernel_detail::stored_rows(rows.J1), J2 = kernel_detail::stored_rows(rows.J2);
  const bool wants1 = J1 != StoredRows::none, wants2 = J2 != StoredRows::none;
  kernel_detail::with_stored_rows(J1 == J2 ? J1 : StoredRows::some, [&]<StoredRows kStored>() {
    for_each_vector<V>(count, [&](std::size_t i, std::size_t n) {
      kernel_detail::compose_lanes<V, kStored>(rows, i, n, wants1, wants2);
    });
  });
}

// The instantiations, one per level.
void compose_rows_scalar(const ComposeRows& rows, std::size_t count);
void compose_rows_avx2(const ComposeRows& rows, std::size_t count);
void compose_rows_avx512(const ComposeRows& rows, std::size_t count);

}  // namespace ominus::detail::simd
