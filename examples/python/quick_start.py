# docs/python.md's example, run by the tests against an installed ominus.
# [quick-start]
import numpy as np
import ominus

robot = np.array([1.0, 2.0, 0.5, 0.1, np.pi / 2 - 1e-9, -0.3])  # x y z roll pitch yaw, next to lock
landmarks = np.random.default_rng(0).uniform(-5, 5, (1000, 6))

inverse = ominus.inverse(robot, jacobian=True)            # (-)robot and d(-)robot/drobot
seen = ominus.compose(inverse.pose, landmarks, jacobians=True)  # broadcast over the 1000
J_robot = seen.jacobian_1 @ inverse.jacobian              # (1000, 6, 6): d seen / d robot
assert inverse.status == ominus.Status.ok and (seen.status == ominus.Status.ok).all()

exact = ominus.oracle.inverse(robot)                      # 113 bits, rounded once
print(np.abs(inverse.pose - exact.pose).max(), inverse.cos_pitch)
# [quick-start]
