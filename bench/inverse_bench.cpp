// Google Benchmark over the registry: every implementation, pose only and
// pose + Jacobian, over a batch of 4096 generic poses, on 1 and 2 threads.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "ominus/implementation.hpp"

namespace {

constexpr std::size_t kBatch = 4096;

std::vector<ominus::Pose> generic_poses() {
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> translation(-10, 10), angle(-3.14, 3.14), pitch(-1.3, 1.3);
  std::vector<ominus::Pose> poses(kBatch);
  for (auto& t : poses)
    t << translation(random), translation(random), translation(random), angle(random), pitch(random), angle(random);
  return poses;
}

void inverse_batch(benchmark::State& state, const ominus::Implementation* impl, bool with_jacobian) {
  const std::vector<ominus::Pose> poses = generic_poses();
  std::vector<ominus::PoseResult> out(kBatch);
  std::vector<ominus::Jacobian> J(with_jacobian ? kBatch : 0);
  for (auto _ : state) {
    impl->inverse_many(poses, out, J);
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  const auto poses_done = static_cast<std::int64_t>(state.iterations() * kBatch);
  state.SetItemsProcessed(poses_done);
  // Inverted rate: elapsed seconds / (poses * 1e-9) = nanoseconds per pose.
  state.counters["ns_per_pose"] = benchmark::Counter(static_cast<double>(poses_done) * 1e-9,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

int main(int argc, char** argv) {
  for (const ominus::Implementation* impl : ominus::registry()) {
    for (bool with_jacobian : {false, true}) {
      const std::string name =
          std::string("inverse/") + std::string(impl->name) + (with_jacobian ? "/pose+J" : "/pose");
      benchmark::RegisterBenchmark(name.c_str(), inverse_batch, impl, with_jacobian)->ThreadRange(1, 2)->UseRealTime();
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
