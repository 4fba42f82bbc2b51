#include "report.hpp"

#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "check.hpp"
#include "error_model.hpp"
#include "generators.hpp"
#include "ominus/oracle.hpp"
#include "ominus/rotation.hpp"
#include "sampling.hpp"

namespace ominus::cli {
namespace {

using props::CheckOptions;
using props::CheckOutcome;
using props::Property;
using props::Subject;

// An error of the seed, found by the suite: where reference (corrected) and
// the seed's printed form differ.
struct Erratum {
  const char* equation;
  const char* entry;
  int row, column;  // in J(-)
  const char* printed;
  const char* correct;
  const char* why;
  const char* mutant;  // the printed form, kept as a mutant
  // The exact difference printed - correct, as a function of the pose.
  double (*predicted_difference)(const Pose& t);
};

const Erratum kErrata[] = {
    {"6", "N(3,2) = d z' / d theta", kZ, kPitch, "a_z x cos(phi) - a_z y sin(phi) + z sin(theta) cos(psi)",
     "-a_z x cos(phi) - a_z y sin(phi) + z sin(theta) cos(psi)",
     "z' = -a.p and d a / d theta = (cos(phi) cos(theta) cos(psi), sin(phi) cos(theta) cos(psi), -sin(theta) "
     "cos(psi)), "
     "so d z'/d theta = -cos(theta) cos(psi) (x cos(phi) + y sin(phi)) + z sin(theta) cos(psi), with a_z = cos(theta) "
     "cos(psi): the first term has the same sign as the second, as in N(1,2) and N(2,2).",
     "seed_as_printed",
     [](const Pose& t) { return 2 * std::cos(t[kPitch]) * std::cos(t[kRoll]) * t[kX] * std::cos(t[kYaw]); }},
};

std::string now_utc() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::ostringstream s;
  s << std::put_time(std::gmtime(&now), "%Y-%m-%d %H:%M UTC");
  return s.str();
}

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string machine() {
  utsname u{};
  uname(&u);
  std::ostringstream s;
  s << cpu_model() << ", " << std::thread::hardware_concurrency() << " hardware threads, " << u.sysname << " "
    << u.release << "; g++ " << __VERSION__;
  return s.str();
}

std::string sci(double v, int digits = 2) {
  std::ostringstream s;
  s << std::setprecision(digits + 1) << std::scientific << v;
  return s.str();
}

std::string fixed(double v, int digits = 1) {
  std::ostringstream s;
  s << std::setprecision(digits) << std::fixed << v;
  return s.str();
}

std::string code_block(const std::string& text) {
  return "```\n" + text + (text.ends_with('\n') ? "" : "\n") + "```\n";
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Errors of one implementation over a sample, against the oracle.
struct Accuracy {
  double max_rotation_ulps = 0, max_translation_ulps = 0;
  double max_jacobian = 0, median_jacobian = 0;
  double max_jacobian_model = 0;  // in units of the error model's u / c'^2
  int non_finite = 0;
};

struct OracleSample {
  std::vector<Pose> poses;
  std::vector<oracle::Inverse> truth;
};

Accuracy measure(const props::InverseFn& inverse, const OracleSample& sample) {
  Accuracy a;
  std::vector<double> jacobian_errors;
  for (std::size_t i = 0; i < sample.poses.size(); ++i) {
    const Pose& t = sample.poses[i];
    const oracle::Inverse& o = sample.truth[i];
    Jacobian J;
    const PoseResult r = inverse(t, &J);
    if (!r.pose.allFinite() || !J.allFinite()) {
      ++a.non_finite;
      continue;
    }
    const double u = props::kUnitRoundoff;
    a.max_rotation_ulps = std::max(a.max_rotation_ulps, props::rotation_error(r.pose, o.pose) / u);
    a.max_translation_ulps =
        std::max(a.max_translation_ulps, props::translation_error(r.pose, o.pose, t.head<3>().norm()) / u);
    const double e = props::relative_frobenius_error(J, o.J_inv_t);
    jacobian_errors.push_back(e);
    a.max_jacobian = std::max(a.max_jacobian, e);
    a.max_jacobian_model = std::max(a.max_jacobian_model, e / (u / (o.cos_pitch * o.cos_pitch)));
  }
  a.median_jacobian = median(jacobian_errors);
  return a;
}

struct PropertyRun {
  const Property* property;
  std::string subject;
  CheckOutcome fixed_seed, fresh_seed;
};

struct MutantRun {
  const Property* property;
  const Subject* mutant;
  CheckOutcome outcome;
};

std::string erratum_section(const Erratum& e, const ReportOptions& options, const OracleSample& sample,
                            const std::vector<MutantRun>& mutant_runs) {
  const Subject* mutant = props::find_mutant(e.mutant);
  std::ostringstream s;
  s << "## Eq. " << e.equation << ", " << e.entry << "\n\n"
    << "| | |\n|---|---|\n"
    << "| printed | `" << e.printed << "` |\n"
    << "| correct | `" << e.correct << "` |\n"
    << "| J(-) entry | row " << e.row + 1 << ", column " << e.column + 1 << " |\n"
    << "| kept as mutant | `" << e.mutant << "` |\n\n"
    << "Derivation: " << e.why << "\n\n";

  for (const MutantRun& run : mutant_runs) {
    if (run.mutant != mutant) continue;
    s << "Property `" << run.property->name << "` (" << run.property->claim << "), seed " << options.fixed_seed << ": "
      << (run.outcome.passed
              ? "**did not reject it**"
              : "rejected it after " + std::to_string(run.outcome.successes) + " passing cases. Shrunk counterexample:")
      << "\n\n";
    if (!run.outcome.passed) s << code_block(run.outcome.counterexample) << "\n";
  }

  // Size of the error over the report's sample of generic poses.
  std::vector<double> relative;
  double max_entry = 0, max_mismatch = 0;
  for (std::size_t i = 0; i < sample.poses.size(); ++i) {
    Jacobian J;
    mutant->inverse(sample.poses[i], &J);
    const double entry_error = J(e.row, e.column) - sample.truth[i].J_inv_t(e.row, e.column);
    relative.push_back(props::relative_frobenius_error(J, sample.truth[i].J_inv_t));
    max_entry = std::max(max_entry, std::abs(entry_error));
    const double predicted = e.predicted_difference(sample.poses[i]);
    max_mismatch = std::max(max_mismatch, std::abs(entry_error - predicted) / std::max(1.0, std::abs(predicted)));
  }
  s << "Size of the error over " << sample.poses.size() << " generic poses (the properties' generator, seed "
    << options.fixed_seed << "): the printed entry is off by up to " << sci(max_entry)
    << " in absolute terms; the whole J(-) is off by a Frobenius-relative " << sci(median(relative)) << " (median), "
    << sci(*std::max_element(relative.begin(), relative.end())) << " (max). The difference printed - correct is "
    << "exactly 2 a_z x cos(phi) = 2 cos(theta) cos(psi) x cos(phi): measured minus predicted stays below "
    << sci(max_mismatch) << " (relative).\n\n";
  return s.str();
}

}  // namespace

int report(const ReportOptions& options) {
  const std::uint64_t fresh_seed = options.fresh_seed.value_or(std::random_device{}() * 0x9E3779B97F4A7C15ull);
  std::cerr << "ominus report: properties with seeds " << options.fixed_seed << " (fixed) and " << fresh_seed
            << " (fresh)\n";

  // 1. Every property on every registered implementation, two seeds.
  std::vector<PropertyRun> property_runs;
  bool all_hold = true;
  for (const Property& p : props::properties())
    for (const Subject& s : props::registered_subjects()) {
      PropertyRun run{&p, std::string(s.name), props::run_property(p, s, {.seed = options.fixed_seed}),
                      props::run_property(p, s, {.seed = fresh_seed})};
      all_hold = all_hold && run.fixed_seed.passed && run.fresh_seed.passed;
      property_runs.push_back(std::move(run));
    }

  // 2. Every property on each mutant it must reject.
  std::vector<MutantRun> mutant_runs;
  bool all_rejected = true;
  for (const Property& p : props::properties())
    for (std::string_view name : p.must_reject) {
      const Subject* m = props::find_mutant(name);
      MutantRun run{&p, m, props::run_property(p, *m, {.seed = options.fixed_seed, .failure_is_expected = true})};
      all_rejected = all_rejected && !run.outcome.passed;
      mutant_runs.push_back(std::move(run));
    }

  // 3. Accuracy against the oracle over a sample of the same generic poses.
  std::cerr << "ominus report: oracle on " << options.accuracy_samples << " generic poses\n";
  OracleSample sample;
  sample.poses = props::sample(props::generic_pose(), options.accuracy_samples, options.fixed_seed);
  for (const Pose& t : sample.poses) sample.truth.push_back(oracle::inverse(t));

  const bool pass = all_hold && all_rejected;
  std::ostringstream md;
  md << "# ominus report\n\n"
     << "Generated " << now_utc() << " by `ominus report` on " << machine() << ".\n\n"
     << "**Verdict: " << (pass ? "PASS" : "FAIL") << "** - "
     << (all_hold ? "every property holds on every implementation" : "a property FAILS on an implementation") << "; "
     << (all_rejected ? "every mutant is rejected by each property that lists it" : "a mutant SURVIVED") << ".\n\n";

  md << "## Properties\n\n"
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

  int rejected = 0;
  for (const MutantRun& r : mutant_runs) rejected += r.outcome.passed ? 0 : 1;
  md << "\n## Mutants\n\n"
     << "Deliberately wrong subjects (props/mutants.cpp); each property must reject the ones it lists. "
     << "Rejected: " << rejected << " of " << mutant_runs.size() << " (seed " << options.fixed_seed << ").\n\n"
     << "| property | mutant | result | shrunk counterexample |\n|---|---|---|---|\n";
  for (const MutantRun& r : mutant_runs) {
    std::string example = r.outcome.counterexample.substr(0, r.outcome.counterexample.find('\n'));
    md << "| `" << r.property->name << "` | `" << r.mutant->name << "` | "
       << (r.outcome.passed ? "**survived**" : "rejected after " + std::to_string(r.outcome.successes)) << " | "
       << (r.outcome.passed ? "" : "`" + example + "`") << " |\n";
  }

  md << "\n## Accuracy on generic poses\n\n"
     << sample.poses.size() << " poses from the properties' generic generator (|pitch| <= " << props::kGenericMaxPitch
     << " rad at input and output; seed " << options.fixed_seed << "), against the 113-bit oracle. "
     << "Rotation: geodesic angle in units of u = 2^-53; translation: |dp'| / |p| in u; Jacobian: "
     << "|dJ|_F / |J|_F, and the same divided by the error model's u / cos(theta')^2 (props/error_model.hpp).\n\n"
     << "| implementation | rotation, max [u] | translation, max [u] | J, median | J, max | J, max [u / c'^2] | "
        "non-finite |\n|---|---|---|---|---|---|---|\n";
  for (const Subject& s : props::registered_subjects()) {
    const Accuracy a = measure(s.inverse, sample);
    md << "| " << s.name << " | " << fixed(a.max_rotation_ulps) << " | " << fixed(a.max_translation_ulps) << " | "
       << sci(a.median_jacobian) << " | " << sci(a.max_jacobian) << " | " << fixed(a.max_jacobian_model) << " | "
       << a.non_finite << " |\n";
  }
  const Accuracy printed = measure(props::find_mutant("seed_as_printed")->inverse, sample);
  md << "| *seed as printed* | " << fixed(printed.max_rotation_ulps) << " | " << fixed(printed.max_translation_ulps)
     << " | " << sci(printed.median_jacobian) << " | " << sci(printed.max_jacobian) << " | "
     << sci(printed.max_jacobian_model) << " | " << printed.non_finite << " |\n";

  md << "\n## Errata in the seed\n\n"
     << std::size(kErrata) << " found; details, counterexamples and sizes in [errata.md](errata.md).\n\n"
     << "| equation | entry | printed | correct |\n|---|---|---|---|\n";
  for (const Erratum& e : kErrata)
    md << "| " << e.equation << " | " << e.entry << " | `" << e.printed << "` | `" << e.correct << "` |\n";

  std::ostringstream errata;
  errata
      << "# Errata in the seed derivation\n\n"
      << "Generated " << now_utc() << " by `ominus report`. The reference implementation (lib/impl/reference.cpp) "
      << "transcribes eqs. 3-7; where the transcription disagreed with the 113-bit oracle, the formula was "
      << "re-derived, the reference fixed, and the printed form kept as a mutant that the properties must reject.\n\n";
  for (const Erratum& e : kErrata) errata << erratum_section(e, options, sample, mutant_runs);

  std::filesystem::create_directories(options.directory);
  std::ofstream(options.directory / "report.md") << md.str();
  std::ofstream(options.directory / "errata.md") << errata.str();
  std::cerr << "ominus report: wrote " << (options.directory / "report.md").string() << " and "
            << (options.directory / "errata.md").string() << "; verdict " << (pass ? "PASS" : "FAIL") << "\n";
  return pass ? 0 : 1;
}

}  // namespace ominus::cli
