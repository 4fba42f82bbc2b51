// How far an implementation may be from the oracle, and how that is measured.
//
// Error model.  Let u = 2^-53 be the unit roundoff and c' = cos(theta') the
// output's distance to gimbal lock.
//  - Rotation: the returned angles must reproduce the oracle's rotation to a
//    few ulps: geodesic angle <= kRotationUlps * u.  The rotation of the inverse
//    is perfectly conditioned, whatever c' is.
//  - Translation: p' = -R^T p is a rotation of p: |dp'| <= kTranslationUlps * u * |p|.
//  - Jacobian: the angle block Q of J(-) has entries of size 1/c'^2 whose
//    common factor 1/(1 - a_x^2) is computed from a_x with absolute error ~u,
//    so it carries a relative error ~u / c'^2.  Hence
//    |dJ|_F / |J|_F <= kJacobianUlps * u / c'^2.
// Each constant is a small multiple of what an error analysis of the seed's
// closed form gives (a handful of roundings per entry).
#pragma once

#include "ominus/pose.hpp"

namespace ominus::props {

inline constexpr double kUnitRoundoff = 0x1p-53;
inline constexpr double kRotationUlps = 16;
inline constexpr double kTranslationUlps = 16;
inline constexpr double kJacobianUlps = 32;

// Geodesic angle between the rotations of two poses' angles.
double rotation_error(const Pose& a, const Pose& b);

// |p_a - p_b| / max(scale, smallest normal).
double translation_error(const Pose& a, const Pose& b, double scale);

// |J - J_ref|_F / |J_ref|_F.
double relative_frobenius_error(const Jacobian& J, const Jacobian& J_ref);

inline double jacobian_tolerance(double cos_pitch) { return kJacobianUlps * kUnitRoundoff / (cos_pitch * cos_pitch); }

}  // namespace ominus::props
