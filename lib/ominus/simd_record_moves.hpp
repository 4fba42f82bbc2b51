// The records of simd_records.hpp through the kernels, written once over the
// lane type V (simd_kernel.hpp) and instantiated per level beside them: a
// vector of records at a time moved into rows on the stack (in L1) by
// transposes in registers, the rows' kernel, and the results moved back the
// same way, J by jacobians_to_records; streamed past the caches in a big
// batch.  The poses and results of the last, partial vector of a span move
// one double at a time (its J through the squares, as any).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "ominus/simd_compose_kernel.hpp"
#include "ominus/simd_kernel.hpp"
#include "ominus/simd_records.hpp"

namespace ominus::detail::simd {

using namespace ::ominus::simd;  // the public rows and levels the kernels serve

namespace kernel_detail {

// Entries 0 .. kWidth-1 of records 0 .. n-1 (record j at records + kStride j)
// into rows (entry k of record j at rows[kMaxLanes k + j]).  A whole vector
// is loaded a square at a time, each load whole where it stays inside the
// vector's records (only the last record's is cut to kWidth).
template <class V, std::size_t kWidth, std::size_t kStride>
void records_to_rows(const double* records, double* rows, std::size_t n) {
  using L = Lanes<V>;
  constexpr std::size_t lanes = L::count;
  if (n < lanes) {
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < kWidth; ++k) rows[kMaxLanes * k + j] = records[kStride * j + k];
    return;
  }
  for (std::size_t first = 0; first < kWidth; first += lanes) {
    const std::size_t entries = std::min(lanes, kWidth - first);
    std::array<V, lanes> square;  // square[j]: entries first .. of record j
    for (std::size_t j = 0; j < lanes; ++j) {
      const bool inside = kStride * j + first + lanes <= kStride * (lanes - 1) + kWidth;
      square[j] = L::load(records + kStride * j + first, inside ? lanes : entries);
    }
    L::transpose(square);  // now square[q]: entry first + q of each record
    for (std::size_t q = 0; q < entries; ++q) L::store(rows + kMaxLanes * (first + q), square[q], lanes);
  }
}

// The way back, whole records of kWidth entries; kStream: past the caches
// (the caller fences).
template <class V, std::size_t kWidth, bool kStream>
void rows_to_records(const double* rows, double* records, std::size_t n) {
  using L = Lanes<V>;
  constexpr std::size_t lanes = L::count;
  if (n < lanes) {  // (bytes copied: a record's last word holds a PoseResult's status)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < kWidth; ++k) std::memcpy(&records[kWidth * j + k], &rows[kMaxLanes * k + j], 8);
    return;
  }
  const auto square =
      transposed_squares<V, kWidth>([&](std::size_t k) { return L::load(rows + kMaxLanes * k, lanes); });
  store_in_order<V, kStream, kWidth>(square, lanes, [&](std::size_t j) { return records + kWidth * j; });
}

// The result rows of one vector: pose, c' and the status words (8 rows in a
// row: simd_records.hpp's records), and the kernel's statuses.
struct alignas(64) ResultRows {
  double words[kResultWords][kMaxLanes];
  Status status[kMaxLanes];
};

namespace {  // no lane type: internal linkage (simd_kernel.hpp)

void point_rows_at(ResultRows& results, std::array<double*, 6>& pose, double*& cos_pitch, Status*& status) {
  for (std::size_t k = 0; k < 6; ++k) pose[k] = results.words[k];
  cos_pitch = results.words[6];
  status = results.status;
}

// Records i .. i+n-1 from the result rows, the statuses as their words.
template <class V, bool kStream>
void results_to_records(ResultRows& results, double* records, std::size_t i, std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint64_t word = static_cast<std::uint8_t>(results.status[j]);
    std::memcpy(&results.words[7][j], &word, sizeof word);
  }
  rows_to_records<V, kResultWords, kStream>(&results.words[0][0], records + kResultWords * i, n);
}

// J of n <= lanes poses from its rows (row 6 r + c: entry (r, c) of each pose)
// to the column-major matrices at J, J + 36, ...: a square of lanes at a time
// transposed in registers.  Only doubles here: the Eigen types' alignment
// depends on the instruction set a file is compiled for, so the kernels never
// touch a Jacobian (simd.cpp, compiled for the baseline, does).  kStream: past
// the caches (the caller fences).
template <class V, bool kStream>
void jacobians_to_records(const double (&rows)[36][kMaxLanes], double* J, std::size_t n) {
  // A column-major matrix holds entry (r, c) at m = 6 c + r.
  const auto row_of = [&rows](std::size_t m) { return rows[6 * (m % 6) + m / 6]; };
  if (n == 1) {  // 36 moves cost less than the squares' shuffles
    for (std::size_t m = 0; m < 36; ++m) J[m] = row_of(m)[0];
    return;
  }
  const auto square = transposed_squares<V, 36>([&](std::size_t m) { return Lanes<V>::load(row_of(m), n); });
  store_in_order<V, kStream, 36>(square, n, [J](std::size_t j) { return J + 36 * j; });
}

StoredRows stored_if(const double* J) { return J != nullptr ? StoredRows::every : StoredRows::none; }

// per_vector.template operator()<kStored, kStream>(i, n) for the vectors of
// lanes i .. i+n-1 that cover 0 .. count-1, kStored the constant of
// `stored`, kStream whether the batch streams (streams_past_caches), and the
// streams fenced after the last.
template <class V, class F>
void for_each_record_vector(std::size_t count, std::size_t bytes, std::initializer_list<const double*> destinations,
                            StoredRows stored, F&& per_vector) {
  const auto run = [&]<bool kStream>() {
    with_stored_rows(stored, [&]<StoredRows kStored>() {
      for_each_vector<V>(count,
                         [&](std::size_t i, std::size_t n) { per_vector.template operator()<kStored, kStream>(i, n); });
    });
    if constexpr (kStream) Lanes<V>::fence();
  };
  if (streams_past_caches(count, bytes, destinations)) return run.template operator()<true>();
  run.template operator()<false>();
}

// rows[k] = the row of entry k of J in `block`.
void point_rows_at(double (&block)[36][kMaxLanes], std::array<double*, 36>& rows) {
  for (std::size_t k = 0; k < 36; ++k) rows[k] = block[k];
}

}  // namespace

}  // namespace kernel_detail

