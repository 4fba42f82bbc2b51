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
#include "report/compose_accuracy.hpp"
#include "check.hpp"
#include "generators.hpp"
#include "judging.hpp"
#include "lock_sweep.hpp"
#include "peer.hpp"
#include "peer_notes.hpp"
#include "report/report_format.hpp"
#include "sampling.hpp"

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

// One table: decades down, the subjects across, one number per cell.  Record:
// Accuracy ((-)t) or ComposeAccuracy ((+)).
template <class Record, class Cell>
void decade_table(std::ostringstream& md, const std::string& title, const std::string& note,
                  const std::vector<const Subject*>& subjects,
                  const std::vector<std::map<int, Record, std::greater<>>>& results, Cell cell) {
  std::map<int, Record, std::greater<>> decades;
  for (const auto& r : results)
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

// A sweep point's input: t, or t1 and t2 of (+).
std::string input_text(const peer::LockSweepPoint& p) {
  if (!p.second_input) return "t = `" + pose_text(p.input) + "`";
  return "t1 = `" + pose_text(p.input) + "`, t2 = `" + pose_text(*p.second_input) + "`";
}

std::string range_text(const peer::AngleRanges& r, int angle) {
  return "[" + fixed(r.min[angle], 4) + ", " + fixed(r.max[angle], 4) + "]";
}

// The sweeps side by side: the worst error of each decade's 8 points (4 directions, 2 poles).
void sweep_table(std::ostringstream& md, const std::string& title,
                 const std::vector<std::pair<const Subject*, const peer::LockSweep*>>& sweeps) {
  md << "\n### " << title << "\n\n"
     << "Each row: the 8 inputs (4 directions, 2 poles) made at that 1 - |a_x|; the distance the oracle measures "
     << "for them may differ below 1e-30, where the double input cannot express it. NaN: a non-finite pose.\n\n"
     << "| 1 - \\|a_x\\| |";
  for (const auto& [subject, sweep] : sweeps) md << " " << subject->name << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < sweeps.size(); ++i) md << "---|";
  md << "\n";
  for (std::size_t first = 0; first < sweeps.front().second->points.size();) {
    const int decade = sweeps.front().second->points[first].decade;
    md << "| 1e-" << decade << " |";
    std::size_t end = first;
    for (const auto& [subject, sweep] : sweeps) {
      double worst = 0;
      for (end = first; end < sweep->points.size() && sweep->points[end].decade == decade; ++end)
        if (!(sweep->points[end].rotation_error <= worst)) worst = sweep->points[end].rotation_error;
      md << " " << sci(worst, 1) << " |";
    }
    md << "\n";
    first = end;
  }
}

// One sweep's verdict as a list item: down to where, the first point beyond and the worst.
void sweep_details(std::ostringstream& md, const peer::LockSweep& sweep) {
  if (sweep.first_unsafe) {
    const peer::LockSweepPoint& p = sweep.points[*sweep.first_unsafe];
    const peer::LockSweepPoint& w = sweep.points[sweep.worst];
    md << "- Rotation within " << sci(peer::kSafeRotationError, 0) << " rad down to 1 - |a_x| = "
       << (sweep.safe_down_to ? sci(*sweep.safe_down_to, 0) : std::string("(not even 1e-1)"))
       << "; the first point beyond: 1 - |a_x| = " << sci(p.distance, 2) << ", error " << sci(p.rotation_error, 2)
       << " rad at " << input_text(p) << "; the worst: 1 - |a_x| = " << sci(w.distance, 2) << ", error "
       << sci(w.rotation_error, 2) << " rad at " << input_text(w) << ".\n";
  } else {
    md << "- Rotation within " << sci(peer::kSafeRotationError, 0) << " rad at every point of the sweep, down to "
       << "1 - |a_x| = " << sci(*sweep.safe_down_to, 0) << " (worst " << sci(sweep.points[sweep.worst].rotation_error, 2)
       << " rad).\n";
  }
}

