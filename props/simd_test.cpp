// The SIMD implementation at every level this CPU supports: its batch entry
// (AoS blocks) and its structure-of-arrays entry give bit for bit what its
// scalar entry gives, pose by pose, whatever the other poses of the batch
// (near lock, at lock, non-finite, angles of 1e300: lanes do not leak into each
// other); the one-lane level is analytic; the non-finite and huge-angle
// contract holds.  The scalar entry is analytic's (one pose through 4-lane
// calls, or glibc's at the one-lane level); the catalogue's
// batch_entry_matches_oracle checks the vector code against the oracle (at
// the best level, and at AVX2 by the test simd.properties_avx2).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <span>
#include <tuple>
#include <vector>

#include "generators.hpp"
#include "ominus/compose.hpp"
#include "ominus/implementation.hpp"
#include "ominus/ominus.hpp"
#include "ominus/sequence.hpp"
#include "ominus/sequence_reduction.hpp"
#include "ominus/simd.hpp"
#include "ominus/simd_records.hpp"

namespace ominus::props {
namespace {

using simd::Level;

const Implementation& simd_impl() { return *find_implementation("simd"); }

std::vector<Level> supported_levels() {
  std::vector<Level> levels;
  for (const Level level : {Level::scalar, Level::avx2, Level::avx512})
    if (simd::supported(level)) levels.push_back(level);
  return levels;
}

// Makes `level` active for the life of the object, then restores the previous one.
class AtLevel {
 public:
  explicit AtLevel(Level level) : previous_(simd::active_level()) { ok_ = simd::use_level(level); }
  ~AtLevel() { simd::use_level(previous_); }
  AtLevel(const AtLevel&) = delete;
  AtLevel& operator=(const AtLevel&) = delete;
  bool ok() const { return ok_; }

