#include "peers_report.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>

#include "angle_ranges.hpp"
#include "gate/baseline.hpp"
#include "report/accuracy.hpp"
#include "check.hpp"
#include "generators.hpp"
#include "judging.hpp"
#include "lock_sweep.hpp"
#include "peer.hpp"
#include "peer_notes.hpp"
#include "report/report_format.hpp"

namespace ominus::cli {
using namespace ominus::verify;  // the report and accuracy logic
namespace {

using props::CheckOutcome;
using props::Property;
using props::Subject;

struct Verdict {
  const Property* property;
  const Subject* peer;
  std::optional<std::string_view> not_applicable;
  CheckOutcome outcome;
};

std::string verdict_cell(const Verdict& v) {
  if (v.not_applicable) return "-";
  return v.outcome.passed ? "pass (" + std::to_string(v.outcome.successes) + ")"
                          : "**FAIL** after " + std::to_string(v.outcome.successes);
}

// One table: decades down, the subjects across, one number per cell.
template <class Cell>
void decade_table(std::ostringstream& md, const std::string& title, const std::string& note,
                  const std::vector<const Subject*>& subjects, const std::vector<AccuracyByDecade>& results,
                  Cell cell) {
  AccuracyByDecade decades;
  for (const AccuracyByDecade& r : results)
    for (const auto& [decade, accuracy] : r) decades[decade].cases = accuracy.cases;
  md << "### " << title << "\n\n" << note << "\n\n| 1 - \\|a_x\\| | cases |";
  for (const Subject* s : subjects) md << " " << s->name << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < subjects.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& [decade, count] : decades) {
    md << "| " << decade_label(decade) << " | " << count.cases << " |";
    for (std::size_t i = 0; i < subjects.size(); ++i) {
      const auto it = results[i].find(decade);
      md << " " << (it == results[i].end() ? std::string("-") : cell(*subjects[i], it->second)) << " |";
    }
    md << "\n";
  }
  md << "\n";
}

// The same poses with every input angle reduced to [-pi, pi] (a new exact
// input, its oracle recomputed): the errors that do not come from angles of
// many turns.
OracleSample with_reduced_angles(const OracleSample& sample) {
  OracleSample reduced;
  for (Pose t : sample.poses) {
    for (int i = kRoll; i <= kYaw; ++i) t[i] = std::remainder(t[i], 2 * std::numbers::pi);
    reduced.poses.push_back(t);
    reduced.truth.push_back(oracle::inverse(t));
  }
  return reduced;
}

// The implementation behind a subject: a peer, or one of the registry (analytic, for scale).
const Implementation* implementation_named(std::string_view name) {
  for (const Implementation* p : peers())
    if (p->name == name) return p;
  return find_implementation(name);
}

std::string pose_text(const Pose& t) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << t[0];
  for (int i = 1; i < 6; ++i) s << ", " << t[i];
  s << "]";
  return s.str();
}

std::string range_text(const peer::AngleRanges& r, int angle) {
  return "[" + fixed(r.min[angle], 4) + ", " + fixed(r.max[angle], 4) + "]";
}

