// The levels of the SIMD implementation and the choice among them at run
// time; the one-lane kernel (glibc's functions: the arithmetic of `analytic`).
//
// Vector math: SLEEF (Debian's libsleef-dev), the u10 sin/cos/atan2, within
// 1 ulp.  glibc's libmvec and xsimd have faster vector atan2s but do not keep
// within 1 ulp; SLEEF's bound is what lets this kernel hold analytic's claim
// (docs/design.md §3.4, §10).
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <cstdlib>

#include "ominus/simd.hpp"
#include "ominus/simd_compose_kernel.hpp"
#include "ominus/simd_kernel.hpp"
#include "ominus/simd_proper_kernel.hpp"
#include "ominus/simd_record_moves.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)
using namespace ominus::detail::simd;  // the kernels

namespace ominus::detail::simd {

// One lane with glibc's functions: the same arithmetic as `analytic`.
template <>
struct Lanes<double> {
  static constexpr std::size_t count = 1;
  static double load(const double* row, std::size_t) { return *row; }
  // (Bytes copied: a record's last word holds a PoseResult's status.)
  static void store(double* row, double value, std::size_t) { std::memcpy(row, &value, sizeof value); }
  static void store_to_matrix(double* out, double value, std::size_t n) { store(out, value, n); }
  // (No streams at this level: a CPU without AVX2 gets plain stores.)
  static void stream(double* out, double value, std::size_t n) { store(out, value, n); }
  static void fence() {}
  static unsigned bits(bool mask) { return mask ? 1u : 0u; }
  static void transpose(std::array<double, 1>&) {}
};

void inverse_rows_scalar(const InverseRows& rows, std::size_t count) { inverse_rows_with<double>(rows, count); }

void compose_rows_scalar(const ComposeRows& rows, std::size_t count) { compose_rows_with<double>(rows, count); }

void proper_inverse_rows_scalar(const InverseRows& rows, std::size_t count) {
  proper_inverse_rows_with<double>(rows, count);
}

void proper_compose_rows_scalar(const ComposeRows& rows, std::size_t count) {
  proper_compose_rows_with<double>(rows, count);
}

void inverse_records_scalar(const InverseRecords& records, std::size_t count) {
  inverse_records_with<double>(records, count);
}

void compose_records_scalar(const ComposeRecords& records, std::size_t count) {
  compose_records_with<double>(records, count);
}

void transcendental_floor_scalar(const std::array<const double*, 3>& angles, double* out, std::size_t count) {
  transcendental_floor_with<double>(angles, out, count);
}

void compose_transcendental_floor_scalar(const std::array<const double*, 6>& angles, double* out, std::size_t count) {
  transcendental_floor_with<double>(angles, out, count);
}

}  // namespace ominus::detail::simd

namespace ominus::simd {
namespace {

// The kernels of one level.
struct Kernels {
  void (*inverse)(const InverseRows& rows, std::size_t count);
  void (*compose)(const ComposeRows& rows, std::size_t count);
  void (*inverse_records)(const InverseRecords& records, std::size_t count);
  void (*compose_records)(const ComposeRecords& records, std::size_t count);
  void (*floor)(const std::array<const double*, 3>& angles, double* out, std::size_t count);
  void (*compose_floor)(const std::array<const double*, 6>& angles, double* out, std::size_t count);
};

Kernels kernels_of(Level level) {
  switch (level) {
    case Level::avx512:
      return {inverse_rows_avx512,    compose_rows_avx512,         inverse_records_avx512,
              compose_records_avx512, transcendental_floor_avx512, compose_transcendental_floor_avx512};
    case Level::avx2:
      return {inverse_rows_avx2,    compose_rows_avx2,         inverse_records_avx2,
              compose_records_avx2, transcendental_floor_avx2, compose_transcendental_floor_avx2};
    case Level::scalar:
      break;
  }
  return {inverse_rows_scalar,    compose_rows_scalar,         inverse_records_scalar,
          compose_records_scalar, transcendental_floor_scalar, compose_transcendental_floor_scalar};
}

Level initial_level() {
  const char* forced = std::getenv("OMINUS_SIMD_LEVEL");
  if (forced != nullptr)
    for (const Level level : {Level::scalar, Level::avx2, Level::avx512})
      if (to_string(level) == forced && supported(level)) return level;
  return best_level();
}

}  // namespace

std::string_view to_string(Level level) {
  switch (level) {
    case Level::avx512:
      return "avx512";
    case Level::avx2:
      return "avx2";
    case Level::scalar:
      break;
  }
  return "scalar";
}

bool supported(Level level) {
  __builtin_cpu_init();  // may run before the constructors that would do it
  switch (level) {
    case Level::avx512:  // (the one-pose path, vector_math.hpp, takes AVX2 and FMA at any level above scalar)
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case Level::avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case Level::scalar:
      break;
  }
  return true;
}

Level best_level() {
  for (const Level level : {Level::avx512, Level::avx2})
    if (supported(level)) return level;
  return Level::scalar;
}

namespace detail {
std::atomic<std::uint8_t> active_level{kLevelUnset};

Level first_active_level() {
  // (A level set by use_level in the meantime is kept.)
  std::uint8_t expected = kLevelUnset;
  active_level.compare_exchange_strong(expected, static_cast<std::uint8_t>(initial_level()), std::memory_order_relaxed);
  return static_cast<Level>(active_level.load(std::memory_order_relaxed));
}
}  // namespace detail

bool use_level(Level level) {
  if (!supported(level)) return false;
  detail::active_level.store(static_cast<std::uint8_t>(level), std::memory_order_relaxed);
  return true;
}

void inverse_rows(const InverseRows& rows, std::size_t count) { kernels_of(active_level()).inverse(rows, count); }

void compose_rows(const ComposeRows& rows, std::size_t count) { kernels_of(active_level()).compose(rows, count); }

}  // namespace ominus::simd

// (Declared in simd_records.hpp, internal.)
namespace ominus::detail::simd {

void inverse_records(const InverseRecords& records, std::size_t count) {
  kernels_of(active_level()).inverse_records(records, count);
}

void compose_records(const ComposeRecords& records, std::size_t count) {
  kernels_of(active_level()).compose_records(records, count);
}

}  // namespace ominus::detail::simd

namespace ominus::simd {

void transcendental_floor_rows(const std::array<const double*, 3>& angles, double* out, std::size_t count) {
  kernels_of(active_level()).floor(angles, out, count);
}

void compose_transcendental_floor_rows(const std::array<const double*, 6>& angles, double* out, std::size_t count) {
  kernels_of(active_level()).compose_floor(angles, out, count);
}

}  // namespace ominus::simd

// (Declared in simd_proper_rows.hpp, internal.)
namespace ominus::detail::simd {

void proper_inverse_rows(const InverseRows& rows, std::size_t count) {
  switch (active_level()) {
    case Level::avx512:
      return proper_inverse_rows_avx512(rows, count);
    case Level::avx2:
      return proper_inverse_rows_avx2(rows, count);
    case Level::scalar:
      break;
  }
  proper_inverse_rows_scalar(rows, count);
}

void proper_compose_rows(const ComposeRows& rows, std::size_t count) {
  switch (active_level()) {
    case Level::avx512:
      return proper_compose_rows_avx512(rows, count);
    case Level::avx2:
      return proper_compose_rows_avx2(rows, count);
    case Level::scalar:
      break;
  }
  proper_compose_rows_scalar(rows, count);
}

}  // namespace ominus::detail::simd
