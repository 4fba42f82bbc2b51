// t1 (+) t2 of the proper-Euler core 'zyz' (docs/design.md §13) against its
// definition (§12.2) evaluated in 100 digits, J1 and J2 against the
// definition differentiated by dual numbers over 100 digits; at every decade
// of the distance c' to the output's lock, on each lock family.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "ominus/dual.hpp"
#include "ominus/euler.hpp"
#include "ominus/proper_compose.hpp"
#include "ominus/proper_euler.hpp"
#include "ominus/sequence_reduction.hpp"
#include "ominus/sequence_rotation.hpp"
#include "sequence_accuracy.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus {
namespace {

using Wide = boost::multiprecision::cpp_bin_float_100;
using WideDual = Dual<Wide, 12>;  // d / d(t1, t2)

constexpr double pi = std::numbers::pi;
constexpr double u = 0x1p-53;
constexpr double kRotationUlps = 16;  // docs/design.md §13.5
constexpr double kJacobianRelative = 2e-14;
// c' below which J is not judged: the reference's own R3 entries, sums of
// O(1) products in 100 digits, are then short of 40 digits relative to c'.
constexpr double kJacobianDownTo = 1e-60;

const Wide& wide_pi() {
  static const Wide value = boost::math::constants::pi<Wide>();
  return value;
}

struct Reference {
  Matrix3<Wide> R3;
  std::array<Wide, 3> p3;
  double scale;                           // |p1| + |p2|: what the translation's rounding is relative to (p3 may cancel)
  Wide c;                                 // c' = |(R3_xz, R3_yz)|
  std::array<std::array<Wide, 12>, 6> J;  // [output][t1 then t2]
};

Reference reference(const Pose& t1, const Pose& t2) {
  std::array<WideDual, 12> x;
  for (int i = 0; i < 6; ++i) {
    x[static_cast<std::size_t>(i)] = WideDual::variable(Wide(t1[i]), i);
    x[static_cast<std::size_t>(i + 6)] = WideDual::variable(Wide(t2[i]), i + 6);
  }
  const Matrix3<WideDual> R1 = rotation_of(kZyz, x[3], x[4], x[5]), R2 = rotation_of(kZyz, x[9], x[10], x[11]);
  const Matrix3<WideDual> R3 = multiply(R1, R2);
  const Vector3<WideDual> v = multiply(R1, Vector3<WideDual>{x[6], x[7], x[8]});
  const EulerAngles<WideDual> angles = proper_angles_from_rotation(R3);  // a1, a2, a3
  Reference r;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r.R3[i][j] = R3[i][j].value;
  const std::array<WideDual, 6> out{v[0] + x[0], v[1] + x[1], v[2] + x[2], angles.roll, angles.pitch, angles.yaw};
  for (std::size_t i = 0; i < 3; ++i) r.p3[i] = out[i].value;
  r.scale = t1.head<3>().norm() + t2.head<3>().norm();
  for (std::size_t i = 0; i < 6; ++i) r.J[i] = out[i].d;
  r.c = sqrt(r.R3[0][2] * r.R3[0][2] + r.R3[1][2] * r.R3[1][2]);
  return r;
}

// Geodesic angle between the rotation of the result's angles and the exact R3.
double rotation_error(const Pose& result, const Reference& ref) {
  const Matrix3<Wide> A = rotation_of(kZyz, Wide(result[3]), Wide(result[4]), Wide(result[5]));
  const Matrix3<Wide> D = multiply(transpose(A), ref.R3);
  const Wide sx = D[2][1] - D[1][2], sy = D[0][2] - D[2][0], sz = D[1][0] - D[0][1];
  const Wide trace = D[0][0] + D[1][1] + D[2][2];
  return static_cast<double>(atan2(sqrt(sx * sx + sy * sy + sz * sz) / 2, (trace - 1) / 2));
}

double translation_error(const Pose& result, const Reference& ref) {
  Wide d2 = 0, n2 = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const Wide d = Wide(result[static_cast<int>(i)]) - ref.p3[i];
    d2 += d * d;
    n2 += ref.p3[i] * ref.p3[i];
  }
  return static_cast<double>(sqrt(d2) /
                             std::max(sqrt(n2), Wide(std::max(ref.scale, std::numeric_limits<double>::min()))));
}