// Per peer: how close to lock its rotation stays within 1e-12 rad, its angles' ranges, what a user who takes
// them for canonical ones gets, and (checked by hand, peer_notes.cpp) the cause and what to do instead.
void per_peer_verdicts(std::ostringstream& md, const std::vector<const Subject*>& measured, const OracleSample& generic,
                       const OracleSample& sample) {
  std::vector<Pose> generic_truth, sample_truth;
  for (const oracle::Inverse& e : generic.truth) generic_truth.push_back(e.pose);
  for (const oracle::Inverse& e : sample.truth) sample_truth.push_back(e.pose);
  md << "\n## Verdicts per peer\n\n"
     << "**Safe down to**: a sweep over the output's distance to lock 1 - |a_x| (peers/lock_sweep.cpp): one input "
     << "per decade from 1e-1 to 1e-32, "
     << "4 directions of approach (output roll and yaw), both poles, the rotation "
     << "against the oracle; the smallest distance down to which every point from 1e-1 on is within "
     << sci(peer::kSafeRotationError, 0) << " rad, and the worst error at any point closer to lock. "
     << "**Angles**: the ranges of the returned roll, pitch, yaw over the " << sample.poses.size()
     << " mixed poses, how many are outside the canonical ranges (roll, yaw in (-pi, pi], pitch in [-pi/2, pi/2]), "
     << "and, over the " << generic.poses.size() << " generic poses, the largest |returned - canonical| of one "
     << "angle: what a user who reads the angles as canonical is off by (0 where they are the canonical ones). "
     << "`analytic` is ours, for scale.\n\n"
     << "| subject | safe down to 1 - \\|a_x\\| = | worst error below [rad] | roll | pitch | yaw | "
        "non-canonical (mixed) | off by, read as canonical [rad] |\n|---|---|---|---|---|---|---|---|\n";
  struct Row {
    const Subject* subject;
    peer::LockSweep sweep;
    peer::AngleRanges generic_ranges;
  };
  std::vector<Row> rows;
  for (const Subject* s : measured) {
    const Implementation* impl = implementation_named(s->name);
    const peer::AngleRanges ranges = peer::angle_ranges(*impl, sample.poses, sample_truth);
    Row row{s, peer::sweep_lock(*impl), peer::angle_ranges(*impl, generic.poses, generic_truth)};
    md << "| " << s->name << " | "
       << (row.sweep.safe_down_to ? sci(*row.sweep.safe_down_to, 0) : std::string("not even 1e-1")) << " | "
       << (row.sweep.first_unsafe ? sci(row.sweep.worst_below, 1) : std::string("-")) << " | " << range_text(ranges, 0)
       << " | " << range_text(ranges, 1) << " | " << range_text(ranges, 2) << " | " << ranges.non_canonical << " of "
       << ranges.cases << " (" << ranges.minus_pi << " only by a -pi) | "
       << sci(row.generic_ranges.max_angle_difference, 1) << " |\n";
    rows.push_back(std::move(row));
  }
  md << "\n### The sweep to lock: rotation error by decade, max [rad]\n\n"
     << "Each row: the 8 inputs (4 directions, 2 poles) made at that 1 - |a_x|; the distance the oracle measures "
     << "for them may differ below 1e-30, where the double input cannot express it. NaN: a non-finite pose.\n\n"
     << "| 1 - \\|a_x\\| |";
  for (const Row& row : rows) md << " " << row.subject->name << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < rows.size(); ++i) md << "---|";
  md << "\n";
  for (std::size_t first = 0; first < rows.front().sweep.points.size();) {
    const int decade = rows.front().sweep.points[first].decade;
    md << "| 1e-" << decade << " |";
    std::size_t end = first;
    for (const Row& row : rows) {
      double worst = 0;
      for (end = first; end < row.sweep.points.size() && row.sweep.points[end].decade == decade; ++end)
        if (!(row.sweep.points[end].rotation_error <= worst)) worst = row.sweep.points[end].rotation_error;
      md << " " << sci(worst, 1) << " |";
    }
    md << "\n";
    first = end;
  }
  for (const Row& row : rows) {
    const peer::LockSweep& sweep = row.sweep;
    md << "\n### " << row.subject->name << "\n\n";
    if (sweep.first_unsafe) {
      const peer::LockSweepPoint& p = sweep.points[*sweep.first_unsafe];
      const peer::LockSweepPoint& w = sweep.points[sweep.worst];
      md << "- Rotation within " << sci(peer::kSafeRotationError, 0) << " rad down to 1 - |a_x| = "
         << (sweep.safe_down_to ? sci(*sweep.safe_down_to, 0) : std::string("(not even 1e-1)"))
         << "; the first point beyond: 1 - |a_x| = " << sci(p.distance, 2) << ", error " << sci(p.rotation_error, 2)
         << " rad at t = `" << pose_text(p.input) << "`; the worst: 1 - |a_x| = " << sci(w.distance, 2) << ", error "
         << sci(w.rotation_error, 2) << " rad at t = `" << pose_text(w.input) << "`.\n";
    } else {
      md << "- Rotation within " << sci(peer::kSafeRotationError, 0) << " rad at every point of the sweep, down to "
         << "1 - |a_x| = " << sci(*sweep.safe_down_to, 0) << " (worst "
         << sci(sweep.points[sweep.worst].rotation_error, 2) << " rad).\n";
    }
    if (row.generic_ranges.max_angle_difference > peer::kSafeRotationError)
      md << "- Read as canonical angles, off by " << sci(row.generic_ranges.max_angle_difference, 3)
         << " rad in one angle at t = `" << pose_text(row.generic_ranges.worst_input) << "` (its rotation is right).\n";
    if (const peer::PeerNotes* notes = peer::notes_for(row.subject->name)) {
      md << "- Cause (checked by hand, peers/README.md): " << notes->cause << "\n";
      md << "- What to do instead: " << notes->advice << "\n";
    }
  }
}

}  // namespace

