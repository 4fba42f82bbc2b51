// Google Benchmark over the registry, 1 and 2 threads, every benchmark in the
// same run so that ratios between them survive a noisy machine:
//   inverse/NAME/pose, inverse/NAME/pose+J   batch throughput over 4096 generic
//                                            poses, in the registry's layout (AoS)
//   inverse_soa/simd/...                     the same for simd in its own
//                                            layout: structure of arrays
//   latency/NAME/pose, latency/NAME/pose+J   the scalar entry, one pose at a time,
//                                            each call waiting for the one before
//   floor/3_sincos_3_atan2                   what any (-)t costs at least: glibc,
//                                            one pose at a time
//   floor/3_sincos_3_atan2_vector            the same in simd's vector math, SoA
//   paired/NAME/pose+J                       NAME's batches alternating with the
//                                            floor's, scalar or vector (the
//                                            gate's measure)
//   versus_floor/...                         the reference, simd's rows and Ceres
//                                            against the scalar floor (bench.md's
//                                            targets)
// Counters: poses/s and ns/pose (on 2 threads, both threads' poses over the
// wall time).
//   ominus_bench [--markdown=reports/bench.md] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "markdown_reporter.hpp"
#include "ominus/implementation.hpp"
#include "ominus/simd.hpp"
#ifdef OMINUS_WITH_PEERS
#include "peers.hpp"
#endif

