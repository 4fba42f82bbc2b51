#include "peer_notes.hpp"

#include <array>
#include <utility>

namespace ominus::peer {
namespace {

// Checked by hand: the source lines are those of the Debian packages the peers are built against
// (peers/CMakeLists.txt); peers/README.md shows the programs that reproduce each mechanism.
constexpr std::array<std::pair<std::string_view, PeerNotes>, 6> kNotes{{
    {"tf2_transform",
     {"/usr/include/tf2/LinearMath/Matrix3x3.h:309-315 (getEulerYPR, behind getRPY): once |r31| rounds to 1, yaw is "
      "set to 0 and roll to atan2(r32, r33), two entries that vanish at lock, where roll must absorb the yaw (row 2 of "
      "Ry(+-pi/2) Rx(roll) is (0, cos roll, -sin roll)): the rotation is off by about the lost yaw, an O(1) angle. "
      "Above that, line 333's pitch = -asin(r31) loses u / c' (asin's slope at 1). Roll and yaw come from atan2 (lines "
      "336, 341), which gives -pi for a -0.0 numerator: outside (-pi, pi].",
      "Read the angles with KDL's Rotation::GetRPY (its row above) or ominus's inverse; with tf2 alone, keep getRPY "
      "away from |r31| > 1 - 1e-8, or take roll = atan2(-r23, r22) with yaw = 0 where |r31| >= 1."}},
    {"bullet_euler_zyx",
     {"/usr/include/bullet/LinearMath/btMatrix3x3.h:567-586 (getEulerZYX): once |r31| rounds to 1, pitch takes the "
      "wrong sign (r31 = -sin(pitch), but r31 > 0 gives +pi/2, line 574-577) and roll = +-pi/2 + atan2(r11, r13) of an "
      "entry that vanishes there (line 573): the rotation is off by pi, and roll reaches 3 pi / 2. Above that, line "
      "591's pitch = -asin(r31) loses u / c'.",
      "Do not use getEulerZYX next to lock; use getEulerYPR (no wrong branch, but u / c' from asin), or better KDL's "
      "GetRPY or ominus's inverse."}},
    {"bullet_euler_ypr",
     {"/usr/include/bullet/LinearMath/btMatrix3x3.h:530 (getEulerYPR): pitch = asin(-r31), whose slope at 1 makes the "
      "rotation lose u / c' toward lock (r31 rounds to +-1 at c' ~ 1e-8, and pitch to +-pi/2, c' off); lines 534-545 "
      "then move roll and yaw by pi, which leaves the rotation as it is only at exact lock.",
      "Take pitch = atan2(-r31, hypot(r11, r21)) and roll from the yaw-rotated rows (as Eigen's eulerAngles does), or "
      "use KDL's GetRPY or ominus's inverse."}},
    {"urdf_rotation",
     {"/usr/include/urdf_model/pose.h:118-126 (Rotation::getRPY): where |sin(pitch)| >= 0.99999 (1 - |a_x| <= 1e-5, c' "
      "<= 4.5e-3) it snaps pitch to +-pi/2 and roll to 0: the rotation is off by up to c'; yaw there is 2 atan2(...) "
      "(lines 121, 125), in (-2 pi, 2 pi], not reduced. Below the threshold line 127's asin costs u / c'.",
      "Convert the quaternion to a matrix and read the angles with KDL's GetRPY or ominus's inverse; never use urdf's "
      "getRPY for pitch within 0.3 degrees of +-90 degrees."}},
    {"eigen_euler_angles",
     {"/usr/include/eigen3/Eigen/src/Geometry/EulerAngles.h:31, 91-98 (MatrixBase::eulerAngles): documented ranges [0, "
      "pi] x [-pi, pi] x [-pi, pi]: where the canonical yaw is negative it returns (yaw + pi, pi - pitch, roll + pi), "
      "the same rotation, with |pitch| > pi/2. The rotation is right to a few u everywhere, also at lock (roll is "
      "solved from the yaw-rotated matrix).",
      "Keep using it for the rotation, but never compare or interpolate its angles as if they were canonical: map them "
      "first (where |pitch| > pi/2, take (roll + pi, +-pi - pitch with the sign of pitch, yaw - pi), roll wrapped to "
      "(-pi, pi]), or use EulerAngles<double, EulerSystemZYX> far from lock."}},
    {"eigen_euler_system",
     {"/usr/include/eigen3/unsupported/Eigen/src/EulerAngles/EulerSystem.h:201-203 (CalcEulerAngles_imp, Tait-Bryan): "
      "until its cos(pitch) estimate falls below 4 eps, roll and yaw are two independent atan2 of entries of size c' "
      "with absolute error u, so the rotation loses u / c' toward lock (only at c' <= 4 eps does the branch of lines "
      "205-211 solve the sum). Its ranges are canonical except that atan2 returns -pi for a -0.0 numerator.",
      "Far from lock it is fine; closer to lock than its safe distance above use Eigen's eulerAngles(2, 1, 0) for the "
      "rotation (mapping its angles to canonical ones), KDL's GetRPY or ominus's inverse."}},
}};

}  // namespace

const PeerNotes* notes_for(std::string_view peer) {
  for (const auto& [name, notes] : kNotes)
    if (name == peer) return &notes;
  return nullptr;
}

}  // namespace ominus::peer
