#include "properties.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <vector>

#include "canonical.hpp"
#include "error_model.hpp"
#include "extreme_inputs.hpp"
#include "generators.hpp"
#include "ominus/oracle.hpp"
#include "ominus/rotation.hpp"
#include "sequence_terms.hpp"

namespace ominus::props {
namespace {

constexpr double u = kUnitRoundoff;

// Inside the claimed domain, and off the exact lock, where J does not exist
// (reached exactly in proper-Euler sequences: a2 = 0).
bool in_domain(const Subject& s, double cos_pitch) { return cos_pitch > 0 && cos_pitch >= s.accuracy.min_cos_pitch; }

// The pose, its oracle, and the coverage tag every oracle property records.
struct Case {
  Pose t;
  oracle::Inverse truth;
};

Case draw_case(const Subject& s) {
  Case c{*any_pose(s.sequence), {}};
  c.truth = oracle::inverse(c.t, s.sequence);
  RC_TAG(lock_decade_tag(c.truth.cos_pitch));
  return c;
}

// r (and J, when not null) judged against the oracle's truth for t, under s's claim.
void assert_matches_oracle(const Subject& s, const Pose& t, const oracle::Inverse& truth, const PoseResult& r,
                           const Jacobian* J) {
  const double cp = truth.cos_pitch;
  const double rotation = rotation_error(r.pose, truth.pose, s.sequence);
  const double translation = translation_error(r.pose, truth.pose, t.head<3>().norm());
  const double jacobian = J != nullptr ? relative_jacobian_error(*J, truth.J_inv_t, t.head<3>().norm()) : 0;
  RC_LOG() << "c' = " << cp << ": rotation error " << rotation << " rad (tolerance "
           << s.accuracy.rotation_tolerance(cp) << "), translation " << translation << " relative, Jacobian "
           << jacobian << " by output block (tolerance " << s.accuracy.jacobian_tolerance(cp) << ")\n";
  RC_ASSERT(r.status == Status::ok);
  RC_ASSERT(rotation <= s.accuracy.rotation_tolerance(cp));
  RC_ASSERT(translation <= kTranslationUlps * u);
  RC_ASSERT(std::abs(r.cos_pitch - cp) <= s.accuracy.rotation_tolerance(cp));
  if (s.has_jacobian && J != nullptr) RC_ASSERT(jacobian <= s.accuracy.jacobian_tolerance(cp));
}

void inverse_matches_oracle(const Subject& s) {
  const Case c = draw_case(s);
  RC_PRE(in_domain(s, c.truth.cos_pitch));
  Jacobian J;
  const PoseResult r = s.inverse(c.t, &J);
  assert_matches_oracle(s, c.t, c.truth, r, &J);
}

// The batch entry judged as the scalar entry is, pose by pose, with J and
// without: on batches of 1 to 19 poses (two vectors of 8 lanes and every
// tail) from the mixed generator, so that an implementation's own kernel
// (simd's) meets poses next to and at lock in every lane.
void batch_entry_matches_oracle(const Subject& s) {
  const int length = *rc::gen::inRange(1, 20);
  const std::vector<Pose> poses =
      *rc::gen::container<std::vector<Pose>>(static_cast<std::size_t>(length), any_pose(s.sequence));
  std::vector<PoseResult> out(poses.size()), out_pose_only(poses.size());
  std::vector<Jacobian> J(poses.size());
  inverse_many(s, poses, out, J);
  inverse_many(s, poses, out_pose_only, {});
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const oracle::Inverse truth = oracle::inverse(poses[i], s.sequence);
    if (!in_domain(s, truth.cos_pitch)) continue;
    RC_LOG() << "pose " << i << " of " << poses.size() << "\n";
    assert_matches_oracle(s, poses[i], truth, out[i], &J[i]);
    assert_matches_oracle(s, poses[i], truth, out_pose_only[i], nullptr);
  }
}

// The contract of docs/design.md §2, everywhere (inside the claimed domain or not).
void singularity_contract(const Subject& s) {
  const Case c = draw_case(s);
  Jacobian J;
  const PoseResult r = s.inverse(c.t, &J);
  RC_LOG() << "status " << to_string(r.status) << ", cos_pitch " << r.cos_pitch << " (oracle " << c.truth.cos_pitch
           << ")\n";
  RC_ASSERT(r.pose.allFinite());
  RC_ASSERT(r.status != Status::invalid_input);
  RC_ASSERT(has_canonical_angles(r.pose, s.sequence));
  RC_ASSERT(std::isfinite(r.cos_pitch) && r.cos_pitch >= 0 && r.cos_pitch <= 1);
  if (r.status == Status::ok && s.has_jacobian) RC_ASSERT(J.allFinite());
  // Singular only where the implementation said its claims end.
  if (in_domain(s, c.truth.cos_pitch)) RC_ASSERT(r.status == Status::ok);
}

// Two compositions of results each within their claims.
void compose_with_inverse_is_identity(const Subject& s) {
  const Case c = draw_case(s);
  RC_PRE(in_domain(s, c.truth.cos_pitch));
  const Pose inverse = s.inverse(c.t, nullptr).pose;
  const double scale = c.t.head<3>().norm();
  // A rotation error of (-)t moves (-)t (+) t's translation by as much, relative to |p|.
  const double rotation_tolerance = 2 * (s.accuracy.rotation_tolerance(c.truth.cos_pitch) + kComposeUlps * u);
  const double translation_tolerance = 2 * kTranslationUlps * u + rotation_tolerance;
  for (const PoseResult& r : {s.compose(c.t, inverse, nullptr, nullptr), s.compose(inverse, c.t, nullptr, nullptr)}) {
    const double rotation = rotation_error(r.pose, Pose::Zero(), s.sequence);
    const double translation = translation_error(r.pose, Pose::Zero(), scale);
    RC_LOG() << "distance to identity: rotation " << rotation << " rad (tolerance " << rotation_tolerance
             << "), translation " << translation << " (tolerance " << translation_tolerance << ")\n";
    RC_ASSERT(rotation <= rotation_tolerance);
    RC_ASSERT(translation <= translation_tolerance);
  }
}

void inverse_is_an_involution(const Subject& s) {
  const Case c = draw_case(s);
  const double cp = c.truth.cos_pitch, c_input = own_lock_cos(c.t, s.sequence);  // (-)(-)t's output lock is t's
  RC_PRE(in_domain(s, cp) && in_domain(s, c_input));
  const Pose twice = s.inverse(s.inverse(c.t, nullptr).pose, nullptr).pose;
  const double rotation = rotation_error(twice, c.t, s.sequence);
  const double translation = translation_error(twice, c.t, c.t.head<3>().norm());
  const double tolerance = s.accuracy.rotation_tolerance(cp) + s.accuracy.rotation_tolerance(c_input);
  RC_LOG() << "(-)(-)t vs t: rotation " << rotation << " rad (tolerance " << tolerance << "), translation "
           << translation << "\n";
  RC_ASSERT(rotation <= tolerance);
  // The second inverse rotates p' by the first one's rotation, error included.
  RC_ASSERT(translation <= 2 * kTranslationUlps * u + tolerance);
}

// Chain rule on (-)(-)t = canonical(t): J(-)((-)t) J(-)(t) = I for a
// canonical input (|theta| <= pi/2 up to turns), diag(1, 1, 1, 1, -1, 1) for
// one whose cos(theta) < 0 (its canonical pitch is pi - theta).  Each factor
// carries its claimed error, amplified by the other's norm; J(-)((-)t) also
// inherits the error of (-)t's angles, amplified by its sensitivity
// ~ (1 + |angles|) / c_input.  "Away from lock": both c' and c_input >= 1e-3.
void jacobian_of_inverse_is_involutive(const Subject& s) {
  const Case c = draw_case(s);
  const double cp = c.truth.cos_pitch, c_input = own_lock_cos(c.t, s.sequence);
  RC_PRE(in_domain(s, cp) && in_domain(s, c_input) && cp >= 1e-3 && c_input >= 1e-3);
  Jacobian J_t, J_inverse;
  const Pose inverse = s.inverse(c.t, &J_t).pose;
  s.inverse(inverse, &J_inverse);
  Jacobian expected = Jacobian::Identity();
  if (canonical_negates_a2(c.t, s.sequence)) expected(kPitch, kPitch) = -1;
  const double residual = (J_inverse * J_t - expected).norm();
  const double propagated = s.accuracy.rotation_tolerance(cp) * jacobian_condition(inverse, c_input);
  const double tolerance = 2 * J_inverse.norm() * J_t.norm() *
                           (s.accuracy.jacobian_tolerance(cp) + s.accuracy.jacobian_tolerance(c_input) + propagated);
  RC_LOG() << "|J(-)((-)t) J(-)(t) - expected|_F = " << residual << ", tolerance " << tolerance << "\n";
  RC_ASSERT(residual <= tolerance);
}

// t (+) (-)t = 0 for all t, differentiated: J1(+) + J2(+) J(-) = 0 at (t, (-)t).
void compose_and_inverse_jacobians_cancel(const Subject& s) {
  const Case c = draw_case(s);
  RC_PRE(in_domain(s, c.truth.cos_pitch));
  Jacobian J_inverse, J1, J2;
  const Pose inverse = s.inverse(c.t, &J_inverse).pose;
  s.compose(c.t, inverse, &J1, &J2);
  const double residual = (J1 + J2 * J_inverse).norm();
  const double tolerance = 2 * (s.accuracy.jacobian_tolerance(c.truth.cos_pitch) + kComposeUlps * u) *
                           (J1.norm() + J2.norm() * J_inverse.norm());
  RC_LOG() << "|J1 + J2 J(-)|_F = " << residual << ", tolerance " << tolerance << "\n";
  RC_ASSERT(residual <= tolerance);
}

// A unit direction in pose space.
Pose draw_direction() {
  const Pose direction = *rc::gen::apply(
      [](double a, double b, double c3, double d, double e, double f) {
        Pose v;
        v << a, b, c3, d, e, f;
        return v;
      },
      symmetric_real(1), symmetric_real(1), symmetric_real(1), symmetric_real(1), symmetric_real(1), symmetric_real(1));
  RC_PRE(direction.norm() > 0.1);
  return direction.normalized();
}

// J delta = (-)(t + delta) - (-)t + O(|delta|^2), row by row (manif's check).
// The angle outputs curve as 1/c'^2, so the angle step is 1e-5 c': the
// remainder is then ~1e-5 of the first-order term; a wrong entry larger than
// 1 % of its row shows.  Angle differences are taken modulo 2 pi.
void first_order_taylor(const Subject& s) {
  const Case c = draw_case(s);
  const double cp = c.truth.cos_pitch;
  RC_PRE(in_domain(s, cp) && cp >= 1e-8);
  Pose delta = draw_direction();
  delta.head<3>() *= 1e-5 * (1 + c.t.head<3>().norm());
  delta.tail<3>() *= 1e-5 * cp;
  Jacobian J;
  const Pose base = s.inverse(c.t, &J).pose;
  const Pose moved = s.inverse(c.t + delta, nullptr).pose;
  Pose difference = moved - base;
  for (int i = kRoll; i <= kYaw; ++i) difference[i] = std::remainder(difference[i], 2 * std::numbers::pi);
  const Pose predicted = J * delta;
  for (int i = 0; i < 6; ++i) {
    const double scale = J.row(i).norm() * delta.norm();
    RC_LOG() << "row " << i + 1 << ": change " << difference[i] << ", J delta " << predicted[i] << "\n";
    RC_ASSERT(std::abs(difference[i] - predicted[i]) <= 1e-2 * scale);
  }
}

// Every in-tree implementation that claims accuracy here agrees with the
// subject within the sum of the two claims.  (Implementations from outside the
// tree and peers are checked against ours, never ours against them.)
void implementations_agree(const Subject& s) {
  const Case c = draw_case(s);
  const double cp = c.truth.cos_pitch;
  RC_PRE(in_domain(s, cp));
  Jacobian J;
  const PoseResult r = s.inverse(c.t, &J);
  for (const Subject& other : in_tree_subjects_in(s.sequence)) {
    if (other.name == s.name || !in_domain(other, cp)) continue;
    Jacobian J_other;
    const PoseResult o = other.inverse(c.t, &J_other);
    const double rotation = rotation_error(r.pose, o.pose, s.sequence);
    const double jacobian = relative_jacobian_error(J, J_other, c.t.head<3>().norm());
    RC_LOG() << "vs " << other.name << ": rotation " << rotation << ", Jacobian " << jacobian << "\n";
    RC_ASSERT(rotation <= s.accuracy.rotation_tolerance(cp) + other.accuracy.rotation_tolerance(cp));
    if (s.has_jacobian)
      RC_ASSERT(jacobian <= s.accuracy.jacobian_tolerance(cp) + other.accuracy.jacobian_tolerance(cp));
  }
}

// A pair for (+), its oracle, and the coverage tag by the output's decade.
struct ComposeCase {
  Pose t1, t2;
  oracle::Compose truth;
  double scale;  // |p1| + |p2|: what the translation and J's translation rows are relative to
};

ComposeCase draw_compose_case(const Subject& s) {
  const auto [t1, t2] = *compose_pair(s.sequence);
  ComposeCase c{t1, t2, oracle::compose(t1, t2, s.sequence), t1.head<3>().norm() + t2.head<3>().norm()};
  RC_TAG(lock_decade_tag(c.truth.cos_pitch));
  return c;
}

bool in_compose_domain(const Subject& s, double cos_pitch) {
  return cos_pitch > 0 && cos_pitch >= s.compose_accuracy.min_cos_pitch;
}

// r (with J1, J2 unless null) against the oracle under s's claim for (+).
void assert_compose_matches_oracle(const Subject& s, const ComposeCase& c, const PoseResult& r, const Jacobian* J1,
                                   const Jacobian* J2) {
  const double cp = c.truth.cos_pitch;
  const AccuracyClaim& claim = s.compose_accuracy;
  const double rotation = rotation_error(r.pose, c.truth.pose, s.sequence);
  const double translation = translation_error(r.pose, c.truth.pose, c.scale);
  RC_LOG() << "c' = " << cp << ": rotation " << rotation << " rad (tolerance " << claim.rotation_tolerance(cp)
           << "), translation " << translation << " relative\n";
  RC_ASSERT(r.status == Status::ok);
  RC_ASSERT(rotation <= claim.rotation_tolerance(cp));
  RC_ASSERT(translation <= 2 * kTranslationUlps * u);
  RC_ASSERT(std::abs(r.cos_pitch - cp) <= claim.rotation_tolerance(cp));
  if (!s.has_jacobian || J1 == nullptr) return;
  const double jacobian1 = relative_jacobian_error(*J1, c.truth.J_compose_t1, c.scale);
  const double jacobian2 = relative_jacobian_error(*J2, c.truth.J_compose_t2, c.scale);
  RC_LOG() << "J1 " << jacobian1 << ", J2 " << jacobian2 << " by output block (tolerance "
           << claim.jacobian_tolerance(cp) << ")\n";
  RC_ASSERT(jacobian1 <= claim.jacobian_tolerance(cp));
  RC_ASSERT(jacobian2 <= claim.jacobian_tolerance(cp));
}

void compose_matches_oracle(const Subject& s) {
  const ComposeCase c = draw_compose_case(s);
  RC_PRE(in_compose_domain(s, c.truth.cos_pitch));
  Jacobian J1, J2;
  const PoseResult r = s.compose(c.t1, c.t2, &J1, &J2);
  assert_compose_matches_oracle(s, c, r, &J1, &J2);
}

// The batch (+) entry judged as the scalar one is, pair by pair, with J1 and
// J2 and without, on batches of 1 to 19 pairs of the pair generator (every
// lane meets outputs next to and at lock, every tail length).
void compose_batch_entry_matches_oracle(const Subject& s) {
  const int length = *rc::gen::inRange(1, 20);
  const auto pairs = *rc::gen::container<std::vector<std::pair<Pose, Pose>>>(static_cast<std::size_t>(length),
                                                                             compose_pair(s.sequence));
  std::vector<Pose> t1, t2;
  for (const auto& [a, b] : pairs) t1.push_back(a), t2.push_back(b);
  std::vector<PoseResult> out(pairs.size()), out_pose_only(pairs.size());
  std::vector<Jacobian> J1(pairs.size()), J2(pairs.size());
  compose_many(s, t1, t2, out, J1, J2);
  compose_many(s, t1, t2, out_pose_only, {}, {});
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const ComposeCase c{t1[i], t2[i], oracle::compose(t1[i], t2[i], s.sequence),
                        t1[i].head<3>().norm() + t2[i].head<3>().norm()};
    if (!in_compose_domain(s, c.truth.cos_pitch)) continue;
    RC_LOG() << "pair " << i << " of " << pairs.size() << "\n";
    assert_compose_matches_oracle(s, c, out[i], &J1[i], &J2[i]);
    assert_compose_matches_oracle(s, c, out_pose_only[i], nullptr, nullptr);
  }
}