int peers_report(const PeersReportOptions& options) {
  const std::vector<Subject>& peer_subjects = peer::peer_subjects();
  std::cerr << "ominus peers: " << peer_subjects.size() << " peers, every property with seed " << options.seed << "\n";
  std::vector<Verdict> verdicts;
  for (const Property& p : props::properties())
    for (const Subject& s : peer_subjects) {
      Verdict v{&p, &s, peer::not_applicable(p, s), {}};
      // A peer's failure is a finding reported here, not a failure to replay from RapidCheck's summary.
      if (!v.not_applicable) v.outcome = props::run_property(p, s, {.seed = options.seed, .failure_is_expected = true});
      verdicts.push_back(std::move(v));
    }

  std::cerr << "ominus peers: oracle on " << options.accuracy_samples << " generic and twice "
            << options.accuracy_samples << " mixed poses\n";
  const OracleSample generic = oracle_sample("generic", options.accuracy_samples, options.seed);
  const OracleSample sample = oracle_sample("any", options.accuracy_samples, options.seed);
  const OracleSample reduced = with_reduced_angles(sample);
  std::vector<const Subject*> measured;
  for (const Subject& s : props::registered_subjects())
    if (s.name == "analytic") measured.push_back(&s);  // ours, for scale
  for (const Subject& s : peer_subjects) measured.push_back(&s);
  std::vector<AccuracyByDecade> results, reduced_results;
  std::vector<Accuracy> generic_accuracy;  // for the table of generic poses and the watch
  for (const Subject* s : measured) {
    results.push_back(measure_by_decade(*s, sample));
    reduced_results.push_back(measure_by_decade(*s, reduced));
    generic_accuracy.push_back(measure(*s, generic));
  }

  const AccuracyClaim& claim = peer::kPeerClaim;
  std::ostringstream md;
  md << "# Peers: inverse compounding in other libraries\n\n"
     << "Written by `ominus peers --seed " << options.seed << "` (a fixed seed: the same build writes the same "
     << "file) on " << machine_description() << "; built against " << peer_libraries() << ".\n\n"
     << "Each peer (peers/) sits behind the same interface as our implementations and goes through the same "
     << "property catalogue, held to what we would demand of any implementation: the claim of the seed's closed "
     << "form (lib/impl/reference.cpp), rotation within " << claim.rotation_ulps << " u / c', J within "
     << claim.jacobian_ulps << " u / c'^" << claim.jacobian_lock_power
     << " by output block, for c' >= " << claim.min_cos_pitch
     << " (u = 2^-53). A failure is a finding about the peer, with RapidCheck's shrunk "
     << "counterexample; it does not fail our tests. Peers that give the value only have their Jacobian "
     << "checks skipped; properties of (+) run only on peers that provide one (none does yet). What "
     << "lies behind the findings, checked by hand outside the harness: [peers/README.md](../peers/README.md).\n\n";

  md << "## The peers\n\n| peer | what | Jacobian |\n|---|---|---|\n";
  for (const Implementation* peer : peers())
    md << "| " << peer->name << " | " << peer->summary << " | " << (peer->has_jacobian ? "yes" : "no (value only)")
       << " |\n";

  md << "\n## Verdicts\n\nCases that passed (RC_PARAMS sets the count), or how many passed before the failure; "
     << "- where the property says nothing about the peer.\n\n| property |";
  for (const Subject& s : peer_subjects) md << " " << s.name << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < peer_subjects.size(); ++i) md << "---|";
  md << "\n";
  for (std::size_t row = 0; row < verdicts.size(); row += peer_subjects.size()) {
    md << "| `" << verdicts[row].property->name << "` |";
    for (std::size_t i = 0; i < peer_subjects.size(); ++i) md << " " << verdict_cell(verdicts[row + i]) << " |";
    md << "\n";
  }

  std::cerr << "ominus peers: sweep to lock and angle ranges\n";
  per_peer_verdicts(md, measured, generic, sample);

  md << "\n## Findings\n\nEach failure with its claim and the shrunk counterexample as the harness prints it "
     << "(the pose, then what the property logged on it).\n";
  int findings = 0;
  for (const Verdict& v : verdicts) {
    if (v.not_applicable || v.outcome.passed) continue;
    ++findings;
    md << "\n### `" << v.peer->name << "` fails `" << v.property->name << "`\n\n"
       << v.property->claim << ". Failed after " << v.outcome.successes << " passing cases.\n\n"
       << code_block(v.outcome.counterexample.empty() ? v.outcome.message : v.outcome.counterexample);
  }
  if (findings == 0) md << "\nNone: every peer passes every property that applies to it.\n";

  md << "\n## Size of the errors on generic poses\n\n"
     << generic.poses.size() << " poses of the properties' generic generator (|pitch| <= " << props::kGenericMaxPitch
     << " rad at input and output, angles in [-pi, pi], seed " << options.seed << "), against the oracle.\n\n"
     << "| subject | rotation, max [u] | translation, max [u] | J Frobenius-relative, median | max | J by output "
        "block, max | non-finite |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const Subject* s = measured[i];
    const Accuracy& a = generic_accuracy[i];
    md << "| " << s->name << " | " << fixed(a.max_rotation_ulps) << " | " << fixed(a.max_translation_ulps) << " | ";
    if (s->has_jacobian)
      md << sci(median(a.jacobian_frobenius)) << " | " << sci(a.max_jacobian_frobenius) << " | "
         << sci(a.max_jacobian_block);
    else
      md << "no J | no J | no J";
    md << " | " << a.non_finite << " |\n";
  }

  md << "\n## Size of the errors by distance to lock\n\n"
     << sample.poses.size() << " poses of the properties' mixed generator (`any_pose`, seed " << options.seed
     << "), against the oracle, by decade of the output's distance to lock 1 - |a_x| (cli/accuracy.cpp); "
     << "`analytic` is ours, for scale.\n\n";
  auto finite = [](const Accuracy& a) { return a.cases > a.non_finite; };
  decade_table(md, "Rotation of the returned pose, max [u]", "geodesic angle to the exact rotation, / u.", measured,
               results,
               [&](const Subject&, const Accuracy& a) { return finite(a) ? fixed(a.max_rotation_ulps) : "-"; });
  decade_table(md, "Jacobian error by output block, max",
               "translation rows and angle rows each against their own norm (props/error_model.hpp); "
               "no J: a value-only peer.",
               measured, results, [&](const Subject& s, const Accuracy& a) {
                 if (!s.has_jacobian) return std::string("no J");
                 return finite(a) ? sci(a.max_jacobian_block, 1) : "-";
               });
  md << "The same poses with every input angle reduced to [-pi, pi] by remainder(angle, 2 pi) before the call (a "
     << "new exact input, its oracle recomputed): what is left without angles of many turns.\n\n";
  decade_table(md, "Rotation, max [u], angles reduced", "as above.", measured, reduced_results,
               [&](const Subject&, const Accuracy& a) { return finite(a) ? fixed(a.max_rotation_ulps) : "-"; });
  decade_table(md, "Jacobian error by output block, max, angles reduced", "as above.", measured, reduced_results,
               [&](const Subject& s, const Accuracy& a) {
                 if (!s.has_jacobian) return std::string("no J");
                 return finite(a) ? sci(a.max_jacobian_block, 1) : "-";
               });
  decade_table(md, "Non-finite results (of them flagged singular)",
               "a NaN or infinite entry in the pose or (for peers with one) the Jacobian.", measured, results,
               [](const Subject&, const Accuracy& a) {
                 return std::to_string(a.non_finite) + " (" + std::to_string(a.singular) + ")";
               });

  // The watch: what changed since the baseline (a library upgrade), as information.
  WatchTable watch;
  for (const Verdict& v : verdicts)
    if (!v.not_applicable)
      watch[{v.peer->name, std::string(v.property->name)}] = {v.outcome.passed, std::numeric_limits<double>::quiet_NaN()};
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const Subject* s = measured[i];
    const Accuracy& a = generic_accuracy[i];
    watch[{s->name, "max rotation error on generic poses [u]"}] = {true, a.max_rotation_ulps};
    if (s->has_jacobian) watch[{s->name, "max J error by output block on generic poses"}] = {true, a.max_jacobian_block};
  }
  md << "\n## Changes since the baseline\n\n";
  try {
    if (options.baseline && options.update_baseline) {
      write_watch_csv(*options.baseline / "peers.csv", watch);
      md << "This run is the baseline (" << (*options.baseline / "peers.csv").string() << ").\n";
    } else if (options.baseline) {
      const std::vector<Finding> changes = compare_watch(read_watch_csv(*options.baseline / "peers.csv"), watch);
      md << "Each peer's verdict on each property and the size of its errors on generic poses, against "
         << (*options.baseline / "peers.csv").string() << ": information about the libraries (an upgrade that "
         << "fixed or broke something), never a failure.\n\n";
      if (changes.empty()) md << "None.\n";
      else md << "| where | change |\n|---|---|\n";
      for (const Finding& f : changes)
        md << "| " << f.subject << " | "
           << (f.kind == Finding::Kind::regression ? "worse: " : f.kind == Finding::Kind::improvement ? "better: " : "")
           << f.what << " |\n";
      std::cerr << "ominus peers: " << changes.size() << " change(s) since the baseline\n";
    } else {
      md << "Not compared (no --baseline).\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "ominus peers: " << e.what() << "\n";
    return 2;
  }

  std::filesystem::create_directories(options.directory);
  const std::filesystem::path path = options.directory / "peers.md";
  std::ofstream out(path);
  out << md.str();
  if (!out) {
    std::cerr << "ominus peers: cannot write " << path.string() << "\n";
    return 2;
  }
  std::cerr << "ominus peers: wrote " << path.string() << "; " << findings << " findings\n";
  return 0;
}

void add_peers_command(CLI::App& app) {
  auto options = std::make_shared<PeersReportOptions>();
  auto* command = app.add_subcommand(
      "peers",
      "Judge every peer (implementations from other libraries, peers/) by the property catalogue, measure its\n"
      "  errors against the oracle by decade of distance to lock, and write peers.md.  Peer failures are\n"
      "  findings: the exit status is 0 once the report is written.");
  command->add_option("--out", options->directory, "Directory for the report")->capture_default_str();
  command->add_option("--seed", options->seed, "The seed of the properties and of the sample")->capture_default_str();
  command->add_option("--samples", options->accuracy_samples, "Poses in the accuracy sample")->capture_default_str();
  command->add_option("--baseline", options->baseline,
                      "Directory of peers.csv: report what changed in the peers' verdicts and error sizes (information)");
  command->add_flag("--update-baseline", options->update_baseline, "Record this run in the baseline's peers.csv");
  // CLI11_PARSE returns a RuntimeError's exit code silently: the command ends the program here.
  command->callback([options] { throw CLI::RuntimeError(peers_report(*options)); });
}

}  // namespace ominus::cli
