#include "report/summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "report/report_format.hpp"

namespace ominus::verify {
namespace {

// "Usable" Jacobian: relative error below this (far below any EKF's noise).
constexpr double kUsable = 1e-8;

// What a row takes from an implementation's decades, far to near: the worst
// errors where its results are finite, its non-finite results (and of those
// the ones not flagged singular), and the first decade where a J is not
// usable.  N Jacobians: J(-), or J1(+) and J2(+).
template <std::size_t N>
struct DecadeWalk {
  double worst_rotation_ulps = 0;
  std::array<double, N> worst_jacobian{};
  int non_finite = 0, unflagged_non_finite = 0;
  int first_unusable_decade = 0;  // 0: usable in every decade sampled
};

// jacobian_errors(a): the N Jacobians' errors in one decade.
template <std::size_t N, class ByDecade, class JacobianErrors>
DecadeWalk<N> walk_decades(const ByDecade& by_decade, JacobianErrors jacobian_errors) {
  DecadeWalk<N> w;
  for (const auto& [decade, a] : by_decade) {
    const std::array<double, N> errors = jacobian_errors(a);
    w.non_finite += a.non_finite;
    w.unflagged_non_finite += a.non_finite - std::min(a.non_finite, a.singular);
    if (a.cases > a.non_finite) {
      w.worst_rotation_ulps = std::max(w.worst_rotation_ulps, a.max_rotation_ulps);
      for (std::size_t k = 0; k < N; ++k) w.worst_jacobian[k] = std::max(w.worst_jacobian[k], errors[k]);
    }
    const bool usable = a.non_finite == 0 && *std::max_element(errors.begin(), errors.end()) <= kUsable;
    if (!usable && w.first_unusable_decade == 0) w.first_unusable_decade = decade;
  }
  return w;
}

// Whether every property that `judged` selects held on `name`, at both seeds.
template <class Judged>
bool properties_hold(const ReportRun& run, const std::string& name, Judged judged) {
  bool hold = true;
  for (const PropertyRun& p : run.property_runs)
    if (p.subject == name && judged(*p.property)) hold = hold && p.fixed_seed.passed && p.fresh_seed.passed;
  return hold;
}

struct Row {
  std::string name;
  bool properties_hold = true;
  double worst_jacobian = 0, worst_rotation_ulps = 0;  // over every decade with finite results
  int non_finite = 0, unflagged_non_finite = 0;
  int first_unusable_decade = 0;  // 0: usable in every decade sampled
  double ns_per_pose_with_J = NAN, ns_per_pose_with_J_2 = NAN, latency_with_J = NAN;
};

std::vector<Row> rows(const ReportRun& run, const std::map<BenchKey, double>& throughput) {
  std::vector<Row> out;
  for (const auto& [name, by_decade] : run.accuracy_by_decade) {
    const auto w = walk_decades<1>(by_decade, [](const Accuracy& a) { return std::array{a.max_jacobian_block}; });
    Row row{name,
            properties_hold(run, name, [](const props::Property&) { return true; }),
            w.worst_jacobian[0],
            w.worst_rotation_ulps,
            w.non_finite,
            w.unflagged_non_finite,
            w.first_unusable_decade};
    row.ns_per_pose_with_J = ns_per_item(throughput, "inverse/" + name + "/pose+J", 1);
    row.ns_per_pose_with_J_2 = ns_per_item(throughput, "inverse/" + name + "/pose+J", 2);
    row.latency_with_J = ns_per_item(throughput, "latency/" + name + "/pose+J", 1);
    out.push_back(row);
  }
  return out;
}

// Where J stops being usable, from the first decade (far to near) where it is not.
std::string usable_text(int first_unusable_decade) {
  if (first_unusable_decade == 0) return "everywhere sampled";
  if (first_unusable_decade == -1) return "not even far from lock";
  return "down to 1 - \\|a_x\\| ~ 1e" + std::to_string(first_unusable_decade + 1);
}

// The decade nearest to lock that the sample reaches short of exact lock.
int nearest_decade(const ReportRun& run) {
  int nearest = 0;
  for (const auto& [name, by_decade] : run.accuracy_by_decade)
    for (const auto& [decade, a] : by_decade)
      if (decade > -400) nearest = std::min(nearest, decade);
  return nearest;
}

}  // namespace

// The one to use: every property holds and J is usable at every distance to
// lock sampled; of those the fastest by `time` (NaN: not measured, then the
// most accurate).
const Row* best_by(const std::vector<Row>& all, double Row::*time) {
  const Row* best = nullptr;
  for (const Row& r : all) {
    if (!r.properties_hold || r.first_unusable_decade != 0) continue;
    const auto key = [&](const Row& x) { return std::isnan(x.*time) ? x.worst_jacobian : x.*time; };
    if (best == nullptr || key(r) < key(*best)) best = &r;
  }
  return best;
}

std::string summary_markdown(const ReportRun& run, const std::map<BenchKey, double>& throughput) {
  const std::vector<Row> all = rows(run, throughput);
  const Row* batch = best_by(all, &Row::ns_per_pose_with_J);
  const Row* single = best_by(all, &Row::latency_with_J);

  std::ostringstream md;
  md << "## Which implementation to use\n\n";
  if (batch == nullptr) {
    md << "**None**: no implementation passes every property with a usable Jacobian (relative error <= "
       << sci(kUsable, 0) << ") at every distance to lock sampled.\n\n";
  } else {
    auto accuracy = [&](const Row& r) {
      return "its Jacobian stays within " + sci(r.worst_jacobian) + " of the oracle (by output block) and its pose within " +
             fixed(r.worst_rotation_ulps, 1) + " u in rotation at every distance to gimbal lock sampled, down to 1 - |a_x| ~ 1e" +
             std::to_string(nearest_decade(run));
    };
    md << "- **Batches: `" << batch->name << "`**. Every property holds on it, and " << accuracy(*batch) << ".";
    if (!std::isnan(batch->ns_per_pose_with_J))
      md << " " << fixed(batch->ns_per_pose_with_J, 0) << " ns per pose with J on 1 thread.";
    md << "\n";
    if (single != nullptr && single != batch && !std::isnan(single->latency_with_J))
      md << "- **One pose at a time: `" << single->name << "`**, " << fixed(single->latency_with_J, 0)
         << " ns per call with J (latency; `" << batch->name << "`: " << fixed(batch->latency_with_J, 0)
         << " ns). Every property holds on it, and " << accuracy(*single) << ".\n";
    md << "\n";
  }
  md << "| implementation | properties | worst J error | worst rotation [u] | J usable (error <= " << sci(kUsable, 0)
     << ") | non-finite results (not flagged) | ns/pose with J, 1 thread | 2 threads | latency with J |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  auto ns = [](double v) { return std::isnan(v) ? std::string("-") : fixed(v, 0); };
  for (const Row& r : all)
    md << "| " << r.name << " | " << (r.properties_hold ? "all hold" : "**FAIL**") << " | " << sci(r.worst_jacobian)
       << " | " << fixed(r.worst_rotation_ulps, 1) << " | " << usable_text(r.first_unusable_decade) << " | " << r.non_finite << " ("
       << r.unflagged_non_finite << ") | " << ns(r.ns_per_pose_with_J) << " | " << ns(r.ns_per_pose_with_J_2) << " | "
       << ns(r.latency_with_J) << " |\n";
  md << "\nErrors against the oracle on " << run.mixed.poses.size()
     << " poses of the mixed generator (seed " << run.fixed_seed
     << "), worst over every decade of distance to lock; J by output block (translation rows and angle rows each "
        "against their own norm); u = 2^-53. Speed: median of the benchmark run of the same job (bench.md).\n\n";
  return md.str();
}

std::string compose_summary_markdown(const ReportRun& run, const std::map<BenchKey, double>& throughput) {
  if (run.compose_by_decade.empty()) return {};
  std::ostringstream md;
  md << "### (+) and its Jacobians\n\n"
     << "| implementation | (+) properties | worst rotation [u] | worst J1 error | worst J2 error | J usable (error <= "
     << sci(kUsable, 0) << ") | non-finite (not flagged) | ns/pose with J1, J2, 1 thread | latency with J1, J2 |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  auto ns = [](double v) { return std::isnan(v) ? std::string("-") : fixed(v, 0); };
  for (const auto& [name, by_decade] : run.compose_by_decade) {
    const bool hold = properties_hold(run, name, [](const props::Property& p) { return props::judges_compose(p); });
    const auto w = walk_decades<2>(
        by_decade, [](const ComposeAccuracy& a) { return std::array{a.max_J1_block, a.max_J2_block}; });
    md << "| " << name << " | " << (hold ? "all hold" : "**FAIL**") << " | " << ulps_text(w.worst_rotation_ulps)
       << " | " << sci(w.worst_jacobian[0]) << " | " << sci(w.worst_jacobian[1]) << " | "
       << usable_text(w.first_unusable_decade) << " | " << w.non_finite << " (" << w.unflagged_non_finite << ") | "
       << ns(ns_per_item(throughput, "compose/" + name + "/pose+J", 1)) << " | "
       << ns(ns_per_item(throughput, "compose_latency/" + name + "/pose+J", 1)) << " |\n";
  }
  md << "\nThe same for each implementation's own (+), on " << run.compose_pairs.pairs.size()
     << " pairs of the pair generator (seed " << run.fixed_seed
     << "), worst over every decade of the distance of t1 (+) t2 to its lock ([accuracy.md](accuracy.md)).\n\n";
  return md.str();
}

}  // namespace ominus::verify
