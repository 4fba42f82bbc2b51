// The one interface every implementation of (-)t sits behind (design notes §3).
#pragma once

#include <span>
#include <string_view>

#include "ominus/pose.hpp"

namespace ominus {

// Scalar entry: the inverse of t; when J_inv_t is not null, also the 6x6
// Jacobian d((-)t)/dt there.  A caller who does not ask for J pays nothing.
using InverseFunction = PoseResult (*)(const Pose& t, Jacobian* J_inv_t);

// Batch entry: out[i] = inverse(poses[i]); J_inv_t is empty or as long as poses.
using InverseBatchFunction = void (*)(std::span<const Pose> poses, std::span<PoseResult> out,
                                      std::span<Jacobian> J_inv_t);

struct Implementation {
  std::string_view name;
  std::string_view summary;  // one line: what the implementation is
  InverseFunction inverse;
  InverseBatchFunction inverse_batch = nullptr;  // null: the scalar entry in a loop

  void inverse_many(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) const;
};

// Every registered implementation, in the order of lib/implementations.list.
std::span<const Implementation* const> registry();

// The registered implementation of that name, or null.
const Implementation* find_implementation(std::string_view name);

}  // namespace ominus