// By output block (docs/design.md §3.3): the translation rows against their
// norm (at least 1), the angle rows against theirs; the larger error counts.
double jacobian_error(const Jacobian& J, const Reference& ref, int offset) {
  double worst = 0;
  for (const int first : {0, 3}) {
    Wide d2 = 0, n2 = 0;
    for (int i = first; i < first + 3; ++i)
      for (int j = 0; j < 6; ++j) {
        const Wide e = ref.J[static_cast<std::size_t>(i)][static_cast<std::size_t>(j + offset)];
        const Wide d = Wide(J(i, j)) - e;
        d2 += d * d;
        n2 += e * e;
      }
    const Wide norm = first == 0 ? std::max(sqrt(n2), Wide(1)) : sqrt(n2);
    worst = std::max(worst, static_cast<double>(sqrt(d2) / norm));
    if (!std::isfinite(worst) || std::isnan(worst)) return std::numeric_limits<double>::infinity();
  }
  return worst;
}

// --- Generators ------------------------------------------------------------

// x + y = L pi + epsilon, exactly as two doubles can: x the double nearest
// L pi, y the rest (to ~1e-32 of it) plus epsilon; for L = 0 both O(epsilon).
std::array<double, 2> pair_near(int L, double epsilon, double spread) {
  if (L == 0) return {epsilon * (1 + spread), -epsilon * spread};
  const Wide target = L * wide_pi();
  const double x = static_cast<double>(target);
  return {x, static_cast<double>(target - Wide(x) + Wide(epsilon))};
}

// One pair of poses whose output is near lock at distance ~10^-k, on family f:
// 0: d -> 0 (mod 2 pi) and b1 + b2 -> 0 or pi;  1: d -> pi and b1 - b2 -> 0 or pi;
// 2: b1, b2 themselves -> 0 or pi, d anywhere;  3: b1, b2 tiny, d -> 0.
// The other angles and the translations anywhere.
struct Pair {
  Pose t1, t2;
};
Pair near_lock_pair(int family, int k, std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0, 1), any(-pi, pi), translation(-10, 10);
  const auto epsilon = [&] { return std::pow(10.0, -k) * (1 + 9 * unit(random)) * (unit(random) < 0.5 ? -1 : 1); };
  const auto pick = [&](std::initializer_list<int> options) {
    return options
        .begin()[static_cast<std::size_t>(unit(random) * static_cast<double>(options.size())) % options.size()];
  };
  double a1 = any(random), g2 = any(random), b1 = 0, b2 = 0;
  switch (family) {
    case 0: {
      const auto d = pair_near(pick({0, 2, -2}), epsilon(), unit(random));
      a1 = d[0], g2 = d[1];
      const auto b = pair_near(pick({0, 1, 2}), epsilon(), unit(random));
      b1 = b[0], b2 = b[1];
      break;
    }
    case 1: {
      const auto d = pair_near(pick({1, -1}), epsilon(), unit(random));
      a1 = d[0], g2 = d[1];
      const auto b = pair_near(pick({0, 1}), epsilon(), unit(random));  // b1 + (-b2)
      b1 = b[0], b2 = -b[1];
      if (unit(random) < 0.5 && k < 15) b1 += 1, b2 += 1;  // b1 - b2 -> 0 with both O(1)
      break;
    }
    case 2: {
      const auto near = [&](int L) { return static_cast<double>(L * wide_pi() + Wide(epsilon())); };
      b1 = near(pick({0, 1})), b2 = near(pick({0, 1}));
      break;
    }
    default: {
      b1 = epsilon(), b2 = epsilon();
      const auto d = pair_near(0, epsilon(), unit(random));
      a1 = d[0], g2 = d[1];
    }
  }
  Pair p;
  p.t1 << translation(random), translation(random), translation(random), a1, b1, any(random);
  p.t2 << translation(random), translation(random), translation(random), any(random), b2, g2;
  return p;
}