template <class V>
void inverse_records_with(const InverseRecords& records, std::size_t count) {
  using namespace kernel_detail;
  struct alignas(64) Block {
    double t[6][kMaxLanes];
    ResultRows results;
    double J[36][kMaxLanes];
  } block;
  InverseRows rows{};
  for (std::size_t k = 0; k < 6; ++k) rows.t[k] = block.t[k];
  point_rows_at(block.results, rows.pose, rows.cos_pitch, rows.status);
  if (records.J != nullptr) point_rows_at(block.J, rows.J);
  const std::size_t bytes = sizeof(double) * (kResultWords + (records.J != nullptr ? 36 : 0));
  for_each_record_vector<V>(count, bytes, {records.result, records.J}, stored_if(records.J),
                            [&]<StoredRows kStored, bool kStream>(std::size_t i, std::size_t n) {
                              records_to_rows<V, 6, 6>(records.t + 6 * i, &block.t[0][0], n);
                              inverse_lanes<V, kStored>(rows, 0, n);
                              results_to_records<V, kStream>(block.results, records.result, i, n);
                              if constexpr (kStored != StoredRows::none)
                                jacobians_to_records<V, kStream>(block.J, records.J + 36 * i, n);
                            });
}

template <class V>
void compose_records_with(const ComposeRecords& records, std::size_t count) {
  using namespace kernel_detail;
  struct alignas(64) Block {
    double t1[6][kMaxLanes], t2[6][kMaxLanes];
    ResultRows results;
    double J1[36][kMaxLanes], J2[36][kMaxLanes];
  } block;
  ComposeRows rows{};
  for (std::size_t k = 0; k < 6; ++k) rows.t1[k] = block.t1[k], rows.t2[k] = block.t2[k];
  point_rows_at(block.results, rows.pose, rows.cos_pitch, rows.status);
  const bool wants1 = records.J1 != nullptr, wants2 = records.J2 != nullptr;
  if (wants1) point_rows_at(block.J1, rows.J1);
  if (wants2) point_rows_at(block.J2, rows.J2);
  // As compose_rows_with: the one constant when both J are wanted or neither.
  const StoredRows stored = wants1 == wants2 ? stored_if(records.J1) : StoredRows::some;
  const std::size_t bytes = sizeof(double) * (kResultWords + (wants1 ? 36 : 0) + (wants2 ? 36 : 0));
  for_each_record_vector<V>(count, bytes, {records.result, records.J1, records.J2}, stored,
                            [&]<StoredRows kStored, bool kStream>(std::size_t i, std::size_t n) {
                              records_to_rows<V, 6, 6>(records.t1 + 6 * i, &block.t1[0][0], n);
                              records_to_rows<V, 6, 6>(records.t2 + 6 * i, &block.t2[0][0], n);
                              compose_lanes<V, kStored>(rows, 0, n, wants1, wants2);
                              results_to_records<V, kStream>(block.results, records.result, i, n);
                              if (wants1) jacobians_to_records<V, kStream>(block.J1, records.J1 + 36 * i, n);
                              if (wants2) jacobians_to_records<V, kStream>(block.J2, records.J2 + 36 * i, n);
                            });
}

}  // namespace ominus::detail::simd
