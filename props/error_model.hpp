// How far a result may be from the oracle, and how that is measured.
//
// Each implementation states its own bounds (AccuracyClaim, in
// include/ominus/implementation.hpp): rotation and Jacobian errors in units of
// u = 2^-53, growing toward gimbal lock as (1/c')^power, inside a domain
// c' >= min_cos_pitch.  What the problem itself allows:
//  - Rotation: the rotation of (-)t is perfectly conditioned at any c': a few
//    ulps are always possible (power 0).
//  - Translation: p' = -R^T p is a rotation of p: |dp'| <= kTranslationUlps u |p|.
//  - Jacobian: the translation rows and the angle rows are compared each with
//    their own norm (the first are O(|p|), the second O(1/c'): one Frobenius
//    norm would hide errors in the first behind the second).  Exact inputs make a few ulps possible at any c'
//    (analytic shows it); the condition number with respect to relative input
//    perturbations is ~ (1 + |angles|) / c', which the reports use as the unit.
#pragma once

#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"

namespace ominus::props {

inline constexpr double kUnitRoundoff = 0x1p-53;
inline constexpr double kTranslationUlps = 16;
// For (+) where an inverse property uses it (t (+) (-)t and its Jacobians):
// its output is the identity there, far from its own lock, so a few ulps.
// The compose properties hold (+) to its implementation's own claim instead.
inline constexpr double kComposeUlps = 32;

// Geodesic angle between the rotations of two poses' angles in a sequence.
double rotation_error(const Pose& a, const Pose& b, Sequence sequence = kXyz);

// |p_a - p_b| / max(scale, smallest normal).
double translation_error(const Pose& a, const Pose& b, double scale);

// |J - J_ref|_F / |J_ref|_F.
double relative_frobenius_error(const Jacobian& J, const Jacobian& J_ref);

// The Jacobian error, output block by output block (NaN if J has a NaN): the
// larger of |dJ_t|_F / max(|J_t|_F, 1 + |p|) over the translation rows
// [-R^T N] and |dJ_a|_F / |J_a|_F over the angle rows [0 Q].  Separate blocks,
// because next to lock Q grows as 1/c' and would hide errors in N; the
// translation rows against u |p|, because N's entries are sums of O(|p|)
// products whose absolute accuracy is u |p| however much they cancel.
double relative_jacobian_error(const Jacobian& J, const Jacobian& J_ref, double translation_norm);

// The condition number of J(-) with respect to relative perturbations of the
// input, to first order: (1 + |psi| + |theta| + |phi|) / c'.
double jacobian_condition(const Pose& t, double cos_pitch);

}  // namespace ominus::props