 private:
  Level previous_;
  bool ok_;
};

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same_bits(const PoseResult& a, const PoseResult& b) {
  if (a.status != b.status || !same_bits(a.cos_pitch, b.cos_pitch)) return false;
  for (Eigen::Index k = 0; k < 6; ++k)
    if (!same_bits(a.pose[k], b.pose[k])) return false;
  return true;
}

bool same_bits(const Jacobian& a, const Jacobian& b) {
  for (Eigen::Index k = 0; k < 36; ++k)
    if (!same_bits(a.data()[k], b.data()[k])) return false;
  return true;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A pose with one non-finite entry (NaN, +inf or -inf) at a random place.
rc::Gen<Pose> non_finite_pose() {
  return rc::gen::apply(
      [](Pose t, int where, int which) {
        t[where] = which == 0 ? kNaN : which == 1 ? kInf : -kInf;
        return t;
      },
      any_pose(), rc::gen::inRange(0, 6), rc::gen::inRange(0, 3));
}

// Angles of +-1e300 (or 1e22) in place of some of a pose's.
rc::Gen<Pose> huge_angle_pose() {
  return rc::gen::apply(
      [](Pose t, int mask, bool negative, bool very) {
        const double huge = (negative ? -1 : 1) * (very ? 1e300 : 1e22);
        for (int k = 0; k < 3; ++k)
          if ((mask >> k) & 1) t[kRoll + k] = huge * (k + 1);
        return t;
      },
      any_pose(), rc::gen::inRange(1, 8), rc::gen::arbitrary<bool>(), rc::gen::arbitrary<bool>());
}

// Batches that mix every kind of pose, of any length (tails of every size).
rc::Gen<std::vector<Pose>> mixed_batch() {
  return rc::gen::container<std::vector<Pose>>(rc::gen::weightedOneOf<Pose>({{4, any_pose()},
                                                                             {2, output_near_lock_pose()},
                                                                             {2, output_lock_family_pose()},
                                                                             {1, non_finite_pose()},
                                                                             {1, huge_angle_pose()}}));
}

// Pairs that mix every kind of pair and pose: the pair generator (outputs
// next to and at lock from every direction), non-finite and huge angles in
// either pose.
rc::Gen<std::vector<std::pair<Pose, Pose>>> mixed_pairs() {
  const auto odd_pose = rc::gen::weightedOneOf<Pose>({{1, non_finite_pose()}, {1, huge_angle_pose()}});
  return rc::gen::container<std::vector<std::pair<Pose, Pose>>>(rc::gen::weightedOneOf<std::pair<Pose, Pose>>(
      {{6, compose_pair()},
       {1, rc::gen::pair(odd_pose, any_pose())},
       {1, rc::gen::pair(any_pose(), odd_pose)}}));
}

// The (+) batch through `entry` (AoS or rows) against the scalar (+) entry,
// pair by pair and bit for bit, at every level.
template <class Entry>
void expect_compose_batch_is_scalar_bitwise(const char* what, Entry entry) {
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    ASSERT_TRUE(at.ok());
    const bool passed = rc::check(std::string(what) + " == scalar (+) at " + std::string(simd::to_string(level)), [&] {
      const std::vector<std::pair<Pose, Pose>> pairs = *mixed_pairs();
      std::vector<Pose> t1, t2;
      for (const auto& [a, b] : pairs) t1.push_back(a), t2.push_back(b);
      std::vector<PoseResult> out(pairs.size());
      std::vector<Jacobian> J1(pairs.size()), J2(pairs.size());
      entry(t1, t2, out, J1, J2);
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        Jacobian J1_scalar, J2_scalar;
        const PoseResult scalar = simd_impl().compose(t1[i], t2[i], &J1_scalar, &J2_scalar);
        RC_LOG() << "pair " << i << " of " << pairs.size() << "\n";
        RC_ASSERT(same_bits(out[i], scalar));
        RC_ASSERT(same_bits(J1[i], J1_scalar));
        RC_ASSERT(same_bits(J2[i], J2_scalar));
      }
    });
    EXPECT_TRUE(passed) << simd::to_string(level);
  }
}

TEST(Simd, ComposeBatchEntryAgreesBitwiseWithScalarEntryAtEveryLevel) {
  expect_compose_batch_is_scalar_bitwise("batch", [](std::span<const Pose> t1, std::span<const Pose> t2,
                                                     std::span<PoseResult> out, std::span<Jacobian> J1,
                                                     std::span<Jacobian> J2) {
    simd_impl().compose_many(t1, t2, out, J1, J2);
    // Without J, or with one of them, the same values.
    std::vector<PoseResult> pose_only(t1.size()), with_one(t1.size());
    std::vector<Jacobian> J_one(t1.size());
    simd_impl().compose_many(t1, t2, pose_only, {}, {});
    for (std::size_t i = 0; i < t1.size(); ++i) RC_ASSERT(same_bits(pose_only[i], out[i]));
    simd_impl().compose_many(t1, t2, with_one, J_one, {});
    for (std::size_t i = 0; i < t1.size(); ++i) RC_ASSERT(same_bits(with_one[i], out[i]) && same_bits(J_one[i], J1[i]));
    simd_impl().compose_many(t1, t2, with_one, {}, J_one);
    for (std::size_t i = 0; i < t1.size(); ++i) RC_ASSERT(same_bits(with_one[i], out[i]) && same_bits(J_one[i], J2[i]));
  });
}

TEST(Simd, ComposeStructureOfArraysEntryAgreesBitwiseWithScalarEntryAtEveryLevel) {
  expect_compose_batch_is_scalar_bitwise("rows", [](std::span<const Pose> t1, std::span<const Pose> t2,
                                                    std::span<PoseResult> out, std::span<Jacobian> J1,
                                                    std::span<Jacobian> J2) {
    simd::ComposeArrays arrays(t1.size(), true);
    for (std::size_t i = 0; i < t1.size(); ++i) arrays.set_input(i, t1[i], t2[i]);
    simd::compose_rows(arrays.rows(), t1.size());
    for (std::size_t i = 0; i < t1.size(); ++i) {
      out[i] = arrays.result(i);
      J1[i] = arrays.jacobian_1(i);
      J2[i] = arrays.jacobian_2(i);
    }
  });
}

// The structure of J(-), J1(+) and J2(+) (simd.hpp) is what the kernels
// compute wherever the status is not invalid_input, and the compact rows
// (structural rows left null) give the full rows' matrices bit for bit.
bool follows_structure(const Jacobian& J, const simd::JacobianStructure& structure) {
  for (std::size_t k = 0; k < 36; ++k)
    if (structure[k] != simd::kComputed &&
        !same_bits(J(static_cast<Eigen::Index>(k / 6), static_cast<Eigen::Index>(k % 6)), structure[k]))
      return false;
  return true;
}

TEST(Simd, CompactJacobianRowsAreTheFullRowsAtEveryLevel) {
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    ASSERT_TRUE(at.ok());
    const bool passed = rc::check(std::string("compact J at ") + std::string(simd::to_string(level)), [] {
      const std::vector<Pose> poses = *mixed_batch();
      simd::InverseArrays full(poses.size(), true), compact(poses.size(), true, simd::JacobianRows::compact);
      for (std::size_t i = 0; i < poses.size(); ++i) full.set_input(i, poses[i]), compact.set_input(i, poses[i]);
      simd::inverse_rows(full.rows(), poses.size());
      simd::inverse_rows(compact.rows(), poses.size());
      for (std::size_t i = 0; i < poses.size(); ++i) {
        RC_ASSERT(same_bits(compact.jacobian(i), full.jacobian(i)));  // NaN everywhere for invalid input
        if (full.status[i] != Status::invalid_input)
          RC_ASSERT(follows_structure(full.jacobian(i), simd::kInverseJacobianStructure));
      }
      const std::vector<std::pair<Pose, Pose>> pairs = *mixed_pairs();
      simd::ComposeArrays full2(pairs.size(), true), compact2(pairs.size(), true, simd::JacobianRows::compact);
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        full2.set_input(i, pairs[i].first, pairs[i].second);
        compact2.set_input(i, pairs[i].first, pairs[i].second);
      }
      simd::compose_rows(full2.rows(), pairs.size());
      simd::compose_rows(compact2.rows(), pairs.size());
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        RC_ASSERT(same_bits(compact2.jacobian_1(i), full2.jacobian_1(i)));
        RC_ASSERT(same_bits(compact2.jacobian_2(i), full2.jacobian_2(i)));
        if (full2.status[i] == Status::invalid_input) continue;
        RC_ASSERT(follows_structure(full2.jacobian_1(i), simd::kComposeJacobian1Structure));
        RC_ASSERT(follows_structure(full2.jacobian_2(i), simd::kComposeJacobian2Structure));
      }
    });
    EXPECT_TRUE(passed) << simd::to_string(level);
  }
}

