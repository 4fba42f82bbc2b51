#include "peers_markdown.hpp"

#include <functional>
#include <map>
#include <sstream>
#include <utility>

#include "generators.hpp"
#include "peer.hpp"
#include "peer_notes.hpp"
#include "report/decade_table.hpp"
#include "report/report_format.hpp"

namespace ominus::peer {
namespace {

using props::Subject;
using verify::Accuracy;
using verify::ComposeAccuracy;
using verify::fixed;
using verify::sci;
using verify::ulps_text;

std::string verdict_cell(const Verdict& v) {
  if (v.not_applicable) return "-";
  return v.outcome.passed ? "pass (" + std::to_string(v.outcome.successes) + ")"
                          : "**FAIL** after " + std::to_string(v.outcome.successes);
}

// verify's table of a measure by decade, a level below the sections here; each
// cell from its subject too (a value-only peer has no J to show).
template <class Record, class Cell>
void decade_table(std::ostream& md, const std::string& title, const std::string& note,
                  const std::vector<const Subject*>& subjects,
                  const std::vector<std::map<int, Record, std::greater<>>>& results, Cell cell) {
  std::map<int, int, std::greater<>> cases;
  std::vector<std::pair<std::string, std::map<int, std::string, std::greater<>>>> cells;
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    auto& [name, by_decade] = cells.emplace_back(subjects[i]->name, std::map<int, std::string, std::greater<>>{});
    for (const auto& [decade, record] : results[i]) {
      cases[decade] = record.cases;
      by_decade[decade] = cell(*subjects[i], record);
    }
  }
  verify::decade_table<std::string>(
      md, title, note, cases, cells, [](const std::string& text) { return text; }, 3);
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
std::string input_text(const NearLockSweepPoint& p) {
  if (!p.second_input) return "t = `" + pose_text(p.input) + "`";
  return "t1 = `" + pose_text(p.input) + "`, t2 = `" + pose_text(*p.second_input) + "`";
}

std::string range_text(const AngleRanges& r, int angle) {
  std::string text = "[";  // appended to, not "[" + ...: g++ 12 warns falsely (-Wrestrict) on that
  text += fixed(r.min[angle], 4);
  text += ", ";
  text += fixed(r.max[angle], 4);
  return text + "]";
}

std::string safe_down_to_text(const NearLockSweep& sweep) {
  return sweep.safe_down_to ? sci(*sweep.safe_down_to, 0) : std::string("not even 1e-1");
}

std::string worst_below_text(const NearLockSweep& sweep) {
  return sweep.first_unsafe ? sci(sweep.worst_below, 1) : std::string("-");
}

// The sweeps side by side: the worst error of each decade's 8 points (4 directions, 2 poles).
void sweep_table(std::ostream& md, const std::string& title,
                 const std::vector<std::pair<const Subject*, const NearLockSweep*>>& sweeps) {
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
void sweep_details(std::ostream& md, const NearLockSweep& sweep) {
  if (sweep.first_unsafe) {
    const NearLockSweepPoint& p = sweep.points[*sweep.first_unsafe];
    const NearLockSweepPoint& w = sweep.points[sweep.worst];
    md << "- Rotation within " << sci(kSafeRotationError, 0) << " rad down to 1 - |a_x| = "
       << (sweep.safe_down_to ? sci(*sweep.safe_down_to, 0) : std::string("(not even 1e-1)"))
       << "; the first point beyond: 1 - |a_x| = " << sci(p.distance, 2) << ", error " << sci(p.rotation_error, 2)
       << " rad at " << input_text(p) << "; the worst: 1 - |a_x| = " << sci(w.distance, 2) << ", error "
       << sci(w.rotation_error, 2) << " rad at " << input_text(w) << ".\n";
  } else {
    md << "- Rotation within " << sci(kSafeRotationError, 0) << " rad at every point of the sweep, down to "
       << "1 - |a_x| = " << sci(*sweep.safe_down_to, 0) << " (worst "
       << sci(sweep.points[sweep.worst].rotation_error, 2) << " rad).\n";
  }
}

void header(std::ostream& md, const PeersResults& results) {
  const AccuracyClaim& claim = kPeerClaim;
  const AccuracyClaim& compose_claim = kPeerComposeClaim;
  md << "# Peers: inverse compounding in other libraries\n\n"
     << "Written by `ominus peers --seed " << results.seed << "` (a fixed seed: the same build writes the same "
     << "file) on " << results.machine << "; built against " << results.libraries << ".\n\n"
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
}

void peers_table(std::ostream& md, const PeersResults& results) {
  md << "## The peers\n\nEach is judged in the Euler-angle sequence of its angles (docs/design.md §12; scipy's names, "
     << "lower case extrinsic, upper case intrinsic).\n\n| peer | sequence | what | Jacobian | (+) "
        "|\n|---|---|---|---|---|\n";
  for (const Implementation* peer : results.peers)
    md << "| " << peer->name << " | '" << name_of(peer->sequence) << "' | " << peer->summary << " | "
       << (peer->has_jacobian ? "yes" : "no (value only)") << " | "
       << (peer->compose == nullptr ? "-"
           : peer->has_jacobian     ? "yes, with J1 and J2"
                                    : "yes, value only")
       << " |\n";
}

void verdicts_table(std::ostream& md, const PeersResults& results) {
  const std::size_t columns = results.judged.size();
  md << "\n## Verdicts\n\nCases that passed (RC_PARAMS sets the count), or how many passed before the failure; "
     << "- where the property says nothing about the peer.\n\n| property |";
  for (const Subject* s : results.judged) md << " " << s->name << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < columns; ++i) md << "---|";
  md << "\n";
  for (std::size_t row = 0; row < results.verdicts.size(); row += columns) {
    md << "| `" << results.verdicts[row].property->name << "` |";
    for (std::size_t i = 0; i < columns; ++i) md << " " << verdict_cell(results.verdicts[row + i]) << " |";
    md << "\n";
  }
}

// Per subject: how close to lock its rotation stays within 1e-12 rad, its angles' ranges, what a user who takes
// them for canonical ones gets, and (checked by hand, peer_notes.cpp) the cause and what to do instead.
void per_peer_verdicts(std::ostream& md, const PeersResults& results) {
  md << "\n## Verdicts per peer\n\n"
     << "**Safe down to**: a sweep over the output's distance to lock 1 - |a_x| (peers/judging/near_lock_sweep.cpp): "
        "one "
     << "input per decade from 1e-1 to 1e-32, "
     << "4 directions of approach (output roll and yaw), both poles, the rotation "
     << "against the oracle; the smallest distance down to which every point from 1e-1 on is within "
     << sci(kSafeRotationError, 0) << " rad, and the worst error at any point closer to lock. "
     << "**Angles**: the ranges of the returned roll, pitch, yaw over the " << results.mixed_poses
     << " mixed poses, how many are outside the canonical ranges (roll, yaw in (-pi, pi], pitch in [-pi/2, pi/2]), "
     << "and, over the " << results.generic_poses << " generic poses, the largest |returned - canonical| of one "
     << "angle: what a user who reads the angles as canonical is off by (0 where they are the canonical ones). "
     << "`analytic` is ours, for scale.\n\n"
     << "In a sequence other than 'xyz' the sweep, the ranges and the oracle are in the peer's own sequence: the "
     << "distance to lock is 1 - |sin a2| (Tait-Bryan) or 1 - |cos a2| (proper Euler, both a2 -> 0 and a2 -> pi, "
     << "the two poles), roll, pitch, yaw are its a1, a2, a3, and a2's canonical range is [0, pi] for proper Euler.\n\n"
     << "| subject | sequence | safe down to 1 - \\|a_x\\| = | worst error below [rad] | roll | pitch | yaw | "
        "non-canonical (mixed) | off by, read as canonical [rad] |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const LockVerdict& v : results.lock_verdicts) {
    const AngleRanges& ranges = v.mixed_ranges;
    md << "| " << v.subject->name << " | '" << name_of(v.subject->sequence) << "' | " << safe_down_to_text(v.sweep)
       << " | " << worst_below_text(v.sweep) << " | " << range_text(ranges, 0) << " | " << range_text(ranges, 1)
       << " | " << range_text(ranges, 2) << " | " << ranges.non_canonical << " of " << ranges.cases << " ("
       << ranges.minus_pi << " only by a -pi) | " << sci(v.generic_ranges.max_angle_difference, 1) << " |\n";
  }
  std::vector<std::pair<const Subject*, const NearLockSweep*>> sweeps;
  for (const LockVerdict& v : results.lock_verdicts) sweeps.emplace_back(v.subject, &v.sweep);
  sweep_table(md, "The sweep to lock: rotation error by decade, max [rad]", sweeps);
  for (const LockVerdict& v : results.lock_verdicts) {
    md << "\n### " << v.subject->name << "\n\n";
    sweep_details(md, v.sweep);
    if (v.generic_ranges.max_angle_difference > kSafeRotationError)
      md << "- Read as canonical angles, off by " << sci(v.generic_ranges.max_angle_difference, 3)
         << " rad in one angle at t = `" << pose_text(v.generic_ranges.worst_input) << "` (its rotation is right).\n";
    if (const PeerNotes* notes = notes_for(v.subject->name)) {
      md << "- Cause (checked by hand, peers/README.md): " << notes->cause << "\n";
      md << "- What to do instead: " << notes->advice << "\n";
    }
  }
}

// (+): how close to the lock of t1 (+) t2 each subject's rotation stays within 1e-12 rad.
void compose_lock_verdicts(std::ostream& md, const ComposeResults& compose) {
  md << "\n## (+): verdicts per peer\n\n"
     << "**Safe down to**, for t1 (+) t2: the same sweep over the distance to lock 1 - |a_x| of the output t1 (+) t2 "
     << "(peers/judging/near_lock_sweep.cpp): one pair per decade from 1e-1 to 1e-32, 4 directions of approach (output "
     << "roll and yaw, each from its own generic t1, t2 the angles of R1^T R3), both poles, the rotation against the "
     << "oracle; the smallest distance down to which every point from 1e-1 on is within " << sci(kSafeRotationError, 0)
     << " rad, and the worst error at any point closer to lock. Only the peers that "
     << "provide a (+); `analytic` is ours, for scale.\n\n"
     << "| subject | safe down to 1 - \\|a_x\\| = | worst error below [rad] |\n|---|---|---|\n";
  std::vector<std::pair<const Subject*, const NearLockSweep*>> table;
  for (std::size_t i = 0; i < compose.composing.size(); ++i) {
    const NearLockSweep& sweep = compose.lock_sweeps[i];
    md << "| " << compose.composing[i]->name << " | " << safe_down_to_text(sweep) << " | " << worst_below_text(sweep)
       << " |\n";
    table.emplace_back(compose.composing[i], &sweep);
  }
  sweep_table(md, "The sweep to the lock of t1 (+) t2: rotation error by decade, max [rad]", table);
  for (std::size_t i = 0; i < compose.composing.size(); ++i) {
    md << "\n### " << compose.composing[i]->name << " (+)\n\n";
    sweep_details(md, compose.lock_sweeps[i]);
  }
}

void findings(std::ostream& md, const PeersResults& results) {
  md << "\n## Findings\n\nEach failure with its claim and the shrunk counterexample as the harness prints it "
     << "(the pose, then what the property logged on it).\n";
  int count = 0;
  for (const Verdict& v : results.verdicts) {
    if (!is_finding(v)) continue;
    ++count;
    md << "\n### `" << v.peer->name << "` fails `" << v.property->name << "`\n\n"
       << v.property->claim << ". Failed after " << v.outcome.successes << " passing cases.\n\n"
       << verify::code_block(v.outcome.counterexample.empty() ? v.outcome.message : v.outcome.counterexample);
  }
  if (count == 0) md << "\nNone: every peer passes every property that applies to it.\n";
}

void error_sizes(std::ostream& md, const PeersResults& results) {
  md << "\n## Size of the errors on generic poses\n\n"
     << results.generic_poses << " poses of the properties' generic generator (|pitch| <= " << props::kGenericMaxPitch
     << " rad at input and output, angles in [-pi, pi], seed " << results.seed << "), against the oracle.\n\n"
     << "| subject | rotation, max [u] | translation, max [u] | J Frobenius-relative, median | max | J by output "
        "block, max | non-finite |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < results.measured.size(); ++i) {
    const Subject* s = results.measured[i];
    const Accuracy& a = results.generic_accuracy[i];
    md << "| " << s->name << " | " << fixed(a.max_rotation_ulps) << " | " << fixed(a.max_translation_ulps) << " | ";
    if (s->has_jacobian)
      md << sci(verify::median(a.jacobian_frobenius)) << " | " << sci(a.max_jacobian_frobenius) << " | "
         << sci(a.max_jacobian_block);
    else
      md << "no J | no J | no J";
    md << " | " << a.non_finite << " |\n";
  }

