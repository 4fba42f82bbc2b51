// The Euler-angle sequence of a pose's angles (docs/design.md §12): about
// which axes, in which order, and whether the axes are fixed or move.
//
//   t = [x y z a1 a2 a3], angles in the order of the name;
//   extrinsic 'ijk' (fixed axes):  R = R_k(a3) R_j(a2) R_i(a1);
//   intrinsic 'IJK' (moving axes): R = R_I(a1) R_J(a2) R_K(a3).
//
// Extrinsic 'xyz' is the convention of docs/design.md §1 (a1 = psi, a2 = theta,
// a3 = phi).  The pose's layout (Pose, PoseIndex) is the same for every sequence.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "ominus/export.hpp"

namespace ominus {

enum class Axis : std::uint8_t { x, y, z };

struct Sequence {
  std::array<Axis, 3> axes;  // in the order of the name: the axes of a1, a2, a3
  bool intrinsic;            // moving axes (scipy's upper case); else fixed axes

  // Proper Euler ('zyz': first axis again last), else Tait-Bryan ('xyz': three axes).
  constexpr bool proper() const { return axes[0] == axes[2]; }
  // Only these name a rotation: an axis twice in a row is one rotation, not two.
  constexpr bool valid() const {
    for (const Axis a : axes)
      if (a != Axis::x && a != Axis::y && a != Axis::z) return false;
    return axes[0] != axes[1] && axes[1] != axes[2];
  }
  friend constexpr bool operator==(const Sequence&, const Sequence&) = default;
};

// Extrinsic 'xyz', roll-pitch-yaw about fixed axes: the default (docs/design.md §1.1).
inline constexpr Sequence kXyz{{Axis::x, Axis::y, Axis::z}, false};
// Extrinsic 'zyz': the core every proper Euler sequence reduces to (docs/design.md §12.4).
inline constexpr Sequence kZyz{{Axis::z, Axis::y, Axis::z}, false};
// Intrinsic 'ZYX', yaw-pitch-roll about moving axes (aerospace): the rotation of kXyz, angles reversed.
inline constexpr Sequence kIntrinsicZyx{{Axis::z, Axis::y, Axis::x}, true};
// Intrinsic 'ZYZ' and 'ZXZ', the proper Euler angles of mechanics and physics.
inline constexpr Sequence kIntrinsicZyz{{Axis::z, Axis::y, Axis::z}, true};
inline constexpr Sequence kIntrinsicZxz{{Axis::z, Axis::x, Axis::z}, true};

namespace sequence_detail {
constexpr std::array<std::array<Axis, 3>, 6> kTaitBryan{{{Axis::x, Axis::y, Axis::z},
                                                         {Axis::x, Axis::z, Axis::y},
                                                         {Axis::y, Axis::x, Axis::z},
                                                         {Axis::y, Axis::z, Axis::x},
                                                         {Axis::z, Axis::x, Axis::y},
                                                         {Axis::z, Axis::y, Axis::x}}};
constexpr std::array<std::array<Axis, 3>, 6> kProper{{{Axis::x, Axis::y, Axis::x},
                                                      {Axis::x, Axis::z, Axis::x},
                                                      {Axis::y, Axis::x, Axis::y},
                                                      {Axis::y, Axis::z, Axis::y},
                                                      {Axis::z, Axis::x, Axis::z},
                                                      {Axis::z, Axis::y, Axis::z}}};
constexpr std::array<Sequence, 24> all() {
  std::array<Sequence, 24> all{};
  std::size_t n = 0;
  for (const bool intrinsic : {false, true}) {
    for (const auto& axes : kTaitBryan) all[n++] = {axes, intrinsic};
    for (const auto& axes : kProper) all[n++] = {axes, intrinsic};
  }
  return all;
}
}  // namespace sequence_detail

// The 24 sequences in a fixed order (docs/design.md §12.1): extrinsic Tait-Bryan,
// extrinsic proper, intrinsic Tait-Bryan, intrinsic proper; within each group
// xyz xzy yxz yzx zxy zyx, and xyx xzx yxy yzy zxz zyz.  kAllSequences[0] is kXyz.
inline constexpr std::array<Sequence, 24> kAllSequences = sequence_detail::all();

// A sequence from its name: scipy's ('xyz' extrinsic, 'ZYX' intrinsic) or
// transforms3d's ('sxyz' static = extrinsic, 'rzyx' rotating = intrinsic, the
// same angle order as scipy's 'ZYX').  Empty for anything else: mixed case,
// another length or letter, an axis twice in a row.
OMINUS_API std::optional<Sequence> parse_sequence(std::string_view name);
// scipy's name: 'xyz', 'ZYX'.
OMINUS_API std::string name_of(Sequence sequence);
// transforms3d's name: 'sxyz', 'rzyx'.
OMINUS_API std::string transforms3d_name_of(Sequence sequence);

}  // namespace ominus
