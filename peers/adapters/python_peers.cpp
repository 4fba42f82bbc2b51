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
    // pybind11 finds numpy's C API once, in a static whose initialisation
    // imports numpy: done here, by one thread, and not by two threads of
    // which one holds the GIL the other's import waits for.
    (void)py::array_t<double>(6);
    PyEval_SaveThread();
    return true;
  }();
  (void)started;
}

// The GIL for the calling thread, by the C API meant for threads Python did
// not start (the sweep's workers), including the one that started it.
class Gil {
 public:
  Gil() : state_(PyGILState_Ensure()) {}
  ~Gil() { PyGILState_Release(state_); }
  Gil(const Gil&) = delete;
  Gil& operator=(const Gil&) = delete;

 private:
  PyGILState_STATE state_;
};

Pose call(const char* module, const char* function, const Pose& t) {
  start_interpreter();
  const Gil gil;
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

// One peer: kFunctions[index] in `in_sequence`, value only.
#define OMINUS_PYTHON_PEER(name, index, in_sequence, summary) \
  extern const Implementation name;                           \
  const Implementation name =                                 \
      adapt_value_only<python_inverse<index>, Convention{.sequence = in_sequence}>(#name, summary, kPeerClaim);

#if OMINUS_PYTHON_PEER_SCIPY
OMINUS_PYTHON_PEER(scipy_from_matrix_xyz, 0, kXyz,
                   "scipy Rotation.from_matrix(R.T).as_euler('xyz'), extrinsic 'xyz' (value only)")
OMINUS_PYTHON_PEER(scipy_inv_xyz, 1, kXyz,
                   "scipy Rotation.from_euler('xyz', a).inv().as_euler('xyz'), extrinsic 'xyz' (value only)")
OMINUS_PYTHON_PEER(scipy_from_matrix_ZYX, 2, kIntrinsicZyx,
                   "scipy Rotation.from_matrix(R.T).as_euler('ZYX'), intrinsic 'ZYX' (value only)")
OMINUS_PYTHON_PEER(scipy_inv_ZYX, 3, kIntrinsicZyx,
                   "scipy Rotation.from_euler('ZYX', a).inv().as_euler('ZYX'), intrinsic 'ZYX' (value only)")
OMINUS_PYTHON_PEER(scipy_from_matrix_ZYZ, 4, kIntrinsicZyz,
                   "scipy Rotation.from_matrix(R.T).as_euler('ZYZ'), intrinsic 'ZYZ' (value only)")
OMINUS_PYTHON_PEER(scipy_inv_ZYZ, 5, kIntrinsicZyz,
                   "scipy Rotation.from_euler('ZYZ', a).inv().as_euler('ZYZ'), intrinsic 'ZYZ' (value only)")
#endif

#if OMINUS_PYTHON_PEER_TRANSFORMS3D
OMINUS_PYTHON_PEER(transforms3d_mat2euler_sxyz, 6, kXyz,
                   "transforms3d euler.mat2euler(euler2mat(a, 'sxyz').T, 'sxyz') (value only)")
OMINUS_PYTHON_PEER(transforms3d_quat2euler_sxyz, 7, kXyz,
                   "transforms3d euler.quat2euler(qinverse(euler2quat(a, 'sxyz')), 'sxyz') (value only)")
OMINUS_PYTHON_PEER(transforms3d_mat2euler_rzyx, 8, kIntrinsicZyx,
                   "transforms3d euler.mat2euler(euler2mat(a, 'rzyx').T, 'rzyx') (value only)")
OMINUS_PYTHON_PEER(transforms3d_mat2euler_szyz, 9, kZyz,
                   "transforms3d euler.mat2euler(euler2mat(a, 'szyz').T, 'szyz') (value only)")
#endif

#if OMINUS_PYTHON_PEER_PYKDL
OMINUS_PYTHON_PEER(pykdl_get_rpy, 10, kXyz,
                   "PyKDL Frame(Rotation.RPY(a), p).Inverse() and M.GetRPY(), extrinsic 'xyz' (value only)")
OMINUS_PYTHON_PEER(pykdl_get_euler_zyz, 11, kIntrinsicZyz,
                   "PyKDL Frame(Rotation.EulerZYZ(a), p).Inverse() and M.GetEulerZYZ(), intrinsic 'ZYZ' (value only)")
#endif

#undef OMINUS_PYTHON_PEER

}  // namespace ominus::peer
