// The oracle in all 24 Euler-angle sequences against a definition of each that
// shares nothing with it: the sequence's rotation as the product of its three
// elementary rotations (Rodrigues' formula, 100 digits), and its angles read
// back from a 100-digit matrix by the atan2 formulas of its family.  The
// definition goes neither through the reduction D nor through the cores'
// value functions; J is its central differences in 100 digits.
//
// Two things are checked at each pose, random ones and ones next to either
// lock of a2 (c' from 1e-3 down to 3e-15):
//  - the oracle's own arithmetic (lib/oracle.cpp's path, rebuilt here: the
//    core's jet at D t in 113 bits, or 332 below kWideBelowCosPitch, moved
//    back by D^-1, before its one rounding to double): the rotation of its
//    angles to 30 digits and J to kRequiredDigits, less where 113 bits next
//    to lock cannot give them (required_digits); the translation to 30 digits;
//  - what oracle::inverse(t, s) and oracle::compose(t1, t2, s) return: that
//    arithmetic rounded once, bit for bit, and so every value and J entry
//    within half an ulp of the 100-digit truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ominus/oracle.hpp"
#include "ominus/oracle_jet.hpp"
#include "ominus/sequence_reduction.hpp"
#include "oracle_validation.hpp"

using namespace ominus::detail;             // lib's internals (lib/ominus/)
using namespace ominus::detail::oracle;     // the jets
using namespace ominus::oracle_validation;  // 100-digit measures

namespace ominus::oracle {
namespace {

// ---- The independent definition, 100 digits ----

using M3 = std::array<std::array<Wide, 3>, 3>;
using V3 = std::array<Wide, 3>;

const Wide& wide_pi() {
  static const Wide pi = boost::math::constants::pi<Wide>();
  return pi;
}

M3 operator*(const M3& A, const M3& B) {
  M3 C;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
  return C;
}

V3 operator*(const M3& A, const V3& v) {
  V3 w;
  for (std::size_t i = 0; i < 3; ++i) w[i] = A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2];
  return w;
}

M3 transposed(const M3& A) {
  M3 T;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) T[i][j] = A[j][i];
  return T;
}

// The last few values of a function that is asked the same again and again.
template <class Key, class Value>
class Recent {
 public:
  template <class F>
  Value get(const Key& key, F compute) {
    for (std::size_t i = 0; i < size_; ++i)
      if (entries_[i].first == key) return entries_[i].second;
    entries_[next_] = {key, compute()};
    const Value& value = entries_[next_].second;
    next_ = (next_ + 1) % entries_.size();
    size_ = std::max(size_, next_ == 0 ? entries_.size() : next_);
    return value;
  }

 private:
  std::array<std::pair<Key, Value>, 16> entries_;
  std::size_t next_ = 0, size_ = 0;
};

// Boost's 100-digit sine takes ~30 us and atan2 ~300 us: most of the test's
// time.  The angles the test needs are within 1e-12 of a double (an input,
// +- the step; a double estimate of an atan2), so it takes Boost's sine and
// cosine at that double once and the rest by power series, summed until the
// terms fall below 1e-110.
struct SinCos {
  Wide sin, cos;
};

const Wide& negligible() {
  static const Wide tiny("1e-110");
  return tiny;
}

// sin d and cos d for |d| < 1e-12.
SinCos small_sin_cos(const Wide& d) {
  const Wide minus_d2 = -d * d;
  Wide s = d, c = 1, s_term = d, c_term = 1;
  for (int k = 1; k < 30 && abs(c_term) > negligible(); ++k) {
    c_term *= minus_d2 / ((2 * k - 1) * (2 * k));
    s_term *= minus_d2 / ((2 * k) * (2 * k + 1));
    c += c_term;
    s += s_term;
  }
  return {s, c};
}

SinCos sin_cos(const Wide& a) {
  static thread_local Recent<double, SinCos> recent;
  const double a0 = static_cast<double>(a);
  const SinCos base = recent.get(a0, [a0] { return SinCos{sin(Wide(a0)), cos(Wide(a0))}; });
  const SinCos rest = small_sin_cos(a - Wide(a0));
  return {base.sin * rest.cos + base.cos * rest.sin, base.cos * rest.cos - base.sin * rest.sin};
}