std::string safe_down_to_text(const peer::LockSweep& sweep) {
  return sweep.safe_down_to ? sci(*sweep.safe_down_to, 0) : std::string("not even 1e-1");
}

std::string worst_below_text(const peer::LockSweep& sweep) {
  return sweep.first_unsafe ? sci(sweep.worst_below, 1) : std::string("-");
}

// Per peer: how close to lock its rotation stays within 1e-12 rad, its angles' ranges, what a user who takes
// them for canonical ones gets, and (checked by hand, peer_notes.cpp) the cause and what to do instead.
void per_peer_verdicts(std::ostringstream& md, const std::vector<const Subject*>& measured, const OracleSample& generic,
                       const OracleSample& sample) {
  std::vector<Pose> generic_truth, sample_truth;
  for (const oracle::Inverse& e : generic.truth) generic_truth.push_back(e.pose);
  for (const oracle::Inverse& e : sample.truth) sample_truth.push_back(e.pose);
  md << "\n## Verdicts per peer\n\n"
     << "**Safe down to**: a sweep over the output's distance to lock 1 - |a_x| (peers/judging/lock_sweep.cpp): one input "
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
       << safe_down_to_text(row.sweep) << " | " << worst_below_text(row.sweep) << " | " << range_text(ranges, 0)
       << " | " << range_text(ranges, 1) << " | " << range_text(ranges, 2) << " | " << ranges.non_canonical << " of "
       << ranges.cases << " (" << ranges.minus_pi << " only by a -pi) | "
       << sci(row.generic_ranges.max_angle_difference, 1) << " |\n";
    rows.push_back(std::move(row));
  }
  std::vector<std::pair<const Subject*, const peer::LockSweep*>> sweeps;
  for (const Row& row : rows) sweeps.emplace_back(row.subject, &row.sweep);
  sweep_table(md, "The sweep to lock: rotation error by decade, max [rad]", sweeps);
  for (const Row& row : rows) {
    md << "\n### " << row.subject->name << "\n\n";
    sweep_details(md, row.sweep);
    if (row.generic_ranges.max_angle_difference > peer::kSafeRotationError)
      md << "- Read as canonical angles, off by " << sci(row.generic_ranges.max_angle_difference, 3)
         << " rad in one angle at t = `" << pose_text(row.generic_ranges.worst_input) << "` (its rotation is right).\n";
    if (const peer::PeerNotes* notes = peer::notes_for(row.subject->name)) {
      md << "- Cause (checked by hand, peers/README.md): " << notes->cause << "\n";
      md << "- What to do instead: " << notes->advice << "\n";
    }
  }
}

// (+): how close to the lock of t1 (+) t2 each peer's rotation stays within 1e-12 rad.
void compose_lock_verdicts(std::ostringstream& md, const std::vector<const Subject*>& composing) {
  md << "\n## (+): verdicts per peer\n\n"
     << "**Safe down to**, for t1 (+) t2: the same sweep over the distance to lock 1 - |a_x| of the output t1 (+) t2 "
     << "(peers/judging/lock_sweep.cpp): one pair per decade from 1e-1 to 1e-32, 4 directions of approach (output roll and "
     << "yaw, each from its own generic t1, t2 the angles of R1^T R3), both poles, the rotation against the oracle; "
     << "the smallest distance down to which every point from 1e-1 on is within " << sci(peer::kSafeRotationError, 0)
     << " rad, and the worst error at any point closer to lock. Only the peers that provide a (+); `analytic` is "
     << "ours, for scale.\n\n"
     << "| subject | safe down to 1 - \\|a_x\\| = | worst error below [rad] |\n|---|---|---|\n";
  std::vector<peer::LockSweep> sweeps;
  for (const Subject* s : composing) {
    sweeps.push_back(peer::sweep_compose_lock(*implementation_named(s->name)));
    md << "| " << s->name << " | " << safe_down_to_text(sweeps.back()) << " | " << worst_below_text(sweeps.back())
       << " |\n";
  }
  std::vector<std::pair<const Subject*, const peer::LockSweep*>> table;
  for (std::size_t i = 0; i < composing.size(); ++i) table.emplace_back(composing[i], &sweeps[i]);
  sweep_table(md, "The sweep to the lock of t1 (+) t2: rotation error by decade, max [rad]", table);
  for (std::size_t i = 0; i < composing.size(); ++i) {
    md << "\n### " << composing[i]->name << " (+)\n\n";
    sweep_details(md, sweeps[i]);
  }
}

