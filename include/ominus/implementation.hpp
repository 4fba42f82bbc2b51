// The one interface every implementation of (-)t and (+) sits behind, and the
// registry that lists them: what the properties, benchmarks, reports and the
// gate iterate over.  A consumer's implementation is one Implementation object
// (see ominus/conventions.hpp to adapt code in other conventions).
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "ominus/export.hpp"
#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"

namespace ominus {

// Scalar entry: the inverse of t; when J_inv_t is not null, also the 6x6
// Jacobian d((-)t)/dt there.  A caller who does not ask for J pays nothing.
using InverseFunction = PoseResult (*)(const Pose& t, Jacobian* J_inv_t);

// Compose entry: t1 (+) t2; when J1 / J2 are not null, also d(t1 (+) t2)/dt1
// and d(t1 (+) t2)/dt2 (docs/design.md §1.4).
using ComposeFunction = PoseResult (*)(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2);

// Batch entry: out[i] = inverse(poses[i]); J_inv_t is empty or as long as poses.
using InverseBatchFunction = void (*)(std::span<const Pose> poses, std::span<PoseResult> out,
                                      std::span<Jacobian> J_inv_t);

// Batch compose entry: out[i] = compose(t1[i], t2[i]); J1, J2 each empty or as
// long as t1 (t1 and t2 as long as out).
using ComposeBatchFunction = void (*)(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                                      std::span<Jacobian> J1, std::span<Jacobian> J2);

// The same entries in a sequence given at run time (ominus/sequence.hpp): for
// an implementation that offers every Euler-angle sequence.
using SequenceInverseFunction = PoseResult (*)(const Pose& t, Sequence sequence, Jacobian* J_inv_t);
using SequenceComposeFunction = PoseResult (*)(const Pose& t1, const Pose& t2, Sequence sequence, Jacobian* J1,
                                               Jacobian* J2);
using SequenceInverseBatchFunction = void (*)(std::span<const Pose> poses, Sequence sequence,
                                              std::span<PoseResult> out, std::span<Jacobian> J_inv_t);
using SequenceComposeBatchFunction = void (*)(std::span<const Pose> t1, std::span<const Pose> t2, Sequence sequence,
                                              std::span<PoseResult> out, std::span<Jacobian> J1,
                                              std::span<Jacobian> J2);

// What an implementation claims about its accuracy against the exact result
// (docs/design.md §3), as bounds in units of u = 2^-53 that may grow toward
// gimbal lock as (1/c')^power, c' = cos(theta') of the output ((-)t's, or
// t1 (+) t2's for the claim about compose).  The properties
// hold each implementation to its own claim, inside its own domain; the
// reports show where each claim is loose or where the domain ends.
struct OMINUS_API AccuracyClaim {
  double rotation_ulps;  // geodesic angle between returned and exact rotation
  int rotation_lock_power;
  double jacobian_ulps;  // J, translation rows and angle rows each against their own norm
  int jacobian_lock_power;
  double min_cos_pitch;  // the claims hold where c' >= this (0: everywhere)

  double rotation_tolerance(double cos_pitch) const;
  double jacobian_tolerance(double cos_pitch) const;
};

// What the seed's closed form achieves (rotation 16 u / c', J 8 u / c'^2 by
// output block, for c' >= 1e-7): the reference's claim,
// the peers' yardstick, and a fair claim for closed-form code of one's own.
inline constexpr AccuracyClaim kClosedFormClaim{
    .rotation_ulps = 16, .rotation_lock_power = 1, .jacobian_ulps = 8, .jacobian_lock_power = 2, .min_cos_pitch = 1e-7};

// The same for (+): what the closed form of t1 (+) t2 achieves (rotation 32 u
// / c', J1 and J2 32 u / c' by output block, for c' >= 1e-7, c' that of the
// output): the reference's claim for (+) and the peers' yardstick for it.
inline constexpr AccuracyClaim kClosedFormComposeClaim{.rotation_ulps = 32,
                                                       .rotation_lock_power = 1,
                                                       .jacobian_ulps = 32,
                                                       .jacobian_lock_power = 1,
                                                       .min_cos_pitch = 1e-7};

struct OMINUS_API Implementation {
  std::string_view name;
  std::string_view summary;  // one line: what the implementation is
  InverseFunction inverse;
  AccuracyClaim accuracy;
  InverseBatchFunction inverse_batch = nullptr;  // null: the scalar entry in a loop
  // false: the implementation gives the value of (-)t only (a peer library
  // without J(-), peers/); asked for J, it fills it with NaN, and the
  // properties skip their Jacobian checks for it (props/properties.hpp).
  bool has_jacobian = true;
  // Optional: (+), null when the implementation does not provide it; its claim
  // is about t1 (+) t2, c' the cosine of its output pitch.  The compose
  // properties run exactly on implementations that provide it.
  ComposeFunction compose = nullptr;
  AccuracyClaim compose_accuracy = {};
  ComposeBatchFunction compose_batch = nullptr;  // null: compose in a loop
  // The Euler-angle sequence of every entry's poses and Jacobians (t = [x y z
  // a1 a2 a3], docs/design.md §12): extrinsic 'xyz' unless declared.
  Sequence sequence = kXyz;
  // Optional: the implementation in every sequence, under the same claims
  // (c' the distance to each sequence's lock); null when it offers `sequence`
  // only.  The properties judge it in each (sequences_of).
  SequenceInverseFunction inverse_in_sequence = nullptr;
  SequenceComposeFunction compose_in_sequence = nullptr;  // with inverse_in_sequence, when compose is set
  // Optional batch entries in any sequence; null: the entries above pose by pose.
  SequenceInverseBatchFunction inverse_batch_in_sequence = nullptr;
  SequenceComposeBatchFunction compose_batch_in_sequence = nullptr;

  void inverse_many(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) const;
  // compose_batch, or compose pair by pair; requires compose.
  void compose_many(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                    std::span<Jacobian> J1, std::span<Jacobian> J2) const;
};

// The sequences an implementation declares: all 24 (kAllSequences, its own
// `sequence` first) when it has inverse_in_sequence, else its `sequence`.
OMINUS_API std::vector<Sequence> sequences_of(const Implementation& implementation);

// Every registered implementation: those of lib/implementations.list, then
// those compiled in from outside the tree (OMINUS_EXTRA_IMPLEMENTATIONS), then
// those registered at run time.  A later registration invalidates the span.
OMINUS_API std::span<const Implementation* const> registry();

// Adds a consumer's implementation to registry(), after the others; call it
// before the registry is used (the checks of ominus::verify, `ominus_add_checks`
// and `ominus_add_tool` do, from their generated main).  The object must
// outlive every use.  Throws std::invalid_argument when the name is empty or
// already registered.
OMINUS_API void register_implementation(const Implementation& implementation);

// Only those of lib/implementations.list: what other implementations are
// cross-checked against, so that a wrong one brought from outside fails its
// own checks and not ours.
OMINUS_API std::span<const Implementation* const> in_tree_registry();

// The registered implementation of that name, or null.
OMINUS_API const Implementation* find_implementation(std::string_view name);

}  // namespace ominus