// The contract of docs/design.md §2 for (+): everywhere on the pair generator, and for
// non-finite input.
void compose_singularity_contract(const Subject& s) {
  auto [t1, t2] = *compose_pair(s.sequence);
  const auto nonfinite = *rc::gen::weightedOneOf<int>({{4, rc::gen::just(-1)}, {1, rc::gen::inRange(0, 12)}});
  if (nonfinite >= 0) {
    const double bad =
        *rc::gen::element(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity());
    (nonfinite < 6 ? t1 : t2)[nonfinite % 6] = bad;
  }
  Jacobian J1, J2;
  const PoseResult r = s.compose(t1, t2, &J1, &J2);
  RC_LOG() << "status " << to_string(r.status) << ", cos_pitch " << r.cos_pitch << "\n";
  if (nonfinite >= 0) {
    RC_ASSERT(r.status == Status::invalid_input);
    RC_ASSERT(r.pose.array().isNaN().all() && std::isnan(r.cos_pitch));
    RC_ASSERT(J1.array().isNaN().all() && J2.array().isNaN().all());
    return;
  }
  const double cp = oracle::compose(t1, t2, s.sequence).cos_pitch;
  RC_TAG(lock_decade_tag(cp));
  RC_ASSERT(r.pose.allFinite());
  RC_ASSERT(r.status != Status::invalid_input);
  RC_ASSERT(has_canonical_angles(r.pose, s.sequence));
  RC_ASSERT(std::isfinite(r.cos_pitch) && r.cos_pitch >= 0 && r.cos_pitch <= 1);
  if (r.status == Status::ok && s.has_jacobian) RC_ASSERT(J1.allFinite() && J2.allFinite());
  if (in_compose_domain(s, cp)) RC_ASSERT(r.status == Status::ok);
}

