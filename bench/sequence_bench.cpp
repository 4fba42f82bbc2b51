// Every Euler-angle sequence against extrinsic 'xyz', on 1 thread, each pair
// of subjects alternating batch by batch (registration.hpp's paired), so that
// counter time_ratio is the sequence's time over 'xyz''s in one run:
//   sequence/inverse/one_pose+J/NAME   ominus::inverse(t, NAME, &J), one pose at a time
//   sequence/inverse/rows+J/NAME       simd::inverse_rows(rows, n, NAME), full J rows
//   sequence/compose/one_pose+J/NAME   ominus::compose(t1, t2, NAME, &J1, &J2)
//   sequence/compose/rows+J/NAME       simd::compose_rows(rows, n, NAME)
// Each sequence's poses are the generic poses of its core moved by its
// reduction (sequence_reduction.hpp's from_core): the cores see the same
// poses in every sequence, so the ratio is what the sequence adds.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "ominus/compose.hpp"
#include "ominus/ominus.hpp"
#include "ominus/sequence.hpp"
#include "ominus/sequence_reduction.hpp"
#include "ominus/simd.hpp"
#include "registration.hpp"

namespace ominus::bench {
namespace {

// A short run per benchmark: 4 subjects x 24 sequences in the default run.
constexpr double kSequenceMinTime = 0.01;

std::vector<Pose> poses_in(Sequence sequence, unsigned stream) {
  const detail::SequenceReduction r = detail::reduction_of(sequence);
  std::vector<Pose> poses = generic_poses(stream);
  for (Pose& t : poses) t = detail::from_core(r, t);
  return poses;
}

// One pose at a time through the one-pose entry of the sequence, with J.
class OnePoseInverse {
 public:
  explicit OnePoseInverse(Sequence sequence)
      : sequence_(sequence), poses_(poses_in(sequence, 0)), out_(kBatch), J_(kBatch) {}
  void run() {
    for (std::size_t i = 0; i < kBatch; ++i) out_[i] = inverse(poses_[i], sequence_, &J_[i]);
    benchmark::DoNotOptimize(out_.data());
    benchmark::DoNotOptimize(J_.data());
    benchmark::ClobberMemory();
  }

 private:
  Sequence sequence_;
  std::vector<Pose> poses_;
  std::vector<PoseResult> out_;
  std::vector<Jacobian> J_;
};

class OnePoseCompose {
 public:
  explicit OnePoseCompose(Sequence sequence)
      : sequence_(sequence),
        t1_(poses_in(sequence, 0)),
        t2_(poses_in(sequence, 1)),
        out_(kBatch),
        J1_(kBatch),
        J2_(kBatch) {}
  void run() {
    for (std::size_t i = 0; i < kBatch; ++i) out_[i] = compose(t1_[i], t2_[i], sequence_, &J1_[i], &J2_[i]);
    benchmark::DoNotOptimize(out_.data());
    benchmark::DoNotOptimize(J1_.data());
    benchmark::DoNotOptimize(J2_.data());
    benchmark::ClobberMemory();
  }

 private:
  Sequence sequence_;
  std::vector<Pose> t1_, t2_;
  std::vector<PoseResult> out_;
  std::vector<Jacobian> J1_, J2_;
};

// simd's rows of the sequence, every row of J stored.  (The arrays are shared
// by copies: benchmarks are registered by value.)
class RowsInverse {
 public:
  explicit RowsInverse(Sequence sequence)
      : sequence_(sequence), arrays_(std::make_shared<simd::InverseArrays>(kBatch, true)) {
    const std::vector<Pose> t = poses_in(sequence, 0);
    for (std::size_t i = 0; i < kBatch; ++i) arrays_->set_input(i, t[i]);
    rows_ = arrays_->rows();
  }
  void run() {
    simd::inverse_rows(rows_, kBatch, sequence_);
    benchmark::DoNotOptimize(rows_.pose[0]);
    benchmark::ClobberMemory();
  }

 private:
  Sequence sequence_;
  std::shared_ptr<simd::InverseArrays> arrays_;
  simd::InverseRows rows_;
};

class RowsCompose {
 public:
  explicit RowsCompose(Sequence sequence)
      : sequence_(sequence), arrays_(std::make_shared<simd::ComposeArrays>(kBatch, true)) {
    const std::vector<Pose> t1 = poses_in(sequence, 0), t2 = poses_in(sequence, 1);
    for (std::size_t i = 0; i < kBatch; ++i) arrays_->set_input(i, t1[i], t2[i]);
    rows_ = arrays_->rows();
  }
  void run() {
    simd::compose_rows(rows_, kBatch, sequence_);
    benchmark::DoNotOptimize(rows_.pose[0]);
    benchmark::ClobberMemory();
  }

 private:
  Sequence sequence_;
  std::shared_ptr<simd::ComposeArrays> arrays_;
  simd::ComposeRows rows_;
};

// The subject of `sequence` paired with the same subject of 'xyz', both made
// when the benchmark runs (not when it is registered: 96 of them would hold
// half a gigabyte).
template <class Subject>
void add_against_xyz(const std::string& what, Sequence sequence) {
  const auto measure = [](benchmark::State& state, Sequence of) { paired(state, Subject(of), Subject(kXyz)); };
  benchmark::internal::Benchmark* b = add_on(1, 1, "sequence/" + what + "/" + name_of(sequence), measure, sequence);
  if (!min_time_given()) b->MinTime(kSequenceMinTime);
}

}  // namespace

void register_sequence_benchmarks() {
  for (const Sequence sequence : kAllSequences) {
    add_against_xyz<OnePoseInverse>("inverse/one_pose+J", sequence);
    add_against_xyz<RowsInverse>("inverse/rows+J", sequence);
    add_against_xyz<OnePoseCompose>("compose/one_pose+J", sequence);
    add_against_xyz<RowsCompose>("compose/rows+J", sequence);
  }
}

}  // namespace ominus::bench
