// ominus.sweep: `ominus sweep` (verify/sweep/) on the implementations named
// and on a Python callable, into a directory whose sweep.csv the Python side
// reads into arrays.
#include <pybind11/stl.h>

#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "ominus/conventions.hpp"
#include "pose_arrays.hpp"
#include "python_inverse.hpp"
#include "sweep/approaches.hpp"
#include "sweep/sweep.hpp"

namespace ominus::python {
namespace {

// The sweep takes Implementations, whose entries are function pointers: the
// callable of the sweep under way sits here, one sweep at a time.
std::mutex sweep_mutex;
std::optional<props::InverseFn> swept_callable;

PoseResult swept_inverse(const Pose& t, Jacobian* J) { return (*swept_callable)(t, J); }

int run_sweep(const std::string& directory, const std::vector<std::string>& implementations, const py::object& fn,
              const std::string& name, bool gives_jacobian, const PythonConvention& convention,
              const std::string& sequence, const std::vector<std::string>& approaches, double from, double to,
              int points_per_decade) {
  verify::SweepOptions options;
  options.implementations = implementations;
  options.approaches = approaches;
  options.sequence = sequence_argument(sequence, "ominus.sweep");
  options.from = from;
  options.to = to;
  options.points_per_decade = points_per_decade;
  options.directory = directory;
  options.plots = false;  // ominus.plot draws them
  std::unique_lock<std::mutex> lock(sweep_mutex, std::defer_lock);
  Implementation callable{.name = name,
                          .summary = "a Python function",
                          .inverse = &swept_inverse,
                          .accuracy = kClosedFormClaim,
                          .has_jacobian = gives_jacobian,
                          .sequence = options.sequence};
  std::ostringstream out, errors;
  py::gil_scoped_release unlocked;  // the sweep's threads take the GIL for each call of fn
  lock.lock();
  if (!fn.is_none()) {
    {
      py::gil_scoped_acquire gil;
      swept_callable = python_inverse(fn, gives_jacobian, convention);
    }
    options.also_known.push_back(&callable);
    options.implementations.push_back(name);
  }
  const int status = verify::sweep(options, out, errors);
  {
    py::gil_scoped_acquire gil;
    swept_callable.reset();
  }
  if (status != 0) {
    py::gil_scoped_acquire gil;
    throw py::value_error(errors.str());
  }
  return status;
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def("run_sweep", &run_sweep, py::arg("directory"), py::arg("implementations"), py::arg("fn"), py::arg("name"),
        py::arg("gives_jacobian"), py::arg("convention"), py::arg("sequence"), py::arg("approaches"), py::arg("from_"),
        py::arg("to"), py::arg("points_per_decade"));
  m.def("approach_names", [](const std::string& sequence) {
    std::vector<std::string> names;
    for (const verify::Approach& a : verify::lock_approaches(sequence_argument(sequence, "ominus.sweep")))
      if (!a.compose) names.emplace_back(a.info.name);
    return names;
  });
}

}  // namespace ominus::python
