// simd::transcendental_chain_floor (simd.hpp): one pose's six functions in
// the one-pose path's calls (FourLanes where the CPU allows, as analytic's
// scalar entry), each pose waiting for the one before.  Its own file: a floor
// for the benchmarks, not part of any implementation.
#include <array>
#include <cstddef>

#include "ominus/simd.hpp"
#include "ominus/transcendentals.hpp"
#include "ominus/vector_math.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::simd {
namespace {

// atan2(sine of angle k, cosine of angle k + 1), as the throughput floors
// pair them; the next pose's angles offset by 0 x the sum, so that nothing
// of its calls starts before this pose's last result.
template <class Math>
double chain(const std::array<const double*, 3>& angles, std::size_t count) {
  double carry = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const auto [r, p, y] = Math::sin_cos_of(angles[0][i] + carry, angles[1][i] + carry, angles[2][i] + carry);
    const std::array<double, 3> a =
        Math::atan2_of(std::array<double, 3>{r.s, p.s, y.s}, std::array<double, 3>{p.c, y.c, r.c});
    carry = (a[0] + a[1] + a[2]) * 0.0;
  }
  return carry;
}

[[gnu::target("avx2,fma"), gnu::flatten]] double chain_in_four_lanes(const std::array<const double*, 3>& angles,
                                                                     std::size_t count) {
  return chain<FourLanes>(angles, count);
}

}  // namespace

double transcendental_chain_floor(const std::array<const double*, 3>& angles, std::size_t count) {
  return vector_math::available() ? chain_in_four_lanes(angles, count) : chain<OneAtATime>(angles, count);
}

}  // namespace ominus::simd
