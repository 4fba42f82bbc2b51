#include "report/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "error_model.hpp"
#include "generators.hpp"
#include "report/decade_table.hpp"
#include "report/report_format.hpp"
#include "sampling.hpp"

namespace ominus::verify {
namespace {

// A subject without a Jacobian (a value-only peer) has its pose measured, its J fields left at 0.
void add(Accuracy& a, const props::Subject& s, const Pose& t, const oracle::Inverse& truth, const PoseResult& r,
         const Jacobian& J) {
  const AccuracyClaim& claim = s.accuracy;
  ++a.cases;
  if (r.status == Status::singular) ++a.singular;
  if (!r.pose.allFinite() || (s.has_jacobian && !J.allFinite())) {
    ++a.non_finite;
    return;
  }
  const double u = props::kUnitRoundoff;
  const double rotation = props::rotation_error(r.pose, truth.pose, s.sequence);
  a.max_rotation_ulps = std::max(a.max_rotation_ulps, rotation / u);
  a.max_translation_ulps =
      std::max(a.max_translation_ulps, props::translation_error(r.pose, truth.pose, t.head<3>().norm()) / u);
  if (truth.cos_pitch >= claim.min_cos_pitch)
    a.max_rotation_claim_ratio =
        std::max(a.max_rotation_claim_ratio, rotation / claim.rotation_tolerance(truth.cos_pitch));
  if (!s.has_jacobian) return;
  const double block = props::relative_jacobian_error(J, truth.J_inv_t, t.head<3>().norm());
  const double frobenius = props::relative_frobenius_error(J, truth.J_inv_t);
  a.max_jacobian_block = std::max(a.max_jacobian_block, block);
  a.max_jacobian_frobenius = std::max(a.max_jacobian_frobenius, frobenius);
  a.jacobian_frobenius.push_back(frobenius);
  a.max_jacobian_condition_units =
      std::max(a.max_jacobian_condition_units, block / (props::jacobian_condition(t, truth.cos_pitch) * u));
  if (truth.cos_pitch >= claim.min_cos_pitch)
    a.max_jacobian_claim_ratio =
        std::max(a.max_jacobian_claim_ratio, block / claim.jacobian_tolerance(truth.cos_pitch));
}

template <class Key>
void measure_into(const props::Subject& subject, const OracleSample& sample, Key key,
                  std::map<int, Accuracy, std::greater<>>& out) {
  for (std::size_t i = 0; i < sample.poses.size(); ++i) {
    Jacobian J;
    const PoseResult r = subject.inverse(sample.poses[i], &J);
    add(out[key(sample.truth[i])], subject, sample.poses[i], sample.truth[i], r, J);
  }
}

}  // namespace

int decade_of(double cos_pitch) {
  const double d = props::lock_distance(cos_pitch);
  if (d <= 0) return -400;  // exactly at lock
  return std::min(-1, static_cast<int>(std::floor(std::log10(d))));
}

std::string decade_label(int decade) {
  if (decade == -1) return ">= 1e-1";
  if (decade == -400) return "0";
  return "[1e" + std::to_string(decade) + ", 1e" + std::to_string(decade + 1) + ")";
}

OracleSample oracle_sample(const std::string& generator, std::size_t count, std::uint64_t seed) {
  OracleSample sample;
  sample.poses = props::sample(generator == "generic" ? props::generic_pose() : props::any_pose(), count, seed);
  for (const Pose& t : sample.poses) sample.truth.push_back(oracle::inverse(t));
  return sample;
}

Accuracy measure(const props::Subject& subject, const OracleSample& sample) {
  std::map<int, Accuracy, std::greater<>> one;
  measure_into(
      subject, sample, [](const oracle::Inverse&) { return 0; }, one);
  return one[0];
}

AccuracyByDecade measure_by_decade(const props::Subject& subject, const OracleSample& sample) {
  AccuracyByDecade by_decade;
  measure_into(
      subject, sample, [](const oracle::Inverse& o) { return decade_of(o.cos_pitch); }, by_decade);
  return by_decade;
}

AccuracyBySubject measure_by_decade(const std::vector<props::Subject>& subjects, const OracleSample& sample) {
  AccuracyBySubject measured;
  for (const props::Subject& s : subjects) measured.emplace_back(s.name, measure_by_decade(s, sample));
  return measured;
}

std::string accuracy_markdown(const AccuracyBySubject& measured, const OracleSample& sample, std::uint64_t seed) {
  std::map<int, int, std::greater<>> cases;  // which decades occur, and how often
  for (const oracle::Inverse& o : sample.truth) ++cases[decade_of(o.cos_pitch)];

  std::ostringstream md;
  md << "# Accuracy next to gimbal lock\n\n"
     << "Generated " << now_utc() << " by `ominus report` on " << machine_description() << ".\n\n"
     << sample.poses.size() << " poses from the properties' mixed generator (`any_pose`, seed " << seed
     << ": next to the output's lock from every direction, on the lock families, at the input's own lock, generic, "
     << "tiny angles; translations from 1e-300 to 1e12; angles wrapped by up to 1e6 turns), each compared with the "
     << "oracle. Rows: decades of the output's distance to lock 1 - |a_x| = 1 - |sin(theta')|. "
     << "Condition number of J with respect to relative input perturbations: "
     << "kappa = (1 + |psi| + |theta| + |phi|) / cos(theta'); u = 2^-53.\n\n";

  using Cell = std::function<std::string(const Accuracy&)>;
  auto table = [&](const std::string& title, const std::string& note, Cell cell) {
    decade_table(md, title, note, cases, measured, cell);
  };
  auto finite_cases = [](const Accuracy& a) { return a.cases > a.non_finite; };
  table("Jacobian error in units of kappa u",
        "max over the decade of the Jacobian error (translation rows and angle rows each against their own norm, "
        "props/error_model.hpp) / (kappa u). Below 1: more accurate than the "
        "problem's conditioning requires (possible because inputs are exact doubles); far above 1: the formula "
        "loses accuracy the problem does not.",
        [&](const Accuracy& a) { return finite_cases(a) ? sci(a.max_jacobian_condition_units, 1) : "-"; });
  table("Jacobian, Frobenius-relative error", "max over the decade of |dJ|_F / |J|_F.",
        [&](const Accuracy& a) { return finite_cases(a) ? sci(a.max_jacobian_frobenius, 1) : "-"; });
  table("Jacobian error by output block",
        "max over the decade of the larger of |dJ_t|_F / max(|J_t|_F, 1 + |p|) (translation rows) and "
        "|dJ_a|_F / |J_a|_F (angle rows).",
        [&](const Accuracy& a) { return finite_cases(a) ? sci(a.max_jacobian_block, 1) : "-"; });
  table("Rotation of the returned pose, in u", "max geodesic angle between the returned and the exact rotation, / u.",
        [&](const Accuracy& a) { return finite_cases(a) ? fixed(a.max_rotation_ulps, 1) : "-"; });
  table("Jacobian error / claimed tolerance",
        "max over the decade of the Jacobian error (by output block) divided by the implementation's own claim (<= 1 "
        "wherever the "
        "claim holds; - outside the claimed domain).",
        [&](const Accuracy& a) { return a.max_jacobian_claim_ratio > 0 ? sci(a.max_jacobian_claim_ratio, 1) : "-"; });
  table("Rotation error / claimed tolerance", "the same for the rotation of the returned pose.",
        [&](const Accuracy& a) { return a.max_rotation_claim_ratio > 0 ? sci(a.max_rotation_claim_ratio, 1) : "-"; });
  table("Non-finite results (of them flagged singular)",
        "results with a NaN or infinite entry in the pose or the Jacobian; in parentheses those whose status said "
        "singular.",
        [](const Accuracy& a) { return std::to_string(a.non_finite) + " (" + std::to_string(a.singular) + ")"; });
  return md.str();
}

}  // namespace ominus::verify
