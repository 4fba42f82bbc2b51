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
#include "python_inverse.hpp"

namespace ominus::python {
namespace {

props::Subject subject_of(const std::string& name, const py::object& fn, bool gives_jacobian, const PythonConvention& c,
                          const AccuracyClaim& claim) {
  return props::subject_of_inverse(name, python_inverse(fn, gives_jacobian, c), claim, gives_jacobian, sequence_of(c));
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
