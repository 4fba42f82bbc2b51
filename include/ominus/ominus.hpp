// ominus: 6-DOF pose inverse compounding (-)t and compounding t1 (+) t2 with
// their Jacobians, accurate to a few ulps at any distance to gimbal lock.
//
//   #include <ominus/ominus.hpp>        // target ominus::ominus (depends on Eigen only)
//
//   ominus::Jacobian J;
//   const ominus::PoseResult r = ominus::inverse(t, &J);  // r.pose = (-)t, J = d((-)t)/dt
//   if (r.status == ominus::Status::singular) ...         // at gimbal lock: J does not exist
//
// Conventions: t = [x y z psi theta phi], roll psi about x, pitch theta about
// y, yaw phi about z, R = Rz(phi) Ry(theta) Rx(psi).  Output angles are
// canonical: psi, phi in (-pi, pi], theta in [-pi/2, pi/2].  Inputs may be any
// finite doubles; a NaN or infinite input gives Status::invalid_input and NaN
// outputs.  r.cos_pitch = cos(theta') is the distance to gimbal lock.
#pragma once

#include <span>

#include "ominus/compose.hpp"
#include "ominus/conventions.hpp"
#include "ominus/export.hpp"
#include "ominus/implementation.hpp"
#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"

namespace ominus {

// The recommended scalar (-)t (the `analytic` implementation): pose within a
// few u of the exact rotation at any distance to lock, J by output block
// within a few u wherever it exists.  A caller who passes no J pays nothing for it.
OMINUS_API PoseResult inverse(const Pose& t, Jacobian* J_inv_t = nullptr);

// The same for a pose in any Euler-angle sequence (ominus/sequence.hpp, e.g.
// ominus::parse_sequence("ZYZ")): t = [x y z a1 a2 a3], (-)t and J in that
// sequence, r.cos_pitch its distance to lock (|cos a2| for Tait-Bryan angles,
// |sin a2| for proper Euler ones), with the same accuracy and contract
// (docs/design.md §12).  For kXyz it is the call above.  Throws
// std::invalid_argument for a Sequence that is not valid().
OMINUS_API PoseResult inverse(const Pose& t, Sequence sequence, Jacobian* J_inv_t = nullptr);

// The recommended batch (-)t (the `simd` implementation: AVX-512, AVX2 or one
// lane, chosen at run time; bit-identical to its one-pose entry):
// out[i] = (-)poses[i]; J_inv_t is empty (no Jacobians) or as long as poses.
// A call that writes more than 8 MiB of results and J writes them past the
// caches (non-temporal stores): a big batch's output then evicts nothing the
// caller still uses, and costs no read of the lines it writes.
OMINUS_API void inverse_many(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t = {});

// t1 (+) t2 with J1 = d/dt1 and J2 = d/dt2 is ominus::compose, and its batch
// ominus::compose_many (ominus/compose.hpp).

}  // namespace ominus
