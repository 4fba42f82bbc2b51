// Names of the Euler-angle sequences (ominus/sequence.hpp, docs/design.md §12.1).
#include "ominus/sequence.hpp"

#include "ominus/sequence_reduction.hpp"

namespace ominus {
namespace {

std::optional<Axis> axis_of_letter(char letter) {
  switch (letter) {
    case 'x':
      return Axis::x;
    case 'y':
      return Axis::y;
    case 'z':
      return Axis::z;
    default:
      return std::nullopt;
  }
}

char letter_of(Axis axis) { return "xyz"[static_cast<std::size_t>(axis)]; }

constexpr char kUpperCaseOffset = 'a' - 'A';

// Three axes, all in lower case or all in upper case.
std::optional<Sequence> parse_axes(std::string_view letters) {
  if (letters.size() != 3) return std::nullopt;
  const bool upper = letters[0] >= 'A' && letters[0] <= 'Z';
  Sequence sequence{{}, upper};
  for (std::size_t i = 0; i < 3; ++i) {
    char letter = letters[i];
    if (upper) {
      if (letter < 'A' || letter > 'Z') return std::nullopt;
      letter = static_cast<char>(letter + kUpperCaseOffset);
    }
    const std::optional<Axis> axis = axis_of_letter(letter);
    if (!axis) return std::nullopt;
    sequence.axes[i] = *axis;
  }
  if (!sequence.valid()) return std::nullopt;
  return sequence;
}

}  // namespace

std::optional<Sequence> parse_sequence(std::string_view name) {
  if (name.size() == 3) return parse_axes(name);
  // transforms3d's: 's' or 'r', then the axes in lower case (its 'r' has the
  // angle order of scipy's upper case: docs/design.md §12.1).
  if (name.size() != 4 || (name[0] != 's' && name[0] != 'r')) return std::nullopt;
  std::optional<Sequence> sequence = parse_axes(name.substr(1));
  if (!sequence || sequence->intrinsic) return std::nullopt;
  sequence->intrinsic = name[0] == 'r';
  return sequence;
}

std::string name_of(Sequence sequence) {
  std::string name;
  for (const Axis axis : sequence.axes) {
    const char letter = letter_of(axis);
    name += sequence.intrinsic ? static_cast<char>(letter - kUpperCaseOffset) : letter;
  }
  return name;
}

std::string transforms3d_name_of(Sequence sequence) {
  std::string name(1, sequence.intrinsic ? 'r' : 's');
  for (const Axis axis : sequence.axes) name += letter_of(axis);
  return name;
}

// The reduction's promises (docs/design.md §12.4), checked once here for all 24.
namespace {
constexpr bool reductions_are_rotations() {
  for (const Sequence s : kAllSequences) {
    const detail::SequenceReduction r = detail::reduction_of(s);
    if (detail::determinant_of(r) != 1) return false;
    // Only a Tait-Bryan middle angle changes sign: the ranges of docs/design.md §12.3 map onto themselves.
    if (r.angle_sign[0] != 1 || r.angle_sign[2] != 1 || (s.proper() && r.angle_sign[1] != 1)) return false;
  }
  return true;
}
static_assert(reductions_are_rotations());
static_assert(detail::reduction_of(kXyz) ==
              detail::SequenceReduction{false, {0, 1, 2}, {1, 1, 1}, {0, 1, 2}, {1, 1, 1}});
}  // namespace

}  // namespace ominus
