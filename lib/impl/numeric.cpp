// J(-) by finite differences of the value function of (-)t (inverse_value.hpp,
// the one analytic uses), refined by Ridders' extrapolation where that is
// needed; the pose is the value function's own result.
//
// Translation columns: p' = -R^T p is linear in p and the angles do not depend
// on p, so one central difference with a step 1 + |p| gives -R^T to rounding.
//
// Angle columns, translation rows: every entry of R, hence of p', is
// c + a cos + b sin of any one angle, so one difference over +-pi/2 is exact
// (formula at translation_rows): rounding errors ~u |p|, nothing to extrapolate.
//
// Angle columns, angle rows: psi', theta', phi' are singular at the output's
// gimbal lock, at a distance delta = pi/2 - |theta'| ~ c' from the input along
// any angle: their Taylor series in the step converge only for h < delta, and
// their curvature grows as 1/c'^2.  So central differences on the steps
// h_i = h_0 / kShrink^i, h_0 = min(kMaxAngleStep, kLockStepFraction delta),
// extrapolated to h = 0 by Neville's scheme in h^2 (Ridders), each entry with
// its own error estimate.  The first kFirstTrustedStep steps are too wide for
// their estimates to be trusted (two of them can agree by chance); after that
// an entry stops as soon as its estimate grows.  An output angle's change is
// taken modulo 2 pi, from the two vectors it is the angle of (angle_changes).
//
// Angles beyond 4 rad are first reduced by 2 pi in double-double (Cody-Waite,
// exact products by fma), so that the steps never have to be finer than the
// spacing of doubles at the angle (1e-9 at 1e7 rad).  The samples sit at
// doubles next to the reduced angle hi + lo, off centre by lo; each difference
// is taken from the value at the unreduced input with the exact offsets (a
// three-point formula), and extrapolating in the product of the offsets
// removes lo exactly.  Beyond 2^50 rad an angle is not reduced, and the angle
// rows of its column are not accurate.
//
// Error model (measured against the oracle, see the claim): a sample's psi'
// and phi' are off by a few u, its theta' by ~u c' (c' is accurate relative to
// itself), so a difference over h ~ c'/5 leaves a relative error
// ~100 u / (c' |row|) in the rows of psi' and phi' and ~100 u / |row| in the
// row of theta'.  Both rows are usually ~1/c' and ~1 long: a relative error of
// a few hundred u at any c' (lock power 0).  The tail is rows much shorter
// than that: the input near its own gimbal lock too, or psi near +-pi/2 at
// the same time, where theta' barely moves.  Where it breaks down: the steps
// cannot be finer than the spacing of doubles at the angle (2.2e-16 next to
// pi/2, 4.4e-16 up to pi), and the trusted steps need h ~ c'/50 above it, so
// from c' ~ 2e-14 (1 - |a_x| ~ 2e-28) down the sequence stalls, and at
// c' ~ 1e-14 the first step is already beyond what double can resolve: no
// useful accuracy (relative errors of 1e-2 and more) below that.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "ominus/compose_near_lock.hpp"
#include "ominus/implementation.hpp"
#include "ominus/inverse_value.hpp"
#include "ominus/nonfinite.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::impl {
namespace {

constexpr int kMaxSteps = 7;                // Ridders steps (two samples each) per angle column
constexpr double kShrink = 1.8;             // h_i / h_{i+1}
constexpr int kFirstTrustedStep = 4;        // error estimates are trusted from this step on
constexpr double kSafe = 2;                 // stop when the error estimate grows by this
constexpr double kLockStepFraction = 0.2;   // first step of the angle rows, in units of delta
constexpr double kMaxAngleStep = 0.25;      // and at most this
constexpr double kSmallestStep = 0x1p-900;  // keeps every quotient finite
constexpr double kTranslationRowStep = std::numbers::pi / 2;

// angle = 2 pi m + hi + lo, |hi + lo| <= pi, to ~1e-30 for |angle| < 2^50.
struct ReducedAngle {
  double hi, lo;
};

double two_sum(double a, double b, double& error) {
  const double sum = a + b, b_virtual = sum - a;
  error = (a - (sum - b_virtual)) + (b - b_virtual);
  return sum;
}

ReducedAngle reduce_angle(double angle) {
  if (!(std::abs(angle) > 4 && std::abs(angle) < 0x1p50)) return {angle, 0};
  // 2 pi = kC1 + kC2 + kC3 to 2^-159.
  constexpr double kC1 = 0x1.921fb54442d18p+2, kC2 = 0x1.1a62633145c07p-52, kC3 = -0x1.f1976b7ed8fbcp-108;
  const double m = std::nearbyint(angle / kC1);
  const double p1 = m * kC1, e1 = std::fma(m, kC1, -p1);  // m kC1 = p1 + e1 exactly
  const double p2 = m * kC2, e2 = std::fma(m, kC2, -p2);
  const double s = angle - p1;  // exact: angle and p1 are within a factor 2
  double error1 = 0, error2 = 0;
  const double s2 = two_sum(two_sum(s, -e1, error1), -p2, error2);
  const double low = error1 + error2 - e2 - m * kC3;
  const double hi = s2 + low;
  return {hi, low - (hi - s2)};
}

// The spacing of doubles above |x| (at the largest double, where nothing is
// above, the spacing below: the same binade).
double spacing_at(double x) {
  const double a = std::abs(x);
  if (a == std::numeric_limits<double>::max()) return a - std::nextafter(a, 0.0);
  return std::nextafter(a, std::numeric_limits<double>::infinity()) - a;
}

// R's entries with angle j of t replaced by `angle` (the other two angles'
// sines and cosines are those of v).
RotationEntries entries_with(const Pose& t, const InverseValue& v, int j, double angle) {
  const SinCos moved = sin_cos(angle);
  return rotation_entries(j == kRoll ? angle : t[kRoll], j == kYaw ? angle : t[kYaw], j == kRoll ? moved : v.roll,
                          j == kPitch ? moved : v.pitch, j == kYaw ? moved : v.yaw);
}

// For each output angle the vector (x, y) it is atan2(y, x) of
// (near_lock_angles.hpp): psi' of (a_z, a_y), theta' of (c', -a_x), phi' of (n_x, o_x).
using AngleVectors = std::array<std::array<double, 2>, 3>;

AngleVectors angle_vectors(const RotationEntries& R) {
  const double cos_pitch = std::sqrt(R.nx * R.nx + R.ox * R.ox);  // c', as inverse_angles forms it
  return {{{R.az, R.ay}, {cos_pitch, -R.ax}, {R.nx, R.ox}}};
}

// Each output angle's change: the angle between its two vectors, i.e. the
// difference modulo 2 pi, formed before either angle is rounded (an output
// next to +-pi/2 or +-pi that barely moves would lose its change to the
// spacing of doubles there, 2.2e-16 to 4.4e-16).
std::array<double, 3> angle_changes(const AngleVectors& sample, const AngleVectors& centre) {
  std::array<double, 3> change{};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& [x1, y1] = sample[k];
    const auto& [x0, y0] = centre[k];
    change[k] = std::atan2(y1 * x0 - x1 * y0, x1 * x0 + y1 * y0);
  }
  return change;
}

