// The opening of reports/report.md, for a reader who wants the answer first:
// which implementation to use, and one row per implementation with how
// accurate it is next to gimbal lock and how fast it is, all from this run.
#pragma once

#include <map>
#include <string>

#include "gate/bench_results.hpp"
#include "report/report.hpp"

namespace ominus::verify {

// `throughput` is the benchmark run's median items/s (empty: no speed columns).
std::string summary_markdown(const ReportRun& run, const std::map<BenchKey, double>& throughput);
// The same for (+), over the implementations that provide their own.
std::string compose_summary_markdown(const ReportRun& run, const std::map<BenchKey, double>& throughput);

}  // namespace ominus::verify