// atan2(y, x): theta0 = the double atan2 is within 1e-15 of it, and
// tan(atan2(y, x) - theta0) = (y cos theta0 - x sin theta0) / (x cos theta0 + y sin theta0).
Wide atan2_100(const Wide& y, const Wide& x) {
  const double theta0 = std::atan2(static_cast<double>(y), static_cast<double>(x));
  const SinCos t = sin_cos(Wide(theta0));
  const Wide tan = (y * t.cos - x * t.sin) / (x * t.cos + y * t.sin), minus_tan2 = -tan * tan;
  Wide sum = tan, power = tan;
  for (int k = 1; k < 30 && abs(power) > negligible(); ++k) {
    power *= minus_tan2;
    sum += power / (2 * k + 1);
  }
  return theta0 + sum;
}

// Rodrigues: R_e(a) = I cos a + [e]x sin a + e e^T (1 - cos a).  With n, m the
// next axes in cyclic order, [e]x e_n = e_m.
M3 about(Axis axis, const Wide& a) {
  const auto e = static_cast<std::size_t>(axis) % 3, n = (e + 1) % 3, m = (e + 2) % 3;
  const SinCos t = sin_cos(a);
  M3 R;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      if (i == j)
        R[i][j] = i == e ? Wide(1) : t.cos;
      else if (i == m && j == n)
        R[i][j] = t.sin;
      else if (i == n && j == m)
        R[i][j] = -t.sin;
      else
        R[i][j] = 0;
    }
  return R;
}

// Extrinsic 'ijk': R_k(a3) R_j(a2) R_i(a1); intrinsic 'IJK': R_I(a1) R_J(a2) R_K(a3).
M3 rotation(Sequence s, const Wide& a1, const Wide& a2, const Wide& a3) {
  const M3 A = about(s.axes[0], a1), B = about(s.axes[1], a2), C = about(s.axes[2], a3);
  return s.intrinsic ? A * B * C : C * B * A;
}

// +1 if (a, b, the third axis) is a cyclic order of (x, y, z).
int parity(std::size_t a, std::size_t b) { return (b + 3 - a) % 3 == 1 ? 1 : -1; }

Wide canonical(const Wide& angle) {
  if (angle <= -wide_pi()) return angle + 2 * wide_pi();
  return angle > wide_pi() ? angle - 2 * wide_pi() : angle;
}

// Canonical angles of M in extrinsic axes (i, j, k), away from lock.  Written
// out from R = R_k(a3) R_j(a2) R_i(a1), e = parity(i, j):
//   Tait-Bryan: M[k][i] = -e s2, M[k][j] = e c2 s1, M[k][k] = c1 c2, M[j][i] = e c2 s3, M[i][i] = c2 c3;
//   proper (k = i, m the third axis): M[i][i] = c2, M[i][j] = s2 s1, M[i][m] = e s2 c1,
//   M[j][i] = s2 s3, M[m][i] = -e s2 c3.
// (IndependentDefinitionRoundTrips checks them.)
std::array<Wide, 3> extrinsic_angles(const std::array<Axis, 3>& axes, const M3& M) {
  const auto i = static_cast<std::size_t>(axes[0]), j = static_cast<std::size_t>(axes[1]);
  const int e = parity(i, j);
  if (axes[0] != axes[2]) {
    const auto k = static_cast<std::size_t>(axes[2]);
    return {canonical(atan2_100(e * M[k][j], M[k][k])), atan2_100(-e * M[k][i], hypot(M[k][j], M[k][k])),
            canonical(atan2_100(e * M[j][i], M[i][i]))};
  }
  const std::size_t m = 3 - i - j;
  return {canonical(atan2_100(M[i][j], e * M[i][m])), atan2_100(hypot(M[i][j], M[i][m]), M[i][i]),
          canonical(atan2_100(M[j][i], -e * M[m][i]))};
}

// Intrinsic 'IJK' (a1, a2, a3) is the product of extrinsic 'KJI' (a3, a2, a1).
std::array<Wide, 3> angles(Sequence s, const M3& M) {
  static thread_local Recent<std::pair<Sequence, M3>, std::array<Wide, 3>> recent;
  return recent.get({s, M}, [&]() -> std::array<Wide, 3> {
    if (!s.intrinsic) return extrinsic_angles(s.axes, M);
    const std::array<Wide, 3> a = extrinsic_angles({s.axes[2], s.axes[1], s.axes[0]}, M);
    return {a[2], a[1], a[0]};
  });
}

M3 rotation_of_pose(Sequence s, const PoseOf<Wide>& t) { return rotation(s, t[3], t[4], t[5]); }
V3 translation_of(const PoseOf<Wide>& t) { return {t[0], t[1], t[2]}; }

