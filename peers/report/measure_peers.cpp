#include "measure_peers.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <utility>

#include "generators.hpp"
#include "judging.hpp"
#include "ominus/sequence_reduction.hpp"
#include "peers.hpp"
#include "report/report_format.hpp"
#include "sampling.hpp"
#include "sequence_accuracy.hpp"

namespace ominus::peer {
namespace {

using props::Property;
using props::Subject;
using verify::ComposeAccuracy;
using verify::ComposeAccuracyByDecade;
using verify::ComposeSample;
using verify::OracleSample;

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
  for (const Implementation* p : all_peers())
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

// The oracle's poses of one sequence: generic, mixed, and the mixed with their angles reduced.
struct SequenceSamples {
  OracleSample generic, mixed, reduced;
  std::vector<Pose> generic_truth, mixed_truth;  // the canonical outputs alone, for angle_ranges
};

// Per sequence, made once and shared by the subjects in it: the poses of its core (extrinsic 'xyz' or 'zyz',
// drawn with the same seed), moved to the sequence.
class SamplesBySequence {
 public:
  SamplesBySequence(std::uint64_t seed, std::size_t samples) : seed_(seed), samples_(samples) {}
  const SequenceSamples& of(Sequence sequence) {
    for (const auto& [s, samples] : made_)
      if (s == sequence) return samples;
    const detail::SequenceReduction r = detail::reduction_of(sequence);
    const Sequence core = detail::core_of(r);
    if (sequence != core) {  // the core's poses and oracle, moved exactly
      const SequenceSamples& in_core = of(core);
      SequenceSamples& made = made_.emplace_back(sequence, SequenceSamples{}).second;
      made.generic = moved_to(in_core.generic, sequence);
      made.mixed = moved_to(in_core.mixed, sequence);
      made.reduced = moved_to(in_core.reduced, sequence);
      return with_truths(made);
    }
    SequenceSamples& made = made_.emplace_back(sequence, SequenceSamples{}).second;
    made.generic = oracle_sample_in(sequence, "generic", samples_, seed_);
    made.mixed = oracle_sample_in(sequence, "any", samples_, seed_);
    made.reduced = peer::with_reduced_angles(made.mixed, sequence);
    return with_truths(made);
  }

 private:
  static const SequenceSamples& with_truths(SequenceSamples& made) {
    for (const oracle::Inverse& e : made.generic.truth) made.generic_truth.push_back(e.pose);
    for (const oracle::Inverse& e : made.mixed.truth) made.mixed_truth.push_back(e.pose);
    return made;
  }
  std::uint64_t seed_;
  std::size_t samples_;
  std::deque<std::pair<Sequence, SequenceSamples>> made_;  // a deque: references stay valid
};

// Per subject: its sweep to lock and the ranges of its angles, in its sequence.
std::vector<LockVerdict> lock_verdicts(const std::vector<const Subject*>& measured, SamplesBySequence& samples) {
  std::vector<LockVerdict> verdicts;
  for (const Subject* s : measured) {
    const Implementation& impl = *implementation_named(s->name);
    const SequenceSamples& in = samples.of(impl.sequence);
    AngleRanges mixed_ranges = angle_ranges(impl, in.mixed.poses, in.mixed_truth);
    NearLockSweep sweep = sweep_lock(impl);
    verdicts.push_back(
        {s, std::move(sweep), std::move(mixed_ranges), angle_ranges(impl, in.generic.poses, in.generic_truth)});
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
  results.peers.assign(all_peers().begin(), all_peers().end());
  for (const Subject& s : peer_subjects()) results.judged.push_back(&s);

  progress << "ominus peers: " << results.judged.size() << " peers, every property with seed " << seed << "\n";
  results.verdicts = judge(results.judged, seed);

  progress << "ominus peers: oracle on " << samples << " generic and twice " << samples
           << " mixed poses in each peer's sequence\n";
  SamplesBySequence by_sequence(seed, samples);
  const SequenceSamples& xyz = by_sequence.of(kXyz);
  results.generic_poses = xyz.generic.poses.size();
  results.mixed_poses = xyz.mixed.poses.size();
  for (const Subject& s : props::registered_subjects())
    if (s.name == "analytic") results.measured.push_back(&s);  // ours, for scale
  results.measured.insert(results.measured.end(), results.judged.begin(), results.judged.end());
  for (const Subject* s : results.measured) {
    const SequenceSamples& in = by_sequence.of(s->sequence);
    results.by_decade.push_back(measure_by_decade_in_sequence(*s, in.mixed));
    results.reduced_by_decade.push_back(measure_by_decade_in_sequence(*s, in.reduced));
    results.generic_accuracy.push_back(measure_in_sequence(*s, in.generic));
  }

  progress << "ominus peers: sweep to lock and angle ranges\n";
  results.lock_verdicts = lock_verdicts(results.measured, by_sequence);

  std::vector<const Subject*> composing;  // (+): analytic, for scale, and the peers that provide one
  for (const Subject* s : results.measured)
    if (s->provides_compose) composing.push_back(s);
  const bool peers_compose = composing.size() > 1 || (composing.size() == 1 && composing.front()->name != "analytic");
  if (peers_compose) results.compose = measure_compose(std::move(composing), seed, samples, progress);
  return results;
}

}  // namespace ominus::peer
