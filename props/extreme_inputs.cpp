#include "extreme_inputs.hpp"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>

#include "canonical.hpp"
#include "generators.hpp"

namespace ominus::props {
namespace {

using limits = std::numeric_limits<double>;

// +v or -v, shrinking toward +v.
rc::Gen<double> either_sign(rc::Gen<double> magnitude) {
  return rc::gen::apply([](double m, bool negative) { return negative ? -m : m; }, std::move(magnitude),
                        rc::gen::arbitrary<bool>());
}

// k * smallest subnormal, k up to 2^52: every subnormal.
rc::Gen<double> subnormal() {
  return either_sign(rc::gen::map(rc::gen::resize(100, rc::gen::inRange<std::int64_t>(1, std::int64_t{1} << 52)),
                                  [](std::int64_t k) { return static_cast<double>(k) * limits::denorm_min(); }));
}

// 1e300 .. 1e300 * 10^7, the scale where angle reduction and products overflow.
rc::Gen<double> huge() {
  return either_sign(rc::gen::map(symmetric_real(1), [](double f) { return 1e300 * std::pow(10.0, 7 * std::abs(f)); }));
}

rc::Gen<double> component() {
  return rc::gen::weightedOneOf<double>({
      {6, symmetric_real(10)},  // ordinary values: shrinking ends here
      {1, rc::gen::element(0.0, -0.0)},
      {2, subnormal()},
      {2, huge()},
      {1, either_sign(rc::gen::element(kMaxTranslation, limits::max()))},
      {1, either_sign(rc::gen::just(limits::infinity()))},
      {1, either_sign(rc::gen::just(limits::quiet_NaN()))},
  });
}

// The same without NaN and +-inf (one draw in seven is redrawn).
rc::Gen<double> finite_component() {
  return rc::gen::suchThat(component(), [](double v) { return std::isfinite(v); });
}

// +-1e300 .. the largest double: translations whose (+) may overflow.
rc::Gen<double> huge_translation() {
  return rc::gen::oneOf(huge(), either_sign(rc::gen::element(kMaxTranslation, limits::max())));
}

// A pose whose translation components and angles are drawn from these.
rc::Gen<Pose> pose_of(rc::Gen<double> (*translation)(), rc::Gen<double> (*angle)()) {
  return rc::gen::apply(
      [](double x, double y, double z, double roll, double pitch, double yaw) {
        Pose t;
        t << x, y, z, roll, pitch, yaw;
        return t;
      },
      translation(), translation(), translation(), angle(), angle(), angle());
}

rc::Gen<std::pair<Pose, Pose>> pair_of(rc::Gen<double> (*translation)(), rc::Gen<double> (*angle)()) {
  return rc::gen::pair(pose_of(translation, angle), pose_of(translation, angle));
}

// What the contract promises of the inputs of one call, as a coverage tag.
std::string kind_of(std::initializer_list<Pose> inputs) {
  for (const Pose& t : inputs)
    if (!t.allFinite()) return "non-finite";
  for (const Pose& t : inputs)
    if (t.head<3>().cwiseAbs().maxCoeff() > kMaxTranslation) return "translation beyond 1e307";
  return "finite";
}

// The contract on a result of (-) or (+) and the Jacobians asked for with it
// (J(-), or J1(+) and J2(+)), for inputs of that kind.  The output
// translation and the translation rows of J(-) and J1(+) grow with the
// translations (d p / d angles), so they are judged only where representable.
void assert_contract(const Subject& s, const std::string& kind, const PoseResult& r,
                     std::initializer_list<const Jacobian*> jacobians) {
  RC_LOG() << kind << " input: status " << to_string(r.status) << ", cos_pitch " << r.cos_pitch << "\n";
  if (kind == "non-finite") {
    RC_ASSERT(r.status == Status::invalid_input);
    RC_ASSERT(r.pose.array().isNaN().all());
    RC_ASSERT(std::isnan(r.cos_pitch));
    for (const Jacobian* J : jacobians) RC_ASSERT(J->array().isNaN().all());
    return;
  }
  RC_ASSERT(r.status == Status::ok || r.status == Status::singular);
  // The output rotation exists for every finite input, whatever its size.
  RC_ASSERT(r.pose.tail<3>().allFinite());
  RC_ASSERT(has_canonical_angles(r.pose, s.sequence));
  RC_ASSERT(std::isfinite(r.cos_pitch) && r.cos_pitch >= 0 && r.cos_pitch <= 1);
  // (A value-only subject has no J to judge: Subject::has_jacobian.)
  const bool judge_jacobians = r.status == Status::ok && s.has_jacobian;
  // J's angle rows grow as 1/c': representable where c' is a normal double
  // (a proper-Euler a2 can be subnormal; an 'xyz' c' from doubles never is).
  if (judge_jacobians && r.cos_pitch >= std::numeric_limits<double>::min())
    for (const Jacobian* J : jacobians) RC_ASSERT(J->bottomRows<3>().allFinite());
  if (kind == "finite") {
    RC_ASSERT(r.pose.head<3>().allFinite());
    if (judge_jacobians)
      for (const Jacobian* J : jacobians) RC_ASSERT(J->topRows<3>().allFinite());
  }
}

}  // namespace

rc::Gen<Pose> extreme_pose() { return pose_of(component, component); }

rc::Gen<std::pair<Pose, Pose>> extreme_pair() {
  return rc::gen::oneOf(pair_of(component, component), pair_of(finite_component, finite_component),
                        pair_of(huge_translation, finite_component));
}

void extreme_inputs_follow_the_contract(const Subject& s) {
  const Pose t = *extreme_pose();
  const std::string kind = kind_of({t});
  RC_TAG(kind);
  Jacobian J;
  assert_contract(s, kind, s.inverse(t, &J), {&J});
}

void extreme_inputs_follow_the_compose_contract(const Subject& s) {
  const auto [t1, t2] = *extreme_pair();
  const std::string kind = kind_of({t1, t2});
  RC_TAG(kind);
  Jacobian J1, J2;
  const PoseResult r = s.compose(t1, t2, &J1, &J2);
  assert_contract(s, kind, r, {&J1, &J2});
  // d p3 / d p2 = R1 and d p3 / d a2 = 0: bounded by 1 for any finite input,
  // so finite wherever J2 exists, even where p3 overflows.
  if (kind != "non-finite" && r.status == Status::ok && s.has_jacobian) RC_ASSERT(J2.topRows<3>().allFinite());
}

}  // namespace ominus::props
