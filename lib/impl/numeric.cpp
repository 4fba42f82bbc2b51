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

#include "ominus/implementation.hpp"
#include "ominus/inverse_value.hpp"
#include "ominus/nonfinite.hpp"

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
// (lock_angles.hpp): psi' of (a_z, a_y), theta' of (c', -a_x), phi' of (n_x, o_x).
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

// Column j of the translation rows.  Each entry of R, hence p', is
// c + a cos + b sin of angle j, so from samples at offsets s+ > 0 > s- of the
// centre its derivative there is exactly
//   (d+ w- - d- w+) / (sin(s+) w- - sin(s-) w+),  w = 1 - cos(s) = 2 sin^2(s/2)
// (d = sample - centre): one wide difference, rounding errors u |p| only.
// The formula holds for any two offsets: next to the largest double, where
// hi +- step overflows, both samples are taken on the other side.
void translation_rows(const Pose& t, const InverseValue& v, int j, Jacobian& J) {
  const ReducedAngle angle = reduce_angle(t[j]);
  const double step = std::max(kTranslationRowStep, spacing_at(angle.hi));  // > pi/2 only beyond 2^50 rad
  const double plus = std::isfinite(angle.hi + step) ? angle.hi + step : angle.hi - 2 * step;
  const double minus = std::isfinite(angle.hi - step) ? angle.hi - step : angle.hi + 2 * step;
  const double s_plus = (plus - angle.hi) - angle.lo, s_minus = (minus - angle.hi) - angle.lo;
  auto translation_at = [&](double at) {
    const Translation centre(v.translation[0], v.translation[1], v.translation[2]);
    return Translation(inverse_translation(entries_with(t, v, j, at), t[kX], t[kY], t[kZ]) - centre);
  };
  const double w_plus = 2 * std::pow(std::sin(s_plus / 2), 2), w_minus = 2 * std::pow(std::sin(s_minus / 2), 2);
  J.block<3, 1>(0, j) = (translation_at(plus) * w_minus - translation_at(minus) * w_plus) /
                        (std::sin(s_plus) * w_minus - std::sin(s_minus) * w_plus);
}

// One entry's Ridders tableau.
struct Extrapolation {
  std::array<double, kMaxSteps> previous{}, current{};
  double best = 0, error = std::numeric_limits<double>::infinity();
  bool done = false;
};

// Column j of the angle rows, by Ridders' extrapolation from first_step down.
void angle_rows(const Pose& t, const InverseValue& v, int j, double first_step, Jacobian& J) {
  const ReducedAngle angle = reduce_angle(t[j]);
  const AngleVectors centre = angle_vectors(v.R);
  std::array<Extrapolation, 3> entry;
  std::array<double, kMaxSteps> x{};  // the extrapolation variable of each step
  const double h0 = std::max({first_step, spacing_at(angle.hi), kSmallestStep});
  double h = h0, previous_x = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kMaxSteps; ++i, h /= kShrink) {
    // Samples at hi +- h, offset from the centre hi + lo by s+ and s- (in units of h0).
    const double plus = angle.hi + h, minus = angle.hi - h;
    const double s_plus = ((plus - angle.hi) - angle.lo) / h0, s_minus = ((minus - angle.hi) - angle.lo) / h0;
    // Every error term of the three-point formula below has the factor
    // -s+ s- (= h^2 - lo^2): extrapolating in it to 0 removes the offset too.
    const auto ui = static_cast<std::size_t>(i);
    x[ui] = -s_plus * s_minus;
    if (!(s_plus > 0 && s_minus < 0 && x[ui] < previous_x)) break;  // the step no longer shrinks
    previous_x = x[ui];
    const std::array<double, 3> d_plus = angle_changes(angle_vectors(entries_with(t, v, j, plus)), centre);
    const std::array<double, 3> d_minus = angle_changes(angle_vectors(entries_with(t, v, j, minus)), centre);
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
  for (std::size_t k = 0; k < 3; ++k) J(static_cast<int>(k) + 3, j) = entry[k].best;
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

// The value function is analytic's, so is the rotation claim.  The Jacobian
// (error model at the top): median 110 u, 99.9 % below 2.6e3 u over 185 000
// draws of the properties' pose mix with c' >= 1e-13, the same at every c';
// the worst, a short theta' row, 2.3e5 u: the claim is 4.6 times that.  Below
// c' = 1e-13 the steps can no longer shrink far enough.
constexpr AccuracyClaim kAccuracy{.rotation_ulps = 16,
                                  .rotation_lock_power = 0,
                                  .jacobian_ulps = 0x1p20,
                                  .jacobian_lock_power = 0,
                                  .min_cos_pitch = 1e-13};

}  // namespace

extern const Implementation numeric;
const Implementation numeric{"numeric",
                             "central differences of analytic's value function, Ridders-extrapolated where not exact",
                             numeric_inverse, kAccuracy};

}  // namespace ominus::impl
