#include "sequence_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "error_model.hpp"
#include "generators.hpp"
#include "ominus/oracle.hpp"
#include "ominus/sequence_reduction.hpp"
#include "sampling.hpp"

namespace ominus::peer {
namespace {

// What verify's accuracy adds for a value-only subject, with the rotation error in the subject's sequence.
void add(verify::Accuracy& a, const props::Subject& s, const Pose& t, const oracle::Inverse& truth,
         const PoseResult& r) {
  ++a.cases;
  if (r.status == Status::singular) ++a.singular;
  if (!r.pose.allFinite()) {
    ++a.non_finite;
    return;
  }
  const double u = props::kUnitRoundoff;
  const double rotation = props::rotation_error(r.pose, truth.pose, s.sequence);
  a.max_rotation_ulps = std::max(a.max_rotation_ulps, rotation / u);
  a.max_translation_ulps =
      std::max(a.max_translation_ulps, props::translation_error(r.pose, truth.pose, t.head<3>().norm()) / u);
  if (truth.cos_pitch >= s.accuracy.min_cos_pitch)
    a.max_rotation_claim_ratio =
        std::max(a.max_rotation_claim_ratio, rotation / s.accuracy.rotation_tolerance(truth.cos_pitch));
}

template <class Key>
void measure_into(const props::Subject& s, const verify::OracleSample& sample, Key key, verify::AccuracyByDecade& out) {
  if (s.has_jacobian)
    throw std::invalid_argument("measure_in_sequence: " + s.name + " has a Jacobian; only value-only peers here");
  for (std::size_t i = 0; i < sample.poses.size(); ++i)
    add(out[key(sample.truth[i])], s, sample.poses[i], sample.truth[i], s.inverse(sample.poses[i], nullptr));
}

}  // namespace

verify::OracleSample oracle_sample_in(Sequence sequence, const std::string& generator, std::size_t count,
                                      std::uint64_t seed) {
  if (sequence == kXyz) return verify::oracle_sample(generator, count, seed);
  verify::OracleSample sample;
  sample.poses =
      props::sample(generator == "generic" ? props::generic_pose(sequence) : props::any_pose(sequence), count, seed);
  for (const Pose& t : sample.poses) sample.truth.push_back(oracle::inverse(t, sequence));
  return sample;
}

verify::OracleSample moved_to(const verify::OracleSample& core_sample, Sequence sequence) {
  const detail::SequenceReduction r = detail::reduction_of(sequence);
  verify::OracleSample moved;
  for (const Pose& t : core_sample.poses) moved.poses.push_back(detail::from_core(r, t));
  for (const oracle::Inverse& o : core_sample.truth)
    moved.truth.push_back({detail::from_core(r, o.pose), detail::jacobian_from_core(r, o.J_inv_t), o.cos_pitch});
  return moved;
}

verify::OracleSample with_reduced_angles(const verify::OracleSample& sample, Sequence sequence) {
  verify::OracleSample reduced;
  for (Pose t : sample.poses) {
    for (int i = kRoll; i <= kYaw; ++i) t[i] = std::remainder(t[i], 2 * std::numbers::pi);
    reduced.poses.push_back(t);
    reduced.truth.push_back(sequence == kXyz ? oracle::inverse(t) : oracle::inverse(t, sequence));
  }
  return reduced;
}

verify::Accuracy measure_in_sequence(const props::Subject& subject, const verify::OracleSample& sample) {
  if (subject.sequence == kXyz) return verify::measure(subject, sample);
  verify::AccuracyByDecade one;
  measure_into(
      subject, sample, [](const oracle::Inverse&) { return 0; }, one);
  return one[0];
}

verify::AccuracyByDecade measure_by_decade_in_sequence(const props::Subject& subject,
                                                       const verify::OracleSample& sample) {
  if (subject.sequence == kXyz) return verify::measure_by_decade(subject, sample);
  verify::AccuracyByDecade by_decade;
  measure_into(
      subject, sample, [](const oracle::Inverse& o) { return verify::decade_of(o.cos_pitch); }, by_decade);
  return by_decade;
}

}  // namespace ominus::peer
