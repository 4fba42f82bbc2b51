// A Python function as an inverse the C++ side can call: fn(t) -> pose, or
// (pose, J) when it gives J, in the user's convention (ominus.Convention),
// behind the convention adapters of ominus/conventions.hpp.
#pragma once

#include <pybind11/pybind11.h>

#include <array>
#include <string>

#include "subject.hpp"

namespace ominus::python {
namespace py = pybind11;

// What the Python side gives of the user's convention (ominus.Convention).
struct PythonConvention {
  std::array<int, 6> pose_slots;
  bool degrees;
  std::array<int, 6> jacobian_slots;
  bool rows_are_inputs;
  std::string sequence;
  std::string quaternion;  // "" (Euler-angle poses), "wxyz" or "xyzw"
};

Sequence sequence_of(const PythonConvention& convention);

// The adapted inverse of fn, callable from any thread (it takes the GIL for
// each call of fn).  Made, copied and destroyed with the GIL held.
props::InverseFn python_inverse(const py::object& fn, bool gives_jacobian, const PythonConvention& convention);

}  // namespace ominus::python
