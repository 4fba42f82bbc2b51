// Structure-of-arrays (+) and (-)t: the `simd` implementation's own entry
// points, for callers that keep poses as rows (entry k of pose i in
// row k at i) and want the fastest batch there is.  The formulas of `analytic`
// (the recommended (-)t and (+)) on vectors of poses with SLEEF's 1-ulp sine,
// cosine and atan2, at the widest instruction set the CPU has (chosen at run
// time: AVX-512, AVX2 + FMA, or one lane with glibc, which is `analytic`);
// every lane gives bit for bit what ominus::inverse / ominus::compose give
// for its pose.  J may come compact: only its computed rows.
//
//   ominus::simd::ComposeArrays pairs(n, true, ominus::simd::JacobianRows::compact);
//   for (i ...) pairs.set_input(i, t1[i], t2[i]);
//   ominus::simd::compose_rows(pairs.rows(), n);   // pairs.result(i), pairs.jacobian_1(i), ...
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <string_view>
#include <vector>

#include "ominus/export.hpp"
#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"

namespace ominus::simd {

enum class Level : std::uint8_t { scalar, avx2, avx512 };

OMINUS_API std::string_view to_string(Level level);
OMINUS_API bool supported(Level level);  // by this CPU and operating system
OMINUS_API Level best_level();           // the widest supported
namespace detail {
inline constexpr std::uint8_t kLevelUnset = 0xFF;
// The active level, kLevelUnset until first asked for (constant-initialised:
// valid before any constructor runs).
extern OMINUS_API std::atomic<std::uint8_t> active_level;
OMINUS_API Level first_active_level();  // sets it from the environment or the CPU
}  // namespace detail

// The level the kernels use: best_level(), or OMINUS_SIMD_LEVEL=scalar|avx2|avx512
// from the environment when that is supported.  Inline, as the one-pose
// entries ask on every call (vector_math.hpp): a load and a predictable branch.
inline Level active_level() {
  const std::uint8_t level = detail::active_level.load(std::memory_order_relaxed);
  return level != detail::kLevelUnset ? static_cast<Level>(level) : detail::first_active_level();
}
// Makes a supported level the active one (for all threads); false, and no
// change, when the CPU does not support it.
OMINUS_API bool use_level(Level level);

// The structure of each Jacobian, row-major (entry (r, c) at 6 r + c): the
// value of an entry that is the same constant for every pose whose status
// is not invalid_input (structural zeros, and the identity block of J1(+)),
// kComputed where it depends on the pose.  props/simd_test.cpp checks that
// the kernels give these constants where the structure says so.
inline constexpr signed char kComputed = -1;
using JacobianStructure = std::array<signed char, 36>;
// From 36 characters, row by row: '0', '1', or '*' where computed.
constexpr JacobianStructure structure_of(const char (&rows)[37]) {
  JacobianStructure s{};
  for (std::size_t k = 0; k < 36; ++k) s[k] = rows[k] == '*' ? kComputed : static_cast<signed char>(rows[k] - '0');
  return s;
}
// J(-): the lower-left block and d x' / d psi are zero.
inline constexpr JacobianStructure kInverseJacobianStructure = structure_of(
    "***0**"
    "******"
    "******"
    "000***"
    "000***"
    "000***");
// J1(+): I beside -[R1 p2]x E_s (zero in its corner); the angle rows have no
// yaw1 column but d yaw3 / d yaw1.
inline constexpr JacobianStructure kComposeJacobian1Structure = structure_of(
    "100***"
    "010***"
    "001**0"
    "000**0"
    "000**0"
    "000***");
// J2(+): R1 beside zeros; the angle rows have no roll2 column but d roll3 / d roll2.
inline constexpr JacobianStructure kComposeJacobian2Structure = structure_of(
    "***000"
    "***000"
    "***000"
    "000***"
    "0000**"
    "0000**");

// Structure of arrays: entry k of pose i is rows[k][i].  J holds the rows of
// J(-) row-major (entry (r, c) in J[6 r + c]); all null: no Jacobian.  A
// null row is not stored: leaving the structural entries' rows null (see
// kInverseJacobianStructure) is the compact output, 26 rows of 36.
struct InverseRows {
  std::array<const double*, 6> t;
  std::array<double*, 6> pose;
  double* cos_pitch;
  Status* status;
  std::array<double*, 36> J;
};

// (-)t for poses 0 .. count-1 of the rows, at the active level.
OMINUS_API void inverse_rows(const InverseRows& rows, std::size_t count);

// The same for (+): entry k of pair i is t1[k][i] and t2[k][i]; J1 and J2 as
// InverseRows' J, each all null when not wanted, null rows not stored (the
// compact output leaves the structural ones null: 15 rows of J1, 16 of J2).
struct ComposeRows {
  std::array<const double*, 6> t1, t2;
  std::array<double*, 6> pose;
  double* cos_pitch;
  Status* status;
  std::array<double*, 36> J1, J2;
};

// t1 (+) t2 for pairs 0 .. count-1 of the rows, at the active level: analytic's
// (+), pairs whose output is near lock (c3 < 0.25) given their extended
// entries one lane at a time.
OMINUS_API void compose_rows(const ComposeRows& rows, std::size_t count);

// The same in any Euler-angle sequence (ominus/sequence.hpp): every lane gives
// bit for bit what ominus::inverse(t, sequence) / ominus::compose(t1, t2,
// sequence) give for its pose, at every level.  The rows' layout is the
// sequence's (angles a1, a2, a3 in rows 3, 4, 5; J's entry (r, c) in row
// 6 r + c); the structural entries of J are the core's, moved and signed by
// the sequence's reduction (docs/design.md §12.5), so the compact rows of
// InverseArrays and ComposeArrays serve kXyz only: other sequences take full
// rows (or any rows left null, which are not stored).  Throws
// std::invalid_argument for a sequence that is not valid().
OMINUS_API void inverse_rows(const InverseRows& rows, std::size_t count, Sequence sequence);
OMINUS_API void compose_rows(const ComposeRows& rows, std::size_t count, Sequence sequence);

// The widest vector: rows of this many doubles hold one vector of poses at any level.
inline constexpr std::size_t kMaxLanes = 8;

// What any (-)t costs at least, in the same vector math and at the same
// level: sine and cosine of 3 input angles and 3 atan2 per pose, over rows of
// angles (roll, pitch, yaw); out[i] sums the atan2s.  For the benchmarks.
OMINUS_API void transcendental_floor_rows(const std::array<const double*, 3>& angles, double* out, std::size_t count);
// The same for (+): sine and cosine of 6 angles (t1's, then t2's) and 3 atan2.
OMINUS_API void compose_transcendental_floor_rows(const std::array<const double*, 6>& angles, double* out,
                                                  std::size_t count);
// What one pose costs at least when each waits for the one before (latency):
// its 3 sine-cosine pairs in one call and its 3 atan2 in another, the calls
// of the scalar entries (4 lanes of SLEEF where the CPU has AVX2 and FMA,
// glibc otherwise), the next pose's angles offset by 0 times this one's
// atan2s.  Returns that 0.  For the benchmarks.
OMINUS_API double transcendental_chain_floor(const std::array<const double*, 3>& angles, std::size_t count);

// Rows of `count` doubles that own their storage.  Rows that are an exact power
// of two apart (4096 doubles, say) map the same index of every row to the same
// cache set, and the 49 rows of one pose then evict each other: the stride is
// padded by one vector so that they are never so.  Each row starts on a cache
// line, so that a vector of 8 lanes is one line, not two.
class OMINUS_API Rows {
 public:
  static constexpr std::size_t kAlignment = 64;  // bytes: a cache line, an AVX-512 vector
  Rows(std::size_t rows, std::size_t count);
  double* operator[](std::size_t row) { return data_.get() + row * stride_; }
  const double* operator[](std::size_t row) const { return data_.get() + row * stride_; }
  std::size_t stride() const { return stride_; }