// n pairs of generic poses (both far from their own lock; t1 (+) t2 may be anywhere), with the oracle's results.
ComposeSample generic_pairs(std::size_t count, std::uint64_t seed) {
  ComposeSample sample;
  sample.pairs = props::sample(rc::gen::pair(props::generic_pose(), props::generic_pose()), count, seed);
  for (const auto& [t1, t2] : sample.pairs) sample.truth.push_back(oracle::compose(t1, t2));
  return sample;
}

// The same pairs with every input angle reduced to [-pi, pi] (new exact inputs, the oracle recomputed).
ComposeSample with_reduced_angles(const ComposeSample& sample) {
  ComposeSample reduced;
  for (auto [t1, t2] : sample.pairs) {
    for (int i = kRoll; i <= kYaw; ++i) {
      t1[i] = std::remainder(t1[i], 2 * std::numbers::pi);
      t2[i] = std::remainder(t2[i], 2 * std::numbers::pi);
    }
    reduced.pairs.emplace_back(t1, t2);
    reduced.truth.push_back(oracle::compose(t1, t2));
  }
  return reduced;
}

// The worst of every decade.
ComposeAccuracy overall(const ComposeAccuracyByDecade& by_decade) {
  ComposeAccuracy all;
  for (const auto& [decade, a] : by_decade) {
    all.cases += a.cases;
    all.max_rotation_ulps = std::max(all.max_rotation_ulps, a.max_rotation_ulps);
    all.max_translation_ulps = std::max(all.max_translation_ulps, a.max_translation_ulps);
    all.max_J1_block = std::max(all.max_J1_block, a.max_J1_block);
    all.max_J2_block = std::max(all.max_J2_block, a.max_J2_block);
    all.non_finite += a.non_finite;
    all.singular += a.singular;
  }
  return all;
}

// Each subject's (+) accuracy by decade, in the subjects' order.
std::vector<ComposeAccuracyByDecade> measure_compose(const std::vector<const Subject*>& composing,
                                                     const ComposeSample& sample) {
  std::vector<Subject> subjects;
  for (const Subject* s : composing) subjects.push_back(*s);
  std::vector<ComposeAccuracyByDecade> results;
  for (auto& [name, by_decade] : measure_compose_by_decade(subjects, sample)) results.push_back(std::move(by_decade));
  return results;
}

