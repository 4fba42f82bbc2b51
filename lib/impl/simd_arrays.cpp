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

namespace {

// Entry (r, c) of pose i's J in row 6 r + c.
Jacobian jacobian_from_rows(const Rows& J, std::size_t i) {
  Jacobian M;
  for (std::size_t k = 0; k < 36; ++k) M(static_cast<Eigen::Index>(k / 6), static_cast<Eigen::Index>(k % 6)) = J[k][i];
  return M;
}

PoseResult result_from_rows(const Rows& pose, const std::vector<double>& cos_pitch, const std::vector<Status>& status,
                            std::size_t i) {
  PoseResult r{Pose(), cos_pitch[i], status[i]};
  for (std::size_t k = 0; k < 6; ++k) r.pose[static_cast<Eigen::Index>(k)] = pose[k][i];
  return r;
}

}  // namespace

PoseResult InverseArrays::result(std::size_t i) const { return result_from_rows(pose, cos_pitch, status, i); }

Jacobian InverseArrays::jacobian(std::size_t i) const { return jacobian_from_rows(J, i); }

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

ComposeArrays::ComposeArrays(std::size_t count_, bool with_jacobians_)
    : count(count_),
      with_jacobians(with_jacobians_),
      t1(6, count_),
      t2(6, count_),
      pose(6, count_),
      J1(with_jacobians_ ? 36 : 0, count_),
      J2(with_jacobians_ ? 36 : 0, count_),
      cos_pitch(count_),
      status(count_) {}

void ComposeArrays::set_input(std::size_t i, const Pose& first, const Pose& second) {
  for (std::size_t k = 0; k < 6; ++k) {
    t1[k][i] = first[static_cast<Eigen::Index>(k)];
    t2[k][i] = second[static_cast<Eigen::Index>(k)];
  }
}

PoseResult ComposeArrays::result(std::size_t i) const { return result_from_rows(pose, cos_pitch, status, i); }
Jacobian ComposeArrays::jacobian_1(std::size_t i) const { return jacobian_from_rows(J1, i); }
Jacobian ComposeArrays::jacobian_2(std::size_t i) const { return jacobian_from_rows(J2, i); }

ComposeRows ComposeArrays::rows() {
  ComposeRows r{};
  for (std::size_t k = 0; k < 6; ++k) {
    r.t1[k] = t1[k];
    r.t2[k] = t2[k];
    r.pose[k] = pose[k];
  }
  r.cos_pitch = cos_pitch.data();
  r.status = status.data();
  if (with_jacobians)
    for (std::size_t k = 0; k < 36; ++k) {
      r.J1[k] = J1[k];
      r.J2[k] = J2[k];
    }
  return r;
}

}  // namespace ominus::simd