  md << "\n## Size of the errors by distance to lock\n\n"
     << results.mixed_poses << " poses of the properties' mixed generator (`any_pose`, seed " << results.seed
     << "), against the oracle, by decade of the output's distance to lock 1 - |a_x| (verify/report/accuracy.cpp); "
     << "`analytic` is ours, for scale.\n\n";
  auto finite = [](const Accuracy& a) { return a.cases > a.non_finite; };
  auto rotation = [&](const Subject&, const Accuracy& a) {
    return finite(a) ? fixed(a.max_rotation_ulps) : std::string("-");
  };
  auto jacobian = [&](const Subject& s, const Accuracy& a) {
    if (!s.has_jacobian) return std::string("no J");
    return finite(a) ? sci(a.max_jacobian_block, 1) : std::string("-");
  };
  decade_table(md, "Rotation of the returned pose, max [u]", "geodesic angle to the exact rotation, / u.",
               results.measured, results.by_decade, rotation);
  decade_table(md, "Jacobian error by output block, max",
               "translation rows and angle rows each against their own norm (props/error_model.hpp); "
               "no J: a value-only peer.",
               results.measured, results.by_decade, jacobian);
  md << "The same poses with every input angle reduced to [-pi, pi] by remainder(angle, 2 pi) before the call (a "
     << "new exact input, its oracle recomputed): what is left without angles of many turns.\n\n";
  decade_table(md, "Rotation, max [u], angles reduced", "as above.", results.measured, results.reduced_by_decade,
               rotation);
  decade_table(md, "Jacobian error by output block, max, angles reduced", "as above.", results.measured,
               results.reduced_by_decade, jacobian);
  decade_table(md, "Non-finite results (of them flagged singular)",
               "a NaN or infinite entry in the pose or (for peers with one) the Jacobian.", results.measured,
               results.by_decade, [](const Subject&, const Accuracy& a) {
                 return std::to_string(a.non_finite) + " (" + std::to_string(a.singular) + ")";
               });
}

