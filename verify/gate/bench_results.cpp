#include "gate/bench_results.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace ominus::verify {
namespace {

// "inverse/analytic/pose+J/min_time:0.200/real_time/threads:2" -> "inverse/analytic/pose+J":
// without the settings Google Benchmark appends (key:value, real_time).
std::string family_name(const std::string& run_name) {
  std::string name;
  std::size_t start = 0;
  while (start <= run_name.size()) {
    const std::size_t end = std::min(run_name.find('/', start), run_name.size());
    const std::string part = run_name.substr(start, end - start);
    if (part.find(':') == std::string::npos && part != "real_time" && part != "process_time")
      name += (name.empty() ? "" : "/") + part;
    start = end + 1;
  }
  return name;
}

}  // namespace

std::map<BenchKey, double> read_median(const std::filesystem::path& json, const std::string& field) {
  std::ifstream in(json);
  if (!in) throw std::runtime_error("cannot read " + json.string());
  const nlohmann::json doc = nlohmann::json::parse(in);
  std::map<BenchKey, double> medians, singles;
  for (const auto& b : doc.at("benchmarks")) {
    if (!b.contains(field)) continue;
    const BenchKey key{family_name(b.at("run_name").get<std::string>()), b.value("threads", 1)};
    const double items = b.at(field).get<double>();
    if (b.value("run_type", "") == "aggregate") {
      if (b.value("aggregate_name", "") == "median") medians[key] = items;
    } else {
      singles[key] = items;  // without repetitions: the one run
    }
  }
  for (const auto& [key, items] : singles) medians.try_emplace(key, items);
  return medians;
}

double ns_per_item(const std::map<BenchKey, double>& throughput, const std::string& name, int threads) {
  const auto it = throughput.find({name, threads});
  return it == throughput.end() || it->second <= 0 ? std::numeric_limits<double>::quiet_NaN() : 1e9 / it->second;
}

}  // namespace ominus::verify