// (t1 (+) t2) (+) t3 = t1 (+) (t2 (+) t3) as rotations and translations, each
// (+) within its claim at its own output's c' (a rotation error of an
// intermediate result carries over unchanged, and moves the translation by as
// much times the |p| it rotates).
void compose_is_associative(const Subject& s) {
  const auto [t1, t2] = *compose_pair(s.sequence);
  const Pose t3 = *rc::gen::oneOf(generic_pose(s.sequence), tiny_angle_pose(), input_lock_pose(s.sequence));
  const PoseResult t12 = s.compose(t1, t2, nullptr, nullptr), t23 = s.compose(t2, t3, nullptr, nullptr);
  const PoseResult left = s.compose(t12.pose, t3, nullptr, nullptr), right = s.compose(t1, t23.pose, nullptr, nullptr);
  const Sequence q = s.sequence;
  const double c12 = oracle::compose(t1, t2, q).cos_pitch, c23 = oracle::compose(t2, t3, q).cos_pitch;
  const double c_left = oracle::compose(t12.pose, t3, q).cos_pitch;
  const double c_right = oracle::compose(t1, t23.pose, q).cos_pitch;
  RC_TAG(lock_decade_tag(c12));
  RC_PRE(in_compose_domain(s, c12) && in_compose_domain(s, c23) && in_compose_domain(s, c_left) &&
         in_compose_domain(s, c_right));
  const AccuracyClaim& claim = s.compose_accuracy;
  const double rotation_tolerance = claim.rotation_tolerance(c12) + claim.rotation_tolerance(c23) +
                                    claim.rotation_tolerance(c_left) + claim.rotation_tolerance(c_right);
  const double scale = t1.head<3>().norm() + t2.head<3>().norm() + t3.head<3>().norm();
  const double rotation = rotation_error(left.pose, right.pose, s.sequence);
  const double translation = translation_error(left.pose, right.pose, scale);
  RC_LOG() << "(t1 (+) t2) (+) t3 vs t1 (+) (t2 (+) t3): rotation " << rotation << " rad (tolerance "
           << rotation_tolerance << "), translation " << translation << "\n";
  RC_ASSERT(rotation <= rotation_tolerance);
  RC_ASSERT(translation <= 4 * kTranslationUlps * u + rotation_tolerance);
}