// The translation rows' derivative along one angle.  Each entry of R, hence
// of p' (or of p3 = R1 p2 + p1), is c + a cos + b sin of any one angle, so
// from samples at offsets s+ > 0 > s- of the centre its derivative there is
// exactly
//   (d+ w- - d- w+) / (sin(s+) w- - sin(s-) w+),  w = 1 - cos(s) = 2 sin^2(s/2)
// (d = sample - centre): one wide difference, rounding errors u |p| only.
// The formula holds for any two offsets: next to the largest double, where
// hi +- step overflows, both samples are taken on the other side.
// change_at(at) is the translation with the angle replaced by `at`, less the centre's.
template <class TranslationChange>
Translation wide_difference(double input_angle, TranslationChange&& change_at) {
  const ReducedAngle angle = reduce_angle(input_angle);
  const double step = std::max(kTranslationRowStep, spacing_at(angle.hi));  // > pi/2 only beyond 2^50 rad
  const double plus = std::isfinite(angle.hi + step) ? angle.hi + step : angle.hi - 2 * step;
  const double minus = std::isfinite(angle.hi - step) ? angle.hi - step : angle.hi + 2 * step;
  const double s_plus = (plus - angle.hi) - angle.lo, s_minus = (minus - angle.hi) - angle.lo;
  const double w_plus = 2 * std::pow(std::sin(s_plus / 2), 2), w_minus = 2 * std::pow(std::sin(s_minus / 2), 2);
  return (change_at(plus) * w_minus - change_at(minus) * w_plus) /
         (std::sin(s_plus) * w_minus - std::sin(s_minus) * w_plus);
}

