// ominus.inverse and ominus.compose on numpy batches: simd's rows in any
// sequence (bit for bit the one-pose entries), a chunk of poses at a time so
// that the rows stay in the caches, with the GIL released while they run.
#include <emmintrin.h>  // SSE2, x86-64's baseline: the streaming stores
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>

#include "bindings.hpp"
#include "ominus/ominus.hpp"
#include "ominus/simd.hpp"
#include "ominus/simd_records.hpp"  // lib's internals: simd's rule for streaming
#include "pose_arrays.hpp"

namespace ominus::python {
namespace {

// Poses per chunk: the rows of a chunk of (+) with both Jacobians, 3 x 6 in
// and 6 + 2 x 36 out, are then well inside a core's L2 cache.
constexpr std::size_t kChunk = 256;

// Where one call's results go: C-contiguous arrays of the leading shape.
struct Outputs {
  double* pose;
  std::uint8_t* status;
  double* cos_pitch;
  double* J1;  // null: not asked for
  double* J2;
};

void gather(const BroadcastPoses& in, std::size_t array, std::size_t start, std::size_t n, simd::Rows& rows) {
  if (const double* records = in.contiguous(array)) {
    records += 6 * start;
    for (std::size_t i = 0; i < n; ++i, records += 6)
      for (std::size_t k = 0; k < 6; ++k) rows[k][i] = records[k];
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Pose t = in.pose(array, start + i);
    for (std::size_t k = 0; k < 6; ++k) rows[k][i] = t[static_cast<Eigen::Index>(k)];
  }
}

// Rows of entries back into records of `width` (even) doubles, from record
// `start`; streamed past the caches when `stream` (records 16-byte aligned),
// which simd's rule for its own records decides (streams_past_caches).
void scatter(const simd::Rows& rows, std::size_t width, std::size_t start, std::size_t n, double* records,
             bool stream) {
  double* out = records + start * width;
  if (!stream) {
    for (std::size_t i = 0; i < n; ++i, out += width)
      for (std::size_t k = 0; k < width; ++k) out[k] = rows[k][i];
    return;
  }
  for (std::size_t i = 0; i < n; ++i, out += width)
    for (std::size_t k = 0; k < width; k += 2) _mm_stream_pd(out + k, _mm_set_pd(rows[k + 1][i], rows[k][i]));
}

template <typename Pointers>
Pointers row_pointers(simd::Rows& rows, std::size_t count) {
  Pointers p{};
  for (std::size_t k = 0; k < count; ++k) p[k] = rows[k];
  return p;
}

void scatter_status(const std::vector<Status>& status, const std::vector<double>& cos_pitch, std::size_t start,
                    std::size_t n, const Outputs& out) {
  for (std::size_t i = 0; i < n; ++i) {
    out.status[start + i] = static_cast<std::uint8_t>(status[i]);
    out.cos_pitch[start + i] = cos_pitch[i];
  }
}

void inverse_chunks(const BroadcastPoses& in, Sequence sequence, const Outputs& out) {
  simd::Rows t(6, kChunk), pose(6, kChunk), J(out.J1 != nullptr ? 36 : 0, kChunk);
  std::vector<double> cos_pitch(kChunk);
  std::vector<Status> status(kChunk);
  simd::InverseRows rows{row_pointers<std::array<const double*, 6>>(t, 6),
                         row_pointers<std::array<double*, 6>>(pose, 6),
                         cos_pitch.data(),
                         status.data(),
                         {}};
  if (out.J1 != nullptr) rows.J = row_pointers<std::array<double*, 36>>(J, 36);
  const bool stream =
      detail::simd::streams_past_caches(in.count(), (out.J1 != nullptr ? 42 : 6) * sizeof(double), {out.pose, out.J1});
  for (std::size_t start = 0; start < in.count(); start += kChunk) {
    const std::size_t n = std::min(kChunk, in.count() - start);
    gather(in, 0, start, n, t);
    simd::inverse_rows(rows, n, sequence);
    scatter(pose, 6, start, n, out.pose, stream);
    scatter_status(status, cos_pitch, start, n, out);
    if (out.J1 != nullptr) scatter(J, 36, start, n, out.J1, stream);
  }
  if (stream) _mm_sfence();  // the streamed stores before the arrays are read
}

void compose_chunks(const BroadcastPoses& in, Sequence sequence, const Outputs& out) {
  const bool with_J = out.J1 != nullptr;
  simd::Rows t1(6, kChunk), t2(6, kChunk), pose(6, kChunk), J1(with_J ? 36 : 0, kChunk), J2(with_J ? 36 : 0, kChunk);
  std::vector<double> cos_pitch(kChunk);
  std::vector<Status> status(kChunk);
  simd::ComposeRows rows{row_pointers<std::array<const double*, 6>>(t1, 6),
                         row_pointers<std::array<const double*, 6>>(t2, 6),
                         row_pointers<std::array<double*, 6>>(pose, 6),
                         cos_pitch.data(),
                         status.data(),
                         {},
                         {}};
  if (with_J) {
    rows.J1 = row_pointers<std::array<double*, 36>>(J1, 36);
    rows.J2 = row_pointers<std::array<double*, 36>>(J2, 36);
  }
  const bool stream =
      detail::simd::streams_past_caches(in.count(), (with_J ? 78 : 6) * sizeof(double), {out.pose, out.J1, out.J2});
  for (std::size_t start = 0; start < in.count(); start += kChunk) {
    const std::size_t n = std::min(kChunk, in.count() - start);
    gather(in, 0, start, n, t1);
    gather(in, 1, start, n, t2);
    simd::compose_rows(rows, n, sequence);
    scatter(pose, 6, start, n, out.pose, stream);
    scatter_status(status, cos_pitch, start, n, out);
    if (with_J) {
      scatter(J1, 36, start, n, out.J1, stream);
      scatter(J2, 36, start, n, out.J2, stream);
    }
  }
  if (stream) _mm_sfence();
}

py::tuple inverse(py::handle t, bool jacobian, const std::string& sequence_name, py::handle out_pose,
                  py::handle out_status, py::handle out_cos_pitch, py::handle out_jacobian) {
  const char* function = "ominus.inverse";
  const Sequence sequence = sequence_argument(sequence_name, function);
  const py::array poses = poses_argument(t, function, "t");
  const BroadcastPoses in({poses}, function);
  const auto& shape = in.shape();
  py::array pose = output_array(out_pose, with_trailing(shape, {6}), false, function, "pose");
  py::array status = output_array(out_status, shape, true, function, "status");
  py::array cos_pitch = output_array(out_cos_pitch, shape, false, function, "cos_pitch");
  py::array J;
  if (jacobian) J = output_array(out_jacobian, with_trailing(shape, {6, 6}), false, function, "jacobian");
  const Outputs out{doubles(pose), static_cast<std::uint8_t*>(status.mutable_data()), doubles(cos_pitch),
                    jacobian ? doubles(J) : nullptr, nullptr};
  {
    py::gil_scoped_release unlocked;
    inverse_chunks(in, sequence, out);
  }
  return py::make_tuple(pose, status, cos_pitch, jacobian ? py::object(J) : py::object(py::none()));
}

py::tuple compose(py::handle t1, py::handle t2, bool jacobians, const std::string& sequence_name, py::handle out_pose,
                  py::handle out_status, py::handle out_cos_pitch, py::handle out_jacobian_1,
                  py::handle out_jacobian_2) {
  const char* function = "ominus.compose";
  const Sequence sequence = sequence_argument(sequence_name, function);
  const py::array first = poses_argument(t1, function, "t1"), second = poses_argument(t2, function, "t2");
  const BroadcastPoses in({first, second}, function);
  const auto& shape = in.shape();
  py::array pose = output_array(out_pose, with_trailing(shape, {6}), false, function, "pose");
  py::array status = output_array(out_status, shape, true, function, "status");
  py::array cos_pitch = output_array(out_cos_pitch, shape, false, function, "cos_pitch");
  py::array J1, J2;
  if (jacobians) {
    J1 = output_array(out_jacobian_1, with_trailing(shape, {6, 6}), false, function, "jacobian_1");
    J2 = output_array(out_jacobian_2, with_trailing(shape, {6, 6}), false, function, "jacobian_2");
  }
  const Outputs out{doubles(pose), static_cast<std::uint8_t*>(status.mutable_data()), doubles(cos_pitch),
                    jacobians ? doubles(J1) : nullptr, jacobians ? doubles(J2) : nullptr};
  {
    py::gil_scoped_release unlocked;
    compose_chunks(in, sequence, out);
  }
  const auto or_none = [jacobians](const py::array& J) { return jacobians ? py::object(J) : py::object(py::none()); };
  return py::make_tuple(pose, status, cos_pitch, or_none(J1), or_none(J2));
}

// The seconds C++'s ominus::inverse_many takes on the poses of t (n, 6), into
// outputs allocated beforehand: what the Python entry is measured against
// (bench/python_bench.py), timed here so that no Python is inside the time.
double cpp_inverse_many_seconds(const py::array_t<double, py::array::c_style | py::array::forcecast>& t,
                                bool jacobian) {
  if (t.ndim() != 2 || t.shape(1) != 6) throw py::value_error("cpp_inverse_many_seconds: t must be (n, 6)");
  const auto n = static_cast<std::size_t>(t.shape(0));
  std::vector<Pose> poses(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 6; ++k) poses[i][static_cast<Eigen::Index>(k)] = t.at(i, k);
  std::vector<PoseResult> out(n);
  std::vector<Jacobian> J(jacobian ? n : 0);
  py::gil_scoped_release unlocked;
  const auto start = std::chrono::steady_clock::now();
  ominus::inverse_many(poses, out, J);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void bind_poses(py::module_& m) {
  m.def("cpp_inverse_many_seconds", &cpp_inverse_many_seconds, py::arg("t"), py::arg("jacobian"));
  m.def("inverse", &inverse, py::arg("t"), py::arg("jacobian"), py::arg("sequence"), py::arg("out_pose"),
        py::arg("out_status"), py::arg("out_cos_pitch"), py::arg("out_jacobian"));
  m.def("compose", &compose, py::arg("t1"), py::arg("t2"), py::arg("jacobians"), py::arg("sequence"),
        py::arg("out_pose"), py::arg("out_status"), py::arg("out_cos_pitch"), py::arg("out_jacobian_1"),
        py::arg("out_jacobian_2"));
  py::list statuses;
  for (const Status s : {Status::ok, Status::singular, Status::invalid_input})
    statuses.append(py::make_tuple(std::string(to_string(s)), static_cast<int>(s)));
  m.attr("statuses") = statuses;
  py::list sequences;
  for (const Sequence& s : kAllSequences) sequences.append(name_of(s));
  m.attr("sequences") = sequences;
  m.def("canonical_sequence_name",
        [](const std::string& name) { return name_of(sequence_argument(name, "ominus.sequence_name")); });
  m.def("simd_level", [] { return std::string(to_string(simd::active_level())); });
}

}  // namespace ominus::python
