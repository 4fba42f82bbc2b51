// The rotation of a sequence's angles by its definition (docs/design.md §12.2):
// the product of three elementary rotations, for any scalar type.  The
// reference that the reduction (sequence_reduction.hpp) is checked against.
#pragma once

#include <cmath>

#include "ominus/euler.hpp"
#include "ominus/sequence.hpp"

namespace ominus::detail {

// R_e(angle): right-handed rotation by angle about the coordinate axis e.
template <class S>
Matrix3<S> elementary_rotation(Axis axis, const S& angle) {
  using std::cos;
  using std::sin;
  const S c = cos(angle), s = sin(angle), zero(0), one(1);
  switch (axis) {
    case Axis::x:
      return {{{one, zero, zero}, {zero, c, -s}, {zero, s, c}}};
    case Axis::y:
      return {{{c, zero, s}, {zero, one, zero}, {-s, zero, c}}};
    case Axis::z:
      break;
  }
  return {{{c, -s, zero}, {s, c, zero}, {zero, zero, one}}};
}

// Extrinsic 'ijk': R = R_k(a3) R_j(a2) R_i(a1); intrinsic 'IJK': R = R_I(a1) R_J(a2) R_K(a3).
// Multiplied left to right; for kXyz this is rotation_from_euler(a1, a2, a3)
// entry for entry (a zero may differ in sign).
template <class S>
Matrix3<S> rotation_of(Sequence sequence, const S& a1, const S& a2, const S& a3) {
  const auto& [i, j, k] = sequence.axes;
  if (sequence.intrinsic)
    return multiply(multiply(elementary_rotation(i, a1), elementary_rotation(j, a2)), elementary_rotation(k, a3));
  return multiply(multiply(elementary_rotation(k, a3), elementary_rotation(j, a2)), elementary_rotation(i, a1));
}

}  // namespace ominus::detail