Pair random_pair(std::mt19937_64& random) {
  std::uniform_real_distribution<double> any(-pi, pi), pitch(0, pi), translation(-10, 10);
  Pair p;
  p.t1 << translation(random), translation(random), translation(random), any(random), pitch(random), any(random);
  p.t2 << translation(random), translation(random), translation(random), any(random), pitch(random), any(random);
  return p;
}

// --- Checks ----------------------------------------------------------------

struct Errors {
  double rotation_ulps, translation, J1, J2, c;
  bool canonical, status_ok;
};

Errors errors_of(const Pair& p) {
  Jacobian J1, J2;
  const PoseResult r = proper_core_compose(p.t1, p.t2, &J1, &J2);
  const Reference ref = reference(p.t1, p.t2);
  Errors e;
  e.c = static_cast<double>(ref.c);
  e.rotation_ulps = rotation_error(r.pose, ref) / u;
  e.translation = translation_error(r.pose, ref);
  e.J1 = jacobian_error(J1, ref, 0);
  e.J2 = jacobian_error(J2, ref, 6);
  e.canonical = canonical(kZyz, r.pose);
  e.status_ok = r.status == (ref.c > 0 ? Status::ok : Status::singular) &&
                std::abs(r.cos_pitch - e.c) <= 8 * u * std::max(e.c, std::numeric_limits<double>::min());
  return e;
}

void check(const Errors& e) {
  RC_ASSERT(e.canonical);
  RC_ASSERT(e.status_ok);
  RC_ASSERT(e.rotation_ulps <= kRotationUlps);
  RC_ASSERT(e.translation <= 16 * u);
  if (e.c >= kJacobianDownTo) {
    RC_ASSERT(e.J1 <= kJacobianRelative);
    RC_ASSERT(e.J2 <= kJacobianRelative);
  }
}

RC_GTEST_PROP(ProperCompose, RandomPairsMatchTheDefinition, ()) {
  std::mt19937_64 random(*rc::gen::arbitrary<std::uint64_t>());
  const Pair p = random_pair(random);
  RC_LOG() << p.t1.transpose() << " | " << p.t2.transpose() << "\n";
  check(errors_of(p));
}

RC_GTEST_PROP(ProperCompose, NearLockPairsMatchTheDefinition, ()) {
  const int family = *rc::gen::inRange(0, 4), k = *rc::gen::inRange(1, 31);
  std::mt19937_64 random(*rc::gen::arbitrary<std::uint64_t>());
  const Pair p = near_lock_pair(family, k, random);
  RC_LOG() << family << " " << k << ": " << p.t1.transpose() << " | " << p.t2.transpose() << "\n";
  check(errors_of(p));
}

// Angles of any size: the output is canonical, and up to 2^50 rad (beyond,
// no accuracy is claimed: docs/design.md §3.1) the rotation within the claim.
RC_GTEST_PROP(ProperCompose, HugeAnglesGiveCanonicalOutput, ()) {
  std::mt19937_64 random(*rc::gen::arbitrary<std::uint64_t>());
  const int exponent = *rc::gen::oneOf(rc::gen::inRange(10, 27), rc::gen::inRange(27, 1024));
  const double scale = std::ldexp(1.0, exponent);
  std::uniform_real_distribution<double> huge(-scale, scale);
  Pair p = random_pair(random);
  for (const int i : {3, 4, 5}) p.t1[i] = huge(random), p.t2[i] = huge(random);
  RC_LOG() << p.t1.transpose() << " | " << p.t2.transpose() << "\n";
  Jacobian J1, J2;
  const PoseResult r = proper_core_compose(p.t1, p.t2, &J1, &J2);
  RC_ASSERT(canonical(kZyz, r.pose));
  RC_ASSERT(r.pose.allFinite());
  if (exponent <= 50) RC_ASSERT(rotation_error(r.pose, reference(p.t1, p.t2)) / u <= kRotationUlps);
}

