// ominus._ominus: what the Python package ominus (python/ominus/) wraps.
#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(_ominus, m) {
  m.doc() = "ominus's compiled entries; use the package ominus, which documents them";
  ominus::python::bind_poses(m);
  ominus::python::bind_oracle(m);
  ominus::python::bind_testing(m);
  ominus::python::bind_sweep(m);
}
