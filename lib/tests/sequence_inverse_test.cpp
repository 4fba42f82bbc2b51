// ominus::inverse in every Euler-angle sequence against the oracle in that
// sequence (docs/design.md §12): the rotation within 16 u, J by output block
// within 32 u, at every decade of the distance to the output's lock, and the
// contract of docs/design.md §2 (status, canonical ranges, NaN).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "ominus/ominus.hpp"
#include "ominus/oracle.hpp"
#include "sequence_accuracy.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double u = kUnitRoundoff;

struct Worst {
  double rotation = 0, translation = 0, jacobian = 0;
};

// One pose: value, status and J against the oracle.
void check(Sequence s, const Pose& t, Worst& worst) {
  Jacobian J;
  const PoseResult r = inverse(t, s, &J);
  const oracle::Inverse exact = oracle::inverse(t, s);
  const std::string where = name_of(s) + " at t = " + text_of(t);
  ASSERT_TRUE(canonical(s, r.pose)) << where;
  const double rotation = rotation_error(s, r.pose, exact.pose) / u;
  const double translation =
      (r.pose.head<3>() - exact.pose.head<3>()).norm() / std::max(t.head<3>().norm(), 1e-300) / u;
  EXPECT_LE(rotation, 16) << where;
  EXPECT_LE(translation, 16) << where;
  worst.rotation = std::max(worst.rotation, rotation);
  worst.translation = std::max(worst.translation, translation);
  EXPECT_NEAR(r.cos_pitch, exact.cos_pitch, 16 * u * std::max(exact.cos_pitch, 1.0)) << where;
  if (exact.cos_pitch == 0) {
    EXPECT_EQ(r.status, Status::singular) << where;
    return;
  }
  ASSERT_EQ(r.status, Status::ok) << where;
  for (const int row : {0, 3}) {
    const double error = block_error(J, exact.J_inv_t, row) / u;
    EXPECT_LE(error, 32) << where << " rows " << row << "..\n" << J << "\noracle\n" << exact.J_inv_t;
    worst.jacobian = std::max(worst.jacobian, error);
  }
}

// t whose (-)t has a2' next to `lock` by `distance`: (-)t = u with that a2,
// so t = (-)u (the oracle's, rounded).
Pose approaching(Sequence s, double lock, double distance, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-pi, pi), position(-10, 10);
  const double a2 = lock > 0 ? lock - distance : lock + distance;
  Pose output;
  output << position(rng), position(rng), position(rng), angle(rng), a2, angle(rng);
  return oracle::inverse(output, s).pose;
}

TEST(SequenceInverse, EverySequenceMatchesTheOracleAtEveryDistanceToLock) {
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> angle(-pi, pi), wide_angle(-1e3, 1e3), position(-100, 100);
  for (const Sequence s : kAllSequences) {
    Worst worst;
    for (int n = 0; n < 40; ++n) {
      Pose t;
      t << position(rng), position(rng), position(rng), angle(rng), angle(rng), angle(rng);
      check(s, t, worst);
      t << position(rng), position(rng), position(rng), wide_angle(rng), wide_angle(rng), wide_angle(rng);
      check(s, t, worst);
    }
    // Both locks of a2: +-pi/2 (Tait-Bryan), 0 and pi (proper Euler).
    const double locks[2] = {s.proper() ? 0.0 : -pi / 2, s.proper() ? pi : pi / 2};
    for (const double lock : locks)
      for (int k = 1; k <= 30; k += 1) check(s, approaching(s, lock, std::pow(10.0, -k), rng), worst);
    std::cout << name_of(s) << ": worst rotation " << worst.rotation << " u, translation " << worst.translation
              << " u, J by block " << worst.jacobian << " u\n";
  }
}

// Angles up to 2^50 rad (beyond, no accuracy is claimed: docs/design.md §3.1)
// with a2 next to lock, where 'xyz' reduces psi +- phi modulo pi (§5.3).
TEST(SequenceInverse, HugeAnglesNextToLockStayWithinTheClaim) {
  std::mt19937_64 rng(7);
  for (const Sequence s : kAllSequences) {
    Worst worst;
    for (const int exponent : {20, 26, 28, 30, 40, 50}) {
      std::uniform_real_distribution<double> huge(-std::ldexp(1.0, exponent), std::ldexp(1.0, exponent));
      for (int n = 0; n < 8; ++n) {
        Pose t;
        t << 1, -2, 3, huge(rng), s.proper() ? 1e-9 : pi / 2 - 1e-9, huge(rng);
        check(s, t, worst);
      }
    }
  }
}

// The one input at lock that doubles hold exactly: proper Euler a2 = 0.
TEST(SequenceInverse, ProperEulerAtExactLockIsSingularWithTheRule) {
  for (const Sequence s : kAllSequences) {
    if (!s.proper()) continue;
    Pose t;
    t << 1, 2, 3, 0.3, 0.0, 0.4;
    Jacobian J;
    const PoseResult r = inverse(t, s, &J);
    EXPECT_EQ(r.status, Status::singular) << name_of(s);
    EXPECT_EQ(r.cos_pitch, 0.0);
    EXPECT_TRUE(std::isnan(J(3, 3)) && std::isnan(J(5, 5)));
    EXPECT_TRUE(J.topRows<3>().allFinite());
    // The rule: the angle applied last about fixed axes is 0, the other carries -(a1 + a3).
    const int last = s.intrinsic ? 3 : 5, other = s.intrinsic ? 5 : 3;
    EXPECT_EQ(r.pose[last], 0.0) << name_of(s);
    EXPECT_NEAR(r.pose[other], -0.7, 4 * u) << name_of(s);
    EXPECT_LE(rotation_error(s, r.pose, oracle::inverse(t, s).pose), 16 * u) << name_of(s);
  }
}

TEST(SequenceInverse, XyzIsTheDefaultEntry) {
  Pose t;
  t << 0.1, -2, 3, 0.7, -1.2, 2.9;
  Jacobian J1, J2;
  const PoseResult a = inverse(t, kXyz, &J1), b = inverse(t, &J2);
  EXPECT_EQ(a.pose, b.pose);
  EXPECT_EQ(J1, J2);
}

TEST(SequenceInverse, NonFiniteInputGivesInvalidInputInEverySequence) {
  for (const Sequence s : kAllSequences) {
    Pose t;
    t << 1, 2, 3, 0.1, std::numeric_limits<double>::quiet_NaN(), 0.2;
    Jacobian J;
    const PoseResult r = inverse(t, s, &J);
    EXPECT_EQ(r.status, Status::invalid_input) << name_of(s);
    EXPECT_TRUE(r.pose.array().isNaN().all() && J.array().isNaN().all()) << name_of(s);
  }
}

TEST(SequenceInverse, RejectsWhatIsNoSequence) {
  const Sequence twice{{Axis::x, Axis::x, Axis::y}, false};
  EXPECT_THROW(inverse(Pose::Zero(), twice), std::invalid_argument);
  EXPECT_THROW(oracle::inverse(Pose::Zero(), twice), std::invalid_argument);
}

}  // namespace
}  // namespace ominus
