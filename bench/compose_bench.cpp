// The benchmarks of (+) over the implementations that provide it, on 1 and 2
// threads, beside a floor of its own in the same run:
//   compose/NAME/pose, compose/NAME/pose+J   batch throughput over 4096 generic
//                                            pairs (+J: J1 and J2), AoS, through
//                                            the batch entry (compose_many)
//   compose_soa/simd/...                     the same for simd in its own
//                                            layout: structure of arrays
//                                            (+J_compact: J's computed rows only)
//   compose_near_lock/NAME/pose+J            the same over pairs whose output is
//                                            near its lock (c' from 2e-5 to 0.2:
//                                            analytic's double-double entries)
//   compose_latency/NAME/pose+J              one pair at a time, each call
//                                            waiting for the one before
//   floor/6_sincos_3_atan2                   what any (+) costs at least: the
//                                            sine-cosine pairs of both inputs'
//                                            angles and three atan2 (glibc)
//   floor/6_sincos_3_atan2_vector            the same in simd's vector math, SoA
//   paired/compose/NAME/pose+J               NAME's batches alternating with the
//                                            floor's, scalar or vector (the
//                                            gate's measure)
//   versus_floor/compose/...                 the reference, simd and Ceres
//                                            against the scalar floor (bench.md's
//                                            targets)
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <utility>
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

// One batch of t1[i] (+) t2[i] with its buffers, through the batch entry
// (a loop over the scalar entry where an implementation has no batch of its own).
class ComposeBatch {
 public:
  ComposeBatch(const Implementation* impl, bool with_jacobians)
      : ComposeBatch(impl, with_jacobians, generic_poses(0), generic_poses(1)) {}
  ComposeBatch(const Implementation* impl, bool with_jacobians, std::vector<Pose> t1, std::vector<Pose> t2)
      : impl_(impl), t1_(std::move(t1)), t2_(std::move(t2)), out_(kBatch), J1_(with_jacobians ? kBatch : 0),
        J2_(with_jacobians ? kBatch : 0), extra_(extra_poses(impl)) {}
  void run() {
    impl_->compose_many(t1_, t2_, out_, J1_, J2_);
    if (extra_ > 0) {
      const auto first = [this](auto& v) { return v.empty() ? std::span<Jacobian>() : std::span(v).first(extra_); };
      impl_->compose_many(std::span(t1_).first(extra_), std::span(t2_).first(extra_), std::span(out_).first(extra_),
                          first(J1_), first(J2_));
    }
    benchmark::DoNotOptimize(out_.data());
    benchmark::DoNotOptimize(J1_.data());
    benchmark::DoNotOptimize(J2_.data());
    benchmark::ClobberMemory();
  }

 private:
  const Implementation* impl_;
  std::vector<Pose> t1_, t2_;
  std::vector<PoseResult> out_;
  std::vector<Jacobian> J1_, J2_;
  std::size_t extra_;
};

void compose_soa(benchmark::State& state, bool with_jacobians, simd::JacobianRows rows_of_J) {
  SoaBatch<simd::ComposeArrays> batch(with_jacobians, rows_of_J);
  for (auto _ : state) batch.run();
  count_poses(state, kBatch);
}

void compose_batch(benchmark::State& state, const Implementation* impl, bool with_jacobians) {
  ComposeBatch batch(impl, with_jacobians);
  for (auto _ : state) batch.run();
  count_poses(state, kBatch);
}

// Pairs whose output's pitch is pitch1 + pitch2 (roll1 = yaw2 = 0), within
// delta of +-pi/2, delta log-uniform from 2e-5 to 0.2; the other angles and
// the translations generic.
std::pair<std::vector<Pose>, std::vector<Pose>> near_lock_pairs() {
  std::vector<Pose> t1 = generic_poses(0), t2 = generic_poses(1);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> exponent(std::log(2e-5), std::log(0.2));
  for (std::size_t i = 0; i < kBatch; ++i) {
    const double pole = (i % 2 == 0 ? 1 : -1) * std::numbers::pi / 2;
    t1[i][kRoll] = 0;
    t2[i][kYaw] = 0;
    t2[i][kPitch] = pole - t1[i][kPitch] - (pole > 0 ? 1 : -1) * std::exp(exponent(random));
  }
  return {t1, t2};
}

void compose_near_lock(benchmark::State& state, const Implementation* impl) {
  auto [t1, t2] = near_lock_pairs();
  ComposeBatch batch(impl, true, std::move(t1), std::move(t2));
  for (auto _ : state) batch.run();
  count_poses(state, kBatch);
}

// One pair at a time; the next pair's angles wait for the previous result.
void compose_latency(benchmark::State& state, const Implementation* impl, bool with_jacobians) {
  const std::vector<Pose> t1s = generic_poses(0), t2s = generic_poses(1);
  Jacobian J1 = Jacobian::Zero(), J2 = Jacobian::Zero();
  double carry = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kBatch; ++i) {
      Pose t1 = t1s[i], t2 = t2s[i];
      t1.tail<3>().array() += carry;
      t2.tail<3>().array() += carry;
      const PoseResult r = impl->compose(t1, t2, with_jacobians ? &J1 : nullptr, with_jacobians ? &J2 : nullptr);
      carry = (r.pose[kX] + r.pose[kRoll] + r.pose[kYaw] + r.cos_pitch + J1(3, 5) + J2(5, 3)) * 0.0;
    }
    benchmark::DoNotOptimize(carry);
  }
  count_poses(state, kBatch);
}

