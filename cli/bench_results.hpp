// Google Benchmark's JSON output (--benchmark_out_format=json) read back as
// speed ratios: each benchmark's median throughput against a floor's, both
// from the same run, so that the speed of the machine cancels.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace ominus::cli {

struct BenchKey {
  std::string name;  // the run name without "/real_time" and "/threads:N"
  int threads = 1;
  auto operator<=>(const BenchKey&) const = default;
};

// Median items per second of every benchmark in the file (the "median"
// aggregate of its repetitions, or the single run when there is no aggregate).
std::map<BenchKey, double> read_median_throughput(const std::filesystem::path& json);

// Time per item relative to the floor's on the same thread count: floor
// throughput / benchmark throughput (2.0 = twice as slow as the floor).  The
// floor itself and benchmarks without a floor on their thread count are left out.
std::map<BenchKey, double> ratios_to_floor(const std::map<BenchKey, double>& throughput, const std::string& floor);

}  // namespace ominus::cli
