#include "peer_notes.hpp"

#include <array>
#include <utility>

namespace ominus::peer {
namespace {

// Checked by hand: the source lines are those of the Debian packages the peers are built against
// (peers/CMakeLists.txt); peers/README.md shows the programs that reproduce each mechanism.  A name ending in '*'
// is the notes of every peer of that prefix (the Eigen peers in their own sequences).
constexpr std::array<std::pair<std::string_view, PeerNotes>, 15> kNotes{{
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
    {"eigen_euler_angles_*",
     {"/usr/include/eigen3/Eigen/src/Geometry/EulerAngles.h:31 (MatrixBase::eulerAngles(a0, a1, a2), intrinsic 'A0 "
      "A1 A2'): documented ranges [0, pi] x [-pi, pi] x [-pi, pi], i.e. the first angle is never negative. Where the "
      "canonical one is, lines 56-66 (proper Euler) shift it by pi and return a2 = -atan2(s2, r_ii) < 0, outside [0, "
      "pi]; lines 91-98 (Tait-Bryan) return a2 = atan2(-r_ik, -c2), |a2| > pi/2; lines 106-107 negate all three for "
      "the even triples. The same rotation: right to a few u everywhere, also at lock (a3 is solved from the matrix "
      "rotated back by a1, lines 83-85 and 102-104).",
      "Keep it for the rotation, but map the angles before comparing them: Tait-Bryan, where |a2| > pi/2, (a1 - pi, "
      "+-pi - a2 with the sign of a2, a3 - pi); proper Euler, where a2 < 0, (a1 - pi, -a2, a3 + pi); a1 and a3 "
      "wrapped to (-pi, pi]. For proper Euler, EulerAngles<double, EulerSystemABA> returns canonical angles and is as "
      "accurate next to lock."}},
    {"eigen_euler_system_*",
     {"/usr/include/eigen3/unsupported/Eigen/src/EulerAngles/EulerSystem.h (EulerAngles<double, EulerSystemABC> from "
      "a matrix; intrinsic 'ABC', checked numerically for all 12 systems). Tait-Bryan, lines 197-203: as for "
      "eigen_euler_system, a1 and a3 are two independent atan2 of lock entries with absolute error u until Rsum <= 4 "
      "eps (lines 205-218), so the rotation loses u / c' toward lock; for the even systems (XYZ, YZX, ZXY) line 203 "
      "multiplies an exact +0 entry by minusPlus = -1, and atan2(-0.0, r_ii < 0) is -pi, outside (-pi, pi]. Proper "
      "Euler, lines 233-241: a2 = atan2(Rsum, r_ii) and a1, a3 from r_ji, r_ki and r_ij, r_ik, entries that are "
      "single products sin(a2) cos(.) of the input's angles and keep their relative accuracy next to lock: right down "
      "to 1e-32, a2 in [0, pi]; only at an extreme input (a2 = -1e307) does line 239's atan2(-1.7e-21, -0.92) round "
      "to -pi.",
      "Proper Euler systems: fine, also next to lock. Tait-Bryan systems: closer to lock than their safe distance "
      "use Eigen's eulerAngles for the rotation (mapping its angles, its row above) or ominus's inverse in that "
      "sequence; wrap a returned -pi to pi."}},
    {"kdl_euler_zyz",
     {"orocos_kdl/src/frames.cpp:275-291 at upstream tag v1.5.1 (Rotation::GetEulerZYZ; the Debian package installs "
      "no .cpp, the source was read from the tag of its version): once |r33| > 1 - 1e-12 (line 277, i.e. sin(beta) < "
      "1.41e-6) it sets gamma = 0, beta = 0 or pi and alpha = atan2(r21, r11) (lines 278-285): the rotation is off by "
      "up to sin(beta), 1.4e-6 rad, and its c' becomes 0 (status singular) inside the claim's domain c' >= 1e-7. "
      "Above that, alpha and gamma are atan2 of single-product entries (lines 287, 289), accurate; line 287 returns "
      "-pi for a -0.0 numerator, outside (-pi, pi].",
      "Use Eigen's EulerAngles<double, EulerSystemZYZ> (right down to 1e-32 here) or ominus's inverse in 'ZYZ'; with "
      "KDL, do not trust GetEulerZYZ within 1.41e-6 rad of beta = 0 or pi."}},
    {"kdl_euler_zyx",
     {"/usr/include/kdl/frames.hpp:493-495: GetEulerZYX is GetRPY with the angles reversed (orocos_kdl/src/"
      "frames.cpp:249-260 at tag v1.5.1), so it does exactly as kdl_frame: pitch by atan2 of a norm, its lock branch "
      "at |pitch| > pi/2 - 1e-12 solves the sum; roll and yaw by atan2 (lines 257-258) are -pi for a -0.0 numerator.",
      "Fine; wrap a returned -pi to pi before comparing angles."}},
    {"scipy_*",
     {"scipy/spatial/transform/_rotation.pyx at tag v1.10.1 (Debian installs only the compiled "
      "_rotation.cpython-311-x86_64-linux-gnu.so, whose line table matches that file): as_euler (:1420) goes through "
      "as_matrix (:1521), whose entries of size c' are differences of quaternion products (:1301-1311), then takes the "
      "middle angle as acos of one entry (:151), which costs u / c' by itself; where that angle is within eps = 1e-7 "
      "of its lock (:137, :154-155) it sets one angle to 0 and warns 'Gimbal lock detected' (:170-192): the rotation "
      "is then off by up to 1e-7 rad times the dropped angle's size. Next to lock the acos of an entry that rounds to "
      "1 - u instead of 1 leaves a2 1.5e-8 rad off however close the pose is (both ways; which one depends on a last "
      "bit). At lock it zeroes the third angle for intrinsic names too, where ominus zeroes a1.",
      "Keep rotations as Rotation objects (inv() is exact) and take Euler angles at the end; next to lock take them "
      "from the matrix with an atan2 middle angle and no 1e-7 snap (Eigen's eulerAngles does), or use "
      "ominus.inverse."}},
    {"transforms3d_mat2euler_*",
     {"/usr/lib/python3/dist-packages/transforms3d/euler.py:289-297 (mat2euler, Tait-Bryan): pitch = atan2(-M[k,i], "
      "cy) with cy = hypot(M[i,i], M[j,i]) (accurate), roll and yaw two atan2 of entries of size c' while cy > _EPS4 "
      "(:290; 4 eps), a lock branch below it (:295-297); euler2mat's entries (:164-234) are products or sums of two "
      "products, so only where the input's own entries cancel (pitch next to +-pi/2: :230's sin rounds to 1) is u / "
      "c' lost. Proper axes (:279-287) then negate all three angles for odd parity (:299-300): 'szyz' and 'rzyz' "
      "return a2 in [-pi, 0], the right rotation outside [0, pi]. atan2 gives -pi for a -0.0 numerator.",
      "Fine for Tait-Bryan axes; for 'szyz'/'rzyz' map (a1, a2, a3) with a2 < 0 to (a1 + pi, -a2, a3 + pi) wrapped to "
      "(-pi, pi]; wrap a returned -pi to pi."}},
    {"transforms3d_quat2euler_sxyz",
     {"/usr/lib/python3/dist-packages/transforms3d/euler.py:404 (quat2euler = mat2euler(quat2mat(q))): quat2mat's "
      "entries of size c' (quaternions.py:145-147) are differences of products of size 1, with absolute error ~u, "
      "and mat2euler takes roll and yaw as two independent atan2 of them (euler.py:291, :293) until cy <= 4 eps: "
      "the rotation loses u / c', up to 0.2 rad just above that branch.",
      "Take the angles from the matrix (mat2euler(euler2mat(a).T)), not through the quaternion, or use "
      "ominus.inverse."}},
    {"pykdl_get_rpy",
     {"KDL's Rotation::GetRPY through its pybind11 bindings (python_orocos_kdl/PyKDL/frames.cpp:336-353 at tag "
      "v1.5.1): the C++ kdl_frame peer's code (orocos_kdl/src/frames.cpp:249-260; the 1e-12 of its lock test checked "
      "in the installed liborocos-kdl.so.1.5 by disassembly): pitch by atan2 of a norm, the sum solved at |pitch| > "
      "pi/2 - 1e-12, roll and yaw -pi for a -0.0 numerator.",
      "Fine; wrap a returned -pi to pi before comparing angles."}},
    {"pykdl_get_euler_zyz",
     {"KDL's Rotation::GetEulerZYZ through its bindings: the C++ kdl_euler_zyz peer's code (orocos_kdl/src/"
      "frames.cpp:275-291 at tag v1.5.1; its 1 - 1e-12 checked in the installed library by disassembly): once |r33| "
      "> 1 - 1e-12 it snaps to the lock, off by up to 1.4e-6 rad.",
      "Use ominus.inverse(t, sequence='ZYZ'), or do not trust GetEulerZYZ within 1.41e-6 rad of beta = 0 or pi."}},
}};

}  // namespace

const PeerNotes* notes_for(std::string_view peer) {
  for (const auto& [name, notes] : kNotes) {
    if (name == peer) return &notes;
    if (name.ends_with('*') && peer.starts_with(name.substr(0, name.size() - 1))) return &notes;
  }
  return nullptr;
}

}  // namespace ominus::peer
