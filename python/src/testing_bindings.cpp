// ominus.testing: the C++ property catalogue itself (props/) run on a Python
// callable, seen through the same convention adapters as C++ code
// (ominus/conventions.hpp).  There is no Python copy of any property.
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "check.hpp"
#include "ominus/conventions.hpp"
#include "ominus/implementation.hpp"
#include "pose_arrays.hpp"
#include "properties.hpp"

namespace ominus::python {
namespace {

// What the Python side gives of the user's convention (ominus.Convention).
struct PythonConvention {
  std::array<int, 6> pose_slots;
  bool degrees;
  std::array<int, 6> jacobian_slots;
  bool rows_are_inputs;
  std::string sequence;
  std::string quaternion;  // "" (Euler-angle poses), "wxyz" or "xyzw"
};

Convention convention_of(const PythonConvention& c) {
  Convention convention;
  convention.pose = PoseOrder{c.pose_slots};
  convention.unit = c.degrees ? AngleUnit::degrees : AngleUnit::radians;
  convention.jacobian = PoseOrder{c.jacobian_slots};
  convention.layout = c.rows_are_inputs ? JacobianLayout::rows_are_inputs : JacobianLayout::rows_are_outputs;
  convention.sequence = sequence_argument(c.sequence, "ominus.testing");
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
    throw py::type_error(std::string("ominus.testing: the function must return ") + what + " of " + std::to_string(N) +
                         " floats, not " + py::repr(value).cast<std::string>());
  Eigen::Matrix<double, N, 1> v;
  for (int k = 0; k < N; ++k) v[k] = a.at(k);
  return v;
}

Jacobian matrix_of(py::handle value) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 2 || a.shape(0) != 6 || a.shape(1) != 6)
    throw py::type_error("ominus.testing: the function must return J as a 6x6 array, not " +
                         py::repr(value).cast<std::string>());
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
    if (pair.size() != 2) throw py::type_error("ominus.testing: a function that gives J must return (pose, J)");
    if (J != nullptr) *J = matrix_of(pair[1]);
    return vector_of<6>(pair[0], "the pose");
  }
  QuaternionPose operator()(const QuaternionPose& t) const {
    py::gil_scoped_acquire gil;
    return vector_of<7>(fn(array_of<7>(t)), "the pose");
  }
};

props::Subject subject_of(const std::string& name, const py::object& fn, bool gives_jacobian, const PythonConvention& c,
                          const AccuracyClaim& claim) {
  const PythonInverse python{fn, gives_jacobian};
  const Convention convention = convention_of(c);
  props::InverseFn inverse;
  if (c.quaternion.empty()) {
    inverse = [python, convention, gives_jacobian](const Pose& t, Jacobian* J) {
      return adapted_inverse(ForeignInverseCallback(python), convention, t, J, gives_jacobian);
    };
  } else {
    if (c.quaternion != "wxyz" && c.quaternion != "xyzw")
      throw py::value_error("ominus.testing: quaternion order '" + c.quaternion + "' is not 'wxyz' or 'xyzw'");
    if (gives_jacobian || convention.sequence != kXyz)
      throw py::value_error("ominus.testing: quaternion poses are checked value-only, in 'xyz'");
    const QuaternionOrder order = c.quaternion == "wxyz" ? QuaternionOrder::wxyz : QuaternionOrder::xyzw;
    inverse = [python, order](const Pose& t, Jacobian* J) {
      return adapted_quaternion_inverse(ForeignQuaternionInverseCallback(python), order, t, J);
    };
  }
  return props::subject_of_inverse(name, inverse, claim, gives_jacobian, convention.sequence);
}

AccuracyClaim claim_of(const std::tuple<double, int, double, int, double>& c) {
  return {std::get<0>(c), std::get<1>(c), std::get<2>(c), std::get<3>(c), std::get<4>(c)};
}

// One property's outcome, as the Python side reports it.
py::dict outcome_of(const props::Property& property, const props::CheckOutcome& outcome) {
  py::dict d;
  d["property"] = std::string(property.name);
  d["claim"] = std::string(property.claim);
  d["passed"] = outcome.passed;
  d["successes"] = outcome.successes;
  d["message"] = outcome.message;
  d["counterexample"] = outcome.counterexample;
  d["replay"] = outcome.replay;
  return d;
}

// The catalogue runs one at a time: RapidCheck's run is not made for two
// threads, and the GIL alone does not serialise calls that run Python code.
std::mutex catalogue_mutex;

py::list run_catalogue(const std::string& name, const py::object& fn, bool gives_jacobian,
                       const PythonConvention& convention, const std::tuple<double, int, double, int, double>& claim,
                       const std::optional<std::vector<std::string>>& only, std::optional<int> max_success,
                       std::optional<std::uint64_t> seed) {
  const props::Subject subject = subject_of(name, fn, gives_jacobian, convention, claim_of(claim));
  // One call outside the catalogue first: a function of the wrong signature
  // raises its own error here, once, instead of failing every property.
  Jacobian J;
  Pose generic;
  generic << 0.5, -1.0, 2.0, 0.3, -0.4, 1.2;
  subject.inverse(generic, gives_jacobian ? &J : nullptr);
  std::unique_lock<std::mutex> lock(catalogue_mutex, std::defer_lock);
  {
    py::gil_scoped_release unlocked;  // wait for the lock without holding the GIL
    lock.lock();
  }
  py::list outcomes;
  for (const props::Property& property : props::properties()) {
    if (only && std::find(only->begin(), only->end(), property.name) == only->end()) continue;
    if (!props::applies(property, subject)) continue;
    props::CheckOptions options;
    options.seed = seed;
    options.max_success = max_success;
    options.failure_is_expected = true;  // reported by the caller, with its replay string
    outcomes.append(outcome_of(property, props::run_property(property, subject, options)));
  }
  return outcomes;
}

// The catalogue as it applies to code of that kind: (name, claim, why it does
// not apply or None) for every property.
py::list catalogue(bool gives_jacobian, const std::string& sequence) {
  const props::Subject subject = props::subject_of_inverse(
      "", [](const Pose&, Jacobian*) { return PoseResult{}; }, kClosedFormClaim, gives_jacobian,
      sequence_argument(sequence, "ominus.testing"));
  py::list entries;
  for (const props::Property& property : props::properties()) {
    const std::optional<std::string_view> why = props::not_applicable(property, subject);
    entries.append(py::make_tuple(std::string(property.name), std::string(property.claim),
                                  why ? py::object(py::str(std::string(*why))) : py::object(py::none())));
  }
  return entries;
}

}  // namespace

void bind_testing(py::module_& m) {
  py::class_<PythonConvention>(m, "_Convention")
      .def(py::init<std::array<int, 6>, bool, std::array<int, 6>, bool, std::string, std::string>());
  m.def("run_catalogue", &run_catalogue, py::arg("name"), py::arg("fn"), py::arg("gives_jacobian"),
        py::arg("convention"), py::arg("claim"), py::arg("only"), py::arg("max_success"), py::arg("seed"));
  m.def("catalogue", &catalogue, py::arg("gives_jacobian"), py::arg("sequence"));
  const auto tuple_of = [](const AccuracyClaim& c) {
    return py::make_tuple(c.rotation_ulps, c.rotation_lock_power, c.jacobian_ulps, c.jacobian_lock_power,
                          c.min_cos_pitch);
  };
  m.attr("closed_form_claim") = tuple_of(kClosedFormClaim);
  m.attr("closed_form_compose_claim") = tuple_of(kClosedFormComposeClaim);
}

}  // namespace ominus::python
