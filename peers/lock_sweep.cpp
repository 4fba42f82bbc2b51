#include "lock_sweep.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "error_model.hpp"
#include "generators.hpp"
#include "ominus/euler.hpp"
#include "ominus/oracle.hpp"

namespace ominus::peer {
namespace {

using std::numbers::pi;

// Output (roll, yaw) of each direction of approach: generic, distinct, of both signs.
constexpr std::array<std::array<double, 2>, 4> kDirections{{{0.3, 0.2}, {-2.9, 1.2}, {1.9, -2.6}, {-0.7, -0.4}}};
constexpr int kFarthestDecade = 1;  // 1 - |a_x| = 1e-1
constexpr int kClosestDecade = 32;  // below what a double output pitch next to pi/2 can express

// The input whose output has pitch pole (pi/2 - delta) with 1 - sin(pi/2 - delta) = 1 - cos(delta) = d,
// that roll and yaw: the angles of R'^T, as the properties' near-lock generator makes them.
Pose input_at(double d, double pole, double out_roll, double out_yaw) {
  const double delta = 2 * std::asin(std::sqrt(d / 2));
  const Matrix3<double> R = transpose(rotation_from_euler(out_roll, pole * (pi / 2 - delta), out_yaw));
  const EulerAngles<double> in = euler_from_rotation(R);
  Pose t;
  t << 1.5, -2.25, 0.75, in.roll, in.pitch, in.yaw;
  return t;
}

}  // namespace

LockSweep sweep_lock(const Implementation& implementation) {
  LockSweep sweep;
  for (int decade = kFarthestDecade; decade <= kClosestDecade; ++decade)
    for (const double pole : {1.0, -1.0})
      for (const auto& [out_roll, out_yaw] : kDirections) {
        const Pose t = input_at(std::pow(10.0, -decade), pole, out_roll, out_yaw);
        const oracle::Inverse exact = oracle::inverse(t);
        const PoseResult r = implementation.inverse(t, nullptr);
        const double error =
            r.pose.allFinite() ? props::rotation_error(r.pose, exact.pose) : std::numeric_limits<double>::quiet_NaN();
        sweep.points.push_back({decade, t, props::lock_distance(exact.cos_pitch), error});
      }
  // A non-finite pose (NaN error) is never safe, and worse than any finite error.
  const auto& points = sweep.points;
  const auto worse = [](double a, double b) { return std::isnan(a) ? !std::isnan(b) : a > b; };
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (worse(points[i].rotation_error, points[sweep.worst].rotation_error)) sweep.worst = i;
    if (!sweep.first_unsafe && worse(points[i].rotation_error, kSafeRotationError)) sweep.first_unsafe = i;
  }
  const int safe_decades = sweep.first_unsafe ? points[*sweep.first_unsafe].decade - 1 : kClosestDecade;
  if (safe_decades >= kFarthestDecade) sweep.safe_down_to = std::pow(10.0, -safe_decades);
  if (!sweep.first_unsafe) return sweep;
  for (std::size_t i = *sweep.first_unsafe; i < points.size(); ++i)  // the grid's order: by decade
    if (worse(points[i].rotation_error, sweep.worst_below)) sweep.worst_below = points[i].rotation_error;
  return sweep;
}

}  // namespace ominus::peer