// Column j of the translation rows of J(-).
void translation_rows(const Pose& t, const InverseValue& v, int j, Jacobian& J) {
  const Translation centre(v.translation[0], v.translation[1], v.translation[2]);
  J.block<3, 1>(0, j) = wide_difference(t[j], [&](double at) {
    return Translation(inverse_translation(entries_with(t, v, j, at), t[kX], t[kY], t[kZ]) - centre);
  });
}

// One entry's Ridders tableau.
struct Extrapolation {
  std::array<double, kMaxSteps> previous{}, current{};
  double best = 0, error = std::numeric_limits<double>::infinity();
  bool done = false;
};

// The derivative of three output angles along one input angle, by Ridders'
// extrapolation from first_step down.  changes_at(at, offset) is the outputs'
// change (modulo 2 pi) with the input angle replaced by `at`, `offset` from
// the centre.
template <class AngleChanges>
std::array<double, 3> extrapolated_column(double input_angle, double first_step, AngleChanges&& changes_at) {
  const ReducedAngle angle = reduce_angle(input_angle);
  std::array<Extrapolation, 3> entry;
  std::array<double, kMaxSteps> x{};  // the extrapolation variable of each step
  const double h0 = std::max({first_step, spacing_at(angle.hi), kSmallestStep});
  double h = h0, previous_x = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kMaxSteps; ++i, h /= kShrink) {
    // Samples at hi +- h, offset from the centre hi + lo by s+ and s- (in units of h0).
    const double plus = angle.hi + h, minus = angle.hi - h;
    const double offset_plus = (plus - angle.hi) - angle.lo, offset_minus = (minus - angle.hi) - angle.lo;
    const double s_plus = offset_plus / h0, s_minus = offset_minus / h0;
    // Every error term of the three-point formula below has the factor
    // -s+ s- (= h^2 - lo^2): extrapolating in it to 0 removes the offset too.
    const auto ui = static_cast<std::size_t>(i);
    x[ui] = -s_plus * s_minus;
    if (!(s_plus > 0 && s_minus < 0 && x[ui] < previous_x)) break;  // the step no longer shrinks
    previous_x = x[ui];
    const std::array<double, 3> d_plus = changes_at(plus, offset_plus), d_minus = changes_at(minus, offset_minus);
    bool all_done = true;
    for (std::size_t k = 0; k < 3; ++k) {
      Extrapolation& e = entry[k];
      if (e.done) continue;
      // Slope at the centre of the parabola through (s-, d-), (0, 0), (s+, d+).
      e.current[0] =
          (d_plus[k] * s_minus * s_minus - d_minus[k] * s_plus * s_plus) / (h0 * s_plus * s_minus * (s_minus - s_plus));
      if (i == 0) e.best = e.current[0];
      // Neville's scheme towards x = 0; the error estimate of each new
      // value is its distance to the two it was formed from.
      for (std::size_t m = 1; m <= ui; ++m) {
        e.current[m] = e.current[m - 1] + (e.current[m - 1] - e.previous[m - 1]) * x[ui] / (x[ui - m] - x[ui]);
        const double estimate =
            std::max(std::abs(e.current[m] - e.current[m - 1]), std::abs(e.current[m] - e.previous[m - 1]));
        if (i >= kFirstTrustedStep && estimate <= e.error) {
          e.error = estimate;
          e.best = e.current[m];
        }
      }
      // Stop when the newest diagonal value moved by more than the best
      // estimate allows: smaller steps only add rounding error.
      if (i > kFirstTrustedStep && std::abs(e.current[ui] - e.previous[ui - 1]) >= kSafe * e.error) e.done = true;
      std::swap(e.previous, e.current);
      all_done = all_done && e.done;
    }
    if (all_done) break;
  }
  return {entry[0].best, entry[1].best, entry[2].best};
}

// Column j of the angle rows of J(-).
void angle_rows(const Pose& t, const InverseValue& v, int j, double first_step, Jacobian& J) {
  const AngleVectors centre = angle_vectors(v.R);
  const std::array<double, 3> column = extrapolated_column(t[j], first_step, [&](double at, double) {
    return angle_changes(angle_vectors(entries_with(t, v, j, at)), centre);
  });
  for (int k = 0; k < 3; ++k) J(k + 3, j) = column[static_cast<std::size_t>(k)];
}

