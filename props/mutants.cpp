// Deliberately wrong implementations.  Each is a correct subject with one
// defect.  The reference mutants show that each property can fail (properties
// list the ones they must reject); the analytic mutants are the mutation set
// whose score reports/mutation.md gives.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "ominus/angular_rates.hpp"
#include "ominus/compose.hpp"
#include "ominus/euler.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/reference.hpp"
#include "ominus/rotation.hpp"
#include "subject.hpp"

using ominus::detail::euler_from_rotation;
using ominus::detail::euler_rates_to_space_velocity;
using ominus::detail::EulerAngles;
using ominus::detail::invalid_input_result;
using ominus::detail::rotation_of;
using ominus::detail::sin_cos;
using ominus::detail::skew;
using ominus::detail::to_array;

namespace ominus::props {
namespace {

// The recommended (+) in the sequence, for subjects without their own.
ComposeFn library_compose(Sequence sequence) {
  if (sequence == kXyz)
    return [](const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) { return compose(t1, t2, J1, J2); };
  return [sequence](const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
    return compose(t1, t2, sequence, J1, J2);
  };
}

// A defect applied to a correct result.
using Defect = std::function<void(const Pose& t, PoseResult& result, Jacobian* J)>;

// (Its batch entry is its scalar entry in a loop, defect included.)
Subject mutate(const Subject& base, std::string name, Defect defect) {
  Subject m = base;
  m.name = std::move(name);
  m.inverse = [inverse = base.inverse, defect = std::move(defect)](const Pose& t, Jacobian* J) {
    PoseResult r = inverse(t, J);
    defect(t, r, J);
    return r;
  };
  m.inverse_many = nullptr;
  return m;
}

// A defect applied to a correct batch: the scalar entry stays right, so only
// a property that calls the batch entry can see it.
using BatchDefect = std::function<void(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J)>;

Subject mutate_batch(const Subject& base, std::string name, BatchDefect defect) {
  Subject m = base;
  m.name = std::move(name);
  m.inverse_many = [base, defect = std::move(defect)](std::span<const Pose> poses, std::span<PoseResult> out,
                                                      std::span<Jacobian> J) {
    inverse_many(base, poses, out, J);
    defect(poses, out, J);
  };
  return m;
}

// A defect applied to correct results of the batch (+) entry.
using ComposeBatchDefect =
    std::function<void(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                       std::span<Jacobian> J1, std::span<Jacobian> J2)>;

Subject mutate_compose_batch(const Subject& base, std::string name, ComposeBatchDefect defect) {
  Subject m = base;
  m.name = std::move(name);
  m.compose_many = [base, defect = std::move(defect)](std::span<const Pose> t1, std::span<const Pose> t2,
                                                      std::span<PoseResult> out, std::span<Jacobian> J1,
                                                      std::span<Jacobian> J2) {
    compose_many(base, t1, t2, out, J1, J2);
    defect(t1, t2, out, J1, J2);
  };
  return m;
}

// A defect applied to a correct result of (+).
using ComposeDefect = std::function<void(const Pose& t1, const Pose& t2, PoseResult& r, Jacobian* J1, Jacobian* J2)>;

Subject mutate_compose(const Subject& base, std::string name, ComposeDefect defect) {
  Subject m = base;
  m.name = std::move(name);
  m.compose = [compose = base.compose, defect = std::move(defect)](const Pose& t1, const Pose& t2, Jacobian* J1,
                                                                   Jacobian* J2) {
    PoseResult r = compose(t1, t2, J1, J2);
    defect(t1, t2, r, J1, J2);
    return r;
  };
  m.compose_many = nullptr;  // the batch (+) is then the mutated one pair by pair
  return m;
}

Subject flip_compose_entry(const Subject& base, std::string name, int which, int row, int column) {
  return mutate_compose(base, std::move(name),
                        [which, row, column](const Pose&, const Pose&, PoseResult&, Jacobian* J1, Jacobian* J2) {
                          Jacobian* J = which == 1 ? J1 : J2;
                          if (J != nullptr) (*J)(row, column) = -(*J)(row, column);
                        });
}

}  // namespace

Subject subject_of(const Implementation& impl) {
  const bool own = impl.compose != nullptr;
  // (A copy: the Implementation may be a temporary.)
  const InverseBatchFn batch = [impl](std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J) {
    impl.inverse_many(poses, out, J);
  };
  const ComposeBatchFn compose_batch = [impl](std::span<const Pose> t1, std::span<const Pose> t2,
                                              std::span<PoseResult> out, std::span<Jacobian> J1,
                                              std::span<Jacobian> J2) { impl.compose_many(t1, t2, out, J1, J2); };
  return {std::string(impl.name),
          impl.inverse,
          impl.accuracy,
          own ? ComposeFn(impl.compose) : library_compose(impl.sequence),
          impl.has_jacobian,
          own,
          impl.compose_accuracy,
          batch,
          own ? compose_batch : ComposeBatchFn(),
          impl.sequence};
}

Subject subject_of_inverse(std::string name, InverseFn inverse, AccuracyClaim claim, bool has_jacobian,
                           Sequence sequence) {
  Subject s;
  s.name = std::move(name);
  s.inverse = std::move(inverse);
  s.accuracy = claim;
  s.compose = library_compose(sequence);
  s.has_jacobian = has_jacobian;
  s.sequence = sequence;
  return s;
}

std::string name_in_sequence(std::string_view implementation, Sequence sequence) {
  return std::string(implementation) + "_in_" + name_of(sequence);
}

Subject subject_of(const Implementation& impl, Sequence sequence) {
  if (sequence == impl.sequence) return subject_of(impl);
  if (impl.inverse_in_sequence == nullptr)
    throw std::invalid_argument(std::string(impl.name) + " does not declare the sequence " + name_of(sequence));
  const bool own = impl.compose_in_sequence != nullptr;
  Subject s = subject_of(impl);
  s.name = name_in_sequence(impl.name, sequence);
  s.inverse = [f = impl.inverse_in_sequence, sequence](const Pose& t, Jacobian* J) { return f(t, sequence, J); };
  s.compose =
      own ? ComposeFn([f = impl.compose_in_sequence, sequence](const Pose& t1, const Pose& t2, Jacobian* J1,
                                                               Jacobian* J2) { return f(t1, t2, sequence, J1, J2); })
          : library_compose(sequence);
  s.provides_compose = own;
  s.inverse_many = nullptr;  // without a batch entry in the sequence: the scalar entry pose by pose
  s.compose_many = nullptr;
  if (impl.inverse_batch_in_sequence != nullptr)
    s.inverse_many = [f = impl.inverse_batch_in_sequence, sequence](std::span<const Pose> poses,
                                                                    std::span<PoseResult> out, std::span<Jacobian> J) {
      f(poses, sequence, out, J);
    };
  if (own && impl.compose_batch_in_sequence != nullptr)
    s.compose_many = [f = impl.compose_batch_in_sequence, sequence](
                         std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                         std::span<Jacobian> J1, std::span<Jacobian> J2) { f(t1, t2, sequence, out, J1, J2); };
  s.sequence = sequence;
  return s;
}

void compose_many(const Subject& s, std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                  std::span<Jacobian> J1, std::span<Jacobian> J2) {
  if (s.compose_many) return s.compose_many(t1, t2, out, J1, J2);
  for (std::size_t i = 0; i < t1.size(); ++i)
    out[i] = s.compose(t1[i], t2[i], J1.empty() ? nullptr : &J1[i], J2.empty() ? nullptr : &J2[i]);
}

void inverse_many(const Subject& s, std::span<const Pose> poses, std::span<PoseResult> out,
                  std::span<Jacobian> J_inv_t) {
  if (s.inverse_many) return s.inverse_many(poses, out, J_inv_t);
  for (std::size_t i = 0; i < poses.size(); ++i) out[i] = s.inverse(poses[i], J_inv_t.empty() ? nullptr : &J_inv_t[i]);
}

namespace {

Subject analytic_subject() { return subject_of(*find_implementation("analytic")); }

// The recommended (+)'s claim with the plain closed form (reference's (+)):
// the double entries of R3 next to the output's lock.
Subject double_path_everywhere() {
  Subject m = analytic_subject();
  m.name = "compose_double_path_everywhere";
  m.compose = find_implementation("reference")->compose;
  m.compose_many = nullptr;
  return m;
}

std::vector<Subject> make_reference_mutants() {
  const Subject reference = subject_of(*find_implementation("reference"));
  Subject printed = reference;
  printed.name = "paper_as_printed";
  printed.inverse = [](const Pose& t, Jacobian* J) {
    return detail::reference::inverse(t, J, detail::reference::PaperForm::as_printed);
  };
  return {
      printed,
      mutate(reference, "jacobian_entry_flipped",
             [](const Pose&, PoseResult&, Jacobian* J) {
               if (J != nullptr) (*J)(kRoll, kRoll) = -(*J)(kRoll, kRoll);  // d psi' / d psi
             }),
      mutate(reference, "rotation_not_inverted",
             [](const Pose& t, PoseResult& r, Jacobian*) {  // angles of R, not of R^T
               const EulerAngles<double> e = euler_from_rotation(to_array(rotation_of(t)));
               r.pose.tail<3>() << e.roll, e.pitch, e.yaw;
             }),
      mutate(reference, "translation_not_rotated",
             [](const Pose& t, PoseResult& r, Jacobian*) { r.pose.head<3>() = -t.head<3>(); }),
      mutate(reference, "yaw_offset", [](const Pose&, PoseResult& r, Jacobian*) { r.pose[kYaw] += 1e-9; }),
      mutate(reference, "yaw_not_canonical",  // the same rotation, yaw' outside (-pi, pi]
             [](const Pose&, PoseResult& r, Jacobian*) { r.pose[kYaw] += 2 * std::numbers::pi; }),
      // The edges of the doubles (extreme_inputs.hpp).
      mutate(reference, "nonfinite_input_reported_ok",
             [](const Pose&, PoseResult& r, Jacobian*) {
               if (r.status == Status::invalid_input) r.status = Status::ok;
             }),
      mutate(reference, "nonfinite_translation_angles_computed",  // angles from finite angles, as if p did not matter
             [](const Pose& t, PoseResult& r, Jacobian*) {
               if (r.status != Status::invalid_input || !t.tail<3>().allFinite()) return;
               Pose rotation_only = t;
               rotation_only.head<3>().setZero();
               r.pose.tail<3>() = find_implementation("reference")->inverse(rotation_only, nullptr).pose.tail<3>();
             }),
      mutate(reference, "huge_angles_unreduced",  // -angles, right for one axis only, and not reduced
             [](const Pose& t, PoseResult& r, Jacobian*) {
               if (t.tail<3>().cwiseAbs().maxCoeff() > 1e6) r.pose.tail<3>() = -t.tail<3>();
             }),
      flip_compose_entry(reference, "compose_J1_entry_flipped", 1, kX, kPitch),          // d x3 / d theta1
      flip_compose_entry(reference, "compose_J2_entry_flipped", 2, kYaw, kYaw),          // d phi3 / d phi2
      flip_compose_entry(reference, "compose_J1_angle_entry_flipped", 1, kRoll, kRoll),  // d psi3 / d psi1
      mutate_compose(reference, "compose_dropped_p1",                                    // p3 = R1 p2, without + p1
                     [](const Pose& t1, const Pose&, PoseResult& r, Jacobian*, Jacobian*) {
                       if (r.status != Status::invalid_input) r.pose.head<3>() -= t1.head<3>();
                     }),
      mutate_compose(reference, "compose_p1_rotated",  // p3 = R1 (p2 + p1)
                     [](const Pose& t1, const Pose&, PoseResult& r, Jacobian*, Jacobian*) {
                       if (r.status != Status::invalid_input)
                         r.pose.head<3>() += rotation_of(t1) * t1.head<3>() - t1.head<3>();
                     }),
      mutate_compose(reference, "compose_translation_not_rotated",  // p3 = p2 + p1
                     [](const Pose& t1, const Pose& t2, PoseResult& r, Jacobian*, Jacobian*) {
                       if (r.status != Status::invalid_input) r.pose.head<3>() = t2.head<3>() + t1.head<3>();
                     }),
      mutate_compose(reference, "compose_yaw_offset",
                     [](const Pose&, const Pose&, PoseResult& r, Jacobian*, Jacobian*) { r.pose[kYaw] += 1e-9; }),
      mutate_compose(reference, "compose_yaw_not_canonical",  // the same rotation, yaw3 outside (-pi, pi]
                     [](const Pose&, const Pose&, PoseResult& r, Jacobian*, Jacobian*) {
                       if (r.status != Status::invalid_input) r.pose[kYaw] += 2 * std::numbers::pi;
                     }),
      mutate_compose(reference, "compose_nonfinite_reported_ok",
                     [](const Pose&, const Pose&, PoseResult& r, Jacobian*, Jacobian*) {
                       if (r.status == Status::invalid_input) r.status = Status::ok;
                     }),
      // The edges of the doubles for (+) (extreme_inputs.hpp).
      mutate_compose(reference, "compose_nonfinite_J2_left_zero",  // the invalid_input result written to J1 only
                     [](const Pose&, const Pose&, PoseResult& r, Jacobian*, Jacobian* J2) {
                       if (r.status == Status::invalid_input && J2 != nullptr) J2->setZero();
                     }),
      mutate_compose(reference, "compose_huge_angles_unreduced",  // angles summed, right for one axis only, not reduced
                     [](const Pose& t1, const Pose& t2, PoseResult& r, Jacobian*, Jacobian*) {
                       const double largest =
                           std::max(t1.tail<3>().cwiseAbs().maxCoeff(), t2.tail<3>().cwiseAbs().maxCoeff());
                       if (r.status != Status::invalid_input && largest > 1e6)
                         r.pose.tail<3>() = t1.tail<3>() + t2.tail<3>();
                     }),
      mutate_compose(reference, "compose_overflow_reported_invalid",  // an overflowed p3 taken for bad input
                     [](const Pose&, const Pose&, PoseResult& r, Jacobian* J1, Jacobian* J2) {
                       if (r.status == Status::invalid_input || r.pose.allFinite()) return;
                       if (J2 != nullptr) invalid_input_result(J2);
                       r = invalid_input_result(J1);
                     }),
      // The recommended (+) and its claim, but status singular and NaN angle
      // rows next to the output's lock, where J exists.
      mutate_compose(analytic_subject(), "compose_singular_next_to_lock",
                     [](const Pose&, const Pose&, PoseResult& r, Jacobian* J1, Jacobian* J2) {
                       if (r.cos_pitch >= 1e-9 || r.status != Status::ok) return;
                       r.status = Status::singular;
                       for (Jacobian* J : {J1, J2})
                         if (J != nullptr) J->bottomRows<3>().setConstant(std::numeric_limits<double>::quiet_NaN());
                     }),
      double_path_everywhere(),
      // Right one pose at a time, wrong in batches: two lanes' results
      // exchanged, as a kernel that mixes up its lanes would.
      mutate_batch(reference, "batch_lanes_swapped",
                   [](std::span<const Pose>, std::span<PoseResult> out, std::span<Jacobian> J) {
                     if (out.size() < 3) return;
                     std::swap(out[1], out[2]);
                     if (!J.empty()) std::swap(J[1], J[2]);
                   }),
      // ... and its pose-only path (no J asked for) with p' = -p.
      mutate_batch(reference, "batch_pose_only_translation_not_rotated",
                   [](std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J) {
                     if (!J.empty()) return;
                     for (std::size_t i = 0; i < poses.size(); ++i)
                       if (out[i].status != Status::invalid_input) out[i].pose.head<3>() = -poses[i].head<3>();
                   }),
      // The same two for the batch (+) entry: lanes exchanged, and p3 = R1 p2
      // on the path without J.
      mutate_compose_batch(reference, "compose_batch_lanes_swapped",
                           [](std::span<const Pose>, std::span<const Pose>, std::span<PoseResult> out,
                              std::span<Jacobian> J1, std::span<Jacobian> J2) {
                             if (out.size() < 3) return;
                             std::swap(out[1], out[2]);
                             if (!J1.empty()) std::swap(J1[1], J1[2]);
                             if (!J2.empty()) std::swap(J2[1], J2[2]);
                           }),
      mutate_compose_batch(reference, "compose_batch_pose_only_p1_dropped",
                           [](std::span<const Pose> t1, std::span<const Pose>, std::span<PoseResult> out,
                              std::span<Jacobian> J1, std::span<Jacobian>) {
                             if (!J1.empty()) return;
                             for (std::size_t i = 0; i < t1.size(); ++i) out[i].pose.head<3>() -= t1[i].head<3>();
                           }),
  };
}

std::vector<Subject> make_analytic_mutants() {
  const Subject analytic = subject_of(*find_implementation("analytic"));
  std::vector<Subject> m;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      m.push_back(mutate(analytic, "analytic_sign_J" + std::to_string(i + 1) + std::to_string(j + 1),
                         [i, j](const Pose&, PoseResult&, Jacobian* J) {
                           if (J != nullptr) (*J)(i, j) = -(*J)(i, j);
                         }));
  m.push_back(mutate(analytic, "analytic_paper_printed_N32", [](const Pose& t, PoseResult&, Jacobian* J) {
    if (J != nullptr) (*J)(kZ, kPitch) += printed_n32_difference(t);
  }));
  m.push_back(mutate(analytic, "analytic_dropped_z_term_N32", [](const Pose& t, PoseResult&, Jacobian* J) {
    if (J != nullptr) (*J)(kZ, kPitch) -= t[kZ] * std::sin(t[kPitch]) * std::cos(t[kRoll]);
  }));
  m.push_back(mutate(analytic, "analytic_dropped_ax_factor_Q13", [](const Pose&, PoseResult& r, Jacobian* J) {
    if (J != nullptr) (*J)(kRoll, kYaw) /= -std::sin(r.pose[kPitch]);  // a_x = -sin(theta')
  }));
  for (const auto& [name, i, j] : {std::tuple{"analytic_perturbed_1e-6_J12", 0, 1},
                                   {"analytic_perturbed_1e-6_J25", 1, 4},
                                   {"analytic_perturbed_1e-6_J55", 4, 4}})
    m.push_back(mutate(analytic, name, [i = i, j = j](const Pose&, PoseResult&, Jacobian* J) {
      if (J != nullptr) (*J)(i, j) *= 1 + 1e-6;
    }));
  m.push_back(mutate(analytic, "analytic_singular_next_to_lock", [](const Pose&, PoseResult& r, Jacobian* J) {
    if (r.cos_pitch < 1e-9) {  // claims the Jacobian does not exist where it does
      r.status = Status::singular;
      if (J != nullptr) J->bottomRightCorner<3, 3>().setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  }));
  m.push_back(mutate(analytic, "analytic_ok_status_with_nan_jacobian", [](const Pose&, PoseResult& r, Jacobian* J) {
    if (r.cos_pitch < 1e-9 && J != nullptr) (*J)(kRoll, kRoll) = std::numeric_limits<double>::quiet_NaN();
  }));
  return m;
}

// The mutation set of analytic's (+): every sign flip of J1(+) and J2(+)
// (those of its structurally zero entries are equivalent), terms of the
// derivation dropped, entries perturbed by 1e-6, wrong statuses.
std::vector<Subject> make_analytic_compose_mutants() {
  const Subject analytic = analytic_subject();
  std::vector<Subject> m;
  for (int which = 1; which <= 2; ++which)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        m.push_back(flip_compose_entry(
            analytic,
            "analytic_compose_sign_J" + std::to_string(which) + "_" + std::to_string(i + 1) + std::to_string(j + 1),
            which, i, j));
  // d yaw3 / d roll1 = (s3 c1 C1 - c3 s1) / c3 without - c3 s1.
  m.push_back(mutate_compose(analytic, "analytic_compose_dropped_s1_term_J1_64",
                             [](const Pose& t1, const Pose&, PoseResult&, Jacobian* J1, Jacobian*) {
                               if (J1 != nullptr) (*J1)(kYaw, kRoll) += std::sin(t1[kPitch]);
                             }));
  // d roll3 / d yaw2 = (s3 c2 C2 - c3 s2) / c3 without - c3 s2.
  m.push_back(mutate_compose(analytic, "analytic_compose_dropped_s2_term_J2_46",
                             [](const Pose&, const Pose& t2, PoseResult&, Jacobian*, Jacobian* J2) {
                               if (J2 != nullptr) (*J2)(kRoll, kYaw) += std::sin(t2[kPitch]);
                             }));
  // d p3 / d a1 = -[R1 p2]x E_s(a1) with p2 for R1 p2.
  m.push_back(mutate_compose(analytic, "analytic_compose_dropped_R1_in_J1_translation",
                             [](const Pose& t1, const Pose& t2, PoseResult&, Jacobian* J1, Jacobian*) {
                               if (J1 == nullptr) return;
                               J1->block<3, 3>(0, 3) =
                                   -skew(t2.head<3>()) *
                                   euler_rates_to_space_velocity(sin_cos(t1[kPitch]), sin_cos(t1[kYaw]));
                             }));
  m.push_back(mutate_compose(analytic, "analytic_compose_dropped_p1",  // p3 = R1 p2
                             [](const Pose& t1, const Pose&, PoseResult& r, Jacobian*, Jacobian*) {
                               if (r.status != Status::invalid_input) r.pose.head<3>() -= t1.head<3>();
                             }));
  for (const auto& [name, which, i, j] : {std::tuple{"analytic_compose_perturbed_1e-6_J1_15", 1, 0, 4},
                                          {"analytic_compose_perturbed_1e-6_J1_44", 1, 3, 3},
                                          {"analytic_compose_perturbed_1e-6_J2_12", 2, 0, 1},
                                          {"analytic_compose_perturbed_1e-6_J2_66", 2, 5, 5}})
    m.push_back(mutate_compose(
        analytic, name,
        [which = which, i = i, j = j](const Pose&, const Pose&, PoseResult&, Jacobian* J1, Jacobian* J2) {
          Jacobian* J = which == 1 ? J1 : J2;
          if (J != nullptr) (*J)(i, j) *= 1 + 1e-6;
        }));
  // Claims J does not exist where it does.
  m.push_back(mutate_compose(analytic, "analytic_compose_singular_next_to_lock",
                             [](const Pose&, const Pose&, PoseResult& r, Jacobian* J1, Jacobian* J2) {
                               if (r.cos_pitch >= 1e-9 || r.status != Status::ok) return;
                               r.status = Status::singular;
                               for (Jacobian* J : {J1, J2})
                                 if (J != nullptr)
                                   J->bottomRows<3>().setConstant(std::numeric_limits<double>::quiet_NaN());
                             }));
  m.push_back(mutate_compose(analytic, "analytic_compose_ok_status_with_nan_jacobian",
                             [](const Pose&, const Pose&, PoseResult& r, Jacobian* J1, Jacobian*) {
                               if (r.cos_pitch < 1e-9 && J1 != nullptr)
                                 (*J1)(kRoll, kRoll) = std::numeric_limits<double>::quiet_NaN();
                             }));
  m.push_back(mutate_compose(analytic, "analytic_compose_nonfinite_reported_ok",
                             [](const Pose&, const Pose&, PoseResult& r, Jacobian*, Jacobian*) {
                               if (r.status == Status::invalid_input) r.status = Status::ok;
                             }));
  return m;
}

}  // namespace

double printed_n32_difference(const Pose& t) {
  return 2 * std::cos(t[kPitch]) * std::cos(t[kRoll]) * t[kX] * std::cos(t[kYaw]);
}

namespace {
std::vector<Subject> subjects_of(std::span<const Implementation* const> implementations) {
  std::vector<Subject> s;
  for (const Implementation* impl : implementations) s.push_back(subject_of(*impl));
  return s;
}
}  // namespace

const std::vector<Subject>& registered_subjects() {
  static const std::vector<Subject> subjects = subjects_of(registry());
  return subjects;
}

const std::vector<Subject>& reference_mutants() {
  static const std::vector<Subject> mutants = make_reference_mutants();
  return mutants;
}

const std::vector<Subject>& analytic_mutants() {
  static const std::vector<Subject> mutants = make_analytic_mutants();
  return mutants;
}

const std::vector<Subject>& analytic_compose_mutants() {
  static const std::vector<Subject> mutants = make_analytic_compose_mutants();
  return mutants;
}

const Subject* find_mutant(std::string_view name) {
  for (const auto* set : {&reference_mutants(), &analytic_mutants(), &analytic_compose_mutants(), &sequence_mutants()})
    for (const Subject& s : *set)
      if (s.name == name) return &s;
  return nullptr;
}

}  // namespace ominus::props
