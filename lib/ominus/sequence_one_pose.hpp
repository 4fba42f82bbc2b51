// The one-pose (-) and (+) of every Euler-angle sequence at the SIMD levels
// above scalar: the core inlined into each sequence's own function, D's
// moves and signs on the way in and out, J's entries stored straight into
// the sequence's slots (docs/design.md §12.5).  Indexed as kAllSequences;
// callable only where vector_math::available() (recommended.cpp keeps the
// plain path for the scalar level).
#pragma once

#include <array>

#include "ominus/implementation.hpp"
#include "ominus/sequence.hpp"

namespace ominus::detail {

extern const std::array<InverseFunction, kAllSequences.size()> kInverseInFourLanes;
extern const std::array<ComposeFunction, kAllSequences.size()> kComposeInFourLanes;

}  // namespace ominus::detail
