#include "proper_generators.hpp"

#include <cmath>
#include <numbers>

#include "ominus/euler.hpp"
#include "ominus/proper_euler.hpp"
#include "ominus/sequence_rotation.hpp"

using ominus::detail::EulerAngles;
using ominus::detail::Matrix3;
using ominus::detail::multiply;
using ominus::detail::PoseOf;
using ominus::detail::proper_angles_from_rotation;
using ominus::detail::proper_inverse_value;
using ominus::detail::rotation_of;
using ominus::detail::transpose;

namespace ominus::props::proper {
namespace {
constexpr double pi = std::numbers::pi;                  // fl(pi): 1.2e-16 below pi
constexpr double pi_remainder = 1.2246467991473532e-16;  // pi - fl(pi), rounded
constexpr double kGenericMinSin = 0.27;

// 0 or fl(pi): the two values of a2 at the lock, shrinking toward 0.
rc::Gen<double> lock_value() {
  return rc::gen::map(rc::gen::resize(100, rc::gen::inRange(0, 2)), [](int k) { return k == 0 ? 0.0 : pi; });
}

Matrix3<double> zyz(double a1, double a2, double a3) { return rotation_of(kZyz, a1, a2, a3); }
}  // namespace

rc::Gen<Pose> generic_pose() {
  const auto pose =
      rc::gen::apply(make_pose, translation(10), symmetric_real(pi), symmetric_real(pi), symmetric_real(pi));
  return rc::gen::suchThat(pose, [](const Pose& t) { return std::abs(std::sin(t[kPitch])) >= kGenericMinSin; });
}

rc::Gen<Pose> near_lock_pose() {
  return rc::gen::apply([](const Eigen::Vector3d& p, double lock, double side, double twin, double delta, double a1,
                           double a3) { return make_pose(p, a1, twin * (lock + side * delta), a3); },
                        translation(10), lock_value(), sign(), sign(), log_uniform_small(0.5, 17), symmetric_real(pi),
                        symmetric_real(pi));
}

rc::Gen<Pose> lock_family_pose() {
  return rc::gen::apply([](const Eigen::Vector3d& p, double lock, double twin, double d2, double a1,
                           double a3) { return make_pose(p, a1, twin * lock + d2, a3); },
                        translation(10), lock_value(), sign(), offset(), symmetric_real(pi), symmetric_real(pi));
}

rc::Gen<Pose> input_lock_pose() {
  return rc::gen::apply([](const Eigen::Vector3d& p, double lock, double twin, double d, double a1,
                           double a3) { return make_pose(p, a1, twin * lock + d, a3); },
                        translation(10), lock_value(), sign(),
                        rc::gen::weightedOneOf<double>({{1, rc::gen::just(0.0)}, {2, symmetric_real(1e-12)}}),
                        symmetric_real(pi), symmetric_real(pi));
}

PoseShapes pose_shapes() {
  return {lock_family_pose(), near_lock_pose(), generic_pose(), input_lock_pose(), tiny_angle_pose()};
}

namespace {
// t2 = the zyz angles of R1^T R3, R3 next to lock from every direction (its
// a1 and a3 at random), t1 at random.
rc::Gen<PosePair> output_near_lock_pair() {
  return rc::gen::apply(
      [](double lock, double side, double delta, double out1, double out3, double b1, double a1, double g1) {
        const Matrix3<double> R1 = zyz(a1, b1, g1);
        const EulerAngles<double> e =
            proper_angles_from_rotation(multiply(transpose(R1), zyz(out1, lock + side * delta, out3)));
        return PosePair{make_pose(Eigen::Vector3d::Zero(), a1, b1, g1),
                        make_pose(Eigen::Vector3d::Zero(), e.roll, e.pitch, e.yaw)};
      },
      lock_value(), sign(), log_uniform_small(0.5, 17), symmetric_real(pi), symmetric_real(pi), symmetric_real(pi),
      symmetric_real(pi), symmetric_real(pi));
}

// R1 R2 = Rz(t1.a3) M Rz(t2.a1), M = Ry(t1.a2) Rz(t1.a1 + t2.a3) Ry(t2.a2)
// (docs/design.md §13): with the turn between them t1.a1 + t2.a3 = 0 + e,
// M ~ Ry(b1 + b2); with pi + e, M ~ Ry(b1 - b2) Rz(pi).  b2 puts b1 +- b2 at
// 0 or fl(pi), + delta: the output's lock at both values, approached along b
// and along the turn between.  And b1 = fl(pi), b2 = (pi - fl(pi)) + delta:
// the two a2s' sum as near pi as two doubles come.
rc::Gen<PosePair> sum_at_lock_pair() {
  const auto signed_small = rc::gen::apply([](double s, double m) { return s * m; }, sign(), log_uniform_small(1, 18));
  const auto small_or_zero = rc::gen::weightedOneOf<double>({{1, rc::gen::just(0.0)}, {3, signed_small}});
  const auto general = rc::gen::apply(
      [](double lock, bool half_turn, double b1, double delta, double e, double between, double outer1, double outer2) {
        const double b2 = half_turn ? b1 - lock + delta : lock - b1 + delta;
        return PosePair{make_pose(Eigen::Vector3d::Zero(), between, b1, outer1),
                        make_pose(Eigen::Vector3d::Zero(), outer2, b2, (half_turn ? pi : 0.0) - between + e)};
      },
      lock_value(), rc::gen::arbitrary<bool>(), symmetric_real(pi), small_or_zero, small_or_zero, symmetric_real(pi),
      symmetric_real(pi), symmetric_real(pi));
  const auto exact_pi = rc::gen::apply(
      [](double delta, double e, double between, double outer1, double outer2) {
        return PosePair{make_pose(Eigen::Vector3d::Zero(), between, pi, outer1),
                        make_pose(Eigen::Vector3d::Zero(), outer2, pi_remainder + delta, -between + e)};
      },
      rc::gen::weightedOneOf<double>(
          {{3, signed_small},
           {2, rc::gen::apply([](double s, double m) { return s * m; }, sign(), log_uniform_small(18, 40))},
           {1, rc::gen::just(0.0)}}),
      small_or_zero, symmetric_real(pi), symmetric_real(pi), symmetric_real(pi));
  return rc::gen::weightedOneOf<PosePair>({{3, general}, {1, exact_pi}});
}

// t (+) ((-)t + small): next to the identity, which is at the lock.
rc::Gen<PosePair> near_inverse_pair() {
  return rc::gen::apply(
      [](const Pose& t, double d1, double d2, double d3) {
        const PoseOf<double> inv = proper_inverse_value(PoseOf<double>{t[0], t[1], t[2], t[3], t[4], t[5]});
        return PosePair{t, make_pose({inv[0], inv[1], inv[2]}, inv[3] + d1, inv[4] + d2, inv[5] + d3)};
      },
      rc::gen::oneOf(generic_pose(), near_lock_pose(), input_lock_pose()), offset(), offset(), offset());
}
}  // namespace

PairShapes pair_shapes() {
  return {output_near_lock_pair(), sum_at_lock_pair(),         input_lock_pair(input_lock_pose(), generic_pose()),
          pair_of(generic_pose()), pair_of(tiny_angle_pose()), near_inverse_pair()};
}

}  // namespace ominus::props::proper
