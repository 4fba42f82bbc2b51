#include "report/report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "error_model.hpp"
#include "generators.hpp"
#include "io/output_file.hpp"
#include "mutation.hpp"
#include "report/accuracy.hpp"
#include "report/errata.hpp"
#include "report/report_format.hpp"
#include "report/speed_plot.hpp"
#include "report/summary.hpp"

namespace ominus::verify {
namespace {

using props::CheckOutcome;
using props::Property;
using props::Subject;

// The first line of a text, as Markdown code.
std::string first_line_code(const std::string& text) {
  std::ostringstream s;
  s << '`' << text.substr(0, text.find('\n')) << '`';
  return s.str();
}

std::string claim_text(const AccuracyClaim& c) {
  auto growth = [](int power) {
    return power == 0 ? std::string() : power == 1 ? std::string(" / c'") : " / c'^" + std::to_string(power);
  };
  std::ostringstream s;
  s << std::setprecision(3) << "rotation " << c.rotation_ulps << " u" << growth(c.rotation_lock_power) << "; J "
    << c.jacobian_ulps << " u" << growth(c.jacobian_lock_power);
  if (c.min_cos_pitch > 0)
    s << "; for c' >= " << c.min_cos_pitch;
  else
    s << "; everywhere";
  return s.str();
}

std::string score_text(const props::MutationScore& s) {
  const int scored = s.killed + s.survived;
  return std::to_string(s.killed) + " of " + std::to_string(scored) + " non-equivalent mutants killed (" +
         std::to_string(scored > 0 ? 100 * s.killed / scored : 100) + " %)";
}

std::string mutation_markdown(const std::vector<MutationSetRun>& sets, std::uint64_t seed) {
  std::ostringstream md;
  md << "# Mutation scores of the analytic implementation\n\n"
     << "Generated " << now_utc() << " by `ominus report`. Each mutant is `analytic` with one defect in its (-) or "
     << "its (+) (props/mutants.cpp); the properties run against it with seed " << seed
     << ". A survivor is equivalent when it returns bit-identical results to `analytic` on 2000 sampled poses (and "
        "2000 sampled pairs for (+)).\n\n";
  for (const MutationSetRun& set : sets) {
    const props::MutationScore s = props::score(set.verdicts);
    md << "## " << set.operation << "\n\n"
       << set.method << "\n\n**Score: " << score_text(s) << "**; " << s.equivalent << " equivalent (" << set.equivalents
       << ").\n\n"
       << "| mutant | verdict | killed by | shrunk counterexample (first killing property) |\n|---|---|---|---|\n";
    for (const auto& v : set.verdicts) {
      md << "| `" << v.mutant->name << "` | "
         << (v.killed       ? "killed"
             : v.equivalent ? "equivalent"
                            : "**SURVIVED**")
         << " | ";
      for (std::size_t i = 0; i < v.killed_by.size(); ++i) md << (i ? ", " : "") << v.killed_by[i];
      md << " | " << (v.killed ? first_line_code(v.outcome.counterexample) : "") << " |\n";
    }
    md << "\n";
  }
  return md.str();
}

// "(-) and (+)": the operations of those sets.
std::string operations_of(const std::vector<const MutationSetRun*>& sets) {
  std::string text;
  for (std::size_t i = 0; i < sets.size(); ++i)
    text += (i == 0 ? "" : i + 1 == sets.size() ? " and " : ", ") + sets[i]->operation;
  return text;
}

// The report's verdict on the mutation sets, for its first line.
std::string mutation_verdict(const std::vector<MutationSetRun>& sets) {
  if (sets.empty()) return "the analytic mutation analysis was skipped";
  std::vector<const MutationSetRun*> all, survived;
  for (const MutationSetRun& set : sets) {
    all.push_back(&set);
    if (props::score(set.verdicts).survived > 0) survived.push_back(&set);
  }
  return survived.empty() ? "the analytic mutation sets of " + operations_of(all) + " are fully killed"
                          : "an analytic mutant of " + operations_of(survived) + " SURVIVED";
}

// The sweep's plots (ominus sweep --out DIR/sweep), when the job ran it.
std::string near_lock_markdown(const ReportRun& run, const std::filesystem::path& directory) {
  std::ostringstream md;
  md << "## Accuracy next to gimbal lock\n\n"
     << "By decade of the distance to lock 1 - |a_x|, every implementation: [accuracy.md](accuracy.md) (the mixed "
        "sample above). Its coverage, poses per decade:";
  if (!run.accuracy_by_decade.empty())
    for (const auto& [decade, a] : run.accuracy_by_decade.front().second)
      md << " " << decade_label(decade) << ": " << a.cases << ";";
  md << " The same for (+), by decade of t1 (+) t2's distance to its lock, below it.\n\n";
  if (std::filesystem::exists(directory / "sweep" / "sweep-jacobian.png"))
    md << "Walked toward the lock along four families of approach for (-)t and two for (+), both poles, several "
          "directions "
          "(`ominus sweep`; numbers in [sweep/sweep.md](sweep/sweep.md), every point in [sweep/sweep.csv]"
          "(sweep/sweep.csv)):\n\n"
       << "![Jacobian error vs distance to lock](sweep/sweep-jacobian.png)\n\n"
       << "![Rotation error of the returned pose vs distance to lock](sweep/sweep-rotation.png)\n\n"
       << "![Norm of J vs distance to lock](sweep/sweep-norm.png)\n";
  return md.str() + "\n";
}

std::string ns(const std::map<BenchKey, double>& throughput, const std::string& name, int threads) {
  const double v = ns_per_item(throughput, name, threads);
  return std::isnan(v) ? "-" : fixed(v, 1);
}

std::string speed_markdown(const ReportRun& run, const std::filesystem::path& directory,
                           const std::map<BenchKey, double>& throughput) {
  std::ostringstream md;
  md << "## Speed\n\n";
  if (throughput.empty()) {
    md << "Not measured in this run (the main job's benchmarks write [bench.md](bench.md)).\n\n";
    return md.str();
  }
  md << "ns per pose, median of the repetitions of this job's benchmark run; batches of 4096 generic poses; on 2 "
        "threads, wall time per pose with both threads working. Latency: one pose at a time, each call waiting for "
        "the one before. All ratios and the machine: [bench.md](bench.md).\n\n"
     << "| implementation | pose | pose + J | pose + J, 2 threads | latency, pose + J |\n|---|---|---|---|---|\n"
     << "| *floor: 3 sincos + 3 atan2 (scalar)* | " << ns(throughput, "floor/3_sincos_3_atan2", 1) << " | | "
     << ns(throughput, "floor/3_sincos_3_atan2", 2) << " | |\n"
     << "| *floor (vector)* | " << ns(throughput, "floor/3_sincos_3_atan2_vector", 1) << " | | "
     << ns(throughput, "floor/3_sincos_3_atan2_vector", 2) << " | |\n";
  for (const props::Subject& s : run.subjects) {
    const std::string batch = "inverse/" + s.name;
    md << "| " << s.name << " | " << ns(throughput, batch + "/pose", 1) << " | " << ns(throughput, batch + "/pose+J", 1)
       << " | " << ns(throughput, batch + "/pose+J", 2) << " | " << ns(throughput, "latency/" + s.name + "/pose+J", 1)
       << " |\n";
  }
  // Benchmarked but not checked here: the peers (peers/), judged in peers.md.
  std::set<std::string> peers;
  for (const auto& [key, items] : throughput)
    if (key.name.starts_with("inverse/") && key.name.ends_with("/pose"))
      peers.insert(key.name.substr(8, key.name.size() - 13));
  for (const props::Subject& s : run.subjects) peers.erase(s.name);
  for (const std::string& peer : peers) {
    const std::string batch = "inverse/" + peer;
    md << "| " << peer << " (peer) | " << ns(throughput, batch + "/pose", 1) << " | "
       << ns(throughput, batch + "/pose+J", 1) << " | " << ns(throughput, batch + "/pose+J", 2) << " | |\n";
  }
  if (throughput.count({"inverse_soa/simd/pose+J", 1}))
    md << "| simd, on its own SoA rows | " << ns(throughput, "inverse_soa/simd/pose", 1) << " | "
       << ns(throughput, "inverse_soa/simd/pose+J", 1) << " | " << ns(throughput, "inverse_soa/simd/pose+J", 2)
       << " | |\n";
  md << "\n(+), ns per composed pose (pairs of generic poses; + J: J1 and J2):\n\n"
     << "| implementation | pose | pose + J | pose + J, 2 threads | latency, pose + J |\n|---|---|---|---|---|\n"
     << "| *floor: 6 sincos + 3 atan2 (scalar)* | " << ns(throughput, "floor/6_sincos_3_atan2", 1) << " | | "
     << ns(throughput, "floor/6_sincos_3_atan2", 2) << " | |\n";
  for (const props::Subject& s : run.subjects) {
    if (!s.provides_compose) continue;
    const std::string batch = "compose/" + s.name;
    md << "| " << s.name << " | " << ns(throughput, batch + "/pose", 1) << " | " << ns(throughput, batch + "/pose+J", 1)
       << " | " << ns(throughput, batch + "/pose+J", 2) << " | "
       << ns(throughput, "compose_latency/" + s.name + "/pose+J", 1) << " |\n";
  }
  const PlotOutcome plot = draw_speed_plot(throughput, directory / "speed.png");
  if (!plot.warnings.empty()) std::cerr << "ominus: gnuplot on speed.png:\n" << plot.warnings;
  if (plot.drawn)
    md << "\n![ns per pose with J, 1 and 2 threads](speed.png)\n";
  else
    md << "\n(No plot: " << plot.message << ".)\n";
  return md.str() + "\n";
}

// Links the peers' verdicts when `ominus peers` wrote them into the same directory.
std::string peers_markdown(const std::filesystem::path& directory) {
  if (!std::filesystem::exists(directory / "peers.md")) return {};
  std::string md =
      "\n## Peers from other libraries\n\nMRPT, Ceres, Orocos KDL, tf2, Bullet, urdfdom_headers and Eigen "
      "behind the same interface, judged by the same properties: [peers.md](peers.md) (verdicts, safe "
      "distances to lock, findings, and what changed since the baseline).\n";
  if (std::filesystem::exists(directory / "sweep-peers" / "sweep-rotation.png"))
    md +=
        "\nTheir rotation error walked toward the lock beside ours (`ominus sweep --impl analytic,peers`; numbers "
        "in [sweep-peers/sweep.md](sweep-peers/sweep.md)):\n\n"
        "![Rotation error of the peers vs distance to lock](sweep-peers/sweep-rotation.png)\n";
  return md;
}

}  // namespace

std::string score_line(const MutationSetRun& set) {
  const props::MutationScore s = props::score(set.verdicts);
  return set.operation + ": " + std::to_string(s.killed) + " of " + std::to_string(s.killed + s.survived) +
         " non-equivalent mutants of `analytic` killed, " + std::to_string(s.equivalent) + " equivalent";
}

bool ReportRun::all_properties_hold() const {
  return std::all_of(property_runs.begin(), property_runs.end(),
                     [](const PropertyRun& r) { return r.fixed_seed.passed && r.fresh_seed.passed; });
}

int ReportRun::mutants_rejected() const {
  return static_cast<int>(
      std::count_if(mutant_runs.begin(), mutant_runs.end(), [](const MutantRun& r) { return !r.outcome.passed; }));
}

bool ReportRun::mutation_complete() const {
  return std::all_of(mutation_sets.begin(), mutation_sets.end(),
                     [](const MutationSetRun& set) { return props::score(set.verdicts).survived == 0; });
}

ReportRun run_checks(const ReportOptions& options) {
  ReportRun run;
  run.fixed_seed = options.fixed_seed;
  run.fresh_seed = options.fresh_seed.value_or(std::random_device{}() * 0x9E3779B97F4A7C15ull);
  const auto wanted = [&options](const Subject& s) {
    return options.sequences.empty() ||
           std::find(options.sequences.begin(), options.sequences.end(), s.sequence) != options.sequences.end();
  };
  for (const Subject& s : options.subjects.empty() ? props::registered_subjects() : options.subjects)
    if (wanted(s)) run.subjects.push_back(s);
  for (const Subject& s : options.subjects.empty() ? props::sequence_subjects() : options.sequence_subjects)
    if (wanted(s)) run.sequence_subjects.push_back(s);
  std::cerr << "ominus: properties with seeds " << run.fixed_seed << " (fixed) and " << run.fresh_seed << " (fresh)\n";

  // 1. Every property on every implementation, two seeds.
  for (const Property& p : props::properties())
    for (const Subject& s : run.subjects) {
      if (!props::applies(p, s)) continue;
      run.property_runs.push_back({&p, s.name, props::run_property(p, s, {.seed = run.fixed_seed}),
                                   props::run_property(p, s, {.seed = run.fresh_seed})});
    }

  // ... and in the other sequences of those that declare them.
  if (!run.sequence_subjects.empty())
    std::cerr << "ominus: properties in " << run.sequence_subjects.size() << " (implementation, other sequence)\n";
  for (const Property& p : props::properties())
    for (const Subject& s : run.sequence_subjects) {
      if (!props::applies(p, s)) continue;
      const std::string suffix = "_in_" + name_of(s.sequence);
      run.property_runs.push_back({&p, s.name, props::run_property(p, s, {.seed = run.fixed_seed}),
                                   props::run_property(p, s, {.seed = run.fresh_seed}), s.sequence,
                                   s.name.substr(0, s.name.size() - suffix.size())});
    }

  // 2. Every property on each reference mutant it must reject.
  for (const Property& p : props::properties())
    for (std::string_view name : p.must_reject) {
      const Subject* m = props::find_mutant(name);
      run.mutant_runs.push_back(
          {&p, m, props::run_property(p, *m, {.seed = run.fixed_seed, .failure_is_expected = true})});
    }

  // 3. The mutation sets of analytic: (-)'s against the whole catalogue,
  // (+)'s against the properties of (+) (a few seconds: props/mutation.hpp).
  if (options.mutation_analysis) {
    std::cerr << "ominus: mutation analysis of analytic, (-) and (+)\n";
    const Subject* analytic = nullptr;
    for (const Subject& s : props::registered_subjects())
      if (s.name == "analytic") analytic = &s;
    run.mutation_sets.push_back(
        {"analytic mutation set", "(-)",
         "The whole property catalogue runs against each mutant; each is listed with every property that kills it.",
         "sign flips of entries that are identically zero: the lower-left block of J(-) and N(1,1) = d x' / d psi",
         props::mutation_analysis(props::analytic_mutants(), *analytic, run.fixed_seed)});
    run.mutation_sets.push_back(
        {"analytic (+) mutation set", "(+)",
         "The properties of (+) run against each mutant, 25 cases each, up to the first that kills it.",
         "sign flips of the entries of J1(+) and J2(+) that are identically zero, as compose_form.hpp writes them",
         props::mutation_analysis(props::analytic_compose_mutants(), *analytic,
                                  props::compose_mutation_options(run.fixed_seed))});
  }

  // 4. Accuracy against the oracle: generic poses, and the mix that concentrates on lock.
  std::cerr << "ominus: oracle on " << options.accuracy_samples << " generic and " << options.accuracy_samples
            << " mixed poses\n";
  run.generic = oracle_sample("generic", options.accuracy_samples, run.fixed_seed);
  run.mixed = oracle_sample("any", options.accuracy_samples, run.fixed_seed);
  run.sequence_samples = std::max<std::size_t>(1, options.accuracy_samples / 10);
  // The 'xyz' tables judge the subjects in 'xyz'; the others, in their own sequences, follow.
  std::vector<Subject> in_xyz, elsewhere;
  for (const Subject& s : run.subjects) (s.sequence == kXyz ? in_xyz : elsewhere).push_back(s);
  run.accuracy_by_decade = measure_by_decade(in_xyz, run.mixed);
  std::cerr << "ominus: oracle on " << options.accuracy_samples << " pairs for (+)\n";
  run.compose_pairs = compose_oracle_sample(options.accuracy_samples, run.fixed_seed);
  run.compose_by_decade = measure_compose_by_decade(in_xyz, run.compose_pairs);
  // ... with the 'xyz' subject of each implementation judged in other sequences too, for its column.
  for (const Subject& s : in_xyz)
    if (std::any_of(run.sequence_subjects.begin(), run.sequence_subjects.end(),
                    [&s](const Subject& o) { return o.name == props::name_in_sequence(s.name, o.sequence); }))
      elsewhere.push_back(s);
  elsewhere.insert(elsewhere.end(), run.sequence_subjects.begin(), run.sequence_subjects.end());
  if (!elsewhere.empty()) {
    std::cerr << "ominus: oracle on " << run.sequence_samples << " poses and pairs in each of " << elsewhere.size()
              << " (implementation, sequence)\n";
    run.sequence_accuracy = measure_sequences(elsewhere, run.sequence_samples, run.fixed_seed);
  }
  return run;
}

void write_reports(const ReportRun& run, const ReportOptions& options, const ReportExtras& extras) {
  const bool all_hold = run.all_properties_hold(), all_rejected = run.all_mutants_rejected();
  const bool pass = run.pass();
  const std::uint64_t fresh_seed = run.fresh_seed;
  const auto& property_runs = run.property_runs;
  const auto& mutant_runs = run.mutant_runs;
  const auto& generic = run.generic;
  std::ostringstream md;
  md << "# ominus report\n\n"
     << "Generated " << now_utc() << " by `ominus report` on " << machine_description() << ".\n\n"
     << "**Verdict: " << (pass ? "PASS" : "FAIL") << "** - "
     << (all_hold ? "every property holds on every implementation" : "a property FAILS on an implementation") << "; "
     << (all_rejected ? "every property rejects the mutants it lists" : "a listed mutant SURVIVED") << "; "
     << mutation_verdict(run.mutation_sets) << ".\n\n"
     << extras.verdict_section << summary_markdown(run, extras.throughput)
     << compose_summary_markdown(run, extras.throughput) << near_lock_markdown(run, options.directory)
     << speed_markdown(run, options.directory, extras.throughput) << "## Errata in the seed\n\n"
     << errata_summary() << peers_markdown(options.directory) << "\n# What was checked\n\n";
  md << "## Implementations and their claims\n\n"
     << "Each implementation declares the accuracy it claims (include/ominus/implementation.hpp); the properties hold "
        "it "
        "to that claim inside its domain and check the singularity contract everywhere.\n\n"
     << "| implementation | what | claim for (-)t | claim for (+) |\n|---|---|---|---|\n";
  for (const Implementation* impl : registry())
    md << "| " << impl->name << " | " << impl->summary << " | " << claim_text(impl->accuracy) << " | "
       << (impl->compose != nullptr ? claim_text(impl->compose_accuracy) : "no (+)") << " |\n";

  md << "\n## Sequences judged\n\n"
     << "Each implementation is judged in the Euler-angle sequences it declares (docs/design.md §12.9): in its own "
        "and in each other one, as `<name>_in_<sequence>` (the test suite runs the others with a quarter of the "
        "cases).\n\n"
     << "| implementation | sequences |\n|---|---|\n";
  for (const Implementation* impl : registry()) {
    const std::vector<Sequence> sequences = sequences_of(*impl);
    md << "| " << impl->name << " | "
       << (sequences.size() == kAllSequences.size() ? "all 24, its own `" + name_of(impl->sequence) + "` first"
                                                    : "`" + name_of(impl->sequence) + "`")
       << " |\n";
  }

  md << "\n## Properties\n\n"
     << "Each property on each registered implementation, with the fixed seed " << options.fixed_seed
     << " and the fresh seed " << fresh_seed << " (cases that passed; RC_PARAMS sets the count). "
     << "Replay either with `ominus report --seed N`, or run the test suite with `RC_PARAMS=\"seed=N\"`.\n\n"
     << "| property | claim | implementation | seed " << options.fixed_seed << " | seed " << fresh_seed << " |\n"
     << "|---|---|---|---|---|\n";
  for (const PropertyRun& r : property_runs) {
    auto cell = [](const CheckOutcome& o) {
      return (o.passed ? "pass, " : "**FAIL** after ") + std::to_string(o.successes);
    };
    md << "| `" << r.property->name << "` | " << r.property->claim << " | " << r.subject << " | " << cell(r.fixed_seed)
       << " | " << cell(r.fresh_seed) << " |\n";
  }
  for (const PropertyRun& r : property_runs)
    for (const CheckOutcome* o : {&r.fixed_seed, &r.fresh_seed})
      if (!o->passed) md << "\n`" << o->id << "` failed:\n\n" << code_block(o->message);

  const int rejected = run.mutants_rejected();
  md << "\n## Each property fails on a wrong implementation\n\n"
     << "Mutants of the reference (props/mutants.cpp); each property must reject the ones it lists. "
     << "Rejected: " << rejected << " of " << mutant_runs.size() << " (seed " << options.fixed_seed << ").\n\n"
     << "| property | mutant | result | shrunk counterexample |\n|---|---|---|---|\n";
  for (const MutantRun& r : mutant_runs)
    md << "| `" << r.property->name << "` | `" << r.mutant->name << "` | "
       << (r.outcome.passed ? "**survived**" : "rejected after " + std::to_string(r.outcome.successes)) << " | "
       << (r.outcome.passed ? "" : first_line_code(r.outcome.counterexample)) << " |\n";

  md << "\n## Mutation score\n\n";
  if (run.mutation_sets.empty()) md << "Not measured in this run (the mutation analysis was skipped).\n";
  for (const MutationSetRun& set : run.mutation_sets) md << "- " << score_line(set) << ".\n";
  if (!run.mutation_sets.empty()) md << "\nEach with its counterexample in [mutation.md](mutation.md).\n";

  md << "\n## Accuracy on generic poses\n\n"
     << generic.poses.size() << " poses from the properties' generic generator (|pitch| <= " << props::kGenericMaxPitch
     << " rad at input and output; seed " << options.fixed_seed << "), against the oracle. Next to gimbal lock: "
     << "[accuracy.md](accuracy.md).\n\n"
     << "| implementation | rotation, max [u] | translation, max [u] | J Frobenius-relative, median | max | J by "
        "output block, max | non-finite |\n|---|---|---|---|---|---|---|\n";
  auto accuracy_row = [&](const std::string& name, const Subject& subject) {
    const Accuracy a = measure(subject, generic);
    md << "| " << name << " | " << fixed(a.max_rotation_ulps) << " | " << fixed(a.max_translation_ulps) << " | "
       << sci(median(a.jacobian_frobenius)) << " | " << sci(a.max_jacobian_frobenius) << " | "
       << sci(a.max_jacobian_block) << " | " << a.non_finite << " |\n";
  };
  for (const Subject& s : run.subjects) accuracy_row(s.name, s);
  accuracy_row("*paper as printed*", *props::find_mutant("paper_as_printed"));

  md << "\n## Reproducing\n\n"
     << "Every number above comes from this run. `ominus report --seed " << run.fixed_seed << " --fresh-seed "
     << run.fresh_seed
     << "` repeats its checks; a failing property replays with the `RC_PARAMS` line it prints "
        "(README, \"Reproducing a failure\").\n";

  write_output_file(options.directory / "report.md", md.str());
  write_output_file(options.directory / "errata.md", errata_markdown(generic, options.fixed_seed, mutant_runs));
  if (!run.mutation_sets.empty())
    write_output_file(options.directory / "mutation.md", mutation_markdown(run.mutation_sets, options.fixed_seed));
  write_output_file(
      options.directory / "accuracy.md",
      accuracy_markdown(run.accuracy_by_decade, run.mixed, options.fixed_seed) +
          compose_accuracy_markdown(run.compose_by_decade, run.compose_pairs, options.fixed_seed) +
          (run.sequence_accuracy.empty()
               ? std::string()
               : sequence_accuracy_markdown(run.sequence_accuracy, run.sequence_samples, options.fixed_seed)));
  std::cerr << "ominus: wrote report.md, errata.md, mutation.md, accuracy.md in " << options.directory.string()
            << "; checks " << (pass ? "PASS" : "FAIL") << "\n";
}

int report(const ReportOptions& options) {
  try {
    create_output_directory(options.directory);  // before minutes of checks
    const ReportRun run = run_checks(options);
    write_reports(run, options);
    return run.pass() ? 0 : 1;
  } catch (const OutputError& e) {
    std::cerr << "ominus report: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace ominus::verify
