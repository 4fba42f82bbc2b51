// What the Eigen peers in other sequences share: Eigen's axis indices by our
// axis names, and the intrinsic sequence of a triple (Eigen's products of
// AngleAxis, and its EulerSystems, rotate about moving axes).
#pragma once

#include "ominus/sequence.hpp"

namespace ominus::peer {

// The index of Eigen::Vector3d::Unit and of eulerAngles' arguments and our Axis, as the adapters' macros spell them (X,
// Y, Z).
inline constexpr int kEigenX = 0;
inline constexpr int kEigenY = 1;
inline constexpr int kEigenZ = 2;
inline constexpr Axis kAxisX = Axis::x;
inline constexpr Axis kAxisY = Axis::y;
inline constexpr Axis kAxisZ = Axis::z;

// Intrinsic 'ABC': R = R_A(a1) R_B(a2) R_C(a3).
constexpr Sequence intrinsic_sequence(Axis a, Axis b, Axis c) { return Sequence{{a, b, c}, true}; }

}  // namespace ominus::peer
