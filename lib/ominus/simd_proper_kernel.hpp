// The proper-Euler core 'zyz' on vectors of lanes: (-)t of
// proper_inverse_core.hpp and (+) of proper_compose.hpp, the formulas one
// pose uses, over the lane type V of simd_kernel.hpp and instantiated per
// instruction set beside the 'xyz' kernels.  Every proper-Euler sequence's
// batch reduces to these (simd_sequences.cpp).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "ominus/proper_compose.hpp"
#include "ominus/proper_inverse_core.hpp"
#include "ominus/simd_kernel.hpp"
#include "ominus/simd_proper_rows.hpp"

namespace ominus::detail::simd {

using namespace ::ominus::simd;  // the public rows and levels the kernels serve

namespace kernel_detail {

// Poses i .. i+n-1 (n <= Lanes<V>::count), as inverse_lanes.
template <class V, StoredRows kStored>
[[gnu::flatten]] void proper_inverse_lanes(const InverseRows& rows, std::size_t i, std::size_t n) {
  using L = Lanes<V>;
  PoseOf<V> t;
  for (std::size_t k = 0; k < 6; ++k) t[k] = L::load(rows.t[k] + i, n);
  const V zero_if_finite = t[0] * 0.0 + t[1] * 0.0 + t[2] * 0.0 + t[3] * 0.0 + t[4] * 0.0 + t[5] * 0.0;
  const auto finite = zero_if_finite == 0.0;
  const V nan(std::numeric_limits<double>::quiet_NaN());
  const bool all_finite = all_lanes(finite);
  const auto store = [&](double* row, const V& value) {
    L::store(row + i, all_finite ? value : select(finite, value, nan), n);
  };
  const ProperInverseOf<V> r =
      proper_inverse_of<OneAtATime, kStored != StoredRows::none>(t, into_rows<kStored>(rows.J, store));
  for (std::size_t k = 0; k < 6; ++k) store(rows.pose[k], r.pose[k]);
  store(rows.cos_pitch, r.cos_pitch);
  store_statuses<L::count>(rows.status + i, L::bits(finite), L::bits(r.cos_pitch > 0.0), n);
}

// Pairs i .. i+n-1, as compose_lanes.
template <class V, StoredRows kStored>
[[gnu::flatten]] void proper_compose_lanes(const ComposeRows& rows, std::size_t i, std::size_t n, bool J1, bool J2) {
  using L = Lanes<V>;
  PoseOf<V> t1, t2;
  for (std::size_t k = 0; k < 6; ++k) {
    t1[k] = L::load(rows.t1[k] + i, n);
    t2[k] = L::load(rows.t2[k] + i, n);
  }
  V zero_if_finite = t1[0] * 0.0;
  for (std::size_t k = 1; k < 12; ++k) zero_if_finite += (k < 6 ? t1[k] : t2[k - 6]) * 0.0;
  const auto finite = zero_if_finite == 0.0;
  const V nan(std::numeric_limits<double>::quiet_NaN());
  const bool all_finite = all_lanes(finite);
  const auto store = [&](double* row, const V& value) {
    L::store(row + i, all_finite ? value : select(finite, value, nan), n);
  };
  const bool with_J1 = kStored == StoredRows::every || (kStored == StoredRows::some && J1);
  const bool with_J2 = kStored == StoredRows::every || (kStored == StoredRows::some && J2);
  const ProperComposeOf<V> r = proper_compose_of<OneAtATime>(
      t1, t2, with_J1, with_J2, into_rows<kStored>(rows.J1, store), into_rows<kStored>(rows.J2, store));
  for (std::size_t k = 0; k < 6; ++k) store(rows.pose[k], r.pose[k]);
  store(rows.cos_pitch, r.cos_pitch);
  store_statuses<L::count>(rows.status + i, L::bits(finite), L::bits(r.cos_pitch > 0.0), n);
}

}  // namespace kernel_detail

template <class V>
void proper_inverse_rows_with(const InverseRows& rows, std::size_t count) {
  kernel_detail::with_stored_rows(kernel_detail::stored_rows(rows.J), [&]<kernel_detail::StoredRows kStored>() {
    for_each_vector<V>(
        count, [&](std::size_t i, std::size_t n) { kernel_detail::proper_inverse_lanes<V, kStored>(rows, i, n); });
  });
}

template <class V>
void proper_compose_rows_with(const ComposeRows& rows, std::size_t count) {
  using kernel_detail::StoredRows;
  const StoredRows J1 = kernel_detail::stored_rows(rows.J1), J2 = kernel_detail::stored_rows(rows.J2);
  const bool wants1 = J1 != StoredRows::none, wants2 = J2 != StoredRows::none;
  kernel_detail::with_stored_rows(J1 == J2 ? J1 : StoredRows::some, [&]<StoredRows kStored>() {
    for_each_vector<V>(count, [&](std::size_t i, std::size_t n) {
      kernel_detail::proper_compose_lanes<V, kStored>(rows, i, n, wants1, wants2);
    });
  });
}

// The instantiations, one per level (proper_inverse_rows and
// proper_compose_rows, simd_proper_rows.hpp, call the active one).
void proper_inverse_rows_scalar(const InverseRows& rows, std::size_t count);
void proper_inverse_rows_avx2(const InverseRows& rows, std::size_t count);
void proper_inverse_rows_avx512(const InverseRows& rows, std::size_t count);
void proper_compose_rows_scalar(const ComposeRows& rows, std::size_t count);
void proper_compose_rows_avx2(const ComposeRows& rows, std::size_t count);
void proper_compose_rows_avx512(const ComposeRows& rows, std::size_t count);

}  // namespace ominus::detail::simd