 private:
  struct OMINUS_API AlignedDelete {
    void operator()(double* p) const;
  };
  std::size_t stride_;
  std::unique_ptr<double[], AlignedDelete> data_;
};

// What arrays hold of J: nothing, every row, or the computed rows only.
enum class JacobianRows : std::uint8_t { none, full, compact };

// Input and output rows for `count` poses, and the InverseRows that views them.
// jacobian(i) gives the structural entries from the structure when compact.
struct OMINUS_API InverseArrays {
  InverseArrays(std::size_t count, bool with_jacobian, JacobianRows rows_of_J = JacobianRows::full);
  std::size_t count;
  bool with_jacobian;
  JacobianRows rows_of_J;
  Rows t, pose, J;
  std::vector<double> cos_pitch;
  std::vector<Status> status;

  void set_input(std::size_t i, const Pose& input);
  PoseResult result(std::size_t i) const;
  Jacobian jacobian(std::size_t i) const;
  InverseRows rows();
};

// Input and output rows for `count` pairs, and the ComposeRows that views them.
struct OMINUS_API ComposeArrays {
  ComposeArrays(std::size_t count, bool with_jacobians, JacobianRows rows_of_J = JacobianRows::full);
  std::size_t count;
  bool with_jacobians;
  JacobianRows rows_of_J;
  Rows t1, t2, pose, J1, J2;
  std::vector<double> cos_pitch;
  std::vector<Status> status;

  void set_input(std::size_t i, const Pose& first, const Pose& second);
  PoseResult result(std::size_t i) const;
  Jacobian jacobian_1(std::size_t i) const;
  Jacobian jacobian_2(std::size_t i) const;
  ComposeRows rows();
};

}  // namespace ominus::simd