TEST(Simd, IsRegisteredAndRunsAtTheBestLevel) {
  ASSERT_NE(find_implementation("simd"), nullptr);
  EXPECT_TRUE(simd::supported(Level::scalar));
  EXPECT_TRUE(simd::supported(simd::best_level()));
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    EXPECT_TRUE(at.ok());
    EXPECT_EQ(simd::active_level(), level);
  }
  for (const Level level : {Level::avx2, Level::avx512})
    if (!simd::supported(level)) {
      EXPECT_FALSE(simd::use_level(level)) << simd::to_string(level);
    }
  std::cout << "best level on this CPU: " << simd::to_string(simd::best_level()) << "\n";
}

TEST(Simd, BatchEntryAgreesBitwiseWithScalarEntryAtEveryLevel) {
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    ASSERT_TRUE(at.ok());
    const bool passed = rc::check(std::string("batch == scalar at ") + std::string(simd::to_string(level)), [] {
      const std::vector<Pose> poses = *mixed_batch();
      std::vector<PoseResult> out(poses.size());
      std::vector<Jacobian> J(poses.size());
      simd_impl().inverse_many(poses, out, J);
      std::vector<PoseResult> out_pose_only(poses.size());
      simd_impl().inverse_many(poses, out_pose_only, {});
      for (std::size_t i = 0; i < poses.size(); ++i) {
        Jacobian J_scalar;
        const PoseResult scalar = simd_impl().inverse(poses[i], &J_scalar);
        RC_ASSERT(same_bits(out[i], scalar));
        RC_ASSERT(same_bits(out_pose_only[i], scalar));
        RC_ASSERT(same_bits(J[i], J_scalar));
      }
    });
    EXPECT_TRUE(passed) << simd::to_string(level);
  }
}

// Big batches, whose results and J pass simd's streaming threshold
// (simd_records.hpp), so that the vector levels write them past the caches:
// `pattern` repeated to `count` poses.
std::vector<Pose> repeated(const std::vector<Pose>& pattern, std::size_t count) {
  std::vector<Pose> poses;
  poses.reserve(count);
  for (std::size_t i = 0; i < count; ++i) poses.push_back(pattern[i % pattern.size()]);
  return poses;
}

