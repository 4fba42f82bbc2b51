// Structure-of-arrays storage for the SIMD implementation.
#include <algorithm>

#include "ominus/simd.hpp"

namespace ominus::simd {

namespace {
// One vector of padding past a multiple of 8: never a power of two apart.
std::size_t padded_stride(std::size_t count) { return (count + 7) / 8 * 8 + 8; }
}  // namespace

Rows::Rows(std::size_t rows, std::size_t count) : stride_(padded_stride(count)) {
  const std::size_t size = std::max<std::size_t>(rows * stride_, 1);
  data_.reset(new (std::align_val_t{kAlignment}) double[size]());
}

void Rows::AlignedDelete::operator()(double* p) const { ::operator delete[](p, std::align_val_t{kAlignment}); }

InverseArrays::InverseArrays(std::size_t count_, bool with_jacobian_)
    : count(count_),
      with_jacobian(with_jacobian_),
      t(6, count_),
      pose(6, count_),
      J(with_jacobian_ ? 36 : 0, count_),
      cos_pitch(count_),
      status(count_) {}

void InverseArrays::set_input(std::size_t i, const Pose& input) {
  for (std::size_t k = 0; k < 6; ++k) t[k][i] = input[static_cast<Eigen::Index>(k)];
}

PoseResult InverseArrays::result(std::size_t i) const {
  PoseResult r{Pose(), cos_pitch[i], status[i]};
  for (std::size_t k = 0; k < 6; ++k) r.pose[static_cast<Eigen::Index>(k)] = pose[k][i];
  return r;
}

Jacobian InverseArrays::jacobian(std::size_t i) const {
  Jacobian M;
  for (std::size_t k = 0; k < 36; ++k) M(static_cast<Eigen::Index>(k / 6), static_cast<Eigen::Index>(k % 6)) = J[k][i];
  return M;
}

InverseRows InverseArrays::rows() {
  InverseRows r{};
  for (std::size_t k = 0; k < 6; ++k) {
    r.t[k] = t[k];
    r.pose[k] = pose[k];
  }
  r.cos_pitch = cos_pitch.data();
  r.status = status.data();
  if (with_jacobian)
    for (std::size_t k = 0; k < 36; ++k) r.J[k] = J[k];
  return r;
}

}  // namespace ominus::simd
