#include "bench_results.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace ominus::cli {
namespace {

// "inverse/analytic/pose+J/real_time/threads:2" -> "inverse/analytic/pose+J"
std::string family_name(std::string run_name) {
  for (const std::string suffix : {"/threads:", "/real_time"}) {
    const auto at = run_name.rfind(suffix);
    if (at != std::string::npos) run_name.erase(at, run_name.find('/', at + 1) - at);
  }
  return run_name;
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

}  // namespace ominus::cli
