// The benchmarks of (-)t over the registry, on 1 and 2 threads:
//   inverse/NAME/pose, inverse/NAME/pose+J   batch throughput over 4096 generic
//                                            poses, in the registry's layout (AoS)
//   inverse_soa/simd/...                     the same for simd in its own
//                                            layout: structure of arrays
//                                            (+J_compact: J's computed rows only)
//   latency/NAME/pose, latency/NAME/pose+J   the scalar entry, one pose at a time,
//                                            each call waiting for the one before
//   floor/3_sincos_3_atan2                   what any (-)t costs at least: glibc,
//                                            one pose at a time
//   floor/3_sincos_3_atan2_vector            the same in simd's vector math, SoA
//   floor/latency_3_sincos_3_atan2           the same in the scalar entries'
//                                            calls, each pose waiting for the one
//                                            before (latency/*'s floor)
//   paired/NAME/pose+J                       NAME's batches alternating with the
//                                            floor's, scalar or vector (the
//                                            gate's measure)
//   versus_floor/...                         the reference, simd's rows and Ceres
//                                            against the scalar floor (bench.md's
//                                            targets)
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "ominus/implementation.hpp"
#include "ominus/simd.hpp"
#include "registration.hpp"
#include "simd_subjects.hpp"
#ifdef OMINUS_WITH_PEERS
#include "peers.hpp"
#endif

namespace ominus::bench {
namespace {

// One batch of an implementation's work, with its buffers: what inverse/* times,
// and one side of paired/*.
class Batch {
 public:
  Batch(const Implementation* impl, bool with_jacobian)
      : impl_(impl), poses_(generic_poses()), out_(kBatch), J_(with_jacobian ? kBatch : 0),
        extra_(extra_poses(impl)) {}
  void run() {
    impl_->inverse_many(poses_, out_, J_);
    if (extra_ > 0)
      impl_->inverse_many(std::span(poses_).first(extra_), std::span(out_).first(extra_),
                          J_.empty() ? std::span<Jacobian>() : std::span(J_).first(extra_));
    benchmark::DoNotOptimize(out_.data());
    benchmark::DoNotOptimize(J_.data());
    benchmark::ClobberMemory();
  }

