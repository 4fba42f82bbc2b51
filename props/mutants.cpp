// Deliberately wrong implementations.  Each is the reference (or the library's
// compose) with one defect; the properties that must reject each are listed
// in properties.cpp, and mutants_rejected_test.cpp checks that they do.
#include <algorithm>
#include <array>

#include "ominus/compose.hpp"
#include "ominus/euler.hpp"
#include "ominus/reference.hpp"
#include "ominus/rotation.hpp"
#include "subject.hpp"

namespace ominus::props {
namespace {

PoseResult correct_inverse(const Pose& t, Jacobian* J) {
  return reference::inverse(t, J, reference::SeedForm::corrected);
}

// Eqs. 3-7 exactly as the seed prints them.
PoseResult seed_as_printed(const Pose& t, Jacobian* J) {
  return reference::inverse(t, J, reference::SeedForm::as_printed);
}

// Q(1,1) = d psi' / d psi with its sign flipped.
PoseResult jacobian_entry_flipped(const Pose& t, Jacobian* J) {
  const PoseResult r = correct_inverse(t, J);
  if (J != nullptr) (*J)(kRoll, kRoll) = -(*J)(kRoll, kRoll);
  return r;
}

// Returns the angles of R instead of R^T (translation still -R^T p).
PoseResult rotation_not_inverted(const Pose& t, Jacobian* J) {
  PoseResult r = correct_inverse(t, J);
  const EulerAngles<double> e = euler_from_rotation(to_array(rotation_of(t)));
  r.pose.tail<3>() << e.roll, e.pitch, e.yaw;
  return r;
}

// p' = -p: forgets to rotate the translation.
PoseResult translation_not_rotated(const Pose& t, Jacobian* J) {
  PoseResult r = correct_inverse(t, J);
  r.pose.head<3>() = -t.head<3>();
  return r;
}

// phi' off by 1e-9 rad: a small, systematic error in one output angle.
PoseResult yaw_offset(const Pose& t, Jacobian* J) {
  PoseResult r = correct_inverse(t, J);
  r.pose[kYaw] += 1e-9;
  return r;
}

PoseResult library_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  return compose(t1, t2, J1, J2);
}

// d x3 / d theta1 with its sign flipped.
PoseResult compose_J1_entry_flipped(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  const PoseResult r = compose(t1, t2, J1, J2);
  if (J1 != nullptr) (*J1)(kX, kPitch) = -(*J1)(kX, kPitch);
  return r;
}

// d phi3 / d phi2 with its sign flipped.
PoseResult compose_J2_entry_flipped(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  const PoseResult r = compose(t1, t2, J1, J2);
  if (J2 != nullptr) (*J2)(kYaw, kYaw) = -(*J2)(kYaw, kYaw);
  return r;
}

const std::array kMutants = {
    Subject{"seed_as_printed", seed_as_printed, library_compose},
    Subject{"jacobian_entry_flipped", jacobian_entry_flipped, library_compose},
    Subject{"rotation_not_inverted", rotation_not_inverted, library_compose},
    Subject{"translation_not_rotated", translation_not_rotated, library_compose},
    Subject{"yaw_offset", yaw_offset, library_compose},
    Subject{"compose_J1_entry_flipped", correct_inverse, compose_J1_entry_flipped},
    Subject{"compose_J2_entry_flipped", correct_inverse, compose_J2_entry_flipped},
};

}  // namespace

std::vector<Subject> registered_subjects() {
  std::vector<Subject> subjects;
  for (const Implementation* impl : registry()) subjects.push_back({impl->name, impl->inverse, library_compose});
  return subjects;
}

std::span<const Subject> mutants() { return kMutants; }

const Subject* find_mutant(std::string_view name) {
  const auto it = std::find_if(kMutants.begin(), kMutants.end(), [&](const Subject& s) { return s.name == name; });
  return it == kMutants.end() ? nullptr : &*it;
}

}  // namespace ominus::props
