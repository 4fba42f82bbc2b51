// Every registered implementation ((-)t and (+), scalar and batch entries) is
// safe to call from several threads at once on shared read-only input (no hidden state: the batch and benchmark
// paths rely on it), and gives bit for bit what one thread gives.  Run under
// ThreadSanitizer by the `tsan` preset.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <random>
#include <thread>
#include <vector>

#include "ominus/implementation.hpp"

namespace ominus {
namespace {

// Generic poses, some at the output's gimbal lock, and some non-finite.
std::vector<Pose> shared_input() {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> translation(-10, 10), angle(-4, 4);
  std::vector<Pose> poses(512);
  for (auto& t : poses)
    t << translation(random), translation(random), translation(random), angle(random), angle(random), angle(random);
  constexpr double half_pi = std::numbers::pi / 2;
  for (std::size_t i = 0; i < poses.size(); i += 16) poses[i].tail<3>() << half_pi, 0.0, half_pi;
  poses[5][kY] = std::numeric_limits<double>::quiet_NaN();
  return poses;
}

// (+)'s second poses: the same poses in another order.
std::vector<Pose> second_poses(const std::vector<Pose>& poses) {
  std::vector<Pose> t2(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) t2[i] = poses[(7 * i + 3) % poses.size()];
  return t2;
}

struct Results {
  std::vector<PoseResult> batch, scalar;
  std::vector<Jacobian> J_batch, J_scalar;
  // (+), where the implementation has one: batch and pair by pair, J1 and J2 after each other.
  std::vector<PoseResult> compose_batch, compose_scalar;
  std::vector<Jacobian> J_compose_batch, J_compose_scalar;
};

Results evaluate(const Implementation& impl, const std::vector<Pose>& poses) {
  const std::size_t n = poses.size();
  Results r{std::vector<PoseResult>(n), std::vector<PoseResult>(n), std::vector<Jacobian>(n), std::vector<Jacobian>(n),
            {}, {}, {}, {}};
  impl.inverse_many(poses, r.batch, r.J_batch);
  for (std::size_t i = 0; i < n; ++i) r.scalar[i] = impl.inverse(poses[i], &r.J_scalar[i]);
  if (impl.compose == nullptr) return r;
  const std::vector<Pose> t2 = second_poses(poses);
  r.compose_batch.resize(n), r.compose_scalar.resize(n), r.J_compose_batch.resize(2 * n), r.J_compose_scalar.resize(2 * n);
  impl.compose_many(poses, t2, r.compose_batch, std::span(r.J_compose_batch).first(n),
                    std::span(r.J_compose_batch).last(n));
  for (std::size_t i = 0; i < n; ++i)
    r.compose_scalar[i] = impl.compose(poses[i], t2[i], &r.J_compose_scalar[i], &r.J_compose_scalar[n + i]);
  return r;
}

// Bit for bit, NaNs included.
bool same_bits(const PoseResult& a, const PoseResult& b) {
  return std::memcmp(a.pose.data(), b.pose.data(), sizeof(double) * 6) == 0 &&
         std::memcmp(&a.cos_pitch, &b.cos_pitch, sizeof(double)) == 0 && a.status == b.status;
}
bool same_bits(const Jacobian& a, const Jacobian& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 36) == 0;
}

void expect_same(const std::vector<PoseResult>& a, const std::vector<PoseResult>& b, const std::vector<Jacobian>& Ja,
                 const std::vector<Jacobian>& Jb, std::string_view what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_EQ(Ja.size(), Jb.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same_bits(a[i], b[i])) << what << " " << i;
  for (std::size_t i = 0; i < Ja.size(); ++i) EXPECT_TRUE(same_bits(Ja[i], Jb[i])) << what << " J " << i;
}

void expect_same(const Results& a, const Results& b, std::string_view name) {
  const std::string n(name);
  expect_same(a.batch, b.batch, a.J_batch, b.J_batch, n + " batch (-)");
  expect_same(a.scalar, b.scalar, a.J_scalar, b.J_scalar, n + " (-)");
  expect_same(a.compose_batch, b.compose_batch, a.J_compose_batch, b.J_compose_batch, n + " batch (+)");
  expect_same(a.compose_scalar, b.compose_scalar, a.J_compose_scalar, b.J_compose_scalar, n + " (+)");
}

TEST(Threads, TwoThreadsOnSharedInputGiveTheSingleThreadResults) {
  const std::vector<Pose> poses = shared_input();
  for (const Implementation* impl : registry()) {
    const Results alone = evaluate(*impl, poses);
    Results first, second;
    std::thread other([&] { second = evaluate(*impl, poses); });
    first = evaluate(*impl, poses);
    other.join();
    expect_same(alone, first, impl->name);
    expect_same(alone, second, impl->name);
  }
}

}  // namespace
}  // namespace ominus