 private:
  const Implementation* impl_;
  std::vector<Pose> poses_;
  std::vector<PoseResult> out_;
  std::vector<Jacobian> J_;
  std::size_t extra_;
};

void inverse_batch(benchmark::State& state, const Implementation* impl, bool with_jacobian) {
  Batch batch(impl, with_jacobian);
  for (auto _ : state) batch.run();
  count_poses(state, kBatch);
}

void inverse_soa(benchmark::State& state, bool with_jacobian, simd::JacobianRows rows_of_J) {
  SoaBatch<simd::InverseArrays> batch(with_jacobian, rows_of_J);
  for (auto _ : state) batch.run();
  count_poses(state, kBatch);
}

// One pose at a time; the next input waits for the previous result (0 times
// it, added to the angles, so that no part of the next call can start early).
void latency(benchmark::State& state, const Implementation* impl, bool with_jacobian) {
  const std::vector<Pose> poses = generic_poses();
  Jacobian J = Jacobian::Zero();
  double carry = 0;
  for (auto _ : state) {
    for (const Pose& pose : poses) {
      Pose t = pose;
      t.tail<3>().array() += carry;
      const PoseResult r = impl->inverse(t, with_jacobian ? &J : nullptr);
      carry = (r.pose[kX] + r.pose[kRoll] + r.pose[kYaw] + r.cos_pitch + J(3, 5)) * 0.0;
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
      const Pose& t = poses_[i];
      const double s0 = std::sin(t[3]), c0 = std::cos(t[3]);
      const double s1 = std::sin(t[4]), c1 = std::cos(t[4]);
      const double s2 = std::sin(t[5]), c2 = std::cos(t[5]);
      out_[i] = std::atan2(s0, c1) + std::atan2(s1, c2) + std::atan2(s2, c0);
    }
    benchmark::DoNotOptimize(out_.data());
    benchmark::ClobberMemory();
  }

 private:
  std::vector<Pose> poses_;
  std::vector<double> out_;
};

void floor_3_sincos_3_atan2(benchmark::State& state) {
  ScalarFloor floor;
  for (auto _ : state) floor.run();
  count_poses(state, kBatch);
}

void floor_3_sincos_3_atan2_vector(benchmark::State& state) {
  VectorFloor<3> floor;
  for (auto _ : state) floor.run();
  count_poses(state, kBatch);
}

// The least a pose can take when each waits for the one before, as in
// latency/*: the six functions in the scalar entries' calls, chained
// (simd::transcendental_chain_floor).
void floor_latency_3_sincos_3_atan2(benchmark::State& state) {
  const std::vector<Pose> poses = generic_poses();
  std::array<std::vector<double>, 3> angles;
  for (std::size_t k = 0; k < 3; ++k)
    for (const Pose& t : poses) angles[k].push_back(t[static_cast<Eigen::Index>(3 + k)]);
  const std::array<const double*, 3> rows{angles[0].data(), angles[1].data(), angles[2].data()};
  for (auto _ : state) benchmark::DoNotOptimize(simd::transcendental_chain_floor(rows, kBatch));
  count_poses(state, kBatch);
}

}  // namespace

void register_inverse_benchmarks() {
  add("floor/3_sincos_3_atan2", floor_3_sincos_3_atan2);
  add("floor/3_sincos_3_atan2_vector", floor_3_sincos_3_atan2_vector);
  add("floor/latency_3_sincos_3_atan2", floor_latency_3_sincos_3_atan2);
  for (const Implementation* impl : registry())
    for (bool with_jacobian : {false, true}) {
      const std::string suffix = std::string(impl->name) + (with_jacobian ? "/pose+J" : "/pose");
      add("inverse/" + suffix, inverse_batch, impl, with_jacobian);
      add("latency/" + suffix, latency, impl, with_jacobian);
    }
#ifdef OMINUS_WITH_PEERS
  for (const Implementation* impl : peers())  // peers/, when built: batches only
    for (bool with_jacobian : {false, true}) {
      if (with_jacobian && !impl->has_jacobian) continue;
      add("inverse/" + std::string(impl->name) + (with_jacobian ? "/pose+J" : "/pose"), inverse_batch, impl,
          with_jacobian);
    }
#endif
  // The gate's pairs: pose + J of every implementation but the reference
  // against the floor in its own kind of math, on 1 thread: the scalar floor
  // for those that loop over the scalar entry, the vector floor for those with
  // a batch entry of their own (simd).  The ratios still have levels, as
  // whatever shares the core comes and goes (reports/baseline/speed.csv holds
  // each one's highest over several runs).  Against the other partners they
  // moved more when this was chosen: simd 0.27 or 0.33 of the scalar floor,
  // analytic 0.79 or 0.87 of the reference, which is the code that changes
  // most.  The reference, the seed as printed, is not gated for speed.
  const Implementation* reference = find_implementation("reference");
  for (const Implementation* impl : registry()) {
    if (impl == reference) continue;
    const std::string name = "paired/" + std::string(impl->name) + "/pose+J";
    if (impl->inverse_batch != nullptr)
      add_on(1, 1, name, paired<Batch, VectorFloor<3>>, Batch(impl, true), VectorFloor<3>());
    else
      add_on(1, 1, name, paired<Batch, ScalarFloor>, Batch(impl, true), ScalarFloor());
  }
  for (bool with_jacobian : {false, true})
    add(std::string("inverse_soa/simd") + (with_jacobian ? "/pose+J" : "/pose"), inverse_soa, with_jacobian,
        simd::JacobianRows::full);
  add("inverse_soa/simd/pose+J_compact", inverse_soa, true, simd::JacobianRows::compact);
  // The same pairs for what the speed targets compare, not gated: the ratios
  // between implementations that bench.md's targets take from these pairs
  // survive the machine's changes of pace, which separate medians do not.
  add_on(1, 1, "versus_floor/reference/pose+J", paired<Batch, ScalarFloor>, Batch(reference, true), ScalarFloor());
  add_on(1, 1, "versus_floor/simd_soa/pose+J", paired<SoaBatch<simd::InverseArrays>, ScalarFloor>,
         SoaBatch<simd::InverseArrays>(true), ScalarFloor());
#ifdef OMINUS_WITH_PEERS
  for (const Implementation* impl : peers())
    if (impl->name == "ceres_jet_value")
      add_on(1, 1, "versus_floor/ceres_jet_value/pose+J", paired<Batch, ScalarFloor>, Batch(impl, true),
             ScalarFloor());
#endif
}

}  // namespace ominus::bench
