#include "near_lock_sweep.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "error_model.hpp"
#include "generators.hpp"
#include "ominus/euler.hpp"
#include "ominus/oracle.hpp"
#include "ominus/sequence_reduction.hpp"

using ominus::detail::euler_from_rotation;
using ominus::detail::EulerAngles;
using ominus::detail::Matrix3;
using ominus::detail::multiply;
using ominus::detail::rotation_from_euler;
using ominus::detail::transpose;

namespace ominus::peer {
namespace {

using std::numbers::pi;

// Output (roll, yaw) of each direction of approach: generic, distinct, of both signs.
constexpr std::array<std::array<double, 2>, 4> kDirections{{{0.3, 0.2}, {-2.9, 1.2}, {1.9, -2.6}, {-0.7, -0.4}}};
constexpr int kFarthestDecade = 1;  // 1 - |a_x| = 1e-1
constexpr int kClosestDecade = 32;  // below what a double output pitch next to pi/2 can express

// The output rotation at pole (pi/2 - delta) with 1 - sin(pi/2 - delta) = 1 - cos(delta) = d, that roll and yaw.
Matrix3<double> output_at(double d, double pole, double out_roll, double out_yaw) {
  const double delta = 2 * std::asin(std::sqrt(d / 2));
  return rotation_from_euler(out_roll, pole * (pi / 2 - delta), out_yaw);
}

// The input whose output (-)t is there: the angles of R'^T, as the properties' near-lock generator makes them.
Pose input_at(double d, double pole, double out_roll, double out_yaw) {
  const EulerAngles<double> in = euler_from_rotation(transpose(output_at(d, pole, out_roll, out_yaw)));
  Pose t;
  t << 1.5, -2.25, 0.75, in.roll, in.pitch, in.yaw;
  return t;
}

// The same in the proper core, extrinsic 'zyz' (R = Rz(a3) Ry(a2) Rz(a1)), whose lock has two families: the output
// a2 = delta (pole +1) or pi - delta (pole -1), with 1 - |cos a2| = 1 - cos(delta) = d.  R^T = Rz(-a1) Ry(-a2)
// Rz(-a3) is the rotation of the angles (-a3, -a2, -a1): an exact input, no rotation to read angles from.
Pose proper_input_at(double d, double pole, double out_a1, double out_a3) {
  const double delta = 2 * std::asin(std::sqrt(d / 2));
  const double out_a2 = pole > 0 ? delta : pi - delta;
  Pose t;
  t << 1.5, -2.25, 0.75, -out_a3, -out_a2, -out_a1;
  return t;
}

// The input in the sequence: made in its core (Tait-Bryan 'xyz' or proper 'zyz'), moved to the sequence by the
// exact reduction D^-1 (lib/ominus/sequence_reduction.hpp), which keeps the distance to lock.
Pose input_in(Sequence sequence, double d, double pole, double out_a1, double out_a3) {
  const detail::SequenceReduction r = detail::reduction_of(sequence);
  return detail::from_core(r, r.proper ? proper_input_at(d, pole, out_a1, out_a3) : input_at(d, pole, out_a1, out_a3));
}

// t1 of each direction of approach of (+): generic, distinct, of both signs.
constexpr std::array<std::array<double, 3>, 4> kFirstAngles{
    {{0.4, -0.7, 1.1}, {-2.2, 0.9, -0.3}, {1.3, 0.2, 2.8}, {-0.6, -1.2, -1.9}}};

// The pair whose t1 (+) t2 is there: t2 the angles of R1^T R3, as the properties' pair generator makes them.
std::pair<Pose, Pose> pair_at(double d, double pole, std::size_t direction) {
  const auto& [out_roll, out_yaw] = kDirections[direction];
  const auto& [roll1, pitch1, yaw1] = kFirstAngles[direction];
  const Matrix3<double> R1 = rotation_from_euler(roll1, pitch1, yaw1);
  const EulerAngles<double> a2 = euler_from_rotation(multiply(transpose(R1), output_at(d, pole, out_roll, out_yaw)));
  Pose t1, t2;
  t1 << 1.5, -2.25, 0.75, roll1, pitch1, yaw1;
  t2 << -0.5, 2, 1.25, a2.roll, a2.pitch, a2.yaw;
  return {t1, t2};
}

double rotation_error_of(const PoseResult& r, const Pose& exact, Sequence sequence = kXyz) {
  return r.pose.allFinite() ? props::rotation_error(r.pose, exact, sequence) : std::numeric_limits<double>::quiet_NaN();
}

// The verdicts from the points, in the grid's order (by decade).
void summarize(NearLockSweep& sweep) {
  // A non-finite pose (NaN error) is never safe, and worse than any finite error.
  const auto& points = sweep.points;
  const auto worse = [](double a, double b) { return std::isnan(a) ? !std::isnan(b) : a > b; };
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (worse(points[i].rotation_error, points[sweep.worst].rotation_error)) sweep.worst = i;
    if (!sweep.first_unsafe && worse(points[i].rotation_error, kSafeRotationError)) sweep.first_unsafe = i;
  }
  const int safe_decades = sweep.first_unsafe ? points[*sweep.first_unsafe].decade - 1 : kClosestDecade;
  if (safe_decades >= kFarthestDecade) sweep.safe_down_to = std::pow(10.0, -safe_decades);
  if (!sweep.first_unsafe) return;
  for (std::size_t i = *sweep.first_unsafe; i < points.size(); ++i)
    if (worse(points[i].rotation_error, sweep.worst_below)) sweep.worst_below = points[i].rotation_error;
}

}  // namespace

NearLockSweep sweep_lock(const Implementation& implementation) {
  NearLockSweep sweep;
  const Sequence sequence = implementation.sequence;
  for (int decade = kFarthestDecade; decade <= kClosestDecade; ++decade)
    for (const double pole : {1.0, -1.0})
      for (const auto& [out_roll, out_yaw] : kDirections) {
        const Pose t = input_in(sequence, std::pow(10.0, -decade), pole, out_roll, out_yaw);
        const oracle::Inverse exact = oracle::inverse(t, sequence);
        const double error = rotation_error_of(implementation.inverse(t, nullptr), exact.pose, sequence);
        sweep.points.push_back({decade, t, std::nullopt, props::lock_distance(exact.cos_pitch), error});
      }
  summarize(sweep);
  return sweep;
}

NearLockSweep sweep_compose_lock(const Implementation& implementation) {
  if (implementation.sequence != kXyz)
    throw std::invalid_argument("sweep_compose_lock: " + std::string(implementation.name) + " is not in 'xyz'");
  NearLockSweep sweep;
  for (int decade = kFarthestDecade; decade <= kClosestDecade; ++decade)
    for (const double pole : {1.0, -1.0})
      for (std::size_t direction = 0; direction < kDirections.size(); ++direction) {
        const auto [t1, t2] = pair_at(std::pow(10.0, -decade), pole, direction);
        const oracle::Compose exact = oracle::compose(t1, t2);
        const double error = rotation_error_of(implementation.compose(t1, t2, nullptr, nullptr), exact.pose);
        sweep.points.push_back({decade, t1, t2, props::lock_distance(exact.cos_pitch), error});
      }
  summarize(sweep);
  return sweep;
}

}  // namespace ominus::peer
