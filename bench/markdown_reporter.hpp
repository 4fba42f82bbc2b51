// A console reporter that also keeps the median of every benchmark and, at
// the end, writes a Markdown table: ns per pose on 1 and 2 threads, and the
// ratios to the transcendental floor and to the reference measured in the
// same run (ratios from one run are what survive a noisy machine).
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace ominus::bench {

class MarkdownReporter : public benchmark::ConsoleReporter {
 public:
  explicit MarkdownReporter(std::string path) : path_(std::move(path)) {}
  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

 private:
  std::string path_;
  std::string context_;
  // function name ("inverse/analytic/pose+J") -> threads -> ns per pose (median)
  std::map<std::string, std::map<std::int64_t, double>> ns_per_pose_;
};

}  // namespace ominus::bench