// More records of `bytes` than streaming needs, ending in a partial vector
// of `tail` (mod 8) records.
std::size_t streamed_count(std::size_t bytes, std::size_t tail) {
  return (detail::simd::kStreamAboveBytes / bytes / 8 + 1) * 8 + tail;
}

// Arrays of `count` records and one more, a guard that must stay as it is.
template <class T>
struct Guarded {
  std::vector<T> all;
  explicit Guarded(std::size_t count) : all(count + 1) {
    std::memset(static_cast<void*>(&all.back()), 0x5A, sizeof(T));
  }
  std::span<T> records() { return std::span(all).first(all.size() - 1); }
  bool guard_kept() const {
    const auto* bytes = reinterpret_cast<const unsigned char*>(&all.back());
    return std::all_of(bytes, bytes + sizeof(T), [](unsigned char b) { return b == 0x5A; });
  }
};

const double* words(const void* records) { return static_cast<const double*>(records); }

TEST(Simd, BigBatchesStreamedPastTheCachesAgreeBitwiseWithScalarEntryAtEveryLevel) {
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    ASSERT_TRUE(at.ok());
    rc::Random seed(static_cast<std::uint64_t>(level) + 1);
    std::vector<Pose> pattern = mixed_batch()(seed.split(), 100).value(), other = mixed_batch()(seed, 100).value();
    pattern.push_back(Pose::Zero()), other.push_back(Pose::Ones());
    // (-)t with J (a tail of one pose), and the pose alone (a smaller record: more poses; a tail of 7).
    for (const bool with_J : {true, false}) {
      const std::size_t bytes = sizeof(PoseResult) + (with_J ? sizeof(Jacobian) : 0);
      const std::vector<Pose> poses = repeated(pattern, streamed_count(bytes, with_J ? 1 : 7));
      Guarded<PoseResult> out(poses.size());
      Guarded<Jacobian> J(with_J ? poses.size() : 0);
      const std::span<Jacobian> J_records = with_J ? J.records() : std::span<Jacobian>();
      EXPECT_TRUE(detail::simd::streams_past_caches(poses.size(), bytes, {words(out.all.data()), words(J.all.data())}));
      simd_impl().inverse_many(poses, out.records(), J_records);
      ASSERT_TRUE(out.guard_kept() && J.guard_kept()) << simd::to_string(level);
      for (std::size_t i = 0; i < poses.size(); ++i) {
        Jacobian J_scalar;
        const PoseResult scalar = simd_impl().inverse(poses[i], &J_scalar);
        ASSERT_TRUE(same_bits(out.all[i], scalar) && (!with_J || same_bits(J.all[i], J_scalar)))
            << "pose " << i << " of " << poses.size() << " at " << simd::to_string(level);
      }
    }
    // (+) with J1 and J2, J1 alone and J2 alone, with tails of 1, 7 and 5 pairs.
    for (const auto& [with1, with2, tail] : {std::tuple{true, true, 1}, {true, false, 7}, {false, true, 5}}) {
      const std::size_t bytes = sizeof(PoseResult) + (with1 + with2) * sizeof(Jacobian);
      const std::size_t pairs = streamed_count(bytes, static_cast<std::size_t>(tail));
      const std::vector<Pose> t1 = repeated(pattern, pairs), t2 = repeated(other, pairs);
      Guarded<PoseResult> out(pairs);
      Guarded<Jacobian> J1(with1 ? pairs : 0), J2(with2 ? pairs : 0);
      EXPECT_TRUE(detail::simd::streams_past_caches(pairs, bytes, {words(out.all.data()), words(J1.all.data())}));
      simd_impl().compose_many(t1, t2, out.records(), with1 ? J1.records() : std::span<Jacobian>(),
                               with2 ? J2.records() : std::span<Jacobian>());
      ASSERT_TRUE(out.guard_kept() && J1.guard_kept() && J2.guard_kept()) << simd::to_string(level);
      for (std::size_t i = 0; i < pairs; ++i) {
        Jacobian J1_scalar, J2_scalar;
        const PoseResult scalar = simd_impl().compose(t1[i], t2[i], &J1_scalar, &J2_scalar);
        ASSERT_TRUE(same_bits(out.all[i], scalar) && (!with1 || same_bits(J1.all[i], J1_scalar)) &&
                    (!with2 || same_bits(J2.all[i], J2_scalar)))
            << "pair " << i << " of " << pairs << " at " << simd::to_string(level);
      }
    }
  }
}

