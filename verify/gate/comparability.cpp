#include "gate/comparability.hpp"

#include <gnu/libc-version.h>

namespace ominus::verify {

std::string running_libm() { return std::string("glibc ") + gnu_get_libc_version(); }

std::string why_speed_not_judged(const SpeedBaseline& baseline, const std::string& cpu) {
  if (baseline.cpu == cpu) return {};
  return "ratios measured on " + (baseline.cpu.empty() ? std::string("an unrecorded CPU") : baseline.cpu) +
         " in the baseline, on " + cpu + " here: a ratio between implementations depends on the CPU";
}

std::string why_instructions_not_judged(const InstructionCounts& baseline, const InstructionCounts& current) {
  if (baseline.simd_level != current.simd_level)
    return "counted at SIMD level " + current.simd_level + ", the baseline at " + baseline.simd_level +
           ": other code paths";
  if (baseline.libm.empty()) {
    if (baseline.cpu == current.cpu) return {};
    return "the baseline records no libm and was counted on " + baseline.cpu + ", this run on " + current.cpu +
           ": record it again with --update-baseline";
  }
  if (baseline.libm != current.libm)
    return "counted with " + current.libm + ", the baseline with " + baseline.libm + ": other code paths";
  return {};
}

}  // namespace ominus::verify
