#include "extreme_inputs.hpp"

#include <cmath>
#include <limits>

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

const char* kind_of(const Pose& t) {
  if (!t.allFinite()) return "non-finite";
  if (t.head<3>().cwiseAbs().maxCoeff() > kMaxTranslation) return "translation beyond 1e307";
  return "finite";
}

}  // namespace

rc::Gen<Pose> extreme_pose() {
  return rc::gen::apply(
      [](double x, double y, double z, double roll, double pitch, double yaw) {
        Pose t;
        t << x, y, z, roll, pitch, yaw;
        return t;
      },
      component(), component(), component(), component(), component(), component());
}

void extreme_inputs_follow_the_contract(const Subject& s) {
  const Pose t = *extreme_pose();
  const std::string kind = kind_of(t);
  RC_TAG(kind);
  Jacobian J;
  const PoseResult r = s.inverse(t, &J);
  RC_LOG() << kind << " input: status " << to_string(r.status) << ", cos_pitch " << r.cos_pitch << "\n";
  if (!t.allFinite()) {
    RC_ASSERT(r.status == Status::invalid_input);
    RC_ASSERT(r.pose.array().isNaN().all());
    RC_ASSERT(std::isnan(r.cos_pitch));
    RC_ASSERT(J.array().isNaN().all());
    return;
  }
  RC_ASSERT(r.status == Status::ok || r.status == Status::singular);
  // The rotation of (-)t exists for every finite input, whatever its size.
  RC_ASSERT(r.pose.tail<3>().allFinite());
  RC_ASSERT(has_canonical_angles(r.pose));
  RC_ASSERT(std::isfinite(r.cos_pitch) && r.cos_pitch >= 0 && r.cos_pitch <= 1);
  // (A value-only subject has no J to judge: Subject::has_jacobian.)
  if (r.status == Status::ok && s.has_jacobian) RC_ASSERT(J.bottomRows<3>().allFinite());
  // The translation part only where it is representable.
  if (kind == "finite") {
    RC_ASSERT(r.pose.head<3>().allFinite());
    if (r.status == Status::ok && s.has_jacobian) RC_ASSERT(J.topRows<3>().allFinite());
  }
}

}  // namespace ominus::props
