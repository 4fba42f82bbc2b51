#include "measure_peers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "generators.hpp"
#include "judging.hpp"
#include "peers.hpp"
#include "report/report_format.hpp"
#include "sampling.hpp"

namespace ominus::peer {
namespace {

using props::Property;
using props::Subject;
using verify::ComposeAccuracy;
using verify::ComposeAccuracyByDecade;
using verify::ComposeSample;
using verify::OracleSample;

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

// n pairs of generic poses (both far from their own lock; t1 (+) t2 may be anywhere), with the oracle's results.
ComposeSample generic_pairs(std::size_t count, std::uint64_t seed) {
  ComposeSample sample;
  sample.pairs = props::sample(rc::gen::pair(props::generic_pose(), props::generic_pose()), count, seed);
  for (const auto& [t1, t2] : sample.pairs) sample.truth.push_back(oracle::compose(t1, t2));
  return sample;
}

// The implementation behind a subject: a peer, or one of the registry (analytic, for scale).
const Implementation* implementation_named(std::string_view name) {
  for (const Implementation* p : peers())
    if (p->name == name) return p;
  return find_implementation(name);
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

std::vector<Verdict> judge(const std::vector<const Subject*>& judged, std::uint64_t seed) {
  std::vector<Verdict> verdicts;
  for (const Property& p : props::properties())
    for (const Subject* s : judged) {
      Verdict v{&p, s, not_applicable(p, *s), {}};
      // A peer's failure is a finding reported here, not a failure to replay from RapidCheck's summary.
      if (!v.not_applicable) v.outcome = props::run_property(p, *s, {.seed = seed, .failure_is_expected = true});
      verdicts.push_back(std::move(v));
    }
  return verdicts;
}

// Per subject: its sweep to lock and the ranges of its angles.
std::vector<LockVerdict> lock_verdicts(const std::vector<const Subject*>& measured, const OracleSample& generic,
                                       const OracleSample& mixed) {
  std::vector<Pose> generic_truth, mixed_truth;
  for (const oracle::Inverse& e : generic.truth) generic_truth.push_back(e.pose);
  for (const oracle::Inverse& e : mixed.truth) mixed_truth.push_back(e.pose);
  std::vector<LockVerdict> verdicts;
  for (const Subject* s : measured) {
    const Implementation& impl = *implementation_named(s->name);
    AngleRanges mixed_ranges = angle_ranges(impl, mixed.poses, mixed_truth);
    NearLockSweep sweep = sweep_lock(impl);
    verdicts.push_back(
        {s, std::move(sweep), std::move(mixed_ranges), angle_ranges(impl, generic.poses, generic_truth)});
  }
  return verdicts;
}

// (+): the sweeps to the lock of t1 (+) t2, and the errors against the oracle on generic pairs and, by decade of
// t1 (+) t2's distance to lock, on the properties' pair generator, with and without angles of many turns.
ComposeResults measure_compose(std::vector<const Subject*> composing, std::uint64_t seed, std::size_t samples,
                               std::ostream& progress) {
  ComposeResults results;
  results.composing = std::move(composing);
  progress << "ominus peers: (+) sweep to lock\n";
  for (const Subject* s : results.composing)
    results.lock_sweeps.push_back(sweep_compose_lock(*implementation_named(s->name)));

  progress << "ominus peers: (+) oracle on " << samples << " generic pairs and twice " << samples
           << " of the pair generator\n";
  const ComposeSample generic = generic_pairs(samples, seed);
  results.generic_pairs = generic.pairs.size();
  for (const oracle::Compose& o : generic.truth)
    results.closest_generic_pair = std::min(results.closest_generic_pair, props::lock_distance(o.cos_pitch));
  for (const ComposeAccuracyByDecade& r : measure_compose(results.composing, generic))
    results.generic_accuracy.push_back(overall(r));

  const ComposeSample sample = verify::compose_oracle_sample(samples, seed);
  results.sampled_pairs = sample.pairs.size();
  results.by_decade = measure_compose(results.composing, sample);
  results.reduced_by_decade = measure_compose(results.composing, with_reduced_angles(sample));
  return results;
}

}  // namespace

PeersResults measure_peers(std::uint64_t seed, std::size_t samples, std::ostream& progress) {
  PeersResults results;
  results.seed = seed;
  results.machine = verify::machine_description();
  results.libraries = peer_libraries();
  results.peers.assign(peers().begin(), peers().end());
  for (const Subject& s : peer_subjects()) results.judged.push_back(&s);

  progress << "ominus peers: " << results.judged.size() << " peers, every property with seed " << seed << "\n";
  results.verdicts = judge(results.judged, seed);

  progress << "ominus peers: oracle on " << samples << " generic and twice " << samples << " mixed poses\n";
  const OracleSample generic = verify::oracle_sample("generic", samples, seed);
  const OracleSample mixed = verify::oracle_sample("any", samples, seed);
  const OracleSample reduced = with_reduced_angles(mixed);
  results.generic_poses = generic.poses.size();
  results.mixed_poses = mixed.poses.size();
  for (const Subject& s : props::registered_subjects())
    if (s.name == "analytic") results.measured.push_back(&s);  // ours, for scale
  results.measured.insert(results.measured.end(), results.judged.begin(), results.judged.end());
  for (const Subject* s : results.measured) {
    results.by_decade.push_back(verify::measure_by_decade(*s, mixed));
    results.reduced_by_decade.push_back(verify::measure_by_decade(*s, reduced));
    results.generic_accuracy.push_back(verify::measure(*s, generic));
  }

  progress << "ominus peers: sweep to lock and angle ranges\n";
  results.lock_verdicts = lock_verdicts(results.measured, generic, mixed);

  std::vector<const Subject*> composing;  // (+): analytic, for scale, and the peers that provide one
  for (const Subject* s : results.measured)
    if (s->provides_compose) composing.push_back(s);
  const bool peers_compose = composing.size() > 1 || (composing.size() == 1 && composing.front()->name != "analytic");
  if (peers_compose) results.compose = measure_compose(std::move(composing), seed, samples, progress);
  return results;
}

}  // namespace ominus::peer