PoseOf<Wide> pose_of(const V3& p, const std::array<Wide, 3>& a) { return {p[0], p[1], p[2], a[0], a[1], a[2]}; }

// (-)t = (-R^T p, angles of R^T).
// -R^T p with R^T given.
V3 inverse_translation(const M3& Rt, const PoseOf<Wide>& t) {
  V3 p = Rt * translation_of(t);
  for (Wide& x : p) x = -x;
  return p;
}

// p1 + R1 p2.
V3 compose_translation(const M3& R1, const PoseOf<Wide>& t1, const PoseOf<Wide>& t2) {
  V3 p = R1 * translation_of(t2);
  for (std::size_t i = 0; i < 3; ++i) p[i] += t1[i];
  return p;
}

PoseOf<Wide> inverse_of(Sequence s, const PoseOf<Wide>& t) {
  const M3 Rt = transposed(rotation_of_pose(s, t));
  return pose_of(inverse_translation(Rt, t), angles(s, Rt));
}

// t1 (+) t2 = (p1 + R1 p2, angles of R1 R2).
PoseOf<Wide> compose_of(Sequence s, const PoseOf<Wide>& t1, const PoseOf<Wide>& t2) {
  const M3 R1 = rotation_of_pose(s, t1);
  return pose_of(compose_translation(R1, t1, t2), angles(s, R1 * rotation_of_pose(s, t2)));
}

// ---- The oracle's arithmetic in sequence s, before its rounding ----

// A sequence's jet in 100-digit numbers (the 113-bit ones held exactly).
struct Exact {
  PoseOf<Wide> pose;
  std::vector<JacobianOf<Wide>> J;  // J(-); or J1(+), J2(+)
  double cos_pitch;
};

// lib/oracle.cpp's path: the core's jet at D t, in 332 bits below
// kWideBelowCosPitch, moved back by D^-1 (from_core, and J_s[slot a][slot b] =
// sign a sign b J_core[a][b]).
template <class R>
PoseOf<Wide> pose_from_core(const SequenceReduction& r, const PoseOf<R>& core) {
  const PoseOf<R> t = from_core(r, core);
  PoseOf<Wide> w;
  for (std::size_t i = 0; i < 6; ++i) w[i] = Wide(t[i]);
  return w;
}

template <class R>
JacobianOf<Wide> jacobian_from_core(const SequenceReduction& r, const JacobianOf<R>& core) {
  JacobianOf<Wide> J;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      J[static_cast<std::size_t>(slot_of(r, a))][static_cast<std::size_t>(slot_of(r, b))] =
          sign_of(r, a) * sign_of(r, b) * Wide(core[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)]);
  return J;
}

template <class R>
Exact exact_from(const SequenceReduction& r, const InverseJet<R>& jet) {
  return {pose_from_core(r, jet.pose), {jacobian_from_core(r, jet.J_inv_t)}, static_cast<double>(jet.cos_pitch)};
}

template <class R>
Exact exact_from(const SequenceReduction& r, const ComposeJet<R>& jet) {
  return {pose_from_core(r, jet.pose),
          {jacobian_from_core(r, jet.J_compose_t1), jacobian_from_core(r, jet.J_compose_t2)},
          static_cast<double>(jet.cos_pitch)};
}

Exact exact_inverse(Sequence s, const Pose& t) {
  const SequenceReduction r = reduction_of(s);
  const Pose core = to_core(r, t);
  const InverseJet<Real> jet = inverse_jet(core, r.proper);
  if (jet.cos_pitch >= kWideBelowCosPitch) return exact_from(r, jet);
  return exact_from(r, inverse_jet(widen<Wide>(core), r.proper));
}

Exact exact_compose(Sequence s, const Pose& t1, const Pose& t2) {
  const SequenceReduction r = reduction_of(s);
  const Pose c1 = to_core(r, t1), c2 = to_core(r, t2);
  const ComposeJet<Real> jet = compose_jet(c1, c2, r.proper);
  if (jet.cos_pitch >= kWideBelowCosPitch) return exact_from(r, jet);
  return exact_from(r, compose_jet(widen<Wide>(c1), widen<Wide>(c2), r.proper));
}

// ---- Measures ----

// a - b for angles: on the branch through b.
Wide angle_difference(const Wide& a, const Wide& b) {
  Wide d = a - b;
  if (d > wide_pi()) d -= 2 * wide_pi();
  if (d < -wide_pi()) d += 2 * wide_pi();
  return d;
}

