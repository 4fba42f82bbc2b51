#include "sweep/proper_approaches.hpp"

#include <numbers>
#include <string>
#include <utility>

#include "ominus/euler.hpp"
#include "ominus/proper_euler.hpp"
#include "ominus/sequence_rotation.hpp"

using ominus::detail::EulerAngles;
using ominus::detail::Matrix3;
using ominus::detail::multiply;
using ominus::detail::proper_angles_from_rotation;
using ominus::detail::rotation_of;
using ominus::detail::transpose;

namespace ominus::verify {
namespace {

constexpr double pi = std::numbers::pi;

// a2 at distance 1 - cos(delta) from the lock value: delta or pi - delta.
double a2_near(bool at_pi, double delta) { return at_pi ? pi - delta : delta; }

}  // namespace

std::vector<Approach> proper_lock_approaches() {
  std::vector<Approach> approaches;

  // The output at a2' -> 0 or pi, a1' and a3' fixed; the input is the exact
  // preimage: a2 = a2', a1 = pi - a3', a3 = -a1' - pi (docs/design.md §12.8).
  Approach output{{"output_lock", "the output's a2' -> 0 and -> pi with its a1' and a3' fixed (4 pairs)"}, false, {}};
  const std::pair<double, double> output_angles[] = {{0.3, -1.1}, {2.5, 0.9}, {-1.7, -2.8}, {0.0, 0.0}};
  for (const bool at_pi : {false, true})
    for (const auto& [a1, a3] : output_angles)
      output.directions.push_back(
          {std::string(at_pi ? "a2'->pi" : "a2'->0") + " a1'=" + angle_label(a1) + " a3'=" + angle_label(a3),
           [at_pi, a1, a3](double delta) { return sweep_pose(pi - a3, a2_near(at_pi, delta), -a1 - pi); }});
  approaches.push_back(std::move(output));

  // (+): t1 generic or at its own lock (a2 = 0), t2 the angles of R1^T R3, R3 next to lock.
  Approach compose_output{{"compose_output_lock",
                           "(+): t1 (+) t2's a2 -> 0 and -> pi with its a1 and a3 fixed (2 pairs), t1 generic or at "
                           "its own lock, t2 = angles of R1^T R3"},
                          false,
                          {},
                          true};
  const std::pair<std::string, double> first_a2[] = {{"t1 generic", 1.1}, {"t1 at lock", 0.0}};
  const std::pair<double, double> composed_angles[] = {{0.3, -1.1}, {2.5, 0.9}};
  for (const bool at_pi : {false, true})
    for (const auto& [which, b1] : first_a2)
      for (const auto& [a1, a3] : composed_angles) {
        Direction d{
            std::string(at_pi ? "a2->pi " : "a2->0 ") + which + " a1=" + angle_label(a1) + " a3=" + angle_label(a3),
            nullptr};
        d.pair_at = [at_pi, b1, a1, a3](double delta) {
          const Pose t1 = sweep_pose(0.4, b1, 1.2);
          const Matrix3<double> R1 = rotation_of(kZyz, t1[kRoll], t1[kPitch], t1[kYaw]);
          const EulerAngles<double> e =
              proper_angles_from_rotation(multiply(transpose(R1), rotation_of(kZyz, a1, a2_near(at_pi, delta), a3)));
          return std::pair{t1, sweep_pose(e.roll, e.pitch, e.yaw)};
        };
        compose_output.directions.push_back(std::move(d));
      }
  approaches.push_back(std::move(compose_output));

  // (+): R1 R2 = Rz(t1.a3) Ry(b1) Rz(t1.a1 + t2.a3) Ry(b2) Rz(t2.a1): with the
  // turn between them 0, b1 + b2 -> 0 or pi; with it pi, b1 - b2 -> 0 or pi.
  Approach a2_sum{{"compose_a2_sum",
                   "(+): the turn between the a2s 0 and b1 + b2 -> 0 or pi (t1's share 1/2), or the turn pi and "
                   "b1 - b2 -> 0 or pi (b1 = 2)"},
                  false,
                  {},
                  true};
  for (const bool at_pi : {false, true}) {
    Direction sum{std::string(at_pi ? "b1+b2->pi" : "b1+b2->0"), nullptr};
    sum.pair_at = [at_pi](double delta) {
      const double total = a2_near(at_pi, delta);
      return std::pair{sweep_pose(0.0, total / 2, 0.7), sweep_pose(-1.3, total - total / 2, 0.0)};
    };
    a2_sum.directions.push_back(std::move(sum));
    Direction difference{std::string(at_pi ? "turn pi, b1-b2->pi" : "turn pi, b1-b2->0"), nullptr};
    difference.pair_at = [at_pi](double delta) {
      constexpr double b1 = 2.0, between1 = pi - 0.2;
      return std::pair{sweep_pose(between1, b1, 0.7), sweep_pose(-1.3, b1 - a2_near(at_pi, delta), 0.2)};
    };
    a2_sum.directions.push_back(std::move(difference));
  }
  approaches.push_back(std::move(a2_sum));
  return approaches;
}

}  // namespace ominus::verify
