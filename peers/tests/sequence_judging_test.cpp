// The judging in a peer's own sequence: the core's oracle samples moved to a
// sequence are the oracle's in that sequence, and the sweep's inputs in it
// have their outputs at the distance to lock of their decade, on both poles;
// the 'xyz'-only tools get only the peers in 'xyz'.
#include <gtest/gtest.h>

#include <cmath>

#include "error_model.hpp"
#include "generators.hpp"
#include "near_lock_sweep.hpp"
#include "ominus/oracle.hpp"
#include "ominus/sequence_reduction.hpp"
#include "peers.hpp"
#include "sequence_accuracy.hpp"

namespace ominus::peer {
namespace {

constexpr double kU = 0x1p-53;

TEST(SequenceJudging, MovedSamplesAreTheOraclesInTheSequence) {
  for (const Sequence& s : kAllSequences) {
    const Sequence core = detail::core_of(detail::reduction_of(s));
    const verify::OracleSample moved = moved_to(oracle_sample_in(core, "any", 40, 7), s);
    for (std::size_t i = 0; i < moved.poses.size(); ++i) {
      const oracle::Inverse direct = oracle::inverse(moved.poses[i], s);
      EXPECT_LE(props::rotation_error(moved.truth[i].pose, direct.pose, s), 4 * kU) << name_of(s);
      EXPECT_LE((moved.truth[i].pose.head<3>() - direct.pose.head<3>()).norm(),
                4 * kU * (1 + moved.poses[i].head<3>().norm()))
          << name_of(s);
      EXPECT_NEAR(moved.truth[i].cos_pitch, direct.cos_pitch, 4 * kU) << name_of(s);
    }
  }
}

// An implementation that returns the oracle's (-)t in a sequence: every sweep point is exact.
template <Sequence s>
PoseResult exact_in(const Pose& t, Jacobian*) {
  const oracle::Inverse o = oracle::inverse(t, s);
  return {o.pose, o.cos_pitch, Status::ok};
}

template <Sequence s>
void expect_sweep_reaches_the_lock() {
  const Implementation exact{.name = "exact", .summary = "the oracle", .inverse = exact_in<s>, .sequence = s};
  const NearLockSweep sweep = sweep_lock(exact);
  ASSERT_TRUE(sweep.safe_down_to.has_value()) << name_of(s);
  EXPECT_EQ(*sweep.safe_down_to, 1e-32) << name_of(s);
  for (const NearLockSweepPoint& p : sweep.points)
    if (p.decade <= 12)  // where 10^-decade is far above u: the output is made at its decade
      EXPECT_NEAR(std::log10(p.distance), -p.decade, 0.01) << name_of(s) << " decade " << p.decade;
}

TEST(SequenceJudging, SweepInputsReachTheLockOfTheirSequence) {
  expect_sweep_reaches_the_lock<kXyz>();
  expect_sweep_reaches_the_lock<kIntrinsicZyx>();
  expect_sweep_reaches_the_lock<Sequence{{Axis::x, Axis::z, Axis::y}, true}>();
  expect_sweep_reaches_the_lock<kIntrinsicZyz>();
  expect_sweep_reaches_the_lock<kZyz>();
  expect_sweep_reaches_the_lock<Sequence{{Axis::x, Axis::y, Axis::x}, true}>();
}

}  // namespace
}  // namespace ominus::peer

namespace ominus::peer {
namespace {

// The tools that judge in 'xyz' only (ominus sweep, the benchmarks) get peers(): never a peer in another sequence.
TEST(SequenceJudging, PeersForTheXyzToolsAreTheXyzOnes) {
  std::size_t in_xyz = 0;
  for (const Implementation* p : all_peers()) in_xyz += p->sequence == kXyz;
  EXPECT_EQ(peers().size(), in_xyz);
  for (const Implementation* p : peers()) EXPECT_EQ(p->sequence, kXyz) << p->name;
}

}  // namespace
}  // namespace ominus::peer