// Digits to which the rotation of `angles` is R: max entry difference, R's entries being O(1).
double rotation_digits(Sequence s, const PoseOf<Wide>& t, const M3& R) {
  const M3 Rt = rotation_of_pose(s, t);
  Wide worst = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) worst = std::max(worst, Wide(abs(Rt[i][j] - R[i][j])));
  return digits(worst, 1);
}

double translation_digits(const PoseOf<Wide>& t, const V3& p) {
  Wide norm = 1, worst = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    norm = std::max(norm, Wide(abs(p[i])));
    worst = std::max(worst, Wide(abs(t[i] - p[i])));
  }
  return digits(worst, norm);
}

// The canonical ranges of docs/design.md §12.3, in the arithmetic of the angles (pi of that arithmetic).
template <class S>
bool in_ranges(Sequence s, const S& a1, const S& a2, const S& a3, const S& pi) {
  const bool middle = s.proper() ? (0 <= a2 && a2 <= pi) : (-pi / 2 <= a2 && a2 <= pi / 2);
  return middle && -pi < a1 && a1 <= pi && -pi < a3 && a3 <= pi;
}

// |d - exact| in ulps of d, less an allowance of 1e-20 * scale for the error of the
// oracle's arithmetic before rounding (down to 1e-34 / c' >= 1e-20 relative).
// Correct rounding is <= 0.5.
double rounding_ulps(double d, const Wide& exact, const Wide& scale) {
  const double ulp = std::nextafter(std::abs(d), std::numeric_limits<double>::infinity()) - std::abs(d);
  const Wide excess = abs(Wide(d) - exact) - Wide("1e-20") * scale;
  return excess <= 0 ? 0 : static_cast<double>(excess / ulp);
}

double pose_rounding_ulps(const Pose& d, const PoseOf<Wide>& exact) {
  double worst = 0;
  const Wide norm = std::max({Wide(1), Wide(abs(exact[0])), Wide(abs(exact[1])), Wide(abs(exact[2]))});
  for (std::size_t i = 0; i < 3; ++i) worst = std::max(worst, rounding_ulps(d[static_cast<int>(i)], exact[i], norm));
  for (std::size_t i = 3; i < 6; ++i) {
    const Wide a = Wide(d[static_cast<int>(i)]);
    worst = std::max(worst, rounding_ulps(d[static_cast<int>(i)], a - angle_difference(a, exact[i]), 1));
  }
  return worst;
}

double jacobian_rounding_ulps(const Jacobian& d, const JacobianOf<Wide>& exact) {
  const Wide norm = frobenius(exact);
  double worst = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      worst = std::max(worst,
                       rounding_ulps(d(i, j), exact[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], norm));
  return worst;
}

bool same_bits(const Pose& d, const PoseOf<Wide>& exact) {
  for (int i = 0; i < 6; ++i)
    if (d[i] != static_cast<double>(exact[static_cast<std::size_t>(i)])) return false;
  return true;
}

bool same_bits(const Jacobian& d, const JacobianOf<Wide>& exact) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (d(i, j) != static_cast<double>(exact[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)])) return false;
  return true;
}

// The digits 113 bits allow next to lock: the vanishing entries of R keep
// 1e-34 absolute, so the angles that they decide and J keep ~1e-34 / c'
// (oracle_jet.hpp); 332 bits below kWideBelowCosPitch.  Two digits of margin.
double required_digits(double full, double cos_pitch) {
  if (cos_pitch < kWideBelowCosPitch) return full;
  return std::min(full, 32 + std::log10(cos_pitch));
}

constexpr double kRequiredValueDigits = 30;

// The worst agreement by decade of c' (the output's distance to lock; 1e-15
// stands for all below kWideBelowCosPitch, where the oracle has 332 bits).
struct Worst {
  struct Decade {
    double rotation = 100, jacobian = 100;
    int poses = 0;
  };
  std::map<int, Decade> decades;
  double translation = 100, value_ulps = 0, jacobian_ulps = 0;
  double value_margin = 100, jacobian_margin = 100;  // over required_digits
  int poses = 0;

