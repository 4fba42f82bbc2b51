#include "python_inverse.hpp"

#include <pybind11/numpy.h>

#include <functional>
#include <memory>

#include "ominus/conventions.hpp"
#include "pose_arrays.hpp"

namespace ominus::python {
namespace {

Convention convention_of(const PythonConvention& c) {
  Convention convention;
  convention.pose = PoseOrder{c.pose_slots};
  convention.unit = c.degrees ? AngleUnit::degrees : AngleUnit::radians;
  convention.jacobian = PoseOrder{c.jacobian_slots};
  convention.layout = c.rows_are_inputs ? JacobianLayout::rows_are_inputs : JacobianLayout::rows_are_outputs;
  convention.sequence = sequence_argument(c.sequence, "ominus.Convention");
  return convention;
}

template <int N>
py::array_t<double> array_of(const Eigen::Matrix<double, N, 1>& v) {
  py::array_t<double> a(N);
  for (int k = 0; k < N; ++k) a.mutable_at(k) = v[k];
  return a;
}

template <int N>
Eigen::Matrix<double, N, 1> vector_of(py::handle value, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 1 || a.shape(0) != N)
    throw py::type_error(std::string("the function must return ") + what + " of " + std::to_string(N) +
                         " floats, not " + py::repr(value).cast<std::string>());
  Eigen::Matrix<double, N, 1> v;
  for (int k = 0; k < N; ++k) v[k] = a.at(k);
  return v;
}

Jacobian matrix_of(py::handle value) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 2 || a.shape(0) != 6 || a.shape(1) != 6)
    throw py::type_error("the function must return J as a 6x6 array, not " + py::repr(value).cast<std::string>());
  Jacobian J;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) J(r, c) = a.at(r, c);
  return J;
}

// The user's function, called as its convention says: fn(t) -> pose, or
// fn(t) -> (pose, J) when it gives J.
struct PythonInverse {
  py::object fn;
  bool gives_jacobian;

  Pose operator()(const Pose& t, Jacobian* J) const {
    py::gil_scoped_acquire gil;
    const py::object result = fn(array_of<6>(t));
    if (!gives_jacobian) return vector_of<6>(result, "the pose");
    const py::tuple pair = py::cast<py::tuple>(result);
    if (pair.size() != 2) throw py::type_error("a function that gives J must return (pose, J)");
    if (J != nullptr) *J = matrix_of(pair[1]);
    return vector_of<6>(pair[0], "the pose");
  }
  QuaternionPose operator()(const QuaternionPose& t) const {
    py::gil_scoped_acquire gil;
    return vector_of<7>(fn(array_of<7>(t)), "the pose");
  }
};

}  // namespace

Sequence sequence_of(const PythonConvention& convention) { return convention_of(convention).sequence; }

props::InverseFn python_inverse(const py::object& fn, bool gives_jacobian, const PythonConvention& c) {
  // Shared, not copied: a copy of a py::object needs the GIL, and the
  // callers copy the function from threads that do not hold it.
  const auto python = std::make_shared<const PythonInverse>(PythonInverse{fn, gives_jacobian});
  const Convention convention = convention_of(c);
  if (c.quaternion.empty())
    return [python, convention, gives_jacobian](const Pose& t, Jacobian* J) {
      return adapted_inverse(ForeignInverseCallback(std::cref(*python)), convention, t, J, gives_jacobian);
    };
  if (c.quaternion != "wxyz" && c.quaternion != "xyzw")
    throw py::value_error("quaternion order '" + c.quaternion + "' is not 'wxyz' or 'xyzw'");
  if (gives_jacobian || convention.sequence != kXyz)
    throw py::value_error("quaternion poses are checked value-only, in 'xyz'");
  const QuaternionOrder order = c.quaternion == "wxyz" ? QuaternionOrder::wxyz : QuaternionOrder::xyzw;
  return [python, order](const Pose& t, Jacobian* J) {
    return adapted_quaternion_inverse(ForeignQuaternionInverseCallback(std::cref(*python)), order, t, J);
  };
}

}  // namespace ominus::python
