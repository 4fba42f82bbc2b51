// `ominus report`: runs the property catalogue and measures accuracy, then
// writes reports/report.md and reports/errata.md.  Every number in them comes
// from the run that wrote them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

namespace ominus::cli {

struct ReportOptions {
  std::filesystem::path directory = "reports";
  std::uint64_t fixed_seed = 1;             // the reproducible run
  std::optional<std::uint64_t> fresh_seed;  // the exploratory run; drawn when absent
  std::size_t accuracy_samples = 20000;
};

// 0 when every property holds on every implementation and every listed
// mutant is rejected, 1 otherwise.
int report(const ReportOptions& options);

}  // namespace ominus::cli
