// 10^6 poses with J, where memory is the limit: ~48 MB in, ~350 MB out
// (PoseResult 64 B and Jacobian 288 B a pose), against a memory floor in the
// same run that moves the same bytes and computes nothing.  On 1 and 2
// threads, each thread its half of the same arrays.  Counters: ns/pose and
// bytes_per_second (in + out).
//   big/NAME/pose+J           the batch entry of analytic and simd
//   floor/memory/pose+J       read each pose, write its result and J from it
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "ominus/implementation.hpp"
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

void count_big(benchmark::State& state, std::size_t poses) {
  count_poses(state, poses);
  state.SetBytesProcessed(static_cast<std::int64_t>(static_cast<double>(state.iterations()) *
                                                    static_cast<double>(poses) * kBytesPerPose));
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
}

}  // namespace ominus::bench
