#include "registration.hpp"

#include <algorithm>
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

void count_poses(benchmark::State& state, std::size_t poses_per_iteration) {
  const double poses = static_cast<double>(state.iterations()) * static_cast<double>(poses_per_iteration);
  state.SetItemsProcessed(static_cast<std::int64_t>(poses));
  state.counters["poses/s"] = benchmark::Counter(poses, benchmark::Counter::kIsRate);
  // Time per 1e-9 pose is ns per pose (the console prints it with an "s").
  state.counters["ns/pose"] =
      benchmark::Counter(poses * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

SlowDown& slow_down() {
  static SlowDown value;
  return value;
}

std::size_t extra_poses(const Implementation* impl) {
  if (impl->name != slow_down().implementation) return 0;
  const auto extra = static_cast<std::size_t>(static_cast<double>(kBatch) * (slow_down().factor - 1));
  return std::min(extra, kBatch);
}

bool& min_time_given() {
  static bool given = false;
  return given;
}

}  // namespace ominus::bench