  Decade& at(double cos_pitch) {
    const int decade = cos_pitch < kWideBelowCosPitch ? -15 : static_cast<int>(std::floor(std::log10(cos_pitch)));
    return decades[std::min(decade, 0)];
  }
  void print(const std::string& what) const {
    std::cout << what << ", " << poses << " in 24 sequences: translation " << translation
              << " digits; by c' (rotation, J digits):";
    for (const auto& [decade, worst] : decades)
      std::cout << " 1e" << decade << " " << worst.rotation << ", " << worst.jacobian << " (" << worst.poses << ");";
    std::cout << " margins over the requirement " << value_margin << ", " << jacobian_margin
              << "; the doubles returned within " << value_ulps << " ulp (values), " << jacobian_ulps << " ulp (J)\n";
  }
};

std::string text_of(Sequence s, const std::vector<Pose>& poses) {
  std::ostringstream text;
  text.precision(17);
  text << name_of(s) << " at";
  for (const Pose& t : poses) text << " [" << t.transpose() << "]";
  return text.str();
}

// ---- Samples ----

constexpr double pi = std::numbers::pi;

// The values of a2 at lock: +-pi/2 (Tait-Bryan), 0 and pi (proper).
std::array<double, 2> locks_of(Sequence s) { return s.proper() ? std::array{0.0, pi} : std::array{-pi / 2, pi / 2}; }

// a2 at `distance` from `lock`, inside the range.
double next_to(double lock, double distance) { return lock > 0 ? lock - distance : lock + distance; }

std::array<double, 3> random_angles(Sequence s, std::mt19937_64& random) {
  std::uniform_real_distribution<double> angle(-pi, pi), tait_bryan(-pi / 2, pi / 2), proper(0, pi);
  const double a1 = angle(random), a2 = s.proper() ? proper(random) : tait_bryan(random);
  return {a1, a2, angle(random)};
}

Pose pose_from(const std::array<double, 3>& p, const std::array<Wide, 3>& a) {
  Pose t;
  t << p[0], p[1], p[2], static_cast<double>(a[0]), static_cast<double>(a[1]), static_cast<double>(a[2]);
  return t;
}

std::array<double, 3> random_translation(std::mt19937_64& random) {
  std::uniform_real_distribution<double> position(-10, 10);
  return {position(random), position(random), position(random)};
}

Pose random_pose(Sequence s, std::mt19937_64& random) {
  const std::array<double, 3> a = random_angles(s, random);
  const std::array<double, 3> p = random_translation(random);
  Pose t;
  t << p[0], p[1], p[2], a[0], a[1], a[2];
  return t;
}

// The output's distances to lock sampled: at each lock these, and below
// kWideBelowCosPitch (where the oracle takes 332 bits, ten times the time) at
// one, the first in the extrinsic names and the second in the intrinsic ones.
// No closer: central differences with h = 1e-30 keep ~(h / c')^2 relative,
// 1e-31 at 3e-15.
std::vector<double> distances_to(Sequence s, double lock) {
  std::vector<double> distances{1e-3, 1e-6, 1e-9, 1e-12};
  if (lock == locks_of(s)[s.intrinsic ? 1 : 0]) distances.push_back(3e-15);
  return distances;
}

// Rotations of angles (a1, a2 next to lock, a3).

M3 near_lock(Sequence s, double lock, double distance, std::mt19937_64& random) {
  const std::array<double, 3> a = random_angles(s, random);
  return rotation(s, a[0], next_to(lock, distance), a[2]);
}

// Per sequence: random poses, poses next to their own lock, and poses whose
// (-)t is next to either lock at each distance (t = angles of R^T, rounded).
std::vector<Pose> inverse_samples(Sequence s, int random_count) {
  std::mt19937_64 random(20261221);
  std::vector<Pose> poses;
  for (int k = 0; k < random_count; ++k) poses.push_back(random_pose(s, random));
  for (const double lock : locks_of(s)) {
    Pose t = random_pose(s, random);
    t[4] = next_to(lock, 1e-7);
    poses.push_back(t);
    for (const double distance : distances_to(s, lock))
      poses.push_back(
          pose_from(random_translation(random), angles(s, transposed(near_lock(s, lock, distance, random)))));
  }
  return poses;
}

// Pairs: random ones, and ones whose R1 R2 is next to either lock at each distance (R2 = R1^T R3, rounded).
std::vector<std::array<Pose, 2>> compose_samples(Sequence s, int random_count) {
  std::mt19937_64 random(20261222);
  std::vector<std::array<Pose, 2>> pairs;
  for (int k = 0; k < random_count; ++k) {
    const Pose t1 = random_pose(s, random);
    pairs.push_back({t1, random_pose(s, random)});
  }
  for (const double lock : locks_of(s))
    for (const double distance : distances_to(s, lock)) {
      const Pose t1 = random_pose(s, random);
      const M3 R2 = transposed(rotation_of_pose(s, widen_pose(t1))) * near_lock(s, lock, distance, random);
      pairs.push_back({t1, pose_from(random_translation(random), angles(s, R2))});
    }
  return pairs;
}

