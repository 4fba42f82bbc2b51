// The Euler-angle sequences (docs/design.md §12): their names, their
// definitions, and the exact reduction of each to its core.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Geometry>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "ominus/dual.hpp"
#include "ominus/euler.hpp"
#include "ominus/rotation.hpp"
#include "ominus/sequence.hpp"
#include "ominus/sequence_reduction.hpp"
#include "ominus/sequence_rotation.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus {

// RapidCheck prints a counterexample's sequence by its name.
std::ostream& operator<<(std::ostream& out, Sequence s) { return out << name_of(s); }

namespace {

constexpr double pi = std::numbers::pi;
constexpr double eps = std::numeric_limits<double>::epsilon();

// The names in the order of kAllSequences (docs/design.md §12.1).
const std::vector<std::string> kScipyNames = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx",
                                              "yxy", "yzy", "zxz", "zyz", "XYZ", "XZY", "YXZ", "YZX",
                                              "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};

TEST(Sequence, ScipyNamesRoundTripInTheDocumentedOrder) {
  ASSERT_EQ(kAllSequences.size(), kScipyNames.size());
  for (std::size_t n = 0; n < kAllSequences.size(); ++n) {
    const Sequence s = kAllSequences[n];
    EXPECT_TRUE(s.valid());
    EXPECT_EQ(name_of(s), kScipyNames[n]);
    EXPECT_EQ(parse_sequence(kScipyNames[n]), s) << kScipyNames[n];
    EXPECT_EQ(s.intrinsic, n >= 12);
    EXPECT_EQ(s.proper(), n % 12 >= 6);
  }
  EXPECT_EQ(kAllSequences[0], kXyz);
}

TEST(Sequence, Transforms3dNamesRoundTrip) {
  std::set<std::string> names;
  for (const Sequence s : kAllSequences) {
    const std::string name = transforms3d_name_of(s);
    EXPECT_EQ(parse_sequence(name), s) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 24u);
  // 's' is scipy's lower case, 'r' its upper case, in the same angle order.
  EXPECT_EQ(parse_sequence("sxyz"), kXyz);
  EXPECT_EQ(parse_sequence("szyz"), kZyz);
  EXPECT_EQ(parse_sequence("rzyx"), parse_sequence("ZYX"));
  EXPECT_EQ(parse_sequence("rzyx"), kIntrinsicZyx);
  EXPECT_EQ(parse_sequence("rzyz"), kIntrinsicZyz);
  EXPECT_EQ(parse_sequence("rzxz"), kIntrinsicZxz);
  EXPECT_EQ(parse_sequence("syxz"), parse_sequence("yxz"));
  EXPECT_EQ(transforms3d_name_of(kIntrinsicZyx), "rzyx");
  EXPECT_EQ(transforms3d_name_of(kXyz), "sxyz");
  EXPECT_EQ(name_of(kIntrinsicZyx), "ZYX");
}

TEST(Sequence, RejectsWhatNamesNoSequence) {
  for (const std::string_view bad : {"",     "x",    "xy",  "xyzx", "xYz", "Xyz",   "xyZ",  "xxz",  "xyy",  "XXY",
                                     "ZYY",  "xxx",  "abc", "xya",  "XYA", "sXYZ",  "rXYZ", "Sxyz", "Rzyx", "txyz",
                                     "sxxz", "rxyy", "s",   "r",    "sxy", "sxyzz", "x y",  "xy ",  " xyz", "sx yz"})
    EXPECT_FALSE(parse_sequence(bad)) << '"' << bad << '"';
  EXPECT_FALSE(parse_sequence(std::string_view("xyz\0", 4)));
  EXPECT_FALSE(parse_sequence(std::string_view("x\0z", 3)));
}

// Eigen's product of AngleAxis: the definitions of docs/design.md §12.2, built
// independently of elementary_rotation.
Rotation by_angle_axis(Sequence s, double a1, double a2, double a3) {
  const auto axis = [](Axis e) { return Eigen::Vector3d::Unit(static_cast<Eigen::Index>(e)); };
  const Eigen::AngleAxisd r1(a1, axis(s.axes[0])), r2(a2, axis(s.axes[1])), r3(a3, axis(s.axes[2]));
  return (s.intrinsic ? Rotation(r1 * r2 * r3) : Rotation(r3 * r2 * r1));
}

double max_difference(const Matrix3<double>& A, const Matrix3<double>& B) {
  double d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      d = std::max(d, std::abs(A[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] -
                               B[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]));
  return d;
}

// Angles of any size, and at and next to the lock of either kind (docs/design.md §12.3).
rc::Gen<double> any_angle() {
  const auto fraction = rc::gen::map(rc::gen::inRange(0, 1 << 30), [](int k) { return std::ldexp(k, -30); });
  const auto lock = rc::gen::element(0.0, -0.0, pi / 2, -pi / 2, pi, -pi, 3 * pi / 2);
  const auto offset = rc::gen::map(rc::gen::inRange(-60, -1), [](int e) { return std::ldexp(1.0, e); });
  return rc::gen::oneOf(rc::gen::map(fraction, [](double u) { return 8 * u - 4; }),
                        rc::gen::map(fraction, [](double u) { return 2e6 * u - 1e6; }),
                        rc::gen::map(fraction, [](double u) { return 2e15 * u - 1e15; }), lock,
                        rc::gen::apply([](double a, double d, bool up) { return a + (up ? d : -d); }, lock, offset,
                                       rc::gen::arbitrary<bool>()),
                        rc::gen::apply([](double a, bool up) { return std::nextafter(a, up ? 10.0 : -10.0); }, lock,
                                       rc::gen::arbitrary<bool>()));
}

rc::Gen<Sequence> any_sequence() { return rc::gen::elementOf(kAllSequences); }

RC_GTEST_PROP(Sequence, RotationIsTheDefinition, ()) {
  const Sequence s = *any_sequence();
  const double a1 = *any_angle(), a2 = *any_angle(), a3 = *any_angle();
  RC_LOG() << name_of(s) << " " << a1 << " " << a2 << " " << a3 << "\n";
  // Eigen multiplies AngleAxis as quaternions, of the half angles: a few more roundings.
  RC_ASSERT(max_difference(rotation_of(s, a1, a2, a3), to_array(by_angle_axis(s, a1, a2, a3))) <= 16 * eps);
}

// Bit for bit, but for the sign of a zero entry (a product with an exact zero).
bool same_entries(const Matrix3<double>& A, const Matrix3<double>& B) {
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (std::bit_cast<std::uint64_t>(A[i][j]) != std::bit_cast<std::uint64_t>(B[i][j]) &&
          !(A[i][j] == 0 && B[i][j] == 0))
        return false;
  return true;
}

RC_GTEST_PROP(Sequence, XyzIsTodaysRotation, ()) {
  const double psi = *any_angle(), theta = *any_angle(), phi = *any_angle();
  RC_ASSERT(same_entries(rotation_of(kXyz, psi, theta, phi), rotation_from_euler(psi, theta, phi)));
}

// transforms3d's documented examples: euler2mat(1, 2, 3, 'syxz') and
// euler2mat(1, 2, 3, 'ryzx') (row 0 summed), euler2quat(1, 2, 3, 'ryxz').
TEST(Sequence, MatchesTransforms3dExamples) {
  const auto row_sum = [](const Matrix3<double>& R) { return R[0][0] + R[0][1] + R[0][2]; };
  EXPECT_NEAR(row_sum(rotation_of(*parse_sequence("syxz"), 1.0, 2.0, 3.0)), -1.34786452, 1e-8);
  EXPECT_NEAR(row_sum(rotation_of(*parse_sequence("ryzx"), 1.0, 2.0, 3.0)), -0.383436184, 1e-9);
  const Eigen::Quaterniond q(to_eigen(rotation_of(*parse_sequence("ryxz"), 1.0, 2.0, 3.0)));
  const Eigen::Vector4d wxyz(q.w(), q.x(), q.y(), q.z()), documented(0.435953, 0.310622, -0.718287, 0.444435);
  // q and -q are the same rotation.
  EXPECT_LT(std::min((wxyz - documented).cwiseAbs().maxCoeff(), (wxyz + documented).cwiseAbs().maxCoeff()), 1e-6);
}

// P as a matrix: P p is the core's translation.
Matrix3<double> p_of(const SequenceReduction& r) {
  Matrix3<double> P{};
  for (std::size_t c = 0; c < 3; ++c) P[c][static_cast<std::size_t>(r.axis_of[c])] = r.translation_sign[c];
  return P;
}

TEST(Sequence, ChangeOfAxesIsARotation) {
  for (const Sequence s : kAllSequences) {
    const SequenceReduction r = reduction_of(s);
    const Rotation P = to_eigen(p_of(r));
    EXPECT_EQ(P.determinant(), 1.0) << name_of(s);
    EXPECT_EQ(P * P.transpose(), Rotation::Identity()) << name_of(s);
    EXPECT_EQ(core_of(r), s.proper() ? kZyz : kXyz);
  }
  EXPECT_EQ(reduction_of(kXyz), (SequenceReduction{false, {0, 1, 2}, {1, 1, 1}, {0, 1, 2}, {1, 1, 1}}));
  EXPECT_EQ(reduction_of(kZyz), (SequenceReduction{true, {0, 1, 2}, {1, 1, 1}, {0, 1, 2}, {1, 1, 1}}));
}

Pose pose_of(double x, double y, double z, double a1, double a2, double a3) {
  Pose t;
  t << x, y, z, a1, a2, a3;
  return t;
}

// R_s(a) = P^T R_core(D a) P, to a few ulps (docs/design.md §12.4).
RC_GTEST_PROP(Sequence, ReductionIsAChangeOfAxes, ()) {
  const Sequence s = *any_sequence();
  const double a1 = *any_angle(), a2 = *any_angle(), a3 = *any_angle();
  RC_LOG() << name_of(s) << " " << a1 << " " << a2 << " " << a3 << "\n";
  const SequenceReduction r = reduction_of(s);
  const Pose b = to_core(r, pose_of(0, 0, 0, a1, a2, a3));
  const Matrix3<double> P = p_of(r);
  const Matrix3<double> R_core = rotation_of(core_of(r), b[3], b[4], b[5]);
  RC_ASSERT(max_difference(rotation_of(s, a1, a2, a3), multiply(transpose(P), multiply(R_core, P))) <= 4 * eps);
}

// The translation moves with P too: P (R p) = R_core (P p).
RC_GTEST_PROP(Sequence, TranslationMovesWithTheAxes, ()) {
  const Sequence s = *any_sequence();
  const double a1 = *any_angle(), a2 = *any_angle(), a3 = *any_angle();
  const double x = *any_angle(), y = *any_angle(), z = *any_angle();
  const SequenceReduction r = reduction_of(s);
  const Pose u = to_core(r, pose_of(x, y, z, a1, a2, a3));
  const Vector3<double> moved = multiply(p_of(r), multiply(rotation_of(s, a1, a2, a3), Vector3<double>{x, y, z}));
  const Vector3<double> in_core =
      multiply(rotation_of(core_of(r), u[3], u[4], u[5]), Vector3<double>{u[0], u[1], u[2]});
  const double scale = std::max({1.0, std::abs(x), std::abs(y), std::abs(z)});
  for (std::size_t i = 0; i < 3; ++i) RC_ASSERT(std::abs(moved[i] - in_core[i]) <= 16 * eps * scale);
}

// Canonical angles of a sequence (docs/design.md §12.3), at and next to the range's ends.
rc::Gen<double> outer_angle() {
  const auto fraction = rc::gen::map(rc::gen::inRange(0, 1 << 30), [](int k) { return std::ldexp(k, -30); });
  return rc::gen::oneOf(rc::gen::map(fraction, [](double u) { return pi - 2 * pi * u; }),
                        rc::gen::element(pi, std::nextafter(pi, 0.0), std::nextafter(-pi, 0.0), 0.0,
                                         std::numeric_limits<double>::denorm_min(), -1e-300, pi / 2, -pi / 2));
}
rc::Gen<double> middle_angle(bool proper) {
  const auto fraction = rc::gen::map(rc::gen::inRange(0, (1 << 30) + 1), [](int k) { return std::ldexp(k, -30); });
  if (proper)
    return rc::gen::oneOf(rc::gen::map(fraction, [](double u) { return pi * u; }),
                          rc::gen::element(0.0, pi, std::nextafter(pi, 0.0), 1e-300, pi / 2));
  return rc::gen::oneOf(rc::gen::map(fraction, [](double u) { return pi * u - pi / 2; }),
                        rc::gen::element(0.0, pi / 2, -pi / 2, std::nextafter(pi / 2, 0.0),
                                         std::nextafter(-pi / 2, 0.0), 1e-300, -1e-300));
}

// The ranges of docs/design.md §12.3.
bool in_canonical_ranges(Sequence s, const Pose& t) {
  const auto in_outer = [](double a) { return a > -pi && a <= pi; };
  const bool middle = s.proper() ? t[4] >= 0 && t[4] <= pi : t[4] >= -pi / 2 && t[4] <= pi / 2;
  return in_outer(t[3]) && middle && in_outer(t[5]);
}

// In range, and no zero is -0.
bool is_canonical(Sequence s, const Pose& t) {
  for (int i = 3; i < 6; ++i)
    if (t[i] == 0 && std::signbit(t[i])) return false;
  return in_canonical_ranges(s, t);
}

bool same_bits(const Pose& a, const Pose& b) {
  for (int i = 0; i < 6; ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

rc::Gen<Pose> canonical_pose(Sequence s) {
  return rc::gen::apply(
      [](double x, double y, double z, double a1, double a2, double a3) { return pose_of(x, y, z, a1, a2, a3); },
      rc::gen::element(0.0, 1.0, -2.5), rc::gen::element(0.0, -1.0, 3.5), rc::gen::element(0.0, 7.0, -0.0),
      outer_angle(), middle_angle(s.proper()), outer_angle());
}

RC_GTEST_PROP(Sequence, ToCoreAndBackIsTheIdentityOnCanonicalPoses, ()) {
  const Sequence s = *any_sequence();
  const SequenceReduction r = reduction_of(s);
  const Pose t = *canonical_pose(s);
  const Pose u = to_core(r, t);
  RC_LOG() << name_of(s) << " t = " << t.transpose() << ", core " << u.transpose() << "\n";
  RC_ASSERT(is_canonical(core_of(r), u));
  RC_ASSERT(same_bits(from_core(r, u), t));
}

RC_GTEST_PROP(Sequence, FromCoreAndBackIsTheIdentityOnCanonicalPoses, ()) {
  const Sequence s = *any_sequence();
  const SequenceReduction r = reduction_of(s);
  const Pose u = *canonical_pose(core_of(r));
  const Pose t = from_core(r, u);
  RC_LOG() << name_of(s) << " core " << u.transpose() << ", t = " << t.transpose() << "\n";
  RC_ASSERT(is_canonical(s, t));
  RC_ASSERT(same_bits(to_core(r, t), u));
}

TEST(Sequence, NegatedAngleStaysCanonical) {
  EXPECT_EQ(negated_angle(pi), pi);
  EXPECT_EQ(negated_angle(-pi), pi);
  EXPECT_EQ(negated_angle(std::nextafter(-pi, 0.0)), std::nextafter(pi, 0.0));
  EXPECT_EQ(negated_angle(1.5), -1.5);
  EXPECT_EQ(negated_angle(-1e300), 1e300);
  EXPECT_EQ(negated_angle(4.0), -4.0);  // beyond the range: negated only, never reduced
  EXPECT_FALSE(std::signbit(negated_angle(0.0)));
  EXPECT_FALSE(std::signbit(negated_angle(-0.0)));
}

// A flipped zero is +0 both ways: xzy's middle angle (the sign of the odd permutation).
TEST(Sequence, FlippedZeroIsPositive) {
  const SequenceReduction r = reduction_of(*parse_sequence("xzy"));
  ASSERT_EQ(r.angle_sign[1], -1);
  EXPECT_FALSE(std::signbit(to_core(r, pose_of(0, 0, 0, 1, 0.0, 1))[4]));
  EXPECT_FALSE(std::signbit(from_core(r, pose_of(0, 0, 0, 1, 0.0, 1))[4]));
  EXPECT_EQ(to_core(r, pose_of(0, 0, 0, 1, -0.0, 1))[4], 0.0);
}

// At exact lock the core gives its last angle (applied last, about fixed axes)
// 0; that is a3 of an extrinsic sequence and a1 of an intrinsic one, unsigned.
TEST(Sequence, RuleAtLockZeroesTheAngleAppliedLastAboutFixedAxes) {
  for (const Sequence s : kAllSequences) {
    const SequenceReduction r = reduction_of(s);
    EXPECT_EQ(r.angle_slot[2], s.intrinsic ? 0 : 2) << name_of(s);
    EXPECT_EQ(r.angle_sign[2], 1) << name_of(s);
    EXPECT_EQ(r.angle_slot[1], 1) << name_of(s);  // the lock is a2's, in every sequence
  }
}

// J_s = D^T J_core D, with D built column by column from to_core.
TEST(Sequence, JacobianIsConjugatedByD) {
  Jacobian J_core;
  for (int i = 0; i < 36; ++i) J_core(i / 6, i % 6) = 1 + i + 0.5 * (i % 5);
  for (const Sequence s : kAllSequences) {
    const SequenceReduction r = reduction_of(s);
    Jacobian D;
    for (int j = 0; j < 6; ++j) D.col(j) = to_core(r, Pose::Unit(j));
    EXPECT_EQ(jacobian_from_core(r, J_core), D.transpose() * J_core * D) << name_of(s);
  }
}

// Angles of moderate size for the through-the-core tests, also at and next to lock.
rc::Gen<double> moderate_angle() {
  const auto fraction = rc::gen::map(rc::gen::inRange(0, 1 << 30), [](int k) { return std::ldexp(k, -30); });
  const auto lock = rc::gen::element(0.0, pi / 2, -pi / 2, pi);
  const auto offset = rc::gen::map(rc::gen::inRange(-40, -1), [](int e) { return std::ldexp(1.0, e); });
  return rc::gen::oneOf(rc::gen::map(fraction, [](double u) { return 8 * u - 4; }), lock,
                        rc::gen::apply([](double a, double d) { return a + d; }, lock, offset));
}

rc::Gen<Sequence> tait_bryan_sequence() {
  return rc::gen::suchThat(any_sequence(), [](Sequence s) { return !s.proper(); });
}

PoseOf<double> any_pose() {
  return {*moderate_angle(), *moderate_angle(), *moderate_angle(),
          *moderate_angle(), *moderate_angle(), *moderate_angle()};
}

Matrix3<double> rotation_of_pose(Sequence s, const PoseOf<double>& t) { return rotation_of(s, t[3], t[4], t[5]); }

// The plain angles of euler.hpp lose about u / c' next to the output's lock
// (docs/design.md §5): the tolerance of a rotation through them.
double plain_tolerance(const PoseOf<double>& core_output, double ulps) {
  return ulps * eps / std::min(1.0, std::abs(std::cos(core_output[4])));
}

// (-)_s = D^-1 (-)_xyz D (docs/design.md §12.5), with the plain (-) of euler.hpp
// as the core: the translation is -R^T p, the rotation R^T, the angles canonical.
RC_GTEST_PROP(Sequence, InverseThroughTheCoreIsTheInverse, ()) {
  const Sequence s = *tait_bryan_sequence();
  const SequenceReduction r = reduction_of(s);
  const PoseOf<double> t = any_pose();
  const PoseOf<double> core = inverse_value(to_core(r, t));
  const PoseOf<double> inv = from_core(r, core);
  const Matrix3<double> Rt = transpose(rotation_of_pose(s, t));
  const Vector3<double> p = multiply(Rt, Vector3<double>{t[0], t[1], t[2]});
  RC_LOG() << name_of(s) << "\n";
  for (std::size_t i = 0; i < 3; ++i) RC_ASSERT(std::abs(inv[i] + p[i]) <= 32 * eps);
  RC_ASSERT(max_difference(rotation_of_pose(s, inv), Rt) <= plain_tolerance(core, 32));
  RC_ASSERT(in_canonical_ranges(s, as_pose(inv)));  // the plain core may give -0
}

// t1 (+)_s t2 = D^-1 ((D t1) (+)_xyz (D t2)): translation R1 p2 + p1, rotation R1 R2.
RC_GTEST_PROP(Sequence, ComposeThroughTheCoreIsTheComposition, ()) {
  const Sequence s = *tait_bryan_sequence();
  const SequenceReduction r = reduction_of(s);
  const PoseOf<double> t1 = any_pose(), t2 = any_pose();
  const PoseOf<double> core = compose_value(to_core(r, t1), to_core(r, t2));
  const PoseOf<double> t12 = from_core(r, core);
  const Matrix3<double> R1 = rotation_of_pose(s, t1);
  const Vector3<double> p = multiply(R1, Vector3<double>{t2[0], t2[1], t2[2]});
  RC_LOG() << name_of(s) << "\n";
  for (std::size_t i = 0; i < 3; ++i) RC_ASSERT(std::abs(t12[i] - (p[i] + t1[i])) <= 64 * eps);
  RC_ASSERT(max_difference(rotation_of_pose(s, t12), multiply(R1, rotation_of_pose(s, t2))) <=
            plain_tolerance(core, 64));
}

using Dual6 = Dual<double, 6>;

// The translation of (-)t, -R^T p, of a sequence's pose by its definition, with
// its derivative in each of the 6 components.
std::array<Dual6, 3> inverse_translation(Sequence s, const PoseOf<double>& t) {
  PoseOf<Dual6> x;
  for (std::size_t i = 0; i < 6; ++i) x[i] = Dual6::variable(t[i], static_cast<int>(i));
  const Matrix3<Dual6> Rt = transpose(rotation_of(s, x[3], x[4], x[5]));
  const Vector3<Dual6> p = multiply(Rt, Vector3<Dual6>{x[0], x[1], x[2]});
  return {-p[0], -p[1], -p[2]};
}

// J_s = D^-1 J_core(D t) D, on J(-)'s translation rows (which D keeps apart
// from the angle rows), each side differentiated from the definition.
RC_GTEST_PROP(Sequence, JacobianThroughTheCoreIsTheDerivative, ()) {
  const Sequence s = *any_sequence();
  const SequenceReduction r = reduction_of(s);
  const PoseOf<double> t = any_pose();
  const std::array<Dual6, 3> direct = inverse_translation(s, t);
  const std::array<Dual6, 3> core = inverse_translation(core_of(r), to_core(r, t));
  Jacobian J_core = Jacobian::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 6; ++j) J_core(i, j) = core[static_cast<std::size_t>(i)].d[static_cast<std::size_t>(j)];
  const Jacobian J = jacobian_from_core(r, J_core);
  RC_LOG() << name_of(s) << "\n";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 6; ++j)
      RC_ASSERT(std::abs(J(i, j) - direct[static_cast<std::size_t>(i)].d[static_cast<std::size_t>(j)]) <= 32 * eps);
}

}  // namespace
}  // namespace ominus