// What every (+) must at least do: sine and cosine of the six input angles,
// and three atan2 for the output angles (glibc, one pair at a time).
class ComposeFloor {
 public:
  ComposeFloor() : t1_(generic_poses(0)), t2_(generic_poses(1)), out_(kBatch) {}
  void run() {
    for (std::size_t i = 0; i < kBatch; ++i) {
      const Pose& a = t1_[i];
      const Pose& b = t2_[i];
      double s[6], c[6];
      for (int k = 0; k < 3; ++k) {
        s[k] = std::sin(a[3 + k]), c[k] = std::cos(a[3 + k]);
        s[3 + k] = std::sin(b[3 + k]), c[3 + k] = std::cos(b[3 + k]);
      }
      out_[i] = std::atan2(s[0] + s[3], c[1] + c[4]) + std::atan2(s[1] + s[4], c[2] + c[5]) +
                std::atan2(s[2] + s[5], c[0] + c[3]);
    }
    benchmark::DoNotOptimize(out_.data());
    benchmark::ClobberMemory();
  }

 private:
  std::vector<Pose> t1_, t2_;
  std::vector<double> out_;
};

void floor_6_sincos_3_atan2(benchmark::State& state) {
  ComposeFloor floor;
  for (auto _ : state) floor.run();
  count_poses(state, kBatch);
}

void floor_6_sincos_3_atan2_vector(benchmark::State& state) {
  VectorFloor<6> floor;
  for (auto _ : state) floor.run();
  count_poses(state, kBatch);
}

}  // namespace

void register_compose_benchmarks() {
  add("floor/6_sincos_3_atan2", floor_6_sincos_3_atan2);
  add("floor/6_sincos_3_atan2_vector", floor_6_sincos_3_atan2_vector);
  for (bool with_jacobians : {false, true})
    add(std::string("compose_soa/simd") + (with_jacobians ? "/pose+J" : "/pose"), compose_soa, with_jacobians,
        simd::JacobianRows::full);
  add("compose_soa/simd/pose+J_compact", compose_soa, true, simd::JacobianRows::compact);
  std::vector<const Implementation*> composers;
  for (const Implementation* impl : registry())
    if (impl->compose != nullptr) composers.push_back(impl);
  for (const Implementation* impl : composers)
    for (bool with_jacobians : {false, true}) {
      const std::string suffix = std::string(impl->name) + (with_jacobians ? "/pose+J" : "/pose");
      add("compose/" + suffix, compose_batch, impl, with_jacobians);
      add("compose_latency/" + suffix, compose_latency, impl, with_jacobians);
    }
  for (const char* name : {"analytic", "simd"})
    add("compose_near_lock/" + std::string(name) + "/pose+J", compose_near_lock, find_implementation(name));
#ifdef OMINUS_WITH_PEERS
  for (const Implementation* impl : peers())
    if (impl->compose != nullptr)
      for (bool with_jacobians : {false, true}) {
        if (with_jacobians && !impl->has_jacobian) continue;
        add("compose/" + std::string(impl->name) + (with_jacobians ? "/pose+J" : "/pose"), compose_batch, impl,
            with_jacobians);
      }
#endif
  // The gate's pairs, as for (-)t: every (+) but the reference's against the
  // floor in its own kind of math (the vector floor for a batch (+) of its
  // own); the reference's, simd's and Ceres's against the scalar floor for
  // bench.md's targets, not gated.
  const Implementation* reference = find_implementation("reference");
  for (const Implementation* impl : composers) {
    const std::string name = "/compose/" + std::string(impl->name) + "/pose+J";
    if (impl == reference)
      add_on(1, 1, "versus_floor" + name, paired<ComposeBatch, ComposeFloor>, ComposeBatch(impl, true), ComposeFloor());
    else if (impl->compose_batch != nullptr) {
      add_on(1, 1, "paired" + name, paired<ComposeBatch, VectorFloor<6>>, ComposeBatch(impl, true),
             VectorFloor<6>());
      add_on(1, 1, "versus_floor" + name, paired<ComposeBatch, ComposeFloor>, ComposeBatch(impl, true), ComposeFloor());
    } else
      add_on(1, 1, "paired" + name, paired<ComposeBatch, ComposeFloor>, ComposeBatch(impl, true), ComposeFloor());
  }
  add_on(1, 1, "versus_floor/compose/simd_soa/pose+J", paired<SoaBatch<simd::ComposeArrays>, ComposeFloor>,
         SoaBatch<simd::ComposeArrays>(true), ComposeFloor());
#ifdef OMINUS_WITH_PEERS
  for (const Implementation* impl : peers())
    if (impl->compose != nullptr && impl->name == "ceres_jet_value")
      add_on(1, 1, "versus_floor/compose/ceres_jet_value/pose+J", paired<ComposeBatch, ComposeFloor>,
             ComposeBatch(impl, true), ComposeFloor());
#endif
}

}  // namespace ominus::bench
