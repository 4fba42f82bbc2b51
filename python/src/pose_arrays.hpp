// numpy arrays of poses, as the bindings take and give them: t of shape
// (..., 6) in float64 (float32 and float16 converted exactly, other dtypes
// refused), any strides, broadcast against each other like numpy; results
// in new C-contiguous arrays, or in the caller's (checked first).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"

namespace ominus::python {
namespace py = pybind11;

// The array of poses in argument `name` of `function`: float64, last axis 6.
// Throws TypeError (dtype) or ValueError (shape) naming both.
py::array poses_argument(py::handle value, const char* function, const char* name);

// The sequence of argument `sequence`: scipy's names ('xyz', 'ZYX') or
// transforms3d's ('sxyz', 'rzyx'); ValueError for any other.
Sequence sequence_argument(const std::string& name, const char* function);

// The poses of one or more arrays broadcast to a common leading shape, read
// pose by pose through their strides (a broadcast axis has stride 0).
class BroadcastPoses {
 public:
  BroadcastPoses(const std::vector<py::array>& arrays, const char* function);
  const std::vector<py::ssize_t>& shape() const { return shape_; }  // the leading shape
  std::size_t count() const { return count_; }
  // Pose `index` (row-major over the leading shape) of array `array`.
  Pose pose(std::size_t array, std::size_t index) const;
  // The poses of array `array` as doubles 6 i .. 6 i + 5 when it is read in
  // that order (C-contiguous, not broadcast), else null.
  const double* contiguous(std::size_t array) const { return contiguous_[array]; }

 private:
  std::vector<py::ssize_t> shape_;
  std::size_t count_ = 1;
  std::vector<const char*> data_;
  std::vector<const double*> contiguous_;
  std::vector<std::vector<py::ssize_t>> strides_;  // per array: the leading strides, then the last axis's
};

// A float64 or uint8 output of `shape`: `given` checked (dtype, shape,
// C-contiguous, writeable; ValueError naming `name` otherwise), or a new array
// when `given` is None.
py::array output_array(py::handle given, const std::vector<py::ssize_t>& shape, bool is_status, const char* function,
                       const char* name);

// The doubles of an array made or checked above (float64, writeable).
inline double* doubles(py::array& a) { return static_cast<double*>(a.mutable_data()); }

std::vector<py::ssize_t> with_trailing(std::vector<py::ssize_t> shape, std::initializer_list<py::ssize_t> trailing);

}  // namespace ominus::python
