// What a property is run on: an inverse, the accuracy it claims, and the
// compose it is checked with: the implementation's own (+) when it provides
// one (the compose properties judge it, under its own claim), otherwise the
// recommended one.  Mutants (mutants.cpp) break one or the other on purpose.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "ominus/implementation.hpp"
#include "ominus/sequence.hpp"

namespace ominus::props {

using InverseFn = std::function<PoseResult(const Pose& t, Jacobian* J_inv_t)>;
using InverseBatchFn =
    std::function<void(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t)>;
using ComposeFn =
    std::function<PoseResult(const Pose& t1, const Pose& t2, Jacobian* J_compose_t1, Jacobian* J_compose_t2)>;
using ComposeBatchFn = std::function<void(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                                          std::span<Jacobian> J1, std::span<Jacobian> J2)>;

struct Subject {
  std::string name;
  InverseFn inverse;
  AccuracyClaim accuracy;
  ComposeFn compose;
  bool has_jacobian = true;  // Implementation::has_jacobian
  // compose is the implementation's own (Implementation::compose), judged
  // under compose_accuracy; false: the recommended (+), judged elsewhere.
  bool provides_compose = false;
  AccuracyClaim compose_accuracy = {};
  // The batch entry (Implementation::inverse_many): the implementation's own
  // kernel, or the scalar entry in a loop; empty: the scalar entry in a loop.
  InverseBatchFn inverse_many;
  // The batch (+) entry (Implementation::compose_many) where compose is the
  // implementation's own; empty: compose pair by pair.
  ComposeBatchFn compose_many;
  // The Euler-angle sequence of every entry's poses and Jacobians, in which
  // the properties judge it (docs/design.md §12).
  Sequence sequence = kXyz;
};

// s.inverse_many, or s.inverse pose by pose when it has none.
void inverse_many(const Subject& s, std::span<const Pose> poses, std::span<PoseResult> out,
                  std::span<Jacobian> J_inv_t);

// s.compose_many, or s.compose pair by pair when it has none.
void compose_many(const Subject& s, std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                  std::span<Jacobian> J1, std::span<Jacobian> J2);

// The subject of an implementation: its inverse and claim, its (+) and claim
// (or the recommended (+), not judged here, when it has none), in its own
// sequence (Implementation::sequence).
Subject subject_of(const Implementation& impl);
// The same in one of the sequences it declares (sequences_of), named
// "<name>_in_<sequence>" outside its own ('analytic_in_ZYZ').
Subject subject_of(const Implementation& impl, Sequence sequence);

// The subject of an inverse that is not an Implementation (a callable from
// Python, which a function pointer cannot hold): its claim and sequence,
// checked with the recommended (+), which is judged elsewhere.
Subject subject_of_inverse(std::string name, InverseFn inverse, AccuracyClaim claim, bool has_jacobian,
                           Sequence sequence);

// "analytic_in_ZYZ": the subject's name in a sequence other than the implementation's own.
std::string name_in_sequence(std::string_view implementation, Sequence sequence);

// One subject per registered implementation, in registry order.
const std::vector<Subject>& registered_subjects();
// Those of lib/implementations.list (see in_tree_registry()) that declare the sequence, in it.
const std::vector<Subject>& in_tree_subjects_in(Sequence sequence);
// Every in-tree implementation in every sequence it declares other than its
// own: the subjects the catalogue judges beside registered_subjects().
const std::vector<Subject>& sequence_subjects();

// Deliberately wrong subjects: mutants of the reference (each property lists
// those it must reject) and the mutation sets of the analytic implementation.
const std::vector<Subject>& reference_mutants();
const std::vector<Subject>& analytic_mutants();
// The mutation set of analytic's (+) (J1(+), J2(+), its value and statuses).
const std::vector<Subject>& analytic_compose_mutants();
// Mutants of the sequences' code: the reduction's parity sign dropped, an
// intrinsic sequence computed as its extrinsic twin, the proper-Euler lock
// branch taken next to the lock.
const std::vector<Subject>& sequence_mutants();
const Subject* find_mutant(std::string_view name);

// What the seed's printed N(3,2) adds to the correct one: 2 a_z x cos(phi),
// a_z = cos(theta) cos(psi) (reports/errata.md).
double printed_n32_difference(const Pose& t);

}  // namespace ominus::props