constexpr int kRandomPoses = 16, kRandomPairs = 8;

// ---- Checks ----

// The value of the oracle's arithmetic `exact` against the definition: R of
// its angles, translation, ranges.
void check_value(Sequence s, const Exact& exact, const M3& R, const V3& p, Worst& worst, const std::string& where) {
  const double rotation = rotation_digits(s, exact.pose, R), translation = translation_digits(exact.pose, p);
  const double required = required_digits(kRequiredValueDigits, exact.cos_pitch);
  EXPECT_GE(rotation, required) << where << " c' = " << exact.cos_pitch;
  EXPECT_GE(translation, kRequiredValueDigits) << where;
  worst.value_margin = std::min(worst.value_margin, rotation - required);
  Worst::Decade& decade = worst.at(exact.cos_pitch);
  decade.rotation = std::min(decade.rotation, rotation);
  ++decade.poses;
  worst.translation = std::min(worst.translation, translation);
  const PoseOf<Wide>& a = exact.pose;
  // In the pi of the arithmetic the angles were computed in.
  const Wide range_pi = exact.cos_pitch < kWideBelowCosPitch ? wide_pi() : Wide(ScalarTraits<Real>::pi());
  EXPECT_TRUE(in_ranges(s, a[3], a[4], a[5], range_pi)) << where;
}

void check_jacobian(const JacobianOf<Wide>& J, const JacobianOf<Wide>& truth, double cos_pitch, Worst& worst,
                    const std::string& where) {
  const double d = digits(frobenius_difference(J, truth), frobenius(truth));
  const double required = required_digits(kRequiredDigits, cos_pitch);
  EXPECT_GE(d, required) << where << " c' = " << cos_pitch;
  worst.jacobian_margin = std::min(worst.jacobian_margin, d - required);
  Worst::Decade& decade = worst.at(cos_pitch);
  decade.jacobian = std::min(decade.jacobian, d);
}

void check_rounded(Sequence s, const Pose& pose, const std::vector<const Jacobian*>& J, const Exact& exact,
                   const PoseOf<Wide>& truth, const std::vector<JacobianOf<Wide>>& J_truth, Worst& worst,
                   const std::string& where) {
  EXPECT_TRUE(same_bits(pose, exact.pose)) << where;
  EXPECT_TRUE(in_ranges(s, pose[3], pose[4], pose[5], pi)) << where;
  const double value = pose_rounding_ulps(pose, truth);
  EXPECT_LE(value, 0.5) << where;
  worst.value_ulps = std::max(worst.value_ulps, value);
  for (std::size_t k = 0; k < J.size(); ++k) {
    EXPECT_TRUE(same_bits(*J[k], exact.J[k])) << where;
    const double entries = jacobian_rounding_ulps(*J[k], J_truth[k]);
    EXPECT_LE(entries, 0.5) << where;
    worst.jacobian_ulps = std::max(worst.jacobian_ulps, entries);
  }
}

void check_inverse(Sequence s, const Pose& t, Worst& worst) {
  const std::string where = text_of(s, {t});
  const PoseOf<Wide> w = widen_pose(t);
  const M3 R = rotation_of_pose(s, w);
  const V3 p = inverse_translation(transposed(R), w);
  const Exact exact = exact_inverse(s, t);
  check_value(s, exact, transposed(R), p, worst, where);
  const JacobianOf<Wide> J = central_differences([s](const PoseOf<Wide>& x) { return inverse_of(s, x); }, w);
  check_jacobian(exact.J[0], J, exact.cos_pitch, worst, where);
  const Inverse rounded = oracle::inverse(t, s);
  check_rounded(s, rounded.pose, {&rounded.J_inv_t}, exact, inverse_of(s, w), {J}, worst, where);
  EXPECT_EQ(rounded.cos_pitch, exact.cos_pitch) << where;
  ++worst.poses;
}