// (+): the errors against the oracle on generic pairs and, by decade of t1 (+) t2's distance to lock, on the
// properties' pair generator, with and without angles of many turns.
void compose_error_sizes(std::ostream& md, const ComposeResults& compose, std::uint64_t seed) {
  md << "\n## (+): size of the errors on generic pairs\n\n"
     << compose.generic_pairs << " pairs of the properties' generic poses (seed " << seed << "; t1 (+) t2 itself "
     << "may be anywhere, closest to lock here at 1 - |a_x| = " << sci(compose.closest_generic_pair, 1)
     << "), against the oracle.\n\n"
     << "| subject | rotation, max [u] | translation, max [u] | J1 by output block, max | J2 by output block, max "
        "| non-finite |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < compose.composing.size(); ++i) {
    const ComposeAccuracy& a = compose.generic_accuracy[i];
    md << "| " << compose.composing[i]->name << " | " << ulps_text(a.max_rotation_ulps) << " | "
       << ulps_text(a.max_translation_ulps) << " | ";
    if (compose.composing[i]->has_jacobian)
      md << sci(a.max_J1_block) << " | " << sci(a.max_J2_block);
    else
      md << "no J | no J";
    md << " | " << a.non_finite << " |\n";
  }

  md << "\n## (+): size of the errors by distance to lock\n\n"
     << compose.sampled_pairs << " pairs of the properties' pair generator (`compose_pair`, seed " << seed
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
  const std::vector<const Subject*>& composing = compose.composing;
  decade_table(md, "(+): rotation of the returned pose, max [u]", "geodesic angle to the exact rotation, / u.",
               composing, compose.by_decade, rotation);
  decade_table(md, "(+): J1 error by output block, max",
               "d(t1 (+) t2)/dt1, translation rows and angle rows each against their own norm "
               "(props/error_model.hpp); no J: a value-only peer.",
               composing, compose.by_decade, jacobian(&ComposeAccuracy::max_J1_block));
  decade_table(md, "(+): J2 error by output block, max", "the same for d(t1 (+) t2)/dt2.", composing, compose.by_decade,
               jacobian(&ComposeAccuracy::max_J2_block));
  md << "The same pairs with every input angle reduced to [-pi, pi] by remainder(angle, 2 pi) before the call (new "
     << "exact inputs, the oracle recomputed): what is left without angles of many turns.\n\n";
  decade_table(md, "(+): rotation, max [u], angles reduced", "as above.", composing, compose.reduced_by_decade,
               rotation);
  decade_table(md, "(+): J1 error by output block, max, angles reduced", "as above.", composing,
               compose.reduced_by_decade, jacobian(&ComposeAccuracy::max_J1_block));
  decade_table(md, "(+): J2 error by output block, max, angles reduced", "as above.", composing,
               compose.reduced_by_decade, jacobian(&ComposeAccuracy::max_J2_block));
  decade_table(md, "(+): non-finite results (of them flagged singular)",
               "a NaN or infinite entry in the pose or (for peers with one) J1 or J2.", composing, compose.by_decade,
               [](const Subject&, const ComposeAccuracy& a) {
                 return std::to_string(a.non_finite) + " (" + std::to_string(a.singular) + ")";
               });
}

