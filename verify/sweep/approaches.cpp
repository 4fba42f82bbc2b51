#include "sweep/approaches.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "ominus/euler.hpp"
#include "ominus/sequence_reduction.hpp"
#include "sweep/proper_approaches.hpp"

using ominus::detail::euler_from_rotation;
using ominus::detail::EulerAngles;
using ominus::detail::Matrix3;
using ominus::detail::multiply;
using ominus::detail::rotation_from_euler;
using ominus::detail::transpose;

namespace ominus::verify {

Pose sweep_pose(double a1, double a2, double a3) {
  static const Translation translation(0.9, -1.7, 2.3);
  Pose t;
  t << translation, a1, a2, a3;
  return t;
}

std::string angle_label(double a) {
  std::ostringstream s;
  s << a;
  return s.str();
}

namespace {

constexpr double half_pi = std::numbers::pi / 2;  // fl(pi/2): 6.1e-17 below pi/2

std::vector<Approach> make_approaches() {
  std::vector<Approach> approaches;

  // The output at theta' = s (pi/2 - delta), its roll and yaw fixed; the input is the angles of R'^T.
  Approach output{{"output_lock",
                   "the output's pitch theta' -> +-pi/2 with its roll and yaw fixed (4 pairs), input = angles of R'^T"},
                  false,
                  {}};
  const std::pair<double, double> output_roll_yaw[] = {{0.3, -1.1}, {2.5, 0.9}, {-1.7, -2.8}, {0.0, 0.0}};
  for (double s : {1.0, -1.0})
    for (const auto& [roll, yaw] : output_roll_yaw)
      output.directions.push_back(
          {"psi'=" + angle_label(roll) + " phi'=" + angle_label(yaw), [s, roll, yaw](double delta) {
             const EulerAngles<double> in =
                 euler_from_rotation(transpose(rotation_from_euler(roll, s * (half_pi - delta), yaw)));
             return sweep_pose(in.roll, in.pitch, in.yaw);
           }});
  approaches.push_back(std::move(output));

  // Input theta = s pi/2 and phi = s psi put the output at lock (generators.hpp); leave by yaw, pitch or both.
  Approach pitch_family{
      {"pitch_family",
       "inputs theta = +-pi/2, phi = +-psi (psi = 0.8) pushed off by delta in yaw, in pitch (input at lock too), "
       "or both"},
      false,
      {}};
  constexpr double roll = 0.8;
  for (double s : {1.0, -1.0}) {
    pitch_family.directions.push_back(
        {"yaw", [s](double delta) { return sweep_pose(roll, s * half_pi, s * roll + delta); }});
    pitch_family.directions.push_back(
        {"pitch", [s](double delta) { return sweep_pose(roll, s * (half_pi - delta), s * roll); }});
    pitch_family.directions.push_back({"pitch+yaw", [s](double delta) {
                                         const double d = delta / std::numbers::sqrt2;
                                         return sweep_pose(roll, s * (half_pi - d), s * roll + d);
                                       }});
  }
  approaches.push_back(std::move(pitch_family));

  // Input psi = s1 pi/2, phi = pi/2 (a_x = s1): leave by roll, yaw or both; theta fixed per direction.
  Approach roll_yaw{
      {"roll_yaw_family", "inputs psi = +-pi/2, phi = pi/2 (any theta) pushed off by delta in roll, in yaw, or both"},
      false,
      {}};
  for (double s : {1.0, -1.0}) {
    roll_yaw.directions.push_back(
        {"roll theta=0.6", [s](double delta) { return sweep_pose(s * half_pi + delta, 0.6, half_pi); }});
    roll_yaw.directions.push_back(
        {"yaw theta=-1.1", [s](double delta) { return sweep_pose(s * half_pi, -1.1, half_pi - delta); }});
    roll_yaw.directions.push_back({"roll+yaw theta=0.3", [s](double delta) {
                                     const double d = delta / std::numbers::sqrt2;
                                     return sweep_pose(s * half_pi - d, 0.3, half_pi + d);
                                   }});
  }
  approaches.push_back(std::move(roll_yaw));

  // The input's own lock, theta -> s pi/2, with roll and yaw that keep the output away from lock.
  Approach input{
      {"input_lock", "the input's pitch theta -> +-pi/2 (roll, yaw fixed: 3 pairs); the output stays away from lock"},
      true,
      {}};
  const std::pair<double, double> input_roll_yaw[] = {{0.4, -1.3}, {2.2, 2.9}, {-0.6, 0.2}};
  for (double s : {1.0, -1.0})
    for (const auto& [r, y] : input_roll_yaw)
      input.directions.push_back({"psi=" + angle_label(r) + " phi=" + angle_label(y),
                                  [s, r, y](double delta) { return sweep_pose(r, s * (half_pi - delta), y); }});
  approaches.push_back(std::move(input));

  // (+): t1 fixed (generic, or at its own lock), t2 = the angles of R1^T R'
  // with R' at theta' = s (pi/2 - delta), its roll and yaw fixed.
  Approach compose_output{{"compose_output_lock",
                           "(+): t1 (+) t2's pitch -> +-pi/2 with its roll and yaw fixed (2 pairs), t1 generic or at "
                           "its own lock, t2 = angles of R1^T R'"},
                          false,
                          {},
                          true};
  const std::pair<std::string, double> first_pitches[] = {{"t1 generic", -0.7}, {"t1 at lock", half_pi}};
  const std::pair<double, double> composed_roll_yaw[] = {{0.3, -1.1}, {2.5, 0.9}};
  for (double s : {1.0, -1.0})
    for (const auto& [which, pitch1] : first_pitches)
      for (const auto& [roll3, yaw3] : composed_roll_yaw) {
        Direction d{which + " psi'=" + angle_label(roll3) + " phi'=" + angle_label(yaw3), nullptr};
        d.pair_at = [s, pitch1, roll3, yaw3](double delta) {
          const Pose t1 = sweep_pose(0.4, pitch1, 1.2);
          const Matrix3<double> R1 = rotation_from_euler(t1[kRoll], t1[kPitch], t1[kYaw]);
          const EulerAngles<double> a2 =
              euler_from_rotation(multiply(transpose(R1), rotation_from_euler(roll3, s * (half_pi - delta), yaw3)));
          return std::pair{t1, sweep_pose(a2.roll, a2.pitch, a2.yaw)};
        };
        compose_output.directions.push_back(std::move(d));
      }
  approaches.push_back(std::move(compose_output));

  // (+): pitches that sum to s (pi/2 - delta), t1's share w of it; roll1 = 0
  // and yaw2 = 0 keep them about the same axis, yaw1 and roll2 at random.
  Approach pitch_sum{{"compose_pitch_sum",
                      "(+): theta1 + theta2 = +-(pi/2 - delta), t1's share w = 1/2, 1/4 or 1 (t2's pitch 0), roll1 = "
                      "yaw2 = 0"},
                     false,
                     {},
                     true};
  for (double s : {1.0, -1.0})
    for (double w : {0.5, 0.25, 1.0}) {
      Direction d{"w=" + angle_label(w), nullptr};
      d.pair_at = [s, w](double delta) {
        const double sum = s * (half_pi - delta);
        return std::pair{sweep_pose(0.0, w * sum, 0.7), sweep_pose(-1.3, sum - w * sum, 0.0)};
      };
      pitch_sum.directions.push_back(std::move(d));
    }
  approaches.push_back(std::move(pitch_sum));
  return approaches;
}

}  // namespace

const std::vector<Approach>& lock_approaches() {
  static const std::vector<Approach> approaches = make_approaches();
  return approaches;
}

const Approach* find_approach(std::string_view name) {
  const auto& all = lock_approaches();
  const auto it = std::find_if(all.begin(), all.end(), [&](const Approach& a) { return a.info.name == name; });
  return it == all.end() ? nullptr : &*it;
}

namespace {
// The core's families with every pose taken to the sequence.
std::vector<Approach> in_sequence(Sequence sequence) {
  const detail::SequenceReduction r = detail::reduction_of(sequence);
  std::vector<Approach> approaches = r.proper ? proper_lock_approaches() : make_approaches();
  for (Approach& a : approaches)
    for (Direction& d : a.directions) {
      if (d.pose_at) d.pose_at = [r, core = d.pose_at](double delta) { return detail::from_core(r, core(delta)); };
      if (d.pair_at)
        d.pair_at = [r, core = d.pair_at](double delta) {
          const auto [t1, t2] = core(delta);
          return std::pair{detail::from_core(r, t1), detail::from_core(r, t2)};
        };
    }
  return approaches;
}
}  // namespace

const std::vector<Approach>& lock_approaches(Sequence sequence) {
  if (sequence == kXyz) return lock_approaches();
  static const std::vector<std::vector<Approach>> all = [] {
    std::vector<std::vector<Approach>> each;
    for (const Sequence& s : kAllSequences) each.push_back(in_sequence(s));
    return each;
  }();
  const auto it = std::find(kAllSequences.begin(), kAllSequences.end(), sequence);
  return all.at(static_cast<std::size_t>(it - kAllSequences.begin()));
}

const Approach* find_approach(std::string_view name, Sequence sequence) {
  const auto& all = lock_approaches(sequence);
  const auto it = std::find_if(all.begin(), all.end(), [&](const Approach& a) { return a.info.name == name; });
  return it == all.end() ? nullptr : &*it;
}

double angle_for_distance(double d) { return 2 * std::asin(std::sqrt(d / 2)); }

}  // namespace ominus::verify