PoseResult numeric_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  const InverseValue v = evaluate_inverse(t);
  const PoseResult result = pose_result(v);
  if (J_inv_t == nullptr) return result;
  Jacobian& J = *J_inv_t;

  // Translation columns: one central difference of p' = -R^T p; the angles do
  // not move.  p' is linear, so the quotient is the same around a point
  // scaled by a power of 2: used where p +- h would overflow.
  const Translation p =
      t.head<3>().cwiseAbs().maxCoeff() > 0x1p1000 ? Translation(t.head<3>() * 0x1p-64) : Translation(t.head<3>());
  const double h = 1 + p.cwiseAbs().maxCoeff();
  for (int j = 0; j < 3; ++j) {
    Translation plus = p, minus = p;
    plus[j] += h;
    minus[j] -= h;
    J.block<3, 1>(0, j) = (inverse_translation(v.R, plus.x(), plus.y(), plus.z()) -
                           inverse_translation(v.R, minus.x(), minus.y(), minus.z())) /
                          (plus[j] - minus[j]);
  }
  J.block<3, 3>(3, 0).setZero();

  // Angle columns.
  const double lock_distance = std::atan2(v.angles.cos_pitch, std::abs(v.R.ax));  // delta = pi/2 - |theta'|
  const double angle_step = std::min(kMaxAngleStep, kLockStepFraction * lock_distance);
  for (int j = kRoll; j <= kYaw; ++j) {
    translation_rows(t, v, j, J);
    if (result.status == Status::ok) angle_rows(t, v, j, angle_step, J);
  }
  if (result.status == Status::singular) J.block<3, 3>(3, 3).setConstant(std::numeric_limits<double>::quiet_NaN());
  return result;
}

// (+): J1 and J2 by the same differences of analytic's value function of
// t1 (+) t2 (compose_form.hpp, compose_near_lock.hpp), the pose its own result.
// Its angles are taken from R3 through three vectors, each known relative to
// c3 (ComposeOutput): (C2, S2) of roll3 - roll2, (c3, s3) of pitch3, (C1, S1)
// of yaw3 - yaw1; an output angle's change is the angle between a sample's
// vector and the centre's, plus the input angle's own offset where it is
// roll2 or yaw1.

struct ComposeValue {
  PoseResult result;
  ComposeOutput output;
};

ComposeValue evaluate_compose(const Pose& t1, const Pose& t2) {
  ComposeOutput output;
  const PoseResult result = compose_closed_form(t1, t2, nullptr, nullptr, [&output](const auto&... arguments) {
    return output = accurate_compose_output<>(arguments...);
  });
  return {result, output};
}

AngleVectors angle_vectors(const ComposeOutput& o) {
  return {{{o.roll_from_roll2.c, o.roll_from_roll2.s}, {o.pitch.c, o.pitch.s}, {o.yaw_from_yaw1.c, o.yaw_from_yaw1.s}}};
}

// p3 = R1 p2 + p1 as the value function forms it.
Translation compose_translation(const Pose& t1, const Pose& t2) {
  return to_eigen(rotation_of(sin_cos_of_angles(t1))) * t2.head<3>() + t1.head<3>();
}