TEST(ProperCompose, HugeAngleRotationErrorByMagnitude) {
  std::mt19937_64 random(11);
  std::printf("|angles| up to   rotation/u (worst of 40)\n");
  for (const int exponent : {10, 20, 24, 26, 28, 30, 40, 50}) {
    std::uniform_real_distribution<double> huge(-std::ldexp(1.0, exponent), std::ldexp(1.0, exponent));
    double worst = 0;
    for (int n = 0; n < 40; ++n) {
      Pair p = random_pair(random);
      for (const int i : {3, 4, 5}) p.t1[i] = huge(random), p.t2[i] = huge(random);
      const PoseResult r = proper_core_compose(p.t1, p.t2, nullptr, nullptr);
      worst = std::max(worst, rotation_error(r.pose, reference(p.t1, p.t2)) / u);
    }
    std::printf("2^%-2d            %.1f\n", exponent, worst);
    EXPECT_LE(worst, kRotationUlps);
  }
}

TEST(ProperCompose, LargestAnglesGiveFiniteCanonicalOutput) {
  const double big = std::numeric_limits<double>::max();
  Pose t1, t2;
  t1 << 1, 2, 3, big, -big, big;
  t2 << 1, 2, 3, big, big, -big;
  const PoseResult r = proper_core_compose(t1, t2, nullptr, nullptr);
  EXPECT_TRUE(r.pose.allFinite());
  EXPECT_TRUE(canonical(kZyz, r.pose)) << r.pose.transpose();
}

// At exact lock: singular, J's angle rows NaN, a3' = 0 and a1' the whole
// rotation about z (docs/design.md §12.3).  Doubles reach exact lock only
// with M = I (d = 0, b2 = -b1) or M = Rz(d) (b1 = b2 = 0): sin of a nonzero
// double is never 0, so a2' = pi is approached (near-lock tests), not reached.
TEST(ProperCompose, ExactLockIsSingularWithTheRule) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> any(-pi, pi);
  for (int n = 0; n < 200; ++n) {
    const double a1 = any(random), b = std::abs(any(random)), g1 = any(random), a2 = any(random);
    Pose t1, t2;
    const int kind = n % 2;
    const double b1 = kind == 0 ? b : 0.0;
    const double b2 = kind == 0 ? -b : 0.0;
    t1 << 1, 2, 3, a1, b1, g1;
    t2 << -1, 0.5, 2, a2, b2, kind == 0 ? -a1 : any(random);
    Jacobian J1, J2;
    const PoseResult r = proper_core_compose(t1, t2, &J1, &J2);
    const Reference ref = reference(t1, t2);
    ASSERT_LT(ref.c, 1e-90);  // 0 but for the reference's own rounding in 100 digits
    EXPECT_EQ(r.status, Status::singular);
    EXPECT_EQ(r.cos_pitch, 0.0);
    EXPECT_EQ(r.pose[5], 0.0);
    EXPECT_TRUE(canonical(kZyz, r.pose)) << r.pose.transpose();
    EXPECT_LE(rotation_error(r.pose, ref) / u, kRotationUlps) << t1.transpose() << " | " << t2.transpose();
    EXPECT_LE(translation_error(r.pose, ref), 16 * u);
    for (int j = 0; j < 6; ++j)
      for (int i = 3; i < 6; ++i) EXPECT_TRUE(std::isnan(J1(i, j)) && std::isnan(J2(i, j)));
    EXPECT_TRUE(J1.topRows<3>().allFinite() && J2.topRows<3>().allFinite());
  }
}

