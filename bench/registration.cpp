#include "registration.hpp"

namespace ominus::bench {

void count_poses(benchmark::State& state, std::size_t poses_per_iteration) {
  const double poses = static_cast<double>(state.iterations()) * static_cast<double>(poses_per_iteration);
  state.SetItemsProcessed(static_cast<std::int64_t>(poses));
  state.counters["poses/s"] = benchmark::Counter(poses, benchmark::Counter::kIsRate);
  // Time per 1e-9 pose is ns per pose (the console prints it with an "s").
  state.counters["ns/pose"] =
      benchmark::Counter(poses * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

bool& min_time_given() {
  static bool given = false;
  return given;
}

}  // namespace ominus::bench