// c' of (-)t's output.
double inverse_cos_pitch(const Pose& t, Sequence sequence) { return oracle::inverse(t, sequence).cos_pitch; }

// The subject's own (+) and (-) undo each other: (t1 (+) t2) (+) (-)t2 = t1,
// (-)t (+) t = 0 and t (+) (-)t = 0 (compose_with_inverse_is_identity is the
// last two on (-)'s poses, with whichever (+) the subject has).  Each step
// within its claim at its own output's c'; a rotation error carries over, and
// moves the translation by as much times the |p| it rotates.
void compose_and_inverse_undo_each_other(const Subject& s) {
  const ComposeCase c = draw_compose_case(s);
  const double c12 = c.truth.cos_pitch, c1 = own_lock_cos(c.t1, s.sequence);
  const double c_inverse1 = inverse_cos_pitch(c.t1, s.sequence), c_inverse2 = inverse_cos_pitch(c.t2, s.sequence);
  RC_PRE(in_compose_domain(s, c12) && in_compose_domain(s, c1) && in_domain(s, c_inverse1) && in_domain(s, c_inverse2));
  const AccuracyClaim &plus = s.compose_accuracy, &minus = s.accuracy;
  const Pose inverse1 = s.inverse(c.t1, nullptr).pose, inverse2 = s.inverse(c.t2, nullptr).pose;
  const Pose t12 = s.compose(c.t1, c.t2, nullptr, nullptr).pose;
  const Pose back = s.compose(t12, inverse2, nullptr, nullptr).pose;
  const double back_rotation_tolerance =
      plus.rotation_tolerance(c12) + minus.rotation_tolerance(c_inverse2) + plus.rotation_tolerance(c1);
  const double rotation = rotation_error(back, c.t1, s.sequence), translation = translation_error(back, c.t1, c.scale);
  RC_LOG() << "(t1 (+) t2) (+) (-)t2 vs t1: rotation " << rotation << " rad (tolerance " << back_rotation_tolerance
           << "), translation " << translation << "\n";
  RC_ASSERT(rotation <= back_rotation_tolerance);
  RC_ASSERT(translation <= 4 * kTranslationUlps * u + back_rotation_tolerance);
  for (const auto& [t, inverse, c_inverse] : {std::tuple{c.t1, inverse1, c_inverse1}, {c.t2, inverse2, c_inverse2}}) {
    const double tolerance = minus.rotation_tolerance(c_inverse) + plus.rotation_tolerance(1);
    for (const Pose& identity :
         {s.compose(inverse, t, nullptr, nullptr).pose, s.compose(t, inverse, nullptr, nullptr).pose}) {
      const double r = rotation_error(identity, Pose::Zero(), s.sequence);
      const double p = translation_error(identity, Pose::Zero(), t.head<3>().norm());
      RC_LOG() << "distance to identity: rotation " << r << " rad (tolerance " << tolerance << "), translation " << p
               << "\n";
      RC_ASSERT(r <= tolerance);
      RC_ASSERT(p <= 2 * kTranslationUlps * u + tolerance);
    }
  }
}