void check_compose(Sequence s, const Pose& t1, const Pose& t2, Worst& worst) {
  const std::string where = text_of(s, {t1, t2});
  const PoseOf<Wide> w1 = widen_pose(t1), w2 = widen_pose(t2);
  const M3 R1 = rotation_of_pose(s, w1);
  const V3 p = compose_translation(R1, w1, w2);
  const Exact exact = exact_compose(s, t1, t2);
  check_value(s, exact, R1 * rotation_of_pose(s, w2), p, worst, where);
  const JacobianOf<Wide> J1 = central_differences([&](const PoseOf<Wide>& x) { return compose_of(s, x, w2); }, w1);
  const JacobianOf<Wide> J2 = central_differences([&](const PoseOf<Wide>& x) { return compose_of(s, w1, x); }, w2);
  check_jacobian(exact.J[0], J1, exact.cos_pitch, worst, where + " J1");
  check_jacobian(exact.J[1], J2, exact.cos_pitch, worst, where + " J2");
  const Compose rounded = oracle::compose(t1, t2, s);
  check_rounded(s, rounded.pose, {&rounded.J_compose_t1, &rounded.J_compose_t2}, exact, compose_of(s, w1, w2), {J1, J2},
                worst, where);
  EXPECT_EQ(rounded.cos_pitch, exact.cos_pitch) << where;
  ++worst.poses;
}

// ---- Tests ----

// The definition's own formulas: angles read back from R of random canonical
// angles are those angles, and R of angles read from R is R; its sines and
// atan2 are Boost's.
TEST(OracleSequences, IndependentDefinitionRoundTrips) {
  std::mt19937_64 random(20261220);
  std::uniform_real_distribution<double> angle(-pi, pi), step(-1e-13, 1e-13);
  double functions = 100;
  for (int k = 0; k < 20; ++k) {
    const Wide a = Wide(angle(random)) + Wide(step(random)) * Wide("1e-3");
    const SinCos t = sin_cos(a);
    const Wide y = sin(a) * 2, x = cos(a) * 2;
    functions = std::min({functions, digits(abs(t.sin - sin(a)), 1), digits(abs(t.cos - cos(a)), 1),
                          digits(abs(atan2_100(y, x) - atan2(y, x)), 1)});
  }
  std::cout << "sines, cosines and atan2 against Boost's: " << functions << " digits\n";
  EXPECT_GE(functions, 98);
  double worst = 100;
  for (const Sequence s : kAllSequences)
    for (int k = 0; k < 20; ++k) {
      const std::array<double, 3> a = random_angles(s, random);
      const M3 R = rotation(s, a[0], a[1], a[2]);
      const std::array<Wide, 3> back = angles(s, R);
      for (std::size_t i = 0; i < 3; ++i) worst = std::min(worst, digits(abs(back[i] - Wide(a[i])), 1));
      worst = std::min(worst, rotation_digits(s, pose_of({}, back), R));
    }
  std::cout << "angles of R of angles, 480 in 24 sequences: " << worst << " digits\n";
  EXPECT_GE(worst, 90);
}

TEST(OracleSequences, InverseAgreesWithTheDefinitionInEverySequence) {
  Worst worst;
  for (const Sequence s : kAllSequences)
    for (const Pose& t : inverse_samples(s, kRandomPoses)) check_inverse(s, t, worst);
  worst.print("(-)t and J(-)");
}

TEST(OracleSequences, ComposeAgreesWithTheDefinitionInEverySequence) {
  Worst worst;
  for (const Sequence s : kAllSequences)
    for (const auto& [t1, t2] : compose_samples(s, kRandomPairs)) check_compose(s, t1, t2, worst);
  worst.print("t1 (+) t2, J1(+) and J2(+)");
}

template <class T>
T& largest_entry(std::array<std::array<T, 6>, 6>& J) {
  T* largest = &J[0][0];
  for (auto& row : J)
    for (T& x : row)
      if (abs(x) > abs(*largest)) largest = &x;
  return *largest;
}

