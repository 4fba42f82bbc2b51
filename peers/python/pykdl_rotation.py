"""⊖ of a pose by PyKDL (the Python bindings of Orocos KDL): ``Frame.Inverse``.

Every function has the signature ``inverse(t) -> ndarray (6,)`` and is value only:
it builds ``Frame(Rotation.<ctor>(a1, a2, a3), Vector(x, y, z))``, takes
``Inverse()`` (rotation Rᵀ, translation −Rᵀp, both KDL's) and reads the angles
back with the matching getter. Convention (``CONVENTIONS``): the 6-vector is
``[x y z a1 a2 a3]``, radians, the angles in the order KDL returns them, in
scipy's naming (ominus's):

- ``frame_inverse_rpy``: ``RPY(roll, pitch, yaw)`` / ``GetRPY()``, extrinsic 'xyz',
  R = Rz(yaw) Ry(pitch) Rx(roll): [x y z roll pitch yaw];
- ``frame_inverse_euler_zyx``: ``EulerZYX(alpha, beta, gamma)`` / ``GetEulerZYX()``,
  intrinsic 'ZYX', R = Rz(alpha) Ry(beta) Rx(gamma): [x y z yaw pitch roll];
- ``frame_inverse_euler_zyz``: ``EulerZYZ(alpha, beta, gamma)`` / ``GetEulerZYZ()``,
  intrinsic 'ZYZ', R = Rz(alpha) Ry(beta) Rz(gamma).
"""

import numpy as np

from peer_conventions import conventions

try:
    import PyKDL
except ImportError as error:  # the study skips this peer without PyKDL
    raise ImportError("pykdl_rotation needs PyKDL (Debian: python3-pykdl)") from error


def _frame_inverse(t, make, get):
    t = np.asarray(t, dtype=float)
    frame = PyKDL.Frame(make(float(t[3]), float(t[4]), float(t[5])), PyKDL.Vector(*map(float, t[:3])))
    inv = frame.Inverse()
    return np.array([inv.p[0], inv.p[1], inv.p[2], *get(inv.M)])


def frame_inverse_rpy(t):
    """⊖t by Frame.Inverse and Rotation.GetRPY, in extrinsic 'xyz'."""
    return _frame_inverse(t, PyKDL.Rotation.RPY, PyKDL.Rotation.GetRPY)


def frame_inverse_euler_zyx(t):
    """⊖t by Frame.Inverse and Rotation.GetEulerZYX, in intrinsic 'ZYX'."""
    return _frame_inverse(t, PyKDL.Rotation.EulerZYX, PyKDL.Rotation.GetEulerZYX)


def frame_inverse_euler_zyz(t):
    """⊖t by Frame.Inverse and Rotation.GetEulerZYZ, in intrinsic 'ZYZ'."""
    return _frame_inverse(t, PyKDL.Rotation.EulerZYZ, PyKDL.Rotation.GetEulerZYZ)


# name -> (function, convention): what ominus declares for each.
CONVENTIONS = conventions([(frame_inverse_rpy, "xyz"), (frame_inverse_euler_zyx, "ZYX"),
                           (frame_inverse_euler_zyz, "ZYZ")])