// (-)(t1 (+) t2) = (-)t2 (+) (-)t1 for all t1, t2, differentiated by t1 and
// by t2: J(-)(t12) J1(+)(t1, t2) = J2(+)((-)t2, (-)t1) J(-)(t1) and
// J(-)(t12) J2(+)(t1, t2) = J1(+)((-)t2, (-)t1) J(-)(t2).  Each factor
// carries its claimed error (by output block, against 1 + |p| for the
// translation rows), amplified by the other's size; those at a computed pose
// also inherit its error, amplified by their sensitivity ~ (1 + |angles|) / c.
// "Away from lock": every output and input c' >= 1e-3, where c' in double
// (no oracle needed: most pairs of the generator are rejected) is accurate
// to 1e-13.
void jacobian_of_inverse_across_compose(const Subject& s) {
  const Sequence q = s.sequence;
  const auto [t1, t2] = *compose_pair(q);
  const Rotation R1 = core_rotation(t1, q), R2 = core_rotation(t2, q), R12 = R1 * R2;
  // c' of the output of (+), and of (-)t, from two entries of R in the core's axes.
  const double c12 = lock_cos_of(R12, q), c_inverse12 = inverse_lock_cos_of(R12, q);
  const double c_inverse1 = inverse_lock_cos_of(R1, q), c_inverse2 = inverse_lock_cos_of(R2, q);
  RC_TAG(lock_decade_tag(c12));
  const double smallest = std::min({c12, c_inverse12, c_inverse1, c_inverse2});
  RC_PRE(smallest >= 1e-3 && in_compose_domain(s, smallest) && in_domain(s, smallest));
  const ComposeCase c{t1, t2, {}, t1.head<3>().norm() + t2.head<3>().norm()};
  const AccuracyClaim &plus = s.compose_accuracy, &minus = s.accuracy;
  Jacobian J1, J2, J_inverse12, J_inverse1, J_inverse2, K1, K2;
  const Pose t12 = s.compose(c.t1, c.t2, &J1, &J2).pose;
  s.inverse(t12, &J_inverse12);
  const Pose inverse1 = s.inverse(c.t1, &J_inverse1).pose, inverse2 = s.inverse(c.t2, &J_inverse2).pose;
  s.compose(inverse2, inverse1, &K1, &K2);
  const double size = 1 + c.scale;  // what a translation row's error is relative to
  const auto norm = [size](const Jacobian& J) { return J.norm() + size; };
  // The claims at each factor's point, and the propagated error of the computed poses.
  const double e12 = minus.jacobian_tolerance(c_inverse12) + plus.jacobian_tolerance(c12) +
                     plus.rotation_tolerance(c12) * jacobian_condition(t12, smallest);
  const double e_inverses = plus.jacobian_tolerance(c_inverse12) + minus.jacobian_tolerance(smallest) +
                            minus.rotation_tolerance(smallest) * jacobian_condition(inverse1, smallest) +
                            minus.rotation_tolerance(smallest) * jacobian_condition(inverse2, smallest);
  for (const auto& [which, left, right, J_inverse] :
       {std::tuple{1, &J1, &K2, &J_inverse1}, std::tuple{2, &J2, &K1, &J_inverse2}}) {
    const double residual = (J_inverse12 * *left - *right * *J_inverse).norm();
    const double tolerance = 4 * (e12 * norm(J_inverse12) * norm(*left) + e_inverses * norm(*right) * norm(*J_inverse));
    RC_LOG() << "by t" << which << ": |J(-)(t12) J" << which << "(+) - J" << 3 - which << "(+)((-)t2, (-)t1) J(-)(t"
             << which << ")|_F = " << residual << ", tolerance " << tolerance << "\n";
    RC_ASSERT(residual <= tolerance);
  }
}