PoseResult numeric_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  if (!all_finite(t1) || !all_finite(t2)) {
    if (J2 != nullptr) invalid_input_result(J2);
    return invalid_input_result(J1);
  }
  const ComposeValue v = evaluate_compose(t1, t2);
  if (J1 == nullptr && J2 == nullptr) return v.result;
  Jacobian K1, K2;  // filled whole, copied to the caller's
  K1.setZero();
  K2.setZero();

  // Translation columns: p3 is affine in p1 and p2 and the angles do not
  // depend on them: one central difference each, exact to rounding relative
  // to the step 1 + |p1|_inf + |p2|_inf.  The quotient of an affine map is the same
  // around scaled translations: used where p +- h would overflow.
  const double largest = std::max(t1.head<3>().cwiseAbs().maxCoeff(), t2.head<3>().cwiseAbs().maxCoeff());
  const double scaling = largest > 0x1p1000 ? 0x1p-64 : 1;
  Pose a = t1, b = t2;
  a.head<3>() *= scaling;
  b.head<3>() *= scaling;
  const double h = 1 + a.head<3>().cwiseAbs().maxCoeff() + b.head<3>().cwiseAbs().maxCoeff();
  for (int which = 1; which <= 2; ++which)
    for (int j = 0; j < 3; ++j) {
      Pose plus_a = a, minus_a = a, plus_b = b, minus_b = b;
      (which == 1 ? plus_a : plus_b)[j] += h;
      (which == 1 ? minus_a : minus_b)[j] -= h;
      const double step = which == 1 ? plus_a[j] - minus_a[j] : plus_b[j] - minus_b[j];
      (which == 1 ? K1 : K2).block<3, 1>(0, j) =
          (compose_translation(plus_a, plus_b) - compose_translation(minus_a, minus_b)) / step;
    }

  // t1's angle columns, translation rows: the wide difference; p3 does not
  // depend on t2's angles.
  const Translation centre_translation = v.result.pose.head<3>();
  for (int j = kRoll; j <= kYaw; ++j)
    K1.block<3, 1>(0, j) = wide_difference(t1[j], [&](double at) {
      Pose moved = t1;
      moved[j] = at;
      return Translation(compose_translation(moved, t2) - centre_translation);
    });

  // Angle columns, angle rows: Ridders, from a fraction of the output's
  // distance delta3 = pi/2 - |theta3| to its lock.
  if (v.result.status == Status::ok) {
    const AngleVectors centre = angle_vectors(v.output);
    const double lock_distance = std::atan2(v.output.pitch.c, std::abs(v.output.pitch.s));
    const double angle_step = std::min(kMaxAngleStep, kLockStepFraction * lock_distance);
    for (int which = 1; which <= 2; ++which)
      for (int j = kRoll; j <= kYaw; ++j) {
        const Pose& varied = which == 1 ? t1 : t2;
        const std::array<double, 3> column = extrapolated_column(varied[j], angle_step, [&](double at, double offset) {
          Pose moved1 = t1, moved2 = t2;
          (which == 1 ? moved1 : moved2)[j] = at;
          std::array<double, 3> change = angle_changes(angle_vectors(evaluate_compose(moved1, moved2).output), centre);
          if (which == 2 && j == kRoll) change[0] += offset;  // roll3 = roll2 + (roll3 - roll2)
          if (which == 1 && j == kYaw) change[2] += offset;   // yaw3 = yaw1 + (yaw3 - yaw1)
          return change;
        });
        for (int k = 0; k < 3; ++k) (which == 1 ? K1 : K2)(k + 3, j) = column[static_cast<std::size_t>(k)];
      }
  } else {
    K1.bottomRightCorner<3, 3>().setConstant(std::numeric_limits<double>::quiet_NaN());
    K2.bottomRightCorner<3, 3>().setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  if (J1 != nullptr) *J1 = K1;
  if (J2 != nullptr) *J2 = K2;
  return v.result;
}

// The value function is analytic's, so is the rotation claim.  The Jacobian
// (error model at the top) does not grow toward lock; its claim keeps a
// margin over the worst short theta' row of the properties' pose mix
// (reports/accuracy.md).  Below c' = 1e-13 the steps can no longer shrink
// far enough.
constexpr AccuracyClaim kAccuracy{.rotation_ulps = 16,
                                  .rotation_lock_power = 0,
                                  .jacobian_ulps = 0x1p20,
                                  .jacobian_lock_power = 0,
                                  .min_cos_pitch = 1e-13};

// (+): the value function is analytic's.  The Jacobian's error grows as
// 1/c3 (short rows of inputs at their own lock); the claim keeps a margin
// over it in every decade (reports/accuracy.md).  Below c3 = 1e-13 the steps
// cannot shrink far enough, as for (-).
constexpr AccuracyClaim kComposeAccuracy{.rotation_ulps = 16,
                                         .rotation_lock_power = 0,
                                         .jacobian_ulps = 0x1p14,
                                         .jacobian_lock_power = 1,
                                         .min_cos_pitch = 1e-13};

}  // namespace

extern const Implementation numeric;
const Implementation numeric{
    .name = "numeric",
    .summary = "central differences of analytic's value functions, Ridders-extrapolated where not exact",
    .inverse = numeric_inverse,
    .accuracy = kAccuracy,
    .compose = numeric_compose,
    .compose_accuracy = kComposeAccuracy};

}  // namespace ominus::impl