namespace {

constexpr std::size_t kBatch = 4096;
// Each benchmark runs 5 times in the main job; 0.2 s each keeps the run
// within a few minutes with every implementation registered.  A
// --benchmark_min_time on the command line takes its place.
constexpr double kMinTime = 0.2;
bool min_time_given = false;

std::vector<ominus::Pose> generic_poses() {
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> translation(-10, 10), angle(-3.14, 3.14), pitch(-1.3, 1.3);
  std::vector<ominus::Pose> poses(kBatch);
  for (auto& t : poses)
    t << translation(random), translation(random), translation(random), angle(random), pitch(random), angle(random);
  return poses;
}

void count_poses(benchmark::State& state, std::size_t poses_per_iteration) {
  const double poses = static_cast<double>(state.iterations()) * static_cast<double>(poses_per_iteration);
  state.SetItemsProcessed(static_cast<std::int64_t>(poses));
  state.counters["poses/s"] = benchmark::Counter(poses, benchmark::Counter::kIsRate);
  // Time per 1e-9 pose is ns per pose (the console prints it with an "s").
  state.counters["ns/pose"] =
      benchmark::Counter(poses * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// --slow-down=NAME:FACTOR makes NAME's batch benchmarks do FACTOR times the
// work for the same count of poses: a real slowdown, to show that the
// regression gate (ominus gate) catches one.
struct SlowDown {
  std::string implementation;
  double factor = 1;
} slow_down;

std::size_t extra_poses(const ominus::Implementation* impl) {
  if (impl->name != slow_down.implementation) return 0;
  return static_cast<std::size_t>(static_cast<double>(kBatch) * (slow_down.factor - 1));
}

// One batch of an implementation's work, with its buffers: what inverse/* times,
// and one side of paired/*.
class Batch {
 public:
  Batch(const ominus::Implementation* impl, bool with_jacobian)
      : impl_(impl), poses_(generic_poses()), out_(kBatch), J_(with_jacobian ? kBatch : 0),
        extra_(std::min(extra_poses(impl), kBatch)) {}
  void run() {
    impl_->inverse_many(poses_, out_, J_);
    if (extra_ > 0)
      impl_->inverse_many(std::span(poses_).first(extra_), std::span(out_).first(extra_),
                          J_.empty() ? std::span<ominus::Jacobian>() : std::span(J_).first(extra_));
    benchmark::DoNotOptimize(out_.data());
    benchmark::DoNotOptimize(J_.data());
    benchmark::ClobberMemory();
  }

 private:
  const ominus::Implementation* impl_;
  std::vector<ominus::Pose> poses_;
  std::vector<ominus::PoseResult> out_;
  std::vector<ominus::Jacobian> J_;
  std::size_t extra_;
};

void inverse_batch(benchmark::State& state, const ominus::Implementation* impl, bool with_jacobian) {
  Batch batch(impl, with_jacobian);
  for (auto _ : state) batch.run();
  count_poses(state, kBatch);
}

// simd in its own layout: rows padded apart (ominus/simd.hpp), no conversion.
// (The rows are shared by copies: benchmarks are registered by value.)
class SoaBatch {
 public:
  explicit SoaBatch(bool with_jacobian)
      : arrays_(std::make_shared<ominus::simd::InverseArrays>(kBatch, with_jacobian)) {
    const std::vector<ominus::Pose> poses = generic_poses();
    for (std::size_t i = 0; i < kBatch; ++i) arrays_->set_input(i, poses[i]);
    rows_ = arrays_->rows();
  }
  void run() {
    ominus::simd::inverse_rows(rows_, kBatch);
    benchmark::DoNotOptimize(rows_.pose[0]);
    benchmark::ClobberMemory();
  }

 private:
  std::shared_ptr<ominus::simd::InverseArrays> arrays_;
  ominus::simd::InverseRows rows_;
};

void inverse_soa(benchmark::State& state, bool with_jacobian) {
  SoaBatch batch(with_jacobian);
  for (auto _ : state) batch.run();
  count_poses(state, kBatch);
}

// One pose at a time; the next input waits for the previous result (0 times
// it, added to the angles, so that no part of the next call can start early).
void latency(benchmark::State& state, const ominus::Implementation* impl, bool with_jacobian) {
  const std::vector<ominus::Pose> poses = generic_poses();
  ominus::Jacobian J = ominus::Jacobian::Zero();
  double carry = 0;
  for (auto _ : state) {
    for (const ominus::Pose& pose : poses) {
      ominus::Pose t = pose;
      t.tail<3>().array() += carry;
      const ominus::PoseResult r = impl->inverse(t, with_jacobian ? &J : nullptr);
      carry = (r.pose[ominus::kX] + r.pose[ominus::kRoll] + r.pose[ominus::kYaw] + r.cos_pitch + J(3, 5)) * 0.0;
    }
    benchmark::DoNotOptimize(carry);
  }
  count_poses(state, kBatch);
}

// What every implementation must at least do: sine and cosine of the three
// input angles, and three atan2 for the output angles.
class ScalarFloor {
 public:
  ScalarFloor() : poses_(generic_poses()), out_(kBatch) {}
  void run() {
    for (std::size_t i = 0; i < kBatch; ++i) {
      const ominus::Pose& t = poses_[i];
      const double s0 = std::sin(t[3]), c0 = std::cos(t[3]);
      const double s1 = std::sin(t[4]), c1 = std::cos(t[4]);
      const double s2 = std::sin(t[5]), c2 = std::cos(t[5]);
      out_[i] = std::atan2(s0, c1) + std::atan2(s1, c2) + std::atan2(s2, c0);
    }
    benchmark::DoNotOptimize(out_.data());
    benchmark::ClobberMemory();
  }

 private:
  std::vector<ominus::Pose> poses_;
  std::vector<double> out_;
};

void floor_3_sincos_3_atan2(benchmark::State& state) {
  ScalarFloor floor;
  for (auto _ : state) floor.run();
  count_poses(state, kBatch);
}

// The regression gate's measure: a subject and a partner (a floor) alternate
// batch by batch, each timed on its own, so that whatever the machine does
// during the run (other jobs, clock changes) hits both alike.  Counter
// time_ratio = subject's time / partner's; Google Benchmark's median over
// repetitions is the gate's number.
template <class Subject, class Partner>
void paired(benchmark::State& state, Subject subject, Partner partner) {
  using Clock = std::chrono::steady_clock;
  Clock::duration subject_time{}, partner_time{};
  auto timed = [](auto& work, Clock::duration& total) {
    const auto start = Clock::now();
    work.run();
    total += Clock::now() - start;
  };
  bool subject_first = true;
  for (auto _ : state) {
    if (subject_first) {
      timed(subject, subject_time);
      timed(partner, partner_time);
    } else {
      timed(partner, partner_time);
      timed(subject, subject_time);
    }
    subject_first = !subject_first;
  }
  state.counters["time_ratio"] = benchmark::Counter(
      static_cast<double>(subject_time.count()) / static_cast<double>(partner_time.count()),
      benchmark::Counter::kAvgThreads);
}

// The same in simd's vector math (SLEEF at the active level), over rows.
// (The rows are shared by copies: benchmarks are registered by value.)
class VectorFloor {
 public:
  VectorFloor() : angles_(std::make_shared<ominus::simd::Rows>(3, kBatch)), out_(kBatch) {
    const std::vector<ominus::Pose> poses = generic_poses();
    for (std::size_t i = 0; i < kBatch; ++i)
      for (std::size_t k = 0; k < 3; ++k) (*angles_)[k][i] = poses[i][static_cast<Eigen::Index>(3 + k)];
  }
  void run() {
    const ominus::simd::Rows& a = *angles_;
    ominus::simd::transcendental_floor_rows({a[0], a[1], a[2]}, out_.data(), kBatch);
    benchmark::DoNotOptimize(out_.data());
    benchmark::ClobberMemory();
  }

 private:
  std::shared_ptr<ominus::simd::Rows> angles_;
  std::vector<double> out_;
};

void floor_3_sincos_3_atan2_vector(benchmark::State& state) {
  VectorFloor floor;
  for (auto _ : state) floor.run();
  count_poses(state, kBatch);
}

// "AMD EPYC 9R14" from /proc/cpuinfo (Google Benchmark 1.7 does not give it).
std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

template <class Function, class... Args>
benchmark::internal::Benchmark* add_on(int threads_from, int threads_to, const std::string& name, Function function,
                                       Args... args) {
  benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(name.c_str(), function, args...);
  b->ThreadRange(threads_from, threads_to)->UseRealTime();
  if (!min_time_given) b->MinTime(kMinTime);
  return b;
}

// On 1 and 2 threads.
template <class Function, class... Args>
void add(const std::string& name, Function function, Args... args) {
  add_on(1, 2, name, function, args...);
}

}  // namespace

int main(int argc, char** argv) {
  std::string markdown;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--markdown=", 11) == 0) {
      markdown = argv[i] + 11;
      continue;
    }
    if (std::strncmp(argv[i], "--slow-down=", 12) == 0) {
      const std::string spec = argv[i] + 12;
      const auto colon = spec.find(':');
      slow_down = {spec.substr(0, colon), colon == std::string::npos ? 1.0 : std::stod(spec.substr(colon + 1))};
      if (!(slow_down.factor >= 1 && slow_down.factor <= 2)) {
        std::fprintf(stderr, "--slow-down=NAME:FACTOR needs 1 <= FACTOR <= 2\n");
        return 1;
      }
      continue;
    }
    if (std::strncmp(argv[i], "--benchmark_min_time", 20) == 0) min_time_given = true;
    args.push_back(argv[i]);
  }
  int count = static_cast<int>(args.size());