TEST(Simd, StructureOfArraysEntryAgreesBitwiseWithScalarEntryAtEveryLevel) {
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    ASSERT_TRUE(at.ok());
    const bool passed = rc::check(std::string("rows == scalar at ") + std::string(simd::to_string(level)), [] {
      const std::vector<Pose> poses = *mixed_batch();
      simd::InverseArrays arrays(poses.size(), true);
      for (std::size_t i = 0; i < poses.size(); ++i) arrays.set_input(i, poses[i]);
      simd::inverse_rows(arrays.rows(), poses.size());
      for (std::size_t i = 0; i < poses.size(); ++i) {
        Jacobian J_scalar;
        const PoseResult scalar = simd_impl().inverse(poses[i], &J_scalar);
        RC_ASSERT(same_bits(arrays.result(i), scalar));
        RC_ASSERT(same_bits(arrays.jacobian(i), J_scalar));
      }
    });
    EXPECT_TRUE(passed) << simd::to_string(level);
  }
}

// The one-lane level's kernel is analytic's arithmetic with glibc's functions
// (the batch entry: the scalar entry is analytic's own).
RC_GTEST_PROP(Simd, OneLaneLevelIsAnalyticBitForBit, ()) {
  const AtLevel at(Level::scalar);
  const Pose t =
      *rc::gen::weightedOneOf<Pose>({{4, any_pose()}, {2, output_lock_family_pose()}, {1, huge_angle_pose()}});
  std::vector<PoseResult> simd(1);
  std::vector<Jacobian> J_simd(1);
  simd_impl().inverse_many(std::span(&t, 1), simd, J_simd);
  Jacobian J_analytic;
  const PoseResult analytic = find_implementation("analytic")->inverse(t, &J_analytic);
  RC_ASSERT(same_bits(simd[0], analytic));
  RC_ASSERT(same_bits(J_simd[0], J_analytic));
}

TEST(Simd, NonFiniteInputGivesInvalidInputAndNaNEverywhereAtEveryLevel) {
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    ASSERT_TRUE(at.ok());
    const bool passed = rc::check(std::string("non-finite at ") + std::string(simd::to_string(level)), [] {
      const Pose t = *non_finite_pose();
      Jacobian J;
      const PoseResult r = simd_impl().inverse(t, &J);
      RC_ASSERT(r.status == Status::invalid_input);
      RC_ASSERT(std::isnan(r.cos_pitch));
      RC_ASSERT(r.pose.array().isNaN().all());
      RC_ASSERT(J.array().isNaN().all());
    });
    EXPECT_TRUE(passed) << simd::to_string(level);
  }
}

TEST(Simd, HugeAnglesGiveAFiniteCanonicalPoseAtEveryLevel) {
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    ASSERT_TRUE(at.ok());
    const bool passed = rc::check(std::string("1e300 at ") + std::string(simd::to_string(level)), [] {
      const Pose t = *huge_angle_pose();
      const PoseResult r = simd_impl().inverse(t, nullptr);
      RC_ASSERT(r.status != Status::invalid_input);
      RC_ASSERT(r.pose.allFinite());
      RC_ASSERT(std::isfinite(r.cos_pitch));
      RC_ASSERT(r.pose[kRoll] > -std::numbers::pi && r.pose[kRoll] <= std::numbers::pi);
      RC_ASSERT(r.pose[kYaw] > -std::numbers::pi && r.pose[kYaw] <= std::numbers::pi);
      RC_ASSERT(std::abs(r.pose[kPitch]) <= std::numbers::pi / 2);
    });
    EXPECT_TRUE(passed) << simd::to_string(level);
  }
}

