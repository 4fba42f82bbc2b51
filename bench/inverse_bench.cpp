// Google Benchmark over the registry: every implementation, pose only and
// pose + Jacobian, over a batch of 4096 generic poses, on 1 and 2 threads;
// and the transcendental floor, 3 sincos + 3 atan2 per pose, in the same run.
//   ominus_bench [--markdown=reports/bench.md] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "markdown_reporter.hpp"
#include "ominus/implementation.hpp"
#ifdef OMINUS_WITH_PEERS
#include "peers.hpp"
#endif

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

void count_poses(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kBatch));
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
  count_poses(state);
}

// What every implementation must at least do: sine and cosine of the three
// input angles, and three atan2 for the output angles.
void floor_3_sincos_3_atan2(benchmark::State& state) {
  const std::vector<ominus::Pose> poses = generic_poses();
  std::vector<double> out(kBatch);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kBatch; ++i) {
      const ominus::Pose& t = poses[i];
      const double s0 = std::sin(t[3]), c0 = std::cos(t[3]);
      const double s1 = std::sin(t[4]), c1 = std::cos(t[4]);
      const double s2 = std::sin(t[5]), c2 = std::cos(t[5]);
      out[i] = std::atan2(s0, c1) + std::atan2(s1, c2) + std::atan2(s2, c0);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  count_poses(state);
}

}  // namespace

int main(int argc, char** argv) {
  std::string markdown;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--markdown=", 11) == 0)
      markdown = argv[i] + 11;
    else
      args.push_back(argv[i]);
  }
  int count = static_cast<int>(args.size());

  benchmark::RegisterBenchmark("floor/3_sincos_3_atan2", floor_3_sincos_3_atan2)->ThreadRange(1, 2)->UseRealTime();
  std::vector<const ominus::Implementation*> benchmarked(ominus::registry().begin(), ominus::registry().end());
#ifdef OMINUS_WITH_PEERS
  benchmarked.insert(benchmarked.end(), ominus::peers().begin(), ominus::peers().end());  // peers/, when built
#endif
  for (const ominus::Implementation* impl : benchmarked)
    for (bool with_jacobian : {false, true}) {
      if (with_jacobian && !impl->has_jacobian) continue;
      const std::string name = "inverse/" + std::string(impl->name) + (with_jacobian ? "/pose+J" : "/pose");
      benchmark::RegisterBenchmark(name.c_str(), inverse_batch, impl, with_jacobian)->ThreadRange(1, 2)->UseRealTime();
    }
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  if (markdown.empty()) {
    benchmark::RunSpecifiedBenchmarks();
  } else {
    ominus::bench::MarkdownReporter reporter(markdown);
    benchmark::RunSpecifiedBenchmarks(&reporter);
  }
  benchmark::Shutdown();
  return 0;
}
