#include "gate/comparability.hpp"

namespace ominus::verify {

std::string why_speed_not_judged(const SpeedBaseline& baseline, const std::string& cpu) {
  if (baseline.cpu == cpu) return {};
  return "ratios measured on " + (baseline.cpu.empty() ? std::string("an unrecorded CPU") : baseline.cpu) +
         " in the baseline, on " + cpu + " here: a ratio between implementations depends on the CPU";
}

std::string why_instructions_not_judged(const InstructionCounts& baseline, const InstructionCounts& current) {
  if (baseline.simd_level != current.simd_level)
    return "counted at SIMD level " + current.simd_level + ", the baseline at " + baseline.simd_level +
           ": other code paths";
  if (baseline.cpu != current.cpu)
    return "counted on " + current.cpu + ", the baseline on " + baseline.cpu + ": other code paths";
  return {};
}

}  // namespace ominus::verify
