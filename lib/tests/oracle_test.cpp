// The oracle is validated against a method that shares nothing with it but the
// value functions: central differences in 100-digit arithmetic.  Its 113-bit
// values are also checked against the same value functions in 100 digits.
#include <gtest/gtest.h>

#include <random>

#include "ominus/oracle_jet.hpp"
#include "oracle_validation.hpp"

using namespace ominus::detail;             // lib's internals (lib/ominus/)
using namespace ominus::detail::oracle;     // the jets
using namespace ominus::oracle_validation;  // 100-digit measures

namespace ominus::oracle {
namespace {

std::vector<Pose> sample_poses(int count) {
  std::mt19937_64 random(20261214);
  std::uniform_real_distribution<double> translation(-10, 10), angle(-3.14, 3.14), pitch(-1.5, 1.5);
  std::vector<Pose> poses;
  for (int k = 0; k < count; ++k) {
    Pose t;
    t << translation(random), translation(random), translation(random), angle(random), pitch(random), angle(random);
    poses.push_back(t);
  }
  return poses;
}

TEST(Oracle, InverseJacobianAgreesWithWideCentralDifferences) {
  double worst = 100;
  for (const Pose& t : sample_poses(200)) {
    const InverseJet<Real> jet = inverse_jet(t);
    const JacobianOf<Wide> J =
        central_differences([](const PoseOf<Wide>& p) { return inverse_value(p); }, widen_pose(t));
    worst = std::min(worst, digits(frobenius_difference(jet.J_inv_t, J), frobenius(J)));
  }
  RecordProperty("worst_significant_digits", std::to_string(worst));
  std::cout << "J(-): oracle vs 100-digit central differences agree to " << worst
            << " significant digits (worst of 200)\n";
  EXPECT_GE(worst, kRequiredDigits);
}

TEST(Oracle, ComposeJacobiansAgreeWithWideCentralDifferences) {
  const std::vector<Pose> poses = sample_poses(200);
  double worst = 100;
  for (std::size_t k = 0; k + 1 < poses.size(); k += 2) {
    const Pose &t1 = poses[k], &t2 = poses[k + 1];
    const ComposeJet<Real> jet = compose_jet(t1, t2);
    const PoseOf<Wide> w1 = widen_pose(t1), w2 = widen_pose(t2);
    const JacobianOf<Wide> J1 = central_differences([&](const PoseOf<Wide>& p) { return compose_value(p, w2); }, w1);
    const JacobianOf<Wide> J2 = central_differences([&](const PoseOf<Wide>& p) { return compose_value(w1, p); }, w2);
    worst = std::min({worst, digits(frobenius_difference(jet.J_compose_t1, J1), frobenius(J1)),
                      digits(frobenius_difference(jet.J_compose_t2, J2), frobenius(J2))});
  }
  std::cout << "J1(+), J2(+): oracle vs 100-digit central differences agree to " << worst
            << " significant digits (worst of 100 pairs)\n";
  EXPECT_GE(worst, kRequiredDigits);
}

TEST(Oracle, ValuesAgreeWithHundredDigitEvaluation) {
  double worst = 100;
  for (const Pose& t : sample_poses(200)) {
    const PoseOf<Wide> exact = inverse_value(widen_pose(t));
    const PoseOf<Wide> oracle = widen(inverse_jet(t).pose);
    for (std::size_t i = 0; i < 6; ++i)
      worst = std::min(worst, digits(abs(oracle[i] - exact[i]), std::max(Wide(1), abs(exact[i]))));
  }
  std::cout << "(-)t: 113-bit oracle vs 100-digit evaluation agree to " << worst << " digits (worst of 200)\n";
  EXPECT_GE(worst, 30);
}

// A wrong derivative rule in the dual numbers would be caught above; this
// shows the check itself can fail: a Jacobian off by 1e-20 relative is refused.
TEST(Oracle, ValidationRejectsAPerturbedJacobian) {
  const Pose t = sample_poses(1).front();
  InverseJet<Real> jet = inverse_jet(t);
  jet.J_inv_t[3][4] *= Real(1) + Real(1e-20);
  const JacobianOf<Wide> J = central_differences([](const PoseOf<Wide>& p) { return inverse_value(p); }, widen_pose(t));
  EXPECT_LT(digits(frobenius_difference(jet.J_inv_t, J), frobenius(J)), kRequiredDigits);
}

}  // namespace
}  // namespace ominus::oracle
