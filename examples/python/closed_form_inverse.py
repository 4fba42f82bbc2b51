"""A user's own (-)t in numpy: the textbook closed form, for poses
[x y z roll pitch yaw] in radians with R = Rz(yaw) Ry(pitch) Rx(roll).
test_closed_form_inverse.py checks it with ominus.testing."""

import numpy as np


def rotation(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def half_open(angle):
    # atan2(-0.0, negative) is -pi; the canonical range is (-pi, pi].
    return np.pi if angle == -np.pi else angle


def angles(R):
    pitch = np.arctan2(-R[2, 0], np.hypot(R[0, 0], R[1, 0]))
    return half_open(np.arctan2(R[2, 1], R[2, 2])), pitch, half_open(np.arctan2(R[1, 0], R[0, 0]))


def inverse(t):
    Rt = rotation(*t[3:]).T
    return np.concatenate([-Rt @ t[:3], angles(Rt)])


def inverse_with_axes_reversed(t):
    """The same with R = Rx Ry Rz: intrinsic 'XYZ' read as extrinsic 'xyz', a
    classic mix-up of the two orders; ominus.testing must reject it."""
    roll, pitch, yaw = t[3:]
    R = rotation(roll, 0, 0) @ rotation(0, pitch, 0) @ rotation(0, 0, yaw)
    Rt = R.T
    return np.concatenate([-Rt @ t[:3], angles(Rt)])
