#include "report/compose_accuracy.hpp"

#include <algorithm>
#include <functional>
#include <sstream>

#include "error_model.hpp"
#include "generators.hpp"
#include "report/accuracy.hpp"
#include "report/decade_table.hpp"
#include "report/report_format.hpp"
#include "sampling.hpp"

namespace ominus::verify {
namespace {

void add(ComposeAccuracy& a, const props::Subject& s, const std::pair<Pose, Pose>& pair, const oracle::Compose& truth) {
  const auto& [t1, t2] = pair;
  Jacobian J1, J2;
  const PoseResult r = s.compose(t1, t2, &J1, &J2);
  ++a.cases;
  if (r.status == Status::singular) ++a.singular;
  if (!r.pose.allFinite() || (s.has_jacobian && !(J1.allFinite() && J2.allFinite()))) {
    ++a.non_finite;
    return;
  }
  const AccuracyClaim& claim = s.compose_accuracy;
  const bool claimed = truth.cos_pitch >= claim.min_cos_pitch;
  const double u = props::kUnitRoundoff, scale = t1.head<3>().norm() + t2.head<3>().norm();
  const double rotation = props::rotation_error(r.pose, truth.pose, s.sequence);
  a.max_rotation_ulps = std::max(a.max_rotation_ulps, rotation / u);
  a.max_translation_ulps = std::max(a.max_translation_ulps, props::translation_error(r.pose, truth.pose, scale) / u);
  if (claimed)
    a.max_rotation_claim_ratio = std::max(a.max_rotation_claim_ratio, rotation / claim.rotation_tolerance(truth.cos_pitch));
  if (!s.has_jacobian) return;
  const double j1 = props::relative_jacobian_error(J1, truth.J_compose_t1, scale);
  const double j2 = props::relative_jacobian_error(J2, truth.J_compose_t2, scale);
  a.max_J1_block = std::max(a.max_J1_block, j1);
  a.max_J2_block = std::max(a.max_J2_block, j2);
  if (claimed)
    a.max_jacobian_claim_ratio =
        std::max(a.max_jacobian_claim_ratio, std::max(j1, j2) / claim.jacobian_tolerance(truth.cos_pitch));
}

}  // namespace

ComposeSample compose_oracle_sample(std::size_t count, std::uint64_t seed) {
  ComposeSample sample;
  sample.pairs = props::sample(props::compose_pair(), count, seed);
  sample.truth.reserve(count);
  for (const auto& [t1, t2] : sample.pairs) sample.truth.push_back(oracle::compose(t1, t2));
  return sample;
}

ComposeAccuracyBySubject measure_compose_by_decade(const std::vector<props::Subject>& subjects,
                                                   const ComposeSample& sample) {
  ComposeAccuracyBySubject measured;
  for (const props::Subject& s : subjects) {
    if (!s.provides_compose) continue;
    ComposeAccuracyByDecade by_decade;
    for (std::size_t i = 0; i < sample.pairs.size(); ++i)
      add(by_decade[decade_of(sample.truth[i].cos_pitch)], s, sample.pairs[i], sample.truth[i]);
    measured.emplace_back(s.name, std::move(by_decade));
  }
  return measured;
}

std::string compose_accuracy_markdown(const ComposeAccuracyBySubject& measured, const ComposeSample& sample,
                                      std::uint64_t seed) {
  std::map<int, int, std::greater<>> cases;
  for (const oracle::Compose& o : sample.truth) ++cases[decade_of(o.cos_pitch)];
  std::ostringstream md;
  md << "# Accuracy of (+) next to the output's gimbal lock\n\n"
     << sample.pairs.size() << " pairs from the properties' pair generator (`compose_pair`, seed " << seed
     << ": t1 (+) t2 next to its lock at both poles from every direction, down to the limit of doubles, inputs at "
        "their own lock, near-inverse pairs, generic pairs), each compared with the oracle. Rows: decades of the "
        "output's distance to lock 1 - |a_x| of t1 (+) t2. Only the implementations that provide their own (+).\n\n";
  using Cell = std::function<std::string(const ComposeAccuracy&)>;
  auto table = [&](const std::string& title, const std::string& note, Cell cell) {
    decade_table(md, title, note, cases, measured, cell);
  };
  auto finite = [](const ComposeAccuracy& a) { return a.cases > a.non_finite; };
  table("(+): rotation of the returned pose, in u", "max geodesic angle between the returned and the exact rotation, / u.",
        [&](const ComposeAccuracy& a) { return finite(a) ? ulps_text(a.max_rotation_ulps) : "-"; });
  table("(+): J1 error by output block",
        "max over the decade of the larger of the translation rows' and the angle rows' relative errors of "
        "d(t1 (+) t2)/dt1 (props/error_model.hpp).",
        [&](const ComposeAccuracy& a) { return finite(a) ? sci(a.max_J1_block, 1) : "-"; });
  table("(+): J2 error by output block", "the same for d(t1 (+) t2)/dt2.",
        [&](const ComposeAccuracy& a) { return finite(a) ? sci(a.max_J2_block, 1) : "-"; });
  table("(+): translation, in u", "max |dp3| / (u (|p1| + |p2|)).",
        [&](const ComposeAccuracy& a) { return finite(a) ? ulps_text(a.max_translation_ulps) : "-"; });
  table("(+): error / claimed tolerance",
        "the larger of rotation and J (J1, J2) errors, each divided by the implementation's claim for (+) (<= 1 "
        "wherever the claim holds; - outside the claimed domain).",
        [](const ComposeAccuracy& a) {
          const double worst = std::max(a.max_rotation_claim_ratio, a.max_jacobian_claim_ratio);
          return worst > 0 ? sci(worst, 1) : std::string("-");
        });
  table("(+): non-finite results (of them flagged singular)",
        "results with a NaN or infinite entry in the pose, J1 or J2; in parentheses those whose status said singular.",
        [](const ComposeAccuracy& a) { return std::to_string(a.non_finite) + " (" + std::to_string(a.singular) + ")"; });
  return md.str();
}

}  // namespace ominus::verify