  ominus::bench::Machine machine{cpu_model(), std::string(ominus::simd::to_string(ominus::simd::active_level())),
                                 "g++ " __VERSION__, OMINUS_BUILD_FLAGS, OMINUS_SIMD_KERNEL_FLAGS};
  benchmark::AddCustomContext("cpu_model", machine.cpu_model);
  benchmark::AddCustomContext("simd_level", machine.simd_level);
  benchmark::AddCustomContext("compiler", machine.compiler);
  benchmark::AddCustomContext("build_flags", machine.build_flags);
  benchmark::AddCustomContext("simd_kernel_flags", machine.simd_kernel_flags);

  add("floor/3_sincos_3_atan2", floor_3_sincos_3_atan2);
  add("floor/3_sincos_3_atan2_vector", floor_3_sincos_3_atan2_vector);
  for (const ominus::Implementation* impl : ominus::registry())
    for (bool with_jacobian : {false, true}) {
      const std::string suffix = std::string(impl->name) + (with_jacobian ? "/pose+J" : "/pose");
      add("inverse/" + suffix, inverse_batch, impl, with_jacobian);
      add("latency/" + suffix, latency, impl, with_jacobian);
    }
#ifdef OMINUS_WITH_PEERS
  for (const ominus::Implementation* impl : ominus::peers())  // peers/, when built: batches only
    for (bool with_jacobian : {false, true}) {
      if (with_jacobian && !impl->has_jacobian) continue;
      add("inverse/" + std::string(impl->name) + (with_jacobian ? "/pose+J" : "/pose"), inverse_batch, impl,
          with_jacobian);
    }
#endif
  // The gate's pairs: pose + J of every implementation but the reference
  // against the floor in its own kind of math, on 1 thread: the scalar floor
  // for those that loop over the scalar entry, the vector floor for those with
  // a batch entry of their own (simd).  The ratios still have two levels, as
  // whatever shares the core comes and goes (over 6-8 runs each: analytic 1.28
  // or 1.34 of the scalar floor, kinematic 1.57 or 1.67, simd 2.01-2.06 of the
  // vector floor).  Against the other partners they moved more: simd 0.27 or
  // 0.33 of the scalar floor, analytic 0.79 or 0.87 of the reference, which is
  // the code that changes most (1.48 or 1.71 of the scalar floor).  The
  // reference, the seed as printed, is not gated for speed.
  const ominus::Implementation* reference = ominus::find_implementation("reference");
  for (const ominus::Implementation* impl : ominus::registry()) {
    if (impl == reference) continue;
    const std::string name = "paired/" + std::string(impl->name) + "/pose+J";
    if (impl->inverse_batch != nullptr)
      add_on(1, 1, name, paired<Batch, VectorFloor>, Batch(impl, true), VectorFloor());
    else
      add_on(1, 1, name, paired<Batch, ScalarFloor>, Batch(impl, true), ScalarFloor());
  }
  for (bool with_jacobian : {false, true})
    add(std::string("inverse_soa/simd") + (with_jacobian ? "/pose+J" : "/pose"), inverse_soa, with_jacobian);
  // The same pairs for what the speed targets compare, not gated: the ratios
  // between implementations that bench.md's targets take from these pairs
  // survive the machine's changes of pace, which separate medians do not.
  add_on(1, 1, "versus_floor/reference/pose+J", paired<Batch, ScalarFloor>, Batch(reference, true), ScalarFloor());
  add_on(1, 1, "versus_floor/simd_soa/pose+J", paired<SoaBatch, ScalarFloor>, SoaBatch(true), ScalarFloor());
#ifdef OMINUS_WITH_PEERS
  for (const ominus::Implementation* impl : ominus::peers())
    if (impl->name == "ceres_jet_value")
      add_on(1, 1, "versus_floor/ceres_jet_value/pose+J", paired<Batch, ScalarFloor>, Batch(impl, true),
             ScalarFloor());
#endif

  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  if (markdown.empty()) {
    benchmark::RunSpecifiedBenchmarks();
  } else {
    ominus::bench::MarkdownReporter reporter(markdown, machine);
    benchmark::RunSpecifiedBenchmarks(&reporter);
  }
  benchmark::Shutdown();
  return 0;
}