TEST(ProperCompose, NonFiniteInputIsInvalid) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const double bad : {nan, inf, -inf})
    for (int i = 0; i < 12; ++i) {
      Pose t1, t2;
      t1 << 1, 2, 3, 0.1, 0.2, 0.3;
      t2 << 1, 2, 3, 0.1, 0.2, 0.3;
      (i < 6 ? t1[i] : t2[i - 6]) = bad;
      Jacobian J1, J2;
      const PoseResult r = proper_core_compose(t1, t2, &J1, &J2);
      EXPECT_EQ(r.status, Status::invalid_input);
      EXPECT_TRUE(r.pose.array().isNaN().all() && std::isnan(r.cos_pitch));
      EXPECT_TRUE(J1.array().isNaN().all() && J2.array().isNaN().all());
    }
}

// Every proper-Euler sequence through the core (docs/design.md §12.5): D^-1 of
// the core's result has the sequence's R1 R2 and R1 p2 + p1, near lock too,
// and the translation rows of J1, J2 conjugated by D are the derivatives of
// the sequence's definition.
RC_GTEST_PROP(ProperCompose, EveryProperSequenceThroughTheCore, ()) {
  const Sequence s = *rc::gen::suchThat(rc::gen::elementOf(kAllSequences), [](Sequence q) { return q.proper(); });
  std::mt19937_64 random(*rc::gen::arbitrary<std::uint64_t>());
  const bool near = *rc::gen::arbitrary<bool>();
  const Pair core =
      near ? near_lock_pair(*rc::gen::inRange(0, 4), *rc::gen::inRange(1, 31), random) : random_pair(random);
  const SequenceReduction r = reduction_of(s);
  const Pose t1 = from_core(r, core.t1), t2 = from_core(r, core.t2);
  RC_LOG() << name_of(s) << ": " << t1.transpose() << " | " << t2.transpose() << "\n";
  Jacobian J1c, J2c;
  const PoseResult result = proper_core_compose(to_core(r, t1), to_core(r, t2), &J1c, &J2c);
  const Pose out = from_core(r, result.pose);
  const auto wide = [](Sequence q, const Pose& t) { return rotation_of(q, Wide(t[3]), Wide(t[4]), Wide(t[5])); };
  Reference ref;
  ref.R3 = multiply(wide(s, t1), wide(s, t2));
  const Vector3<Wide> v = multiply(wide(s, t1), Vector3<Wide>{Wide(t2[0]), Wide(t2[1]), Wide(t2[2])});
  for (std::size_t i = 0; i < 3; ++i) ref.p3[i] = v[i] + Wide(t1[static_cast<int>(i)]);
  ref.scale = t1.head<3>().norm() + t2.head<3>().norm();
  const Matrix3<Wide> A = rotation_of(s, Wide(out[3]), Wide(out[4]), Wide(out[5]));
  const Matrix3<Wide> D = multiply(transpose(A), ref.R3);
  const Wide sx = D[2][1] - D[1][2], sy = D[0][2] - D[2][0], sz = D[1][0] - D[0][1];
  const double angle =
      static_cast<double>(atan2(sqrt(sx * sx + sy * sy + sz * sz) / 2, (D[0][0] + D[1][1] + D[2][2] - 1) / 2));
  RC_ASSERT(angle / u <= kRotationUlps);
  RC_ASSERT(translation_error(out, ref) <= 16 * u);
  // J's translation rows through D against the sequence's definition
  // differentiated directly (its angle rows are the core's, moved by D).
  std::array<WideDual, 12> x;
  for (int i = 0; i < 6; ++i) {
    x[static_cast<std::size_t>(i)] = WideDual::variable(Wide(t1[i]), i);
    x[static_cast<std::size_t>(i + 6)] = WideDual::variable(Wide(t2[i]), i + 6);
  }
  const Vector3<WideDual> p = multiply(rotation_of(s, x[3], x[4], x[5]), Vector3<WideDual>{x[6], x[7], x[8]});
  const Jacobian J1 = jacobian_from_core(r, J1c), J2 = jacobian_from_core(r, J2c);
  Wide d2 = 0, n2 = 1;
  for (std::size_t i = 0; i < 3; ++i) {
    const WideDual p3 = p[i] + x[i];
    for (std::size_t j = 0; j < 12; ++j) {
      const double entry =
          j < 6 ? J1(static_cast<int>(i), static_cast<int>(j)) : J2(static_cast<int>(i), static_cast<int>(j - 6));
      d2 += (Wide(entry) - p3.d[j]) * (Wide(entry) - p3.d[j]);
      n2 += p3.d[j] * p3.d[j];
    }
  }
  RC_ASSERT(static_cast<double>(sqrt(d2 / n2)) <= kJacobianRelative);
}

