#include "properties.hpp"

#include <algorithm>
#include <cmath>

#include "error_model.hpp"
#include "generators.hpp"
#include "ominus/oracle.hpp"
#include "ominus/rotation.hpp"

namespace ominus::props {
namespace {

constexpr double u = kUnitRoundoff;

// cos(theta') of (-)t from the definition, independent of the subject: the
// norm of the first row of R.
double output_cos_pitch(const Pose& t) {
  const Rotation R = rotation_of(t);
  return std::hypot(R(0, 0), R(0, 1));
}

void inverse_matches_oracle(const Subject& s) {
  const Pose t = *generic_pose();
  Jacobian J;
  const PoseResult r = s.inverse(t, &J);
  const oracle::Inverse o = oracle::inverse(t);
  const double rotation = rotation_error(r.pose, o.pose);
  const double translation = translation_error(r.pose, o.pose, t.head<3>().norm());
  const double jacobian = relative_frobenius_error(J, o.J_inv_t);
  RC_LOG() << "rotation error " << rotation << " rad, translation error " << translation
           << " (relative), Jacobian error " << jacobian << " (Frobenius-relative), cos_pitch " << o.cos_pitch << "\n";
  RC_ASSERT(r.status == Status::ok);
  RC_ASSERT(rotation <= kRotationUlps * u);
  RC_ASSERT(translation <= kTranslationUlps * u);
  RC_ASSERT(std::abs(r.cos_pitch - o.cos_pitch) <= kRotationUlps * u);
  RC_ASSERT(jacobian <= jacobian_tolerance(o.cos_pitch));
}

// Two compositions of results each within the error model: twice its bounds.
void compose_with_inverse_is_identity(const Subject& s) {
  const Pose t = *generic_pose();
  const Pose inverse = s.inverse(t, nullptr).pose;
  const double scale = t.head<3>().norm();
  for (const PoseResult& r : {s.compose(t, inverse, nullptr, nullptr), s.compose(inverse, t, nullptr, nullptr)}) {
    const double rotation = rotation_error(r.pose, Pose::Zero());
    const double translation = translation_error(r.pose, Pose::Zero(), scale);
    RC_LOG() << "distance to identity: rotation " << rotation << " rad, translation " << translation << "\n";
    RC_ASSERT(rotation <= 2 * kRotationUlps * u);
    RC_ASSERT(translation <= 2 * kTranslationUlps * u);
  }
}

void inverse_is_an_involution(const Subject& s) {
  const Pose t = *generic_pose();
  const Pose twice = s.inverse(s.inverse(t, nullptr).pose, nullptr).pose;
  const double rotation = rotation_error(twice, t);
  const double translation = translation_error(twice, t, t.head<3>().norm());
  RC_LOG() << "(-)(-)t vs t: rotation " << rotation << " rad, translation " << translation << "\n";
  RC_ASSERT(rotation <= 2 * kRotationUlps * u);
  RC_ASSERT(translation <= 2 * kTranslationUlps * u);
}

// Chain rule on (-)(-)t = t: J(-)((-)t) J(-)(t) = I.  Each factor carries its
// own relative error (error_model.hpp), amplified by the other's norm.
void jacobian_of_inverse_is_involutive(const Subject& s) {
  const Pose t = *generic_pose();
  Jacobian J_t, J_inverse;
  const Pose inverse = s.inverse(t, &J_t).pose;
  s.inverse(inverse, &J_inverse);
  const double residual = (J_inverse * J_t - Jacobian::Identity()).norm();
  const double tolerance = J_inverse.norm() * J_t.norm() *
                           (jacobian_tolerance(output_cos_pitch(t)) + jacobian_tolerance(std::cos(t[kPitch])));
  RC_LOG() << "|J(-)((-)t) J(-)(t) - I|_F = " << residual << ", tolerance " << tolerance << "\n";
  RC_ASSERT(residual <= tolerance);
}

// t (+) (-)t = 0 for all t, differentiated: J1(+) + J2(+) J(-) = 0 at (t, (-)t).
void compose_and_inverse_jacobians_cancel(const Subject& s) {
  const Pose t = *generic_pose();
  Jacobian J_inverse, J1, J2;
  const Pose inverse = s.inverse(t, &J_inverse).pose;
  s.compose(t, inverse, &J1, &J2);
  const double residual = (J1 + J2 * J_inverse).norm();
  const double tolerance = 2 * jacobian_tolerance(output_cos_pitch(t)) * (J1.norm() + J2.norm() * J_inverse.norm());
  RC_LOG() << "|J1 + J2 J(-)|_F = " << residual << ", tolerance " << tolerance << "\n";
  RC_ASSERT(residual <= tolerance);
}

void compose_matches_oracle(const Subject& s) {
  const Pose t1 = *generic_pose();
  const Pose t2 = *generic_pose();
  Jacobian J1, J2;
  const PoseResult r = s.compose(t1, t2, &J1, &J2);
  const oracle::Compose o = oracle::compose(t1, t2);
  const double rotation = rotation_error(r.pose, o.pose);
  const double translation = translation_error(r.pose, o.pose, t1.head<3>().norm() + t2.head<3>().norm());
  const double jacobian1 = relative_frobenius_error(J1, o.J_compose_t1);
  const double jacobian2 = relative_frobenius_error(J2, o.J_compose_t2);
  RC_LOG() << "rotation " << rotation << " rad, translation " << translation << ", J1 " << jacobian1 << ", J2 "
           << jacobian2 << ", cos_pitch " << o.cos_pitch << "\n";
  RC_ASSERT(rotation <= 2 * kRotationUlps * u);
  RC_ASSERT(translation <= 2 * kTranslationUlps * u);
  RC_ASSERT(jacobian1 <= jacobian_tolerance(o.cos_pitch));
  RC_ASSERT(jacobian2 <= jacobian_tolerance(o.cos_pitch));
}

const std::vector<Property>& catalogue() {
  static const std::vector<Property> all = {
      {"inverse_matches_oracle",
       "(-)t and J(-) agree with the 113-bit oracle: rotation, translation, Jacobian (norm-wise)",
       inverse_matches_oracle,
       {"seed_as_printed", "jacobian_entry_flipped", "rotation_not_inverted", "translation_not_rotated", "yaw_offset"}},
      {"compose_with_inverse_is_identity",
       "t (+) (-)t = 0 and (-)t (+) t = 0",
       compose_with_inverse_is_identity,
       {"rotation_not_inverted", "translation_not_rotated", "yaw_offset"}},
      {"inverse_is_an_involution",
       "(-)(-)t = t, compared as rotation and translation",
       inverse_is_an_involution,
       {"yaw_offset"}},
      {"jacobian_of_inverse_is_involutive",
       "J(-)((-)t) J(-)(t) = I away from gimbal lock",
       jacobian_of_inverse_is_involutive,
       {"seed_as_printed", "jacobian_entry_flipped"}},
      {"compose_and_inverse_jacobians_cancel",
       "J1(+) + J2(+) J(-) = 0 at (t, (-)t)",
       compose_and_inverse_jacobians_cancel,
       {"seed_as_printed", "jacobian_entry_flipped", "compose_J1_entry_flipped", "compose_J2_entry_flipped"}},
      {"compose_matches_oracle",
       "t1 (+) t2, J1(+) and J2(+) agree with the 113-bit oracle",
       compose_matches_oracle,
       {"compose_J1_entry_flipped", "compose_J2_entry_flipped"}},
  };
  return all;
}

}  // namespace

std::span<const Property> properties() { return catalogue(); }

const Property* find_property(std::string_view name) {
  const auto& all = catalogue();
  const auto it = std::find_if(all.begin(), all.end(), [&](const Property& p) { return p.name == name; });
  return it == all.end() ? nullptr : &*it;
}

}  // namespace ominus::props
