// The Python libraries' (-)t, judged like every peer: scipy's Rotation (the
// two ways a user takes (-)t with it), transforms3d's euler module and PyKDL.
// Each way is a function inverse(t) -> t' of peers/python/<module>.py, in its
// own sequence (CONVENTIONS there), called in an interpreter embedded in this
// process (Debian's, cmake/OminusPython.cmake).  Value only: none has a J.
#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include "ominus/conventions.hpp"
#include "ominus/sequence.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {
namespace py = pybind11;

// The interpreter starts on the first call and is never finalised: a peer may
// be called until the process exits.  Between calls no thread holds the GIL,
// so that whichever thread calls next can take it (the sweep has several).
void start_interpreter() {
  static const bool started = [] {
    py::initialize_interpreter();
    py::module_::import("sys").attr("path").attr("insert")(0, OMINUS_PYTHON_PEERS_DIR);
    // scipy warns at each pose it takes to be at lock; the judging measures that instead.
    py::module_::import("warnings").attr("simplefilter")("ignore");
    PyEval_SaveThread();
    return true;
  }();
  (void)started;
}

Pose call(const char* module, const char* function, const Pose& t) {
  start_interpreter();
  py::gil_scoped_acquire gil;
  py::array_t<double> in(6);
  for (int k = 0; k < 6; ++k) in.mutable_at(k) = t[k];
  const auto out = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      py::module_::import(module).attr(function)(in));
  if (!out || out.size() != 6) throw std::runtime_error(std::string(module) + "." + function + " gave no pose");
  Pose pose;
  for (int k = 0; k < 6; ++k) pose[k] = out.at(k);
  return pose;
}

struct PythonFunction {
  const char* module;
  const char* function;
};

// Every function judged: its index is the template argument of its entry.
constexpr PythonFunction kFunctions[] = {
    {"scipy_rotation", "from_matrix_xyz"},    {"scipy_rotation", "inv_xyz"},
    {"scipy_rotation", "from_matrix_ZYX"},    {"scipy_rotation", "inv_ZYX"},
    {"scipy_rotation", "from_matrix_ZYZ"},    {"scipy_rotation", "inv_ZYZ"},
    {"transforms3d_euler", "mat2euler_sxyz"}, {"transforms3d_euler", "quat2euler_sxyz"},
    {"transforms3d_euler", "mat2euler_rzyx"}, {"transforms3d_euler", "mat2euler_szyz"},
    {"pykdl_rotation", "frame_inverse_rpy"},  {"pykdl_rotation", "frame_inverse_euler_zyz"},
};

template <int index>
Pose python_inverse(const Pose& t, Jacobian*) {
  return call(kFunctions[index].module, kFunctions[index].function, t);
}

}  // namespace

// scipy.spatial.transform.Rotation.
#if OMINUS_PYTHON_PEER_SCIPY
extern const Implementation scipy_from_matrix_xyz, scipy_inv_xyz, scipy_from_matrix_ZYX, scipy_inv_ZYX,
    scipy_from_matrix_ZYZ, scipy_inv_ZYZ;
const Implementation scipy_from_matrix_xyz = adapt_value_only<python_inverse<0>, Convention{.sequence = kXyz}>(
    "scipy_from_matrix_xyz", "scipy Rotation.from_matrix(R.T).as_euler('xyz'), extrinsic 'xyz' (value only)",
    kPeerClaim);
const Implementation scipy_inv_xyz = adapt_value_only<python_inverse<1>, Convention{.sequence = kXyz}>(
    "scipy_inv_xyz", "scipy Rotation.from_euler('xyz', a).inv().as_euler('xyz'), extrinsic 'xyz' (value only)",
    kPeerClaim);
const Implementation scipy_from_matrix_ZYX = adapt_value_only<python_inverse<2>, Convention{.sequence = kIntrinsicZyx}>(
    "scipy_from_matrix_ZYX", "scipy Rotation.from_matrix(R.T).as_euler('ZYX'), intrinsic 'ZYX' (value only)",
    kPeerClaim);
const Implementation scipy_inv_ZYX = adapt_value_only<python_inverse<3>, Convention{.sequence = kIntrinsicZyx}>(
    "scipy_inv_ZYX", "scipy Rotation.from_euler('ZYX', a).inv().as_euler('ZYX'), intrinsic 'ZYX' (value only)",
    kPeerClaim);
const Implementation scipy_from_matrix_ZYZ = adapt_value_only<python_inverse<4>, Convention{.sequence = kIntrinsicZyz}>(
    "scipy_from_matrix_ZYZ", "scipy Rotation.from_matrix(R.T).as_euler('ZYZ'), intrinsic 'ZYZ' (value only)",
    kPeerClaim);
const Implementation scipy_inv_ZYZ = adapt_value_only<python_inverse<5>, Convention{.sequence = kIntrinsicZyz}>(
    "scipy_inv_ZYZ", "scipy Rotation.from_euler('ZYZ', a).inv().as_euler('ZYZ'), intrinsic 'ZYZ' (value only)",
    kPeerClaim);
#endif

// transforms3d.euler.
#if OMINUS_PYTHON_PEER_TRANSFORMS3D
extern const Implementation transforms3d_mat2euler_sxyz, transforms3d_quat2euler_sxyz, transforms3d_mat2euler_rzyx,
    transforms3d_mat2euler_szyz;
const Implementation transforms3d_mat2euler_sxyz = adapt_value_only<python_inverse<6>, Convention{.sequence = kXyz}>(
    "transforms3d_mat2euler_sxyz", "transforms3d euler.mat2euler(euler2mat(a, 'sxyz').T, 'sxyz') (value only)",
    kPeerClaim);
const Implementation transforms3d_quat2euler_sxyz = adapt_value_only<python_inverse<7>, Convention{.sequence = kXyz}>(
    "transforms3d_quat2euler_sxyz",
    "transforms3d euler.quat2euler(qinverse(euler2quat(a, 'sxyz')), 'sxyz') (value only)", kPeerClaim);
const Implementation transforms3d_mat2euler_rzyx =
    adapt_value_only<python_inverse<8>, Convention{.sequence = kIntrinsicZyx}>(
        "transforms3d_mat2euler_rzyx", "transforms3d euler.mat2euler(euler2mat(a, 'rzyx').T, 'rzyx') (value only)",
        kPeerClaim);
const Implementation transforms3d_mat2euler_szyz = adapt_value_only<python_inverse<9>, Convention{.sequence = kZyz}>(
    "transforms3d_mat2euler_szyz", "transforms3d euler.mat2euler(euler2mat(a, 'szyz').T, 'szyz') (value only)",
    kPeerClaim);
#endif

// PyKDL, KDL's Python bindings.
#if OMINUS_PYTHON_PEER_PYKDL
extern const Implementation pykdl_get_rpy, pykdl_get_euler_zyz;
const Implementation pykdl_get_rpy = adapt_value_only<python_inverse<10>, Convention{.sequence = kXyz}>(
    "pykdl_get_rpy", "PyKDL Frame(Rotation.RPY(a), p).Inverse() and M.GetRPY(), extrinsic 'xyz' (value only)",
    kPeerClaim);
const Implementation pykdl_get_euler_zyz = adapt_value_only<python_inverse<11>, Convention{.sequence = kIntrinsicZyz}>(
    "pykdl_get_euler_zyz",
    "PyKDL Frame(Rotation.EulerZYZ(a), p).Inverse() and M.GetEulerZYZ(), intrinsic 'ZYZ' (value only)", kPeerClaim);
#endif

}  // namespace ominus::peer
