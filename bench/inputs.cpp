#include "inputs.hpp"

#include <algorithm>
#include <cstdio>
#include <random>

namespace ominus::bench {

std::vector<Pose> generic_poses(unsigned stream) {
  std::mt19937_64 random(42 + stream);
  std::uniform_real_distribution<double> translation(-10, 10), angle(-3.14, 3.14), pitch(-1.3, 1.3);
  std::vector<Pose> poses(kBatch);
  for (auto& t : poses)
    t << translation(random), translation(random), translation(random), angle(random), pitch(random), angle(random);
  return poses;
}

SlowDown& slow_down() {
  static SlowDown value;
  return value;
}

bool parse_slow_down(const std::string& spec) {
  const auto colon = spec.find(':');
  slow_down() = {spec.substr(0, colon), colon == std::string::npos ? 1.0 : std::stod(spec.substr(colon + 1))};
  if (slow_down().factor >= 1 && slow_down().factor <= 2) return true;
  std::fprintf(stderr, "--slow-down=NAME:FACTOR needs 1 <= FACTOR <= 2\n");
  return false;
}

std::size_t extra_poses(const Implementation* impl, std::size_t batch) {
  if (impl->name != slow_down().implementation) return 0;
  const auto extra = static_cast<std::size_t>(static_cast<double>(batch) * (slow_down().factor - 1));
  return std::min(extra, batch);
}

}  // namespace ominus::bench