// (+): the errors against the oracle on generic pairs and, by decade of t1 (+) t2's distance to lock, on the
// properties' pair generator, with and without angles of many turns.
void compose_error_sizes(std::ostringstream& md, const std::vector<const Subject*>& composing,
                         const ComposeSample& generic, const std::vector<ComposeAccuracy>& generic_accuracy,
                         const ComposeSample& sample, std::uint64_t seed) {
  md << "\n## (+): size of the errors on generic pairs\n\n"
     << generic.pairs.size() << " pairs of the properties' generic poses (seed " << seed << "; t1 (+) t2 itself "
     << "may be anywhere, closest to lock here at 1 - |a_x| = ";
  double closest = 1;
  for (const oracle::Compose& o : generic.truth) closest = std::min(closest, props::lock_distance(o.cos_pitch));
  md << sci(closest, 1) << "), against the oracle.\n\n"
     << "| subject | rotation, max [u] | translation, max [u] | J1 by output block, max | J2 by output block, max "
        "| non-finite |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < composing.size(); ++i) {
    const ComposeAccuracy& a = generic_accuracy[i];
    md << "| " << composing[i]->name << " | " << ulps_text(a.max_rotation_ulps) << " | "
       << ulps_text(a.max_translation_ulps) << " | ";
    if (composing[i]->has_jacobian) md << sci(a.max_J1_block) << " | " << sci(a.max_J2_block);
    else md << "no J | no J";
    md << " | " << a.non_finite << " |\n";
  }

  const ComposeSample reduced = with_reduced_angles(sample);
  const std::vector<ComposeAccuracyByDecade> results = measure_compose(composing, sample),
                                             reduced_results = measure_compose(composing, reduced);
  md << "\n## (+): size of the errors by distance to lock\n\n"
     << sample.pairs.size() << " pairs of the properties' pair generator (`compose_pair`, seed " << seed
     << ": t1 (+) t2 next to its lock from every direction, inputs at their own lock, near-inverse, generic and tiny "
        "pairs, translations of every scale, angles wrapped by multiples of 2 pi), against the oracle, by decade of "
        "the distance to lock 1 - |a_x| of t1 (+) t2 (verify/report/compose_accuracy.cpp); `analytic` is ours, for "
        "scale.\n\n";
  auto finite = [](const ComposeAccuracy& a) { return a.cases > a.non_finite; };
  auto rotation = [&](const Subject&, const ComposeAccuracy& a) {
    return finite(a) ? ulps_text(a.max_rotation_ulps) : std::string("-");
  };
  auto jacobian = [&](double ComposeAccuracy::*block) {
    return [&, block](const Subject& s, const ComposeAccuracy& a) {
      if (!s.has_jacobian) return std::string("no J");
      return finite(a) ? sci(a.*block, 1) : std::string("-");
    };
  };
  decade_table(md, "(+): rotation of the returned pose, max [u]", "geodesic angle to the exact rotation, / u.",
               composing, results, rotation);
  decade_table(md, "(+): J1 error by output block, max",
               "d(t1 (+) t2)/dt1, translation rows and angle rows each against their own norm "
               "(props/error_model.hpp); no J: a value-only peer.",
               composing, results, jacobian(&ComposeAccuracy::max_J1_block));
  decade_table(md, "(+): J2 error by output block, max", "the same for d(t1 (+) t2)/dt2.", composing, results,
               jacobian(&ComposeAccuracy::max_J2_block));
  md << "The same pairs with every input angle reduced to [-pi, pi] by remainder(angle, 2 pi) before the call (new "
     << "exact inputs, the oracle recomputed): what is left without angles of many turns.\n\n";
  decade_table(md, "(+): rotation, max [u], angles reduced", "as above.", composing, reduced_results, rotation);
  decade_table(md, "(+): J1 error by output block, max, angles reduced", "as above.", composing, reduced_results,
               jacobian(&ComposeAccuracy::max_J1_block));
  decade_table(md, "(+): J2 error by output block, max, angles reduced", "as above.", composing, reduced_results,
               jacobian(&ComposeAccuracy::max_J2_block));
  decade_table(md, "(+): non-finite results (of them flagged singular)",
               "a NaN or infinite entry in the pose or (for peers with one) J1 or J2.", composing, results,
               [](const Subject&, const ComposeAccuracy& a) {
                 return std::to_string(a.non_finite) + " (" + std::to_string(a.singular) + ")";
               });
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
  const AccuracyClaim& compose_claim = peer::kPeerComposeClaim;
  std::ostringstream md;
  md << "# Peers: inverse compounding in other libraries\n\n"
     << "Written by `ominus peers --seed " << options.seed << "` (a fixed seed: the same build writes the same "
     << "file) on " << machine_description() << "; built against " << peer_libraries() << ".\n\n"
     << "Each peer (peers/) sits behind the same interface as our implementations and goes through the same "
     << "property catalogue, held to what we would demand of any implementation: the claim of the seed's closed "
     << "form (lib/impl/reference.cpp), rotation within " << claim.rotation_ulps << " u / c', J within "
     << claim.jacobian_ulps << " u / c'^" << claim.jacobian_lock_power
     << " by output block, for c' >= " << claim.min_cos_pitch
     << " (u = 2^-53); for (+), the closed form's claim for t1 (+) t2 (lib/impl/reference.cpp), rotation within "
     << compose_claim.rotation_ulps << " u / c', J1 and J2 within " << compose_claim.jacobian_ulps << " u / c'^"
     << compose_claim.jacobian_lock_power << " by output block, for c' >= " << compose_claim.min_cos_pitch
     << ", c' that of t1 (+) t2. A failure is a finding about the peer, with RapidCheck's shrunk "
     << "counterexample; it does not fail our tests. Peers that give the value only have their Jacobian "
     << "checks skipped; the properties of (+) run on the peers that provide one (column (+) below), and the "
     << "properties that compose with (-)t use a peer's own (+) where it has one. What "
     << "lies behind the findings, checked by hand outside the harness: [peers/README.md](../peers/README.md).\n\n";

  md << "## The peers\n\n| peer | what | Jacobian | (+) |\n|---|---|---|---|\n";
  for (const Implementation* peer : peers())
    md << "| " << peer->name << " | " << peer->summary << " | " << (peer->has_jacobian ? "yes" : "no (value only)")
       << " | " << (peer->compose == nullptr ? "-" : peer->has_jacobian ? "yes, with J1 and J2" : "yes, value only")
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
  std::vector<const Subject*> composing;  // (+): analytic, for scale, and the peers that provide one
  for (const Subject* s : measured)
    if (s->provides_compose) composing.push_back(s);
  const bool peers_compose = composing.size() > 1 || (composing.size() == 1 && composing.front()->name != "analytic");
  if (peers_compose) {
    std::cerr << "ominus peers: (+) sweep to lock\n";
    compose_lock_verdicts(md, composing);
  }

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
     << "), against the oracle, by decade of the output's distance to lock 1 - |a_x| (verify/report/accuracy.cpp); "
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

  std::vector<ComposeAccuracy> compose_generic_accuracy;
  if (peers_compose) {
    std::cerr << "ominus peers: (+) oracle on " << options.accuracy_samples << " generic pairs and twice "
              << options.accuracy_samples << " of the pair generator\n";
    const ComposeSample generic_pair_sample = generic_pairs(options.accuracy_samples, options.seed);
    for (const ComposeAccuracyByDecade& r : measure_compose(composing, generic_pair_sample))
      compose_generic_accuracy.push_back(overall(r));
    compose_error_sizes(md, composing, generic_pair_sample, compose_generic_accuracy,
                        compose_oracle_sample(options.accuracy_samples, options.seed), options.seed);
  }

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
  for (std::size_t i = 0; i < compose_generic_accuracy.size(); ++i) {
    const Subject* s = composing[i];
    const ComposeAccuracy& a = compose_generic_accuracy[i];
    watch[{s->name, "(+) max rotation error on generic pairs [u]"}] = {true, a.max_rotation_ulps};
    if (!s->has_jacobian) continue;
    watch[{s->name, "(+) max J1 error by output block on generic pairs"}] = {true, a.max_J1_block};
    watch[{s->name, "(+) max J2 error by output block on generic pairs"}] = {true, a.max_J2_block};
  }
  md << "\n## Changes since the baseline\n\n";
  try {
    if (options.baseline && options.update_baseline) {
      write_watch_csv(*options.baseline / "peers.csv", watch);
      md << "This run is the baseline (" << (*options.baseline / "peers.csv").string() << ").\n";
    } else if (options.baseline) {
      const std::vector<Finding> changes = compare_watch(read_watch_csv(*options.baseline / "peers.csv"), watch);
      md << "Each peer's verdict on each property and the size of its errors on generic poses (and of its (+) "
         << "on generic pairs), against "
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
