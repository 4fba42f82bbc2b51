#include "markdown_reporter.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "ominus/implementation.hpp"

namespace ominus::bench {
namespace {
std::string number(double v, int digits = 1) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}
}  // namespace

bool MarkdownReporter::ReportContext(const Context& context) {
  std::ostringstream s;
  s << context.cpu_info.num_cpus << " CPUs at " << context.cpu_info.cycles_per_second / 1e6 << " MHz";
  context_ = s.str();
  return ConsoleReporter::ReportContext(context);
}

void MarkdownReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& run : runs) {
    const bool is_median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
    const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
    if (run.error_occurred || !(is_median || single)) continue;
    const auto items = run.counters.find("items_per_second");
    if (items == run.counters.end() || items->second.value <= 0) continue;
    ns_per_pose_[run.run_name.function_name][run.threads] = 1e9 / items->second.value;
  }
}

void MarkdownReporter::Finalize() {
  ConsoleReporter::Finalize();
  auto get = [&](const std::string& name, std::int64_t threads) {
    const auto it = ns_per_pose_.find(name);
    if (it == ns_per_pose_.end()) return 0.0;
    const auto t = it->second.find(threads);
    return t == it->second.end() ? 0.0 : t->second;
  };
  const double floor1 = get("floor/3_sincos_3_atan2", 1);
  const double reference1 = get("inverse/reference/pose+J", 1);
  std::ostringstream md;
  md << "# Speed\n\n"
     << "Google Benchmark, median of the repetitions, on " << context_
     << "; a batch of 4096 generic poses per iteration; ns per pose = 1 / throughput (on 2 threads, both threads' "
        "poses over the wall time). Floor: 3 sincos + 3 atan2 per pose (glibc, scalar) in the same run: "
     << number(floor1) << " ns per pose on 1 thread.\n\n"
     << "| implementation | pose, 1 thread | pose, 2 threads | pose + J, 1 thread | pose + J, 2 threads | "
        "pose + J / floor | pose + J / reference | 2 threads / 1 thread |\n|---|---|---|---|---|---|---|---|\n";
  for (const Implementation* impl : registry()) {
    const std::string base = "inverse/" + std::string(impl->name);
    const double p1 = get(base + "/pose", 1), p2 = get(base + "/pose", 2);
    const double j1 = get(base + "/pose+J", 1), j2 = get(base + "/pose+J", 2);
    md << "| " << impl->name << " | " << number(p1) << " | " << number(p2) << " | " << number(j1) << " | " << number(j2)
       << " | " << (floor1 > 0 ? number(j1 / floor1, 2) : "-") << " | "
       << (reference1 > 0 ? number(j1 / reference1, 2) : "-") << " | " << (j2 > 0 ? number(j1 / j2, 2) : "-") << " |\n";
  }
  md << "\nAll times in ns per pose. The last column is the throughput gained by a second thread (2.0 = perfect "
        "scaling).\n";
  std::ofstream(path_) << md.str();
}

}  // namespace ominus::bench
