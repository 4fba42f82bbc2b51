// The oracle is validated against a method that shares nothing with it but the
// value functions: central differences in 100-digit arithmetic.  Its 113-bit
// values are also checked against the same value functions in 100 digits.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <random>

#include "ominus/oracle_jet.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)
using namespace ominus::detail::oracle;  // the jets

namespace ominus::oracle {
namespace {

using Wide = boost::multiprecision::cpp_bin_float_100;

// Relative agreement in significant digits: -log10(|a - b| / |b|).
double digits(const Wide& difference, const Wide& scale) {
  if (difference == 0) return 100;
  return -static_cast<double>(log10(difference / scale));
}

template <std::size_t N>
std::array<Wide, N> widen(const std::array<Real, N>& a) {
  std::array<Wide, N> w;
  for (std::size_t i = 0; i < N; ++i) w[i] = Wide(a[i]);
  return w;
}

// d f / d t by central differences, step h: truncation error O(h^2 f''') and
// rounding O(1e-100 / h); h = 1e-30 leaves both far below 1e-40.
template <class F>
JacobianOf<Wide> central_differences(F f, const PoseOf<Wide>& t) {
  const Wide h("1e-30");
  JacobianOf<Wide> J;
  for (std::size_t j = 0; j < 6; ++j) {
    PoseOf<Wide> plus = t, minus = t;
    plus[j] += h;
    minus[j] -= h;
    const PoseOf<Wide> fp = f(plus), fm = f(minus);
    for (std::size_t i = 0; i < 6; ++i) J[i][j] = (fp[i] - fm[i]) / (2 * h);
  }
  return J;
}

Wide frobenius(const JacobianOf<Wide>& A) {
  Wide s = 0;
  for (const auto& row : A)
    for (const Wide& x : row) s += x * x;
  return sqrt(s);
}

Wide frobenius_difference(const JacobianOf<Real>& A, const JacobianOf<Wide>& B) {
  Wide s = 0;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < 6; ++j) {
      const Wide d = Wide(A[i][j]) - B[i][j];
      s += d * d;
    }
  return sqrt(s);
}

PoseOf<Wide> widen_pose(const Pose& t) {
  PoseOf<Wide> w;
  for (int i = 0; i < 6; ++i) w[static_cast<std::size_t>(i)] = Wide(t[i]);
  return w;
}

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

constexpr double kRequiredDigits = 25;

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
