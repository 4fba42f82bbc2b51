// Structure-of-arrays storage for the SIMD implementation.
#include <algorithm>
#include <limits>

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

InverseArrays::InverseArrays(std::size_t count_, bool with_jacobian_, JacobianRows rows_of_J_)
    : count(count_),
      with_jacobian(with_jacobian_),
      rows_of_J(with_jacobian_ ? rows_of_J_ : JacobianRows::none),
      t(6, count_),
      pose(6, count_),
      J(with_jacobian_ ? 36 : 0, count_),
      cos_pitch(count_),
      status(count_) {}

void InverseArrays::set_input(std::size_t i, const Pose& input) {
  for (std::size_t k = 0; k < 6; ++k) t[k][i] = input[static_cast<Eigen::Index>(k)];
}

namespace {

// Entry (r, c) of pose i's J in row 6 r + c, or where the rows are compact
// the structure's constant (NaN, as every entry, for invalid input).
Jacobian jacobian_from_rows(const Rows& J, std::size_t i, Status status, JacobianRows rows_of_J,
                            const JacobianStructure& structure) {
  const double structural_nan = std::numeric_limits<double>::quiet_NaN();
  Jacobian M;
  for (std::size_t k = 0; k < 36; ++k) {
    const bool constant = rows_of_J == JacobianRows::compact && structure[k] != kComputed;
    const double value = !constant ? J[k][i] : status == Status::invalid_input ? structural_nan : structure[k];
    M(static_cast<Eigen::Index>(k / 6), static_cast<Eigen::Index>(k % 6)) = value;
  }
  return M;
}

// The rows of J that are stored: every one, or the computed ones.
void view_jacobian_rows(Rows& J, JacobianRows rows_of_J, const JacobianStructure& structure,
                        std::array<double*, 36>& view) {
  if (rows_of_J == JacobianRows::none) return;
  for (std::size_t k = 0; k < 36; ++k)
    view[k] = rows_of_J == JacobianRows::compact && structure[k] != kComputed ? nullptr : J[k];
}

PoseResult result_from_rows(const Rows& pose, const std::vector<double>& cos_pitch, const std::vector<Status>& status,
                            std::size_t i) {
  PoseResult r{Pose(), cos_pitch[i], status[i]};
  for (std::size_t k = 0; k < 6; ++k) r.pose[static_cast<Eigen::Index>(k)] = pose[k][i];
  return r;
}

}  // namespace

PoseResult InverseArrays::result(std::size_t i) const { return result_from_rows(pose, cos_pitch, status, i); }

Jacobian InverseArrays::jacobian(std::size_t i) const {
  return jacobian_from_rows(J, i, status[i], rows_of_J, kInverseJacobianStructure);
}

InverseRows InverseArrays::rows() {
  InverseRows r{};
  for (std::size_t k = 0; k < 6; ++k) {
    r.t[k] = t[k];
    r.pose[k] = pose[k];
  }
  r.cos_pitch = cos_pitch.data();
  r.status = status.data();
  view_jacobian_rows(J, rows_of_J, kInverseJacobianStructure, r.J);
  return r;
}

ComposeArrays::ComposeArrays(std::size_t count_, bool with_jacobians_, JacobianRows rows_of_J_)
    : count(count_),
      with_jacobians(with_jacobians_),
      rows_of_J(with_jacobians_ ? rows_of_J_ : JacobianRows::none),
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
Jacobian ComposeArrays::jacobian_1(std::size_t i) const {
  return jacobian_from_rows(J1, i, status[i], rows_of_J, kComposeJacobian1Structure);
}
Jacobian ComposeArrays::jacobian_2(std::size_t i) const {
  return jacobian_from_rows(J2, i, status[i], rows_of_J, kComposeJacobian2Structure);
}

ComposeRows ComposeArrays::rows() {
  ComposeRows r{};
  for (std::size_t k = 0; k < 6; ++k) {
    r.t1[k] = t1[k];
    r.t2[k] = t2[k];
    r.pose[k] = pose[k];
  }
  r.cos_pitch = cos_pitch.data();
  r.status = status.data();
  view_jacobian_rows(J1, rows_of_J, kComposeJacobian1Structure, r.J1);
  view_jacobian_rows(J2, rows_of_J, kComposeJacobian2Structure, r.J2);
  return r;
}

}  // namespace ominus::simd
