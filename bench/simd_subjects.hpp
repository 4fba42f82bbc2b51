// simd on its own rows, as benchmark subjects for (-)t and (+) alike: the
// batch in its structure-of-arrays layout (no conversion), and the vector
// floor in the same vector math.  (Their arrays are shared by copies:
// benchmarks are registered by value.)
#pragma once

#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

#include "inputs.hpp"
#include "ominus/simd.hpp"

namespace ominus::bench {

// simd::InverseArrays (poses of generic_poses()) or simd::ComposeArrays
// (pairs of generic_poses(0) and generic_poses(1)) through their rows' entry.
template <class Arrays>
class SoaBatch {
  static constexpr bool kCompose = std::is_same_v<Arrays, simd::ComposeArrays>;

 public:
  explicit SoaBatch(bool with_jacobian, simd::JacobianRows rows_of_J = simd::JacobianRows::full)
      : arrays_(std::make_shared<Arrays>(kBatch, with_jacobian, rows_of_J)) {
    const std::vector<Pose> t1 = generic_poses(0), t2 = generic_poses(1);
    for (std::size_t i = 0; i < kBatch; ++i)
      if constexpr (kCompose)
        arrays_->set_input(i, t1[i], t2[i]);
      else
        arrays_->set_input(i, t1[i]);
    rows_ = arrays_->rows();
  }
  void run() {
    if constexpr (kCompose)
      simd::compose_rows(rows_, kBatch);
    else
      simd::inverse_rows(rows_, kBatch);
    benchmark::DoNotOptimize(rows_.pose[0]);
    benchmark::ClobberMemory();
  }

 private:
  std::shared_ptr<Arrays> arrays_;
  decltype(std::declval<Arrays&>().rows()) rows_;
};

// The floor in simd's vector math (SLEEF at the active level), over rows of
// kAngles angles: the poses' 3, or t1's and then t2's for (+)
// (transcendental_floor_rows, compose_transcendental_floor_rows).
template <std::size_t kAngles>
class VectorFloor {
  static_assert(kAngles == 3 || kAngles == 6);

 public:
  VectorFloor() : angles_(std::make_shared<simd::Rows>(kAngles, kBatch)), out_(kBatch) {
    const std::vector<Pose> t[2] = {generic_poses(0), generic_poses(1)};
    for (std::size_t i = 0; i < kBatch; ++i)
      for (std::size_t k = 0; k < kAngles; ++k) (*angles_)[k][i] = t[k / 3][i][static_cast<Eigen::Index>(3 + k % 3)];
  }
  void run() {
    std::array<const double*, kAngles> rows;
    for (std::size_t k = 0; k < kAngles; ++k) rows[k] = (*angles_)[k];
    if constexpr (kAngles == 3)
      simd::transcendental_floor_rows(rows, out_.data(), kBatch);
    else
      simd::compose_transcendental_floor_rows(rows, out_.data(), kBatch);
    benchmark::DoNotOptimize(out_.data());
    benchmark::ClobberMemory();
  }

 private:
  std::shared_ptr<simd::Rows> angles_;
  std::vector<double> out_;
};

}  // namespace ominus::bench
