// What the benchmarks and the instruction-count driver share, without Google
// Benchmark: the generic inputs and the --slow-down switch that the gate's
// speed tests inject (wall clock and instruction counts alike).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ominus/implementation.hpp"

namespace ominus::bench {

inline constexpr std::size_t kBatch = 4096;

// kBatch generic poses (|pitch| <= 1.3, other angles within +-3.14), the
// same every run; `stream` picks an independent sequence (a second operand).
std::vector<Pose> generic_poses(unsigned stream = 0);

// --slow-down=NAME:FACTOR: NAME's batches do FACTOR times the work for the
// same count of poses (a real slowdown, for the gate's tests).
struct SlowDown {
  std::string implementation;
  double factor = 1;
};
SlowDown& slow_down();
// Sets slow_down() from "NAME:FACTOR"; false (and a message) unless 1 <= FACTOR <= 2.
bool parse_slow_down(const std::string& spec);
// The extra inputs NAME's batch of `batch` poses processes under --slow-down, at most `batch`.
std::size_t extra_poses(const Implementation* impl, std::size_t batch = kBatch);

}  // namespace ominus::bench
