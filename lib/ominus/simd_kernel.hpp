// The kernel of the SIMD implementation, written once over a vector type V of
// lanes and instantiated per instruction set (lib/impl/simd_avx512.cpp,
// simd_avx2.cpp; simd_dispatch.cpp for one lane, V = double).  V provides arithmetic,
// comparisons giving masks, select / all_lanes / any_lane, abs, sqrt, sin_cos,
// atan2, canonical_angle; Lanes<V> loads and stores the first n lanes, streams
// them past the caches (stream, fence), and transposes a square of count vectors.
#pragma once

#include <algorithm>
#include <array>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#include "ominus/inverse_jacobian.hpp"
#include "ominus/inverse_rotation.hpp"
#include "ominus/inverse_value.hpp"
#include "ominus/near_lock_angles.hpp"
#include "ominus/simd.hpp"

namespace ominus::detail::simd {

using namespace ::ominus::simd;  // the public rows and levels the kernels serve

template <class V>
struct Lanes;  // count, load(row, n), store(row, value, n), stream, fence, bits(mask): lane j in bit j,
               // transpose(square)

// The lanes SLEEF's sincos takes (sin_cos_lane_by_lane): |x| below this.
inline constexpr double kSleefOrdinaryBelow = 8.0;

// euler.hpp's canonical_angle, lane by lane: (-pi, pi] from atan2's [-pi, pi].
template <class V>
V canonical_angle_of_lanes(const V& atan2_result) {
  constexpr double pi = boost::math::constants::pi<double>();
  return select(atan2_result <= -pi, atan2_result + (pi + pi), atan2_result);
}

// sin and cos of any x, lane by lane.  SLEEF 3.5.1's sincos switches the
// whole vector to another argument reduction when one lane is 15 or more (and
// to Payne-Hanek at 1e14, or for a non-finite lane), which moves the other
// lanes' results by an ulp now and then (20 in 100 000 arguments next to
// multiples of pi/2, 1% at 1e14).  So SLEEF sees only lanes below 8, the
// others set to 0, and the rare lanes at 8 or more (angles wrapped by 2 pi k,
// 1e300, non-finite) take glibc's sin and cos one lane at a time: each lane's
// result depends on its own argument only, and one pose alone gives what it
// gives in any batch (props/simd_test.cpp checks it).  atan2 has no such switch.
template <class V, class SleefSinCos>
SinCosOf<V> sin_cos_lane_by_lane(const V& x, SleefSinCos sleef_sin_cos) {
  using L = Lanes<V>;
  const auto ordinary = abs(x) < kSleefOrdinaryBelow;
  if (all_lanes(ordinary)) return sleef_sin_cos(x);
  const SinCosOf<V> vector = sleef_sin_cos(select(ordinary, x, V(0.0)));
  double lanes[L::count], s[L::count], c[L::count];
  L::store(lanes, x, L::count);
  L::store(s, vector.s, L::count);
  L::store(c, vector.c, L::count);
  const unsigned ordinary_bits = L::bits(ordinary);
  for (std::size_t j = 0; j < L::count; ++j)
    if (((ordinary_bits >> j) & 1) == 0) {
      s[j] = std::sin(lanes[j]);
      c[j] = std::cos(lanes[j]);
    }
  return {L::load(s, L::count), L::load(c, L::count)};
}

namespace kernel_detail {

// (The helpers here that take no lane type have internal linkage, as all
// of each kernel file but its entry points: a copy compiled for AVX-512 must
// never stand in for a baseline one.)
namespace {

// The statuses of lanes 0 .. n-1 (of kLanes) from the lanes' bits:
// invalid_input where an input is not finite, else ok where c' > 0, else
// singular (pose_result, inverse_value.hpp).  A whole vector all ok, the
// common case, in one store.
template <std::size_t kLanes>
void store_statuses(Status* status, unsigned finite_bits, unsigned regular_bits, std::size_t n) {
  constexpr unsigned all = (1U << kLanes) - 1;
  if (n == kLanes && (finite_bits & regular_bits & all) == all) {
    std::array<Status, kLanes> ok;
    ok.fill(Status::ok);
    std::memcpy(status, ok.data(), sizeof ok);
    return;
  }
  for (std::size_t j = 0; j < n; ++j)
    status[j] = ((finite_bits >> j) & 1) == 0    ? Status::invalid_input
                : ((regular_bits >> j) & 1) != 0 ? Status::ok
                                                 : Status::singular;
}

// Which rows of a J are stored (a null row is not): decided once per call,
// so that the full output pays no test per entry.
enum class StoredRows : std::uint8_t { none, every, some };
StoredRows stored_rows(const std::array<double*, 36>& J) {
  const auto stored = std::count_if(J.begin(), J.end(), [](const double* row) { return row != nullptr; });
  return stored == 0 ? StoredRows::none : stored == 36 ? StoredRows::every : StoredRows::some;
}

// put(row, column, value) for a J's entries into its rows, through `store`.
template <StoredRows kStored, class Store>
auto into_rows(const std::array<double*, 36>& J, Store& store) {
  return [&J, &store](int row, int column, const auto& value) {
    double* out = J[static_cast<std::size_t>(6 * row + column)];
    if (kStored == StoredRows::every || out != nullptr) store(out, value);
  };
}

// f.template operator()<kStored>() with kStored the constant of `stored`.
template <class F>
void with_stored_rows(StoredRows stored, F&& f) {
  switch (stored) {
    case StoredRows::none:
      return f.template operator()<StoredRows::none>();
    case StoredRows::every:
      return f.template operator()<StoredRows::every>();
    case StoredRows::some:
      break;
  }
  f.template operator()<StoredRows::some>();
}

}  // namespace

// Poses i .. i+n-1 (n <= Lanes<V>::count): lanes past n are zeros in, and not
// stored out, so one pose alone goes through the same arithmetic as in a batch.
// Flattened: the formulas' small functions pass vectors by value, and each
// call they are not inlined into costs a trip through the stack.
template <class V, StoredRows kStored>
[[gnu::flatten]] void inverse_lanes(const InverseRows& rows, std::size_t i, std::size_t n) {
  using L = Lanes<V>;
  std::array<V, 6> t;
  for (std::size_t k = 0; k < 6; ++k) t[k] = L::load(rows.t[k] + i, n);
  // 0 in a lane whose six inputs are finite, NaN where one is NaN or +-inf.
  const V zero_if_finite = t[0] * 0.0 + t[1] * 0.0 + t[2] * 0.0 + t[3] * 0.0 + t[4] * 0.0 + t[5] * 0.0;
  const auto finite = zero_if_finite == 0.0;
  const V nan(std::numeric_limits<double>::quiet_NaN());
  // (A select per stored row only where some lane needs one.)
  const bool all_finite = all_lanes(finite);
  const auto store = [&](double* row, const V& value) {
    L::store(row + i, all_finite ? value : select(finite, value, nan), n);
  };

  // One vector call per angle (OneAtATime, transcendentals.hpp): a lane per pose.
  const auto [r, p, y] = OneAtATime::sin_cos_of(t[kRoll], t[kPitch], t[kYaw]);
  const RotationEntriesOf<V> e = rotation_entries<OneAtATime>(t[kRoll], t[kYaw], r, p, y);
  const V cos_pitch = cos_pitch_of_inverse(e);
  const Vector3<V> translation = inverse_translation_of(e, t[kX], t[kY], t[kZ]);
  // J before the atan2s, which it does not need (as analytic.cpp's scalar
  // entry): its work fills the wait on their chain.
  if constexpr (kStored != StoredRows::none)
    inverse_jacobian(e, r, p, y, cos_pitch, t[kX], t[kY], t[kZ], translation[1], translation[2],
                     into_rows<kStored>(rows.J, store));
  const InverseAnglesOf<V> a = inverse_angles<OneAtATime>(e, cos_pitch);
  const std::array<V, 6> pose{translation[0], translation[1], translation[2], a.roll, a.pitch, a.yaw};
  for (std::size_t k = 0; k < 6; ++k) store(rows.pose[k], pose[k]);
  store(rows.cos_pitch, a.cos_pitch);
  store_statuses<L::count>(rows.status + i, L::bits(finite), L::bits(a.cos_pitch > 0), n);
}

}  // namespace kernel_detail

// f(i, n) for the vectors of lanes i .. i+n-1 that cover 0 .. count-1.
template <class V, class F>
void for_each_vector(std::size_t count, F f) {
  constexpr std::size_t lanes = Lanes<V>::count;
  std::size_t i = 0;
  for (; i + lanes <= count; i += lanes) f(i, lanes);
  if (i < count) f(i, count - i);
}

template <class V>
void inverse_rows_with(const InverseRows& rows, std::size_t count) {
  kernel_detail::with_stored_rows(kernel_detail::stored_rows(rows.J), [&]<kernel_detail::StoredRows kStored>() {
    for_each_vector<V>(count,
                       [&](std::size_t i, std::size_t n) { kernel_detail::inverse_lanes<V, kStored>(rows, i, n); });
  });
}

// The rows of kEntries entries (row_of(k): entry k of every record) as
// squares transposed in registers: square[s][j] holds entries lanes s .. of
// record j (zeros past kEntries).
template <class V, std::size_t kEntries, class Row>
auto transposed_squares(Row row_of) {
  constexpr std::size_t lanes = Lanes<V>::count;
  std::array<std::array<V, lanes>, (kEntries + lanes - 1) / lanes> square;
  for (std::size_t s = 0; s < square.size(); ++s) {
    for (std::size_t q = 0; q < lanes; ++q) {
      const std::size_t k = lanes * s + q;
      square[s][q] = k < kEntries ? row_of(k) : V(0.0);
    }
    Lanes<V>::transpose(square[s]);
  }
  return square;
}

// Transposed squares (square[s][j]: entries lanes s .. of record j) to
// records 0 .. width-1 of kEntries entries, record j at destination(j):
// record after record, each in order.  kStream: past the caches
// (Lanes<V>::stream, pairs; the caller fences), where that order lets the
// write-combining buffers fill whole lines (a square at a time, across
// records, leaves many lines half written, each then read back to merge).
template <class V, bool kStream, std::size_t kEntries, std::size_t kSquares, class Destination>
void store_in_order(const std::array<std::array<V, Lanes<V>::count>, kSquares>& square, std::size_t width,
                    Destination destination) {
  constexpr std::size_t lanes = Lanes<V>::count;
  static_assert(!kStream || kEntries % 2 == 0, "Lanes<V>::stream writes pairs");
  for (std::size_t j = 0; j < width; ++j)
    for (std::size_t s = 0; s < kSquares; ++s) {
      double* out = destination(j) + lanes * s;
      const std::size_t entries = std::min(lanes, kEntries - lanes * s);
      if constexpr (kStream)
        Lanes<V>::stream(out, square[s][j], entries);
      else
        Lanes<V>::store_to_matrix(out, square[s][j], entries);
    }
}

// The floors in the kernel's own functions: sine and cosine of each of N rows
// of angles (3 for (-)t, 6 for (+): t1's then t2's) and 3 atan2 per pose,
// atan2(sum of the sines of angle k, sum of the cosines of angle k + 1).
template <class V, std::size_t N>
void transcendental_floor_with(const std::array<const double*, N>& angles, double* out, std::size_t count) {
  using L = Lanes<V>;
  for_each_vector<V>(count, [&](std::size_t i, std::size_t n) {
    std::array<SinCosOf<V>, N> sc;
    for (std::size_t k = 0; k < N; ++k) sc[k] = sin_cos(L::load(angles[k] + i, n));
    V sum(0.0);
    for (std::size_t k = 0; k < 3; ++k) {
      V y = sc[k].s, x = sc[(k + 1) % 3].c;
      for (std::size_t g = 3; g < N; g += 3) y += sc[g + k].s, x += sc[g + (k + 1) % 3].c;
      sum += atan2(y, x);
    }
    L::store(out + i, sum, n);
  });
}

// The instantiations, one per level (each in a file compiled for its target).
void inverse_rows_scalar(const InverseRows& rows, std::size_t count);
void inverse_rows_avx2(const InverseRows& rows, std::size_t count);
void inverse_rows_avx512(const InverseRows& rows, std::size_t count);
void transcendental_floor_scalar(const std::array<const double*, 3>& angles, double* out, std::size_t count);
void transcendental_floor_avx2(const std::array<const double*, 3>& angles, double* out, std::size_t count);
void transcendental_floor_avx512(const std::array<const double*, 3>& angles, double* out, std::size_t count);
void compose_transcendental_floor_scalar(const std::array<const double*, 6>& angles, double* out, std::size_t count);
void compose_transcendental_floor_avx2(const std::array<const double*, 6>& angles, double* out, std::size_t count);
void compose_transcendental_floor_avx512(const std::array<const double*, 6>& angles, double* out, std::size_t count);

}  // namespace ominus::detail::simd