// Every Euler-angle sequence: the rows' entries with a sequence give bit for
// bit what ominus::inverse(t, sequence) and ominus::compose(t1, t2, sequence)
// give, at every level, with and without J.  The poses are the sequence's
// images of the core's hard cases (sequence_reduction.hpp's from_core): for
// Tait-Bryan ones the 'xyz' generators' (output next to and at lock, input at
// lock), for proper Euler ones a2 at and next to 0 and pi; angles of exactly
// 0, -0, +-pi and +-pi/2; non-finite entries and huge angles.

// An angle where the reductions' signs matter: 0, -0, +-pi, +-pi/2, or one of
// them moved by a few ulps or by a log-uniform amount.
rc::Gen<double> special_angle() {
  constexpr double pi = std::numbers::pi;
  return rc::gen::apply(
      [](int which, int ulps, bool far, double small) {
        const double base[] = {0.0, -0.0, pi, -pi, pi / 2, -pi / 2};
        double a = base[which];
        if (far) return a + small;
        for (int k = 0; k < ulps; ++k) a = std::nextafter(a, ulps % 2 == 0 ? 4.0 : -4.0);
        return a;
      },
      rc::gen::inRange(0, 6), rc::gen::inRange(0, 4), rc::gen::arbitrary<bool>(), log_uniform_small(1, 16));
}

// A proper-Euler core pose at or next to its lock: a2 at 0 or pi.
rc::Gen<Pose> proper_lock_pose() {
  return rc::gen::apply(
      [](Pose t, double a2, double a1, bool other_angles_special) {
        t[4] = a2;
        if (other_angles_special) t[3] = a1, t[5] = -a1;
        return t;
      },
      any_pose(),
      rc::gen::mapcat(rc::gen::elementOf(std::vector<double>{0.0, -0.0, std::numbers::pi, -std::numbers::pi}),
                      [](double a2) {
                        return rc::gen::weightedOneOf<double>(
                            {{1, rc::gen::just(a2)},
                             {2, rc::gen::map(log_uniform_small(1, 17), [a2](double d) { return a2 + d; })},
                             {2, rc::gen::map(log_uniform_small(1, 17), [a2](double d) { return a2 - d; })}});
                      }),
      special_angle(), rc::gen::arbitrary<bool>());
}

// A pose with every angle special.
rc::Gen<Pose> special_angles_pose() {
  return rc::gen::apply(
      [](Pose t, double a1, double a2, double a3) {
        t[3] = a1, t[4] = a2, t[5] = a3;
        return t;
      },
      any_pose(), special_angle(), special_angle(), special_angle());
}

// A core pose from the hard cases of the sequence's core.
rc::Gen<Pose> core_pose(Sequence sequence) {
  if (sequence.proper())
    return rc::gen::weightedOneOf<Pose>({{3, any_pose()},
                                         {4, proper_lock_pose()},
                                         {2, special_angles_pose()},
                                         {1, non_finite_pose()},
                                         {1, huge_angle_pose()}});
  return rc::gen::weightedOneOf<Pose>({{3, any_pose()},
                                       {2, output_near_lock_pose()},
                                       {2, output_lock_family_pose()},
                                       {1, input_lock_pose()},
                                       {2, special_angles_pose()},
                                       {1, non_finite_pose()},
                                       {1, huge_angle_pose()}});
}

// Poses of the sequence whose core poses are the core's hard cases.
rc::Gen<std::vector<Pose>> sequence_batch(Sequence sequence) {
  const detail::SequenceReduction r = detail::reduction_of(sequence);
  return rc::gen::container<std::vector<Pose>>(
      rc::gen::map(core_pose(sequence), [r](const Pose& core) { return detail::from_core(r, core); }));
}

