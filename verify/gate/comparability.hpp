// Which of this run's measurements can be judged against the baseline.  A
// time ratio between two implementations depends on the CPU it was measured
// on (its caches, its vector units, its clock behaviour), so ratios are
// judged only on the CPU model that recorded them.  An instruction count
// depends on the code paths executed (glibc's, SLEEF's, the SIMD level the
// dispatch chose): judged on the same CPU model at the same SIMD level.
#pragma once

#include <string>

#include "gate/baseline.hpp"

namespace ominus::verify {

// Why this run's ratios, measured on `cpu`, cannot be judged against the
// baseline's; empty when they can.
std::string why_speed_not_judged(const SpeedBaseline& baseline, const std::string& cpu);

// Why `current`'s counts cannot be judged against `baseline`'s; empty when
// they can.
std::string why_instructions_not_judged(const InstructionCounts& baseline, const InstructionCounts& current);

}  // namespace ominus::verify
