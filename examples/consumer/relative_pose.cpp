// ominus::ominus in a program: the pose of a landmark seen from the robot,
// (-)robot (+) landmark, and the Jacobian of (-) for the EKF's covariance.
#include <iostream>
#include <numbers>
#include <ominus/ominus.hpp>

int main() {
  ominus::Pose robot, landmark;
  robot << 1.0, 2.0, 0.5, 0.1, std::numbers::pi / 2 - 1e-9, -0.3;  // pitched up next to gimbal lock
  landmark << 4.0, -1.0, 2.0, 0.0, 0.2, 1.0;

  ominus::Jacobian J_inverse;
  const ominus::PoseResult inverse = ominus::inverse(robot, &J_inverse);
  if (inverse.status != ominus::Status::ok) {
    std::cerr << "at gimbal lock: no Jacobian\n";
    return 1;
  }
  ominus::Jacobian J1, J2;
  const ominus::PoseResult relative = ominus::compose(inverse.pose, landmark, &J1, &J2);
  const ominus::Jacobian J_relative = J1 * J_inverse;  // d(relative) / d(robot)

  std::cout << "relative pose: " << relative.pose.transpose() << "\n"
            << "distance to gimbal lock of (-)robot: cos(pitch') = " << inverse.cos_pitch << "\n"
            << "|d relative / d robot|_F = " << J_relative.norm() << "\n";
  return relative.pose.allFinite() && J_relative.allFinite() ? 0 : 1;
}