// Pairs of the sequence: for Tait-Bryan ones the 'xyz' pair generator's, for
// proper Euler ones t2 = (-)t1 (+) t3 with t3 at or next to lock, so that
// t1 (+) t2 is at or next to the output's lock; and odd poses on either side.
rc::Gen<std::vector<std::pair<Pose, Pose>>> sequence_pairs(Sequence sequence) {
  const detail::SequenceReduction r = detail::reduction_of(sequence);
  const auto odd_pose = rc::gen::weightedOneOf<Pose>({{1, non_finite_pose()}, {1, huge_angle_pose()}});
  const auto core_pair =
      sequence.proper() ? rc::gen::apply(
                              [](const Pose& t1, const Pose& t3) {
                                return std::pair{t1, ominus::compose(ominus::inverse(t1, kZyz).pose, t3, kZyz).pose};
                              },
                              any_pose(), proper_lock_pose())
                        : compose_pair();
  const auto pair =
      rc::gen::weightedOneOf<std::pair<Pose, Pose>>({{6, core_pair},
                                                     {1, rc::gen::pair(any_pose(), any_pose())},
                                                     {1, rc::gen::pair(special_angles_pose(), special_angles_pose())},
                                                     {1, rc::gen::pair(odd_pose, any_pose())},
                                                     {1, rc::gen::pair(any_pose(), odd_pose)}});
  return rc::gen::container<std::vector<std::pair<Pose, Pose>>>(rc::gen::map(pair, [r](const std::pair<Pose, Pose>& p) {
    return std::pair{detail::from_core(r, p.first), detail::from_core(r, p.second)};
  }));
}

// (-) of `poses` in `sequence` through the rows, with J (full rows) or without.
std::vector<std::pair<PoseResult, Jacobian>> inverse_rows_in(Sequence sequence, const std::vector<Pose>& poses,
                                                             bool with_J) {
  simd::InverseArrays arrays(poses.size(), with_J);
  for (std::size_t i = 0; i < poses.size(); ++i) arrays.set_input(i, poses[i]);
  simd::inverse_rows(arrays.rows(), poses.size(), sequence);
  std::vector<std::pair<PoseResult, Jacobian>> out;
  for (std::size_t i = 0; i < poses.size(); ++i)
    out.emplace_back(arrays.result(i), with_J ? arrays.jacobian(i) : Jacobian::Zero());
  return out;
}

void expect_sequence_inverse_rows_are_one_pose_bitwise(const std::vector<Pose>& poses, Sequence sequence) {
  const auto with_J = inverse_rows_in(sequence, poses, true);
  const auto without_J = inverse_rows_in(sequence, poses, false);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Jacobian J;
    const PoseResult one = ominus::inverse(poses[i], sequence, &J);
    RC_LOG() << "pose " << i << " of " << poses.size() << ": " << poses[i].transpose() << "\n";
    RC_ASSERT(same_bits(with_J[i].first, one));
    RC_ASSERT(same_bits(with_J[i].second, J));
    RC_ASSERT(same_bits(without_J[i].first, ominus::inverse(poses[i], sequence)));
  }
}

void expect_sequence_compose_rows_are_one_pose_bitwise(const std::vector<std::pair<Pose, Pose>>& pairs,
                                                       Sequence sequence) {
  simd::ComposeArrays arrays(pairs.size(), true), pose_only(pairs.size(), false);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    arrays.set_input(i, pairs[i].first, pairs[i].second);
    pose_only.set_input(i, pairs[i].first, pairs[i].second);
  }
  simd::compose_rows(arrays.rows(), pairs.size(), sequence);
  simd::compose_rows(pose_only.rows(), pairs.size(), sequence);
  // J1 alone: J2's rows null.
  simd::ComposeArrays first_only(pairs.size(), true);
  for (std::size_t i = 0; i < pairs.size(); ++i) first_only.set_input(i, pairs[i].first, pairs[i].second);
  simd::ComposeRows rows = first_only.rows();
  rows.J2.fill(nullptr);
  simd::compose_rows(rows, pairs.size(), sequence);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    Jacobian J1, J2;
    const auto& [t1, t2] = pairs[i];
    const PoseResult one = ominus::compose(t1, t2, sequence, &J1, &J2);
    RC_LOG() << "pair " << i << " of " << pairs.size() << ": " << t1.transpose() << " | " << t2.transpose() << "\n";
    RC_ASSERT(same_bits(arrays.result(i), one));
    RC_ASSERT(same_bits(arrays.jacobian_1(i), J1));
    RC_ASSERT(same_bits(arrays.jacobian_2(i), J2));
    RC_ASSERT(same_bits(pose_only.result(i), ominus::compose(t1, t2, sequence)));
    RC_ASSERT(same_bits(first_only.result(i), one));
    RC_ASSERT(same_bits(first_only.jacobian_1(i), J1));
  }
}

// Batches of up to 20 poses (RapidCheck's size bounds a container's length):
// every tail of the widest vector and a vector more, in each of 24 sequences
// at each level, in a time the sanitizer run of the test command can afford.
constexpr int kBatchSize = 20;

