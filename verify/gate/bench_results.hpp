// Google Benchmark's JSON output (--benchmark_out_format=json) read back:
// median throughputs for the report, and the paired benchmarks' time ratios
// (bench/inverse_bench.cpp, paired/*) for the regression gate.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace ominus::verify {

struct BenchKey {
  std::string name;  // the run name without "/real_time" and "/threads:N"
  int threads = 1;
  auto operator<=>(const BenchKey&) const = default;
};

// The median of a field ("items_per_second", or a counter such as
// "time_ratio") of every benchmark that has it: the "median" aggregate of its
// repetitions, or the single run when there is no aggregate.
std::map<BenchKey, double> read_median(const std::filesystem::path& json, const std::string& field);

inline std::map<BenchKey, double> read_median_throughput(const std::filesystem::path& json) {
  return read_median(json, "items_per_second");
}

// 1e9 / throughput of that benchmark on that many threads; NaN when it did not run.
double ns_per_item(const std::map<BenchKey, double>& throughput, const std::string& name, int threads);

}  // namespace ominus::verify
