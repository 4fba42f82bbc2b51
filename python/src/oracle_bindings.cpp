// ominus.oracle: the 113-bit (332 next to lock) oracle on numpy batches,
// each entry rounded once to float64; the GIL released while it runs.
#include <cstring>
#include <string>

#include "bindings.hpp"
#include "ominus/oracle.hpp"
#include "pose_arrays.hpp"

namespace ominus::python {
namespace {

void store(const Pose& pose, double* out) { std::memcpy(out, pose.data(), 6 * sizeof(double)); }

void store_row_major(const Jacobian& J, double* out) {
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) out[6 * r + c] = J(r, c);
}

py::tuple oracle_inverse(py::handle t, const std::string& sequence_name) {
  const char* function = "ominus.oracle.inverse";
  const Sequence sequence = sequence_argument(sequence_name, function);
  const py::array poses = poses_argument(t, function, "t");
  const BroadcastPoses in({poses}, function);
  py::array pose(py::dtype::of<double>(), with_trailing(in.shape(), {6}));
  py::array J(py::dtype::of<double>(), with_trailing(in.shape(), {6, 6}));
  py::array cos_pitch(py::dtype::of<double>(), in.shape());
  double *p = doubles(pose), *j = doubles(J), *c = doubles(cos_pitch);
  {
    py::gil_scoped_release unlocked;
    for (std::size_t i = 0; i < in.count(); ++i) {
      const oracle::Inverse exact = oracle::inverse(in.pose(0, i), sequence);
      store(exact.pose, p + 6 * i);
      store_row_major(exact.J_inv_t, j + 36 * i);
      c[i] = exact.cos_pitch;
    }
  }
  return py::make_tuple(pose, cos_pitch, J);
}

py::tuple oracle_compose(py::handle t1, py::handle t2, const std::string& sequence_name) {
  const char* function = "ominus.oracle.compose";
  const Sequence sequence = sequence_argument(sequence_name, function);
  const py::array first = poses_argument(t1, function, "t1"), second = poses_argument(t2, function, "t2");
  const BroadcastPoses in({first, second}, function);
  py::array pose(py::dtype::of<double>(), with_trailing(in.shape(), {6}));
  py::array J1(py::dtype::of<double>(), with_trailing(in.shape(), {6, 6}));
  py::array J2(py::dtype::of<double>(), with_trailing(in.shape(), {6, 6}));
  py::array cos_pitch(py::dtype::of<double>(), in.shape());
  double *p = doubles(pose), *j1 = doubles(J1), *j2 = doubles(J2), *c = doubles(cos_pitch);
  {
    py::gil_scoped_release unlocked;
    for (std::size_t i = 0; i < in.count(); ++i) {
      const oracle::Compose exact = oracle::compose(in.pose(0, i), in.pose(1, i), sequence);
      store(exact.pose, p + 6 * i);
      store_row_major(exact.J_compose_t1, j1 + 36 * i);
      store_row_major(exact.J_compose_t2, j2 + 36 * i);
      c[i] = exact.cos_pitch;
    }
  }
  return py::make_tuple(pose, cos_pitch, J1, J2);
}

}  // namespace

void bind_oracle(py::module_& m) {
  m.def("oracle_inverse", &oracle_inverse, py::arg("t"), py::arg("sequence"));
  m.def("oracle_compose", &oracle_compose, py::arg("t1"), py::arg("t2"), py::arg("sequence"));
}

}  // namespace ominus::python