// The worst errors per decade of c', over every family, printed; each decade
// within the targets.
TEST(ProperCompose, WorstErrorsPerDecadeOfDistanceToLock) {
  constexpr int kDecades = 320;  // c' in [10^-(k+1), 10^-k)
  std::array<double, kDecades> rotation{}, J1{}, J2{};
  std::array<int, kDecades> count{};
  std::mt19937_64 random(20261221);
  const auto record = [&](const Pair& p) {
    const Errors e = errors_of(p);
    if (!(e.c > 0)) return;
    const int k = std::clamp(static_cast<int>(std::floor(-std::log10(e.c))), 0, kDecades - 1);
    ++count[static_cast<std::size_t>(k)];
    rotation[static_cast<std::size_t>(k)] = std::max(rotation[static_cast<std::size_t>(k)], e.rotation_ulps);
    if (e.c >= kJacobianDownTo) {
      J1[static_cast<std::size_t>(k)] = std::max(J1[static_cast<std::size_t>(k)], e.J1);
      J2[static_cast<std::size_t>(k)] = std::max(J2[static_cast<std::size_t>(k)], e.J2);
    }
    EXPECT_TRUE(e.canonical && e.status_ok) << p.t1.transpose() << " | " << p.t2.transpose();
  };
  for (int n = 0; n < 300; ++n) record(random_pair(random));
  for (int family = 0; family < 4; ++family)
    for (int k = 1; k <= 30; ++k)
      for (int n = 0; n < 6; ++n) record(near_lock_pair(family, k, random));
  // Down to the limit of doubles: tiny b1, b2 and d (c' ~ their size).
  for (const int k : {40, 60, 100, 150, 200, 250, 290, 300})
    for (int n = 0; n < 6; ++n) record(near_lock_pair(3, k, random));
  std::printf("decade of c'     pairs  rotation/u   J1 by block   J2 by block\n");
  for (int k = 0; k < kDecades; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    if (count[i] == 0) continue;
    if (std::pow(10.0, -k) > kJacobianDownTo)
      std::printf("[1e-%03d, 1e-%03d) %5d  %10.2f  %12.2e  %12.2e\n", k + 1, k, count[i], rotation[i], J1[i], J2[i]);
    else
      std::printf("[1e-%03d, 1e-%03d) %5d  %10.2f  %12s  %12s\n", k + 1, k, count[i], rotation[i], "-", "-");
    EXPECT_LE(rotation[i], kRotationUlps) << "decade " << k;
    EXPECT_LE(J1[i], kJacobianRelative) << "decade " << k;
    EXPECT_LE(J2[i], kJacobianRelative) << "decade " << k;
  }
  for (int k = 0; k < 30; ++k) EXPECT_GT(count[static_cast<std::size_t>(k)], 0) << "no pair in decade " << k;
}

}  // namespace
}  // namespace ominus