// What changed since the baseline (a library upgrade), as information.
void baseline_changes(std::ostream& md, const BaselineComparison& baseline) {
  md << "\n## Changes since the baseline\n\n";
  switch (baseline.kind) {
    case BaselineComparison::Kind::recorded:
      md << "This run is the baseline (" << baseline.file.string() << ").\n";
      return;
    case BaselineComparison::Kind::not_compared:
      md << "Not compared (no --baseline).\n";
      return;
    case BaselineComparison::Kind::compared:
      break;
  }
  md << "Each peer's verdict on each property and the size of its errors on generic poses (and of its (+) "
     << "on generic pairs), against " << baseline.file.string() << ": information about the libraries (an upgrade "
     << "that fixed or broke something), never a failure.\n\n";
  if (baseline.changes.empty())
    md << "None.\n";
  else
    md << "| where | change |\n|---|---|\n";
  for (const verify::Finding& f : baseline.changes)
    md << "| " << f.subject << " | "
       << (f.kind == verify::Finding::Kind::regression    ? "worse: "
           : f.kind == verify::Finding::Kind::improvement ? "better: "
                                                          : "")
       << f.what << " |\n";
}

}  // namespace

std::string peers_markdown(const PeersResults& results, const BaselineComparison& baseline) {
  std::ostringstream md;
  header(md, results);
  peers_table(md, results);
  verdicts_table(md, results);
  per_peer_verdicts(md, results);
  if (results.compose) compose_lock_verdicts(md, *results.compose);
  findings(md, results);
  error_sizes(md, results);
  if (results.compose) compose_error_sizes(md, *results.compose, results.seed);
  baseline_changes(md, baseline);
  return md.str();
}

}  // namespace ominus::peer