// J1 d1 + J2 d2 = (t1 + d1) (+) (t2 + d2) - t1 (+) t2 + O(|d|^2), row by
// row, for d along t1 only, t2 only and both: first_order_taylor for (+).
// The output angles curve as 1/c'^2 in the input angles, so the angle steps
// are 1e-5 c': the remainder is then ~1e-5 of the first-order term.  The
// steps are taken as the doubles move (an angle of many turns rounds them).
void compose_first_order_taylor(const Subject& s) {
  const ComposeCase c = draw_compose_case(s);
  const double cp = c.truth.cos_pitch;
  RC_PRE(in_compose_domain(s, cp) && cp >= 1e-8);
  Pose d1 = draw_direction(), d2 = draw_direction();
  for (Pose* d : {&d1, &d2}) {
    d->head<3>() *= 1e-5 * (1 + c.scale);
    d->tail<3>() *= 1e-5 * cp;
  }
  Jacobian J1, J2;
  const Pose base = s.compose(c.t1, c.t2, &J1, &J2).pose;
  for (const auto& [name, move1, move2] : {std::tuple{"t1", true, false}, {"t2", false, true}, {"both", true, true}}) {
    const Pose t1 = move1 ? Pose(c.t1 + d1) : c.t1, t2 = move2 ? Pose(c.t2 + d2) : c.t2;
    const Pose step1 = t1 - c.t1, step2 = t2 - c.t2;
    Pose difference = s.compose(t1, t2, nullptr, nullptr).pose - base;
    for (int i = kRoll; i <= kYaw; ++i) difference[i] = std::remainder(difference[i], 2 * std::numbers::pi);
    const Pose predicted = J1 * step1 + J2 * step2;
    const double step = std::hypot(step1.norm(), step2.norm());
    for (int i = 0; i < 6; ++i) {
      const double scale = std::hypot(J1.row(i).norm(), J2.row(i).norm()) * step;
      RC_LOG() << "along " << name << ", row " << i + 1 << ": change " << difference[i] << ", J d " << predicted[i]
               << "\n";
      RC_ASSERT(std::abs(difference[i] - predicted[i]) <= 1e-2 * scale);
    }
  }
}