TEST(SimdSequences, InverseRowsAgreeBitwiseWithOnePoseEntryInEverySequenceAtEveryLevel) {
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    ASSERT_TRUE(at.ok());
    for (const Sequence sequence : kAllSequences) {
      const bool passed = rc::check(
          name_of(sequence) + " (-) rows == one pose at " + std::string(to_string(level)),
          [sequence] {
            expect_sequence_inverse_rows_are_one_pose_bitwise(*rc::gen::resize(kBatchSize, sequence_batch(sequence)),
                                                              sequence);
          });
      EXPECT_TRUE(passed) << name_of(sequence) << " at " << simd::to_string(level);
    }
  }
}

TEST(SimdSequences, ComposeRowsAgreeBitwiseWithOnePoseEntryInEverySequenceAtEveryLevel) {
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    ASSERT_TRUE(at.ok());
    for (const Sequence sequence : kAllSequences) {
      const bool passed = rc::check(
          name_of(sequence) + " (+) rows == one pose at " + std::string(to_string(level)),
          [sequence] {
            expect_sequence_compose_rows_are_one_pose_bitwise(*rc::gen::resize(kBatchSize, sequence_pairs(sequence)),
                                                              sequence);
          });
      EXPECT_TRUE(passed) << name_of(sequence) << " at " << simd::to_string(level);
    }
  }
}

// Batches of every length up to two vectors of the widest level, and about
// the chunk the sequences' entries pass the rows in: every tail, every chunk,
// each case in a sequence drawn from the 24.
TEST(SimdSequences, RowsOfEveryLengthAgreeBitwiseWithOnePoseEntry) {
  std::vector<std::size_t> lengths;
  for (std::size_t n = 0; n <= 2 * simd::kMaxLanes + 1; ++n) lengths.push_back(n);
  for (const std::size_t n : {255, 256, 257, 513, 600}) lengths.push_back(n);
  const std::vector<Sequence> sequences(kAllSequences.begin(), kAllSequences.end());
  for (const Level level : supported_levels()) {
    const AtLevel at(level);
    ASSERT_TRUE(at.ok());
    const bool passed = rc::check("rows of every length at " + std::string(to_string(level)), [&] {
      const Sequence sequence = *rc::gen::elementOf(sequences);
      const std::size_t n = *rc::gen::elementOf(lengths);
      const detail::SequenceReduction r = detail::reduction_of(sequence);
      const auto of_sequence = [r](const Pose& core) { return detail::from_core(r, core); };
      const auto poses = *rc::gen::container<std::vector<Pose>>(n, rc::gen::map(core_pose(sequence), of_sequence));
      const auto others = *rc::gen::container<std::vector<Pose>>(n, rc::gen::map(core_pose(sequence), of_sequence));
      RC_LOG() << name_of(sequence) << ", " << n << " poses\n";
      std::vector<std::pair<Pose, Pose>> pairs;
      for (std::size_t i = 0; i < n; ++i) pairs.emplace_back(poses[i], others[i]);
      expect_sequence_inverse_rows_are_one_pose_bitwise(poses, sequence);
      expect_sequence_compose_rows_are_one_pose_bitwise(pairs, sequence);
    });
    EXPECT_TRUE(passed) << simd::to_string(level);
  }
}

TEST(SimdSequences, InvalidSequenceThrows) {
  simd::InverseArrays inverse_arrays(3, true);
  simd::ComposeArrays compose_arrays(3, true);
  const Sequence twice{{Axis::x, Axis::x, Axis::y}, false};
  EXPECT_THROW(simd::inverse_rows(inverse_arrays.rows(), 3, twice), std::invalid_argument);
  EXPECT_THROW(simd::compose_rows(compose_arrays.rows(), 3, twice), std::invalid_argument);
}

// Rows 4096 doubles long are padded: never a power of two apart.
TEST(Simd, RowsOfAPowerOfTwoArePaddedApart) {
  const simd::Rows rows(6, 4096);
  const std::size_t stride = rows.stride();
  EXPECT_GE(stride, 4096u);
  EXPECT_NE(stride & (stride - 1), 0u);
}

}  // namespace
}  // namespace ominus::props
