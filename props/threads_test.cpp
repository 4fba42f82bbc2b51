// Every registered implementation is safe to call from several threads at
// once on shared read-only input (no hidden state: the batch and benchmark
// paths rely on it), and gives bit for bit what one thread gives.  Run under
// ThreadSanitizer by the `tsan` preset.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <numbers>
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

struct Results {
  std::vector<PoseResult> batch, scalar;
  std::vector<Jacobian> J_batch, J_scalar;
};

Results evaluate(const Implementation& impl, const std::vector<Pose>& poses) {
  Results r{std::vector<PoseResult>(poses.size()), std::vector<PoseResult>(poses.size()),
            std::vector<Jacobian>(poses.size()), std::vector<Jacobian>(poses.size())};
  impl.inverse_many(poses, r.batch, r.J_batch);
  for (std::size_t i = 0; i < poses.size(); ++i) r.scalar[i] = impl.inverse(poses[i], &r.J_scalar[i]);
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

void expect_same(const Results& a, const Results& b, std::string_view name) {
  for (std::size_t i = 0; i < a.batch.size(); ++i) {
    EXPECT_TRUE(same_bits(a.batch[i], b.batch[i]) && same_bits(a.J_batch[i], b.J_batch[i])) << name << " pose " << i;
    EXPECT_TRUE(same_bits(a.scalar[i], b.scalar[i]) && same_bits(a.J_scalar[i], b.J_scalar[i]))
        << name << " pose " << i;
  }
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