// The checks can fail.  A J off by 1e-20 relative in one entry is refused, in
// a proper and a Tait-Bryan intrinsic sequence, for (-) and (+).
TEST(OracleSequences, ValidationRejectsAPerturbedJacobian) {
  for (const Sequence s : {Sequence{{Axis::y, Axis::z, Axis::y}, true}, Sequence{{Axis::x, Axis::z, Axis::y}, true}}) {
    const Pose t = inverse_samples(s, 1).front();
    Exact exact = exact_inverse(s, t);
    largest_entry(exact.J[0]) *= 1 + Wide("1e-20");
    const JacobianOf<Wide> J =
        central_differences([s](const PoseOf<Wide>& x) { return inverse_of(s, x); }, widen_pose(t));
    EXPECT_LT(digits(frobenius_difference(exact.J[0], J), frobenius(J)), kRequiredDigits) << name_of(s);

    const auto [t1, t2] = compose_samples(s, 1).front();
    Exact composed = exact_compose(s, t1, t2);
    largest_entry(composed.J[1]) *= 1 + Wide("1e-20");
    const PoseOf<Wide> w1 = widen_pose(t1);
    const JacobianOf<Wide> J2 =
        central_differences([&](const PoseOf<Wide>& x) { return compose_of(s, w1, x); }, widen_pose(t2));
    EXPECT_LT(digits(frobenius_difference(composed.J[1], J2), frobenius(J2)), kRequiredDigits) << name_of(s);
  }
}

// ... and the doubles returned: one entry of J one ulp further from the truth is not correctly rounded.
TEST(OracleSequences, ValidationRejectsAJacobianOneUlpOff) {
  const Sequence s{{Axis::z, Axis::x, Axis::z}, false};
  const Pose t = inverse_samples(s, 1).front();
  Inverse rounded = oracle::inverse(t, s);
  const JacobianOf<Wide> J =
      central_differences([s](const PoseOf<Wide>& x) { return inverse_of(s, x); }, widen_pose(t));
  EXPECT_LE(jacobian_rounding_ulps(rounded.J_inv_t, J), 0.5);
  Eigen::Index row = 0, column = 0;
  rounded.J_inv_t.cwiseAbs().maxCoeff(&row, &column);
  double& entry = rounded.J_inv_t(row, column);
  const Wide& truth = J[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)];
  entry = std::nextafter(entry, Wide(entry) > truth ? 1e300 : -1e300);
  EXPECT_GT(jacobian_rounding_ulps(rounded.J_inv_t, J), 0.5);
}

// An oracle called with the intrinsic twin of an extrinsic sequence ('XYZ' for
// 'xyz', ...) is refused by the value checks in all 12: for (+) by the
// rotation; for (-) by the rotation in the Tait-Bryan six, and by the
// translation alone in the proper six, whose twin has the same (-) angles:
// R^T is Rz(-a1) Ry(-a2) Rz(-a3) in 'zyz' and Rz(-a3) Ry(-a2) Rz(-a1) in
// 'ZYZ', the angles (-a3, -a2, -a1) in either reading.
TEST(OracleSequences, ValueCheckRejectsTheIntrinsicTwin) {
  for (const Sequence s : kAllSequences) {
    if (s.intrinsic) continue;
    const Sequence twin{s.axes, true};
    const Pose t = inverse_samples(s, 1).front();
    const PoseOf<Wide> w = widen_pose(t);
    const M3 R = rotation_of_pose(s, w);
    const V3 p = inverse_translation(transposed(R), w);
    const Exact right = exact_inverse(s, t), wrong = exact_inverse(twin, t);
    EXPECT_GE(rotation_digits(s, right.pose, transposed(R)), kRequiredValueDigits) << name_of(s);
    EXPECT_GE(translation_digits(right.pose, p), kRequiredValueDigits) << name_of(s);
    EXPECT_LT(translation_digits(wrong.pose, p), 3) << name_of(s);
    if (s.proper()) {
      EXPECT_GE(rotation_digits(s, wrong.pose, transposed(R)), kRequiredValueDigits) << name_of(s);
    } else {
      EXPECT_LT(rotation_digits(s, wrong.pose, transposed(R)), 3) << name_of(s);
    }
    EXPECT_GT(pose_rounding_ulps(oracle::inverse(t, twin).pose, inverse_of(s, w)), 1e10) << name_of(s);

    const auto [t1, t2] = compose_samples(s, 1).front();
    const PoseOf<Wide> w1 = widen_pose(t1), w2 = widen_pose(t2);
    const M3 R3 = rotation_of_pose(s, w1) * rotation_of_pose(s, w2);
    EXPECT_GE(rotation_digits(s, exact_compose(s, t1, t2).pose, R3), kRequiredValueDigits) << name_of(s);
    EXPECT_LT(rotation_digits(s, exact_compose(twin, t1, t2).pose, R3), 3) << name_of(s);
    EXPECT_GT(pose_rounding_ulps(oracle::compose(t1, t2, twin).pose, compose_of(s, w1, w2)), 1e10) << name_of(s);
  }
}

}  // namespace
}  // namespace ominus::oracle