const std::vector<Property>& catalogue() {
  static const std::vector<Property> all = {
      {"inverse_matches_oracle",
       "(-)t and J(-) agree with the oracle within the implementation's claim: rotation, translation, J by output "
       "block",
       inverse_matches_oracle,
       {"paper_as_printed", "jacobian_entry_flipped", "rotation_not_inverted", "translation_not_rotated", "yaw_offset",
        "sequence_parity_sign_dropped", "sequence_intrinsic_as_extrinsic", "proper_lock_branch_next_to_lock"}},
      {"batch_entry_matches_oracle",
       "the batch entry's (-)t and J(-), with J and without, agree with the oracle pose by pose within the "
       "implementation's claim, on batches of every length up to 19 that mix every kind of pose",
       batch_entry_matches_oracle,
       {"batch_lanes_swapped", "batch_pose_only_translation_not_rotated"}},
      {"singularity_contract",
       "finite canonical pose, status ok inside the claimed domain, finite J whenever the status is ok",
       singularity_contract,
       {"yaw_not_canonical"}},
      {"extreme_inputs_follow_the_contract",
       "NaN or +-inf in: invalid_input, all NaN out; any finite input (subnormal, 1e300, huge translation): ok or "
       "singular, finite canonical angles, cos_pitch in [0, 1], finite J when ok",
       extreme_inputs_follow_the_contract,
       {"nonfinite_input_reported_ok", "nonfinite_translation_angles_computed", "huge_angles_unreduced"}},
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
       {"paper_as_printed", "jacobian_entry_flipped"},
       Judges::jacobian},
      {"compose_and_inverse_jacobians_cancel",
       "J1(+) + J2(+) J(-) = 0 at (t, (-)t)",
       compose_and_inverse_jacobians_cancel,
       {"paper_as_printed", "jacobian_entry_flipped", "compose_J1_entry_flipped", "compose_J2_entry_flipped"},
       Judges::jacobian},
      {"first_order_taylor",
       "J(-) delta = (-)(t + delta) - (-)t to first order, row by row",
       first_order_taylor,
       {"paper_as_printed", "jacobian_entry_flipped"},
       Judges::jacobian},
      {"implementations_agree",
       "agrees with every other registered implementation within both claims",
       implementations_agree,
       {"paper_as_printed", "jacobian_entry_flipped", "yaw_offset"}},
      {"compose_matches_oracle",
       "t1 (+) t2, J1(+) and J2(+) agree with the oracle within the implementation's claim for (+), concentrated "
       "on the output's gimbal lock: rotation, translation, J1 and J2 by output block",
       compose_matches_oracle,
       {"compose_J1_entry_flipped", "compose_J2_entry_flipped", "compose_J1_angle_entry_flipped", "compose_dropped_p1",
        "compose_p1_rotated", "compose_yaw_offset", "compose_double_path_everywhere", "sequence_parity_sign_dropped",
        "sequence_intrinsic_as_extrinsic"},
       Judges::compose},
      {"compose_batch_entry_matches_oracle",
       "the batch (+) entry's t1 (+) t2, J1(+) and J2(+), with J and without, agree with the oracle pair by pair "
       "within the implementation's claim for (+), on batches of every length up to 19 from the pair generator",
       compose_batch_entry_matches_oracle,
       {"compose_batch_lanes_swapped", "compose_batch_pose_only_p1_dropped", "compose_J1_entry_flipped",
        "compose_yaw_offset"},
       Judges::compose},
      {"compose_singularity_contract",
       "(+): finite canonical pose, cos_pitch in [0, 1], status ok inside the claimed domain, finite J1 and J2 "
       "whenever ok; NaN or +-inf in: invalid_input, all NaN out",
       compose_singularity_contract,
       {"compose_yaw_not_canonical", "compose_nonfinite_reported_ok", "compose_singular_next_to_lock"},
       Judges::compose},
      {"extreme_inputs_follow_the_compose_contract",
       "(+), NaN or +-inf in either pose: invalid_input, all NaN out, J1 and J2 too; any finite pair (subnormal, "
       "1e300, huge translation): ok or singular, finite canonical angles, cos_pitch in [0, 1], finite J1 and J2 "
       "when ok (p3 and J1's translation rows where translations are within 1e307, J2's everywhere; the angle rows "
       "where c' is a normal double)",
       extreme_inputs_follow_the_compose_contract,
       {"compose_nonfinite_reported_ok", "compose_nonfinite_J2_left_zero", "compose_yaw_not_canonical",
        "compose_huge_angles_unreduced", "compose_overflow_reported_invalid"},
       Judges::compose},
      {"compose_is_associative",
       "(t1 (+) t2) (+) t3 = t1 (+) (t2 (+) t3), compared as rotation and translation",
       compose_is_associative,
       {"compose_p1_rotated", "compose_yaw_offset"},
       Judges::compose},
      {"compose_and_inverse_undo_each_other",
       "the subject's own (+) and (-): (t1 (+) t2) (+) (-)t2 = t1, (-)t (+) t = 0 and t (+) (-)t = 0, compared as "
       "rotation and translation",
       compose_and_inverse_undo_each_other,
       {"compose_p1_rotated", "compose_yaw_offset", "compose_translation_not_rotated", "rotation_not_inverted"},
       Judges::compose},
      {"jacobian_of_inverse_across_compose",
       "(-)(t1 (+) t2) = (-)t2 (+) (-)t1 differentiated: J(-)(t1 (+) t2) J1(+) = J2(+)((-)t2, (-)t1) J(-)(t1) and "
       "J(-)(t1 (+) t2) J2(+) = J1(+)((-)t2, (-)t1) J(-)(t2), away from gimbal lock",
       jacobian_of_inverse_across_compose,
       {"compose_J1_entry_flipped", "compose_J2_entry_flipped", "compose_J1_angle_entry_flipped",
        "jacobian_entry_flipped", "paper_as_printed"},
       Judges::compose_jacobian},
      {"compose_first_order_taylor",
       "J1(+) d1 + J2(+) d2 = (t1 + d1) (+) (t2 + d2) - t1 (+) t2 to first order, row by row, along t1, t2 and both",
       compose_first_order_taylor,
       {"compose_J1_entry_flipped", "compose_J2_entry_flipped", "compose_J1_angle_entry_flipped"},
       Judges::compose_jacobian},
  };
  return all;
}

}  // namespace

std::span<const Property> properties() { return catalogue(); }

std::optional<std::string_view> not_applicable(const Property& property, const Subject& subject) {
  if (property.body == implementations_agree &&
      std::ranges::none_of(in_tree_subjects_in(subject.sequence),
                           [&subject](const Subject& other) { return other.name != subject.name; }))
    return "no other in-tree implementation in its sequence to agree with";
  if (property.body == compose_and_inverse_jacobians_cancel && subject.sequence.proper())
    return "t (+) (-)t is the identity, at the lock of a proper-Euler sequence: J(+) does not exist there";
  if (judges_compose(property) && !subject.provides_compose) return "provides no (+) to judge";
  if (property.judges == Judges::compose_jacobian && !subject.has_jacobian) return "value only: no Jacobian to judge";
  if (property.judges == Judges::jacobian && !subject.has_jacobian) return "value only: no Jacobian to judge";
  return std::nullopt;
}

}  // namespace ominus::props
