// 10^6 poses with J, where memory is the limit: ~48 MB in, ~350 MB out
// (PoseResult 64 B and Jacobian 288 B a pose), against a memory floor in the
// same run that moves the same bytes and computes nothing.  On 1 and 2
// threads, each thread its half of the same arrays.  Counters: ns/pose and
// bytes_per_second (in + out).
//   big/NAME/pose+J           the batch entry of analytic and simd
//   big_soa/simd/pose+J       simd on its own rows (393 B a pose: 6 + 7 + 36
//                             doubles and a status byte)
//   big_soa/simd/pose+J_compact  the same with J's 26 computed rows (313 B)
//   floor/memory/pose+J       read each pose, write its result and J from it
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "ominus/implementation.hpp"
#include "ominus/simd.hpp"
#include "registration.hpp"

namespace ominus::bench {
namespace {

constexpr std::size_t kBigBatch = 1'000'000;
constexpr double kBytesPerPose = sizeof(Pose) + sizeof(PoseResult) + sizeof(Jacobian);

// The arrays, made and touched once (no first-touch page faults in the timing)
// and shared by every benchmark of this file.
struct BigArrays {
  std::vector<Pose> poses;
  std::vector<PoseResult> out;
  std::vector<Jacobian> J;
  BigArrays() : out(kBigBatch), J(kBigBatch, Jacobian::Zero()) {
    const std::vector<Pose> generic = generic_poses();
    poses.reserve(kBigBatch);
    for (std::size_t i = 0; i < kBigBatch; ++i) poses.push_back(generic[i % generic.size()]);
  }
};
BigArrays& big_arrays() {
  static BigArrays arrays;
  return arrays;
}

// This thread's part of [0, kBigBatch).
std::pair<std::size_t, std::size_t> slice(const benchmark::State& state) {
  const auto threads = static_cast<std::size_t>(state.threads()), index = static_cast<std::size_t>(state.thread_index());
  return {kBigBatch * index / threads, kBigBatch * (index + 1) / threads};
}

void count_big(benchmark::State& state, std::size_t poses, double bytes_per_pose = kBytesPerPose) {
  count_poses(state, poses);
  state.SetBytesProcessed(
      static_cast<std::int64_t>(static_cast<double>(state.iterations()) * static_cast<double>(poses) * bytes_per_pose));
}

void big_batch(benchmark::State& state, const Implementation* impl) {
  BigArrays& a = big_arrays();
  const auto [begin, end] = slice(state);
  const std::size_t n = end - begin;
  for (auto _ : state) {
    impl->inverse_many(std::span(a.poses).subspan(begin, n), std::span(a.out).subspan(begin, n),
                       std::span(a.J).subspan(begin, n));
    benchmark::ClobberMemory();
  }
  count_big(state, n);
}

// simd's own rows for 10^6 poses, full or compact J, made and touched once;
// bytes: a pose's 6 inputs, 7 outputs, status byte and stored rows of J.
struct BigRows {
  simd::InverseArrays arrays;
  double bytes_per_pose;
  explicit BigRows(simd::JacobianRows rows_of_J) : arrays(kBigBatch, true, rows_of_J) {
    const std::vector<Pose> generic = generic_poses();
    for (std::size_t i = 0; i < kBigBatch; ++i) arrays.set_input(i, generic[i % generic.size()]);
    const simd::InverseRows rows = arrays.rows();
    simd::inverse_rows(rows, kBigBatch);
    const auto stored = std::count_if(rows.J.begin(), rows.J.end(), [](const double* row) { return row != nullptr; });
    bytes_per_pose = static_cast<double>(sizeof(double) * (6 + 7 + static_cast<std::size_t>(stored)) + sizeof(Status));
  }
};
BigRows& big_rows(simd::JacobianRows rows_of_J) {
  if (rows_of_J == simd::JacobianRows::compact) {
    static BigRows compact(rows_of_J);
    return compact;
  }
  static BigRows full(rows_of_J);
  return full;
}

void big_soa(benchmark::State& state, simd::JacobianRows rows_of_J) {
  BigRows& big = big_rows(rows_of_J);
  const auto [begin, end] = slice(state);
  simd::InverseRows rows = big.arrays.rows();  // from this thread's first pose
  for (auto& row : rows.t) row += begin;
  for (auto& row : rows.pose) row += begin;
  for (auto& row : rows.J)
    if (row != nullptr) row += begin;
  rows.cos_pitch += begin;
  rows.status += begin;
  for (auto _ : state) {
    simd::inverse_rows(rows, end - begin);
    benchmark::ClobberMemory();
  }
  count_big(state, end - begin, big.bytes_per_pose);
}

// The same bytes moved, nothing computed: each pose read, its result and
// its J (from the pose's entries) written.
void memory_floor(benchmark::State& state) {
  BigArrays& a = big_arrays();
  const auto [begin, end] = slice(state);
  for (auto _ : state) {
    for (std::size_t i = begin; i < end; ++i) {
      const Pose& t = a.poses[i];
      a.out[i] = {t, t[kX], Status::ok};
      double* J = a.J[i].data();
      for (int k = 0; k < 36; k += 6) std::copy(t.data(), t.data() + 6, J + k);
    }
    benchmark::ClobberMemory();
  }
  count_big(state, end - begin);
}

}  // namespace

void register_big_batch_benchmarks() {
  add("floor/memory/pose+J", memory_floor);
  for (const char* name : {"analytic", "simd"})
    if (const Implementation* impl = find_implementation(name)) add("big/" + std::string(name) + "/pose+J", big_batch, impl);
  add("big_soa/simd/pose+J", big_soa, simd::JacobianRows::full);
  add("big_soa/simd/pose+J_compact", big_soa, simd::JacobianRows::compact);
}

}  // namespace ominus::bench
