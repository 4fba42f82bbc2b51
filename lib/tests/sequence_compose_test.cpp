// ominus::compose in every Euler-angle sequence against the oracle in that
// sequence (docs/design.md §12): the rotation within 16 u at every distance to
// the output's lock, J1 and J2 by output block within 32 u where the claim of
// (+) holds (c' >= 1e-17), and the contract of docs/design.md §2.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "ominus/compose.hpp"
#include "ominus/oracle.hpp"
#include "ominus/sequence_reduction.hpp"
#include "sequence_accuracy.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double u = kUnitRoundoff;

struct Worst {
  double rotation = 0, jacobian = 0;
  double closest = 1;  // the smallest c' checked
};

void check(Sequence s, const Pose& t1, const Pose& t2, Worst& worst) {
  Jacobian J1, J2;
  const PoseResult r = compose(t1, t2, s, &J1, &J2);
  const oracle::Compose exact = oracle::compose(t1, t2, s);
  const std::string where = name_of(s) + " at t1 = " + text_of(t1) + ", t2 = " + text_of(t2);
  ASSERT_TRUE(canonical(s, r.pose)) << where;
  const double rotation = rotation_error(s, r.pose, exact.pose) / u;
  const double scale = std::max(t1.head<3>().norm() + t2.head<3>().norm(), 1e-300);
  EXPECT_LE(rotation, 16) << where;
  EXPECT_LE((r.pose.head<3>() - exact.pose.head<3>()).norm() / scale / u, 16) << where;
  worst.rotation = std::max(worst.rotation, rotation);
  worst.closest = std::min(worst.closest, exact.cos_pitch);
  if (exact.cos_pitch == 0) {
    EXPECT_EQ(r.status, Status::singular) << where;
    return;
  }
  ASSERT_EQ(r.status, Status::ok) << where;
  if (exact.cos_pitch < 1e-17) return;  // below the claim of (+) (docs/design.md §6.4)
  for (const int row : {0, 3}) {
    const double e1 = block_error(J1, exact.J_compose_t1, row) / u, e2 = block_error(J2, exact.J_compose_t2, row) / u;
    EXPECT_LE(e1, 32) << where << " J1 rows " << row << "..";
    EXPECT_LE(e2, 32) << where << " J2 rows " << row << "..";
    worst.jacobian = std::max({worst.jacobian, e1, e2});
  }
}

// Pairs whose core middle angles sum to the core's lock plus `distance`, the
// other angles random: M = Ry(a2 + b2) about the core's axes (docs/design.md
// §6.3, §12.4).  Tait-Bryan: a2 = fl(pi/2), b2 = (pi/2 - fl(pi/2)) + distance
// to ~1e-33; proper Euler: both tiny.  Mapped to the sequence by D^-1.
std::pair<Pose, Pose> middle_angles_next_to_lock(Sequence s, double distance, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-pi, pi), position(-10, 10);
  const SequenceReduction r = reduction_of(s);
  Pose c1, c2;
  c1 << position(rng), position(rng), position(rng), angle(rng), 0, angle(rng);
  c2 << position(rng), position(rng), position(rng), angle(rng), 0, angle(rng);
  // The core angles that meet in M, a1 of t1 and a3 of t2 (xyz: roll1, yaw2), cancel.
  c1[3] = 0, c2[5] = 0;
  if (r.proper) {
    c1[4] = distance / 2, c2[4] = distance / 2;
  } else {
    c1[4] = pi / 2, c2[4] = 6.123233995736766e-17 - distance;
  }
  return {from_core(r, c1), from_core(r, c2)};
}

TEST(SequenceCompose, EverySequenceMatchesTheOracleAtEveryDistanceToLock) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> angle(-pi, pi), wide_angle(-1e3, 1e3), position(-100, 100);
  for (const Sequence s : kAllSequences) {
    Worst worst;
    for (int n = 0; n < 40; ++n) {
      Pose t1, t2;
      t1 << position(rng), position(rng), position(rng), angle(rng), angle(rng), angle(rng);
      t2 << position(rng), position(rng), position(rng), angle(rng), angle(rng), angle(rng);
      check(s, t1, t2, worst);
      t1 << position(rng), position(rng), position(rng), wide_angle(rng), wide_angle(rng), wide_angle(rng);
      check(s, t1, t2, worst);
    }
    for (int k = 1; k <= 30; ++k) {
      const auto [t1, t2] = middle_angles_next_to_lock(s, std::pow(10.0, -k), rng);
      check(s, t1, t2, worst);
    }
    std::cout << name_of(s) << ": worst rotation " << worst.rotation << " u, J1 and J2 by block " << worst.jacobian
              << " u, down to c' = " << worst.closest << "\n";
    EXPECT_LT(worst.closest, 1e-29) << name_of(s) << ": the pairs did not reach the lock";
  }
}

TEST(SequenceCompose, XyzIsTheDefaultEntry) {
  Pose t1, t2;
  t1 << 0.1, -2, 3, 0.7, -1.2, 2.9;
  t2 << 1, 2, -3, -0.2, 0.4, -2.5;
  Jacobian A1, A2, B1, B2;
  const PoseResult a = compose(t1, t2, kXyz, &A1, &A2), b = compose(t1, t2, &B1, &B2);
  EXPECT_EQ(a.pose, b.pose);
  EXPECT_EQ(A1, B1);
  EXPECT_EQ(A2, B2);
}

TEST(SequenceCompose, NonFiniteInputGivesInvalidInputInEverySequence) {
  for (const Sequence s : kAllSequences) {
    Pose t1 = Pose::Zero(), t2 = Pose::Zero();
    t2[5] = std::numeric_limits<double>::infinity();
    Jacobian J1, J2;
    const PoseResult r = compose(t1, t2, s, &J1, &J2);
    EXPECT_EQ(r.status, Status::invalid_input) << name_of(s);
    EXPECT_TRUE(r.pose.array().isNaN().all() && J1.array().isNaN().all() && J2.array().isNaN().all()) << name_of(s);
  }
}

TEST(SequenceCompose, RejectsWhatIsNoSequence) {
  const Sequence twice{{Axis::y, Axis::z, Axis::z}, true};
  EXPECT_THROW(compose(Pose::Zero(), Pose::Zero(), twice), std::invalid_argument);
  EXPECT_THROW(oracle::compose(Pose::Zero(), Pose::Zero(), twice), std::invalid_argument);
}

}  // namespace
}  // namespace ominus
