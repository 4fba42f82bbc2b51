"""⊖ of a pose by transforms3d.euler, the two ways users take it.

Every function has the signature ``inverse(t) -> ndarray (6,)`` and is value only.
Convention of every function (``CONVENTIONS``): the 6-vector is
``[x y z a1 a2 a3]``, radians, with transforms3d's (ai, aj, ak) as (a1, a2, a3).
transforms3d's axes strings map to scipy's names (ominus's) as

- ``sxyz`` = extrinsic 'xyz', R = Rz(a3) Ry(a2) Rx(a1): [x y z roll pitch yaw];
- ``rzyx`` = intrinsic 'ZYX', R = Rz(a1) Ry(a2) Rx(a3): [x y z yaw pitch roll];
- ``szyz`` = extrinsic 'zyz', R = Rz(a3) Ry(a2) Rz(a1);
- ``rzyz`` = intrinsic 'ZYZ', R = Rz(a1) Ry(a2) Rz(a3).

The two ways:

- ``mat2euler_<axes>``: M = ``euler2mat(a1, a2, a3, axes)``, the angles
  ``mat2euler(M.T, axes)``, the translation ``-M.T @ p``;
- ``quat2euler_<axes>``: q = ``euler2quat(a1, a2, a3, axes)``, its
  ``quaternions.qinverse``, the angles ``quat2euler(q_inv, axes)`` (which is
  ``mat2euler(quat2mat(q_inv))``), the translation ``rotate_vector(-p, q_inv)``.
"""

import numpy as np

from peer_conventions import conventions

try:
    from transforms3d import euler, quaternions
except ImportError as error:  # the study skips this peer without transforms3d
    raise ImportError("transforms3d_euler needs transforms3d (Debian: python3-transforms3d)") from error

AXES = {"sxyz": "xyz", "rzyx": "ZYX", "szyz": "zyz", "rzyz": "ZYZ"}


def _by_matrix(axes):
    def inverse(t):
        t = np.asarray(t, dtype=float)
        m = euler.euler2mat(t[3], t[4], t[5], axes)
        return np.concatenate([-m.T @ t[:3], euler.mat2euler(m.T, axes)])

    inverse.__name__ = "mat2euler_" + axes
    inverse.__doc__ = f"⊖t by mat2euler(euler2mat(a, '{axes}').T, '{axes}'), in '{AXES[axes]}'."
    return inverse


def _by_quaternion(axes):
    def inverse(t):
        t = np.asarray(t, dtype=float)
        q_inv = quaternions.qinverse(euler.euler2quat(t[3], t[4], t[5], axes))
        return np.concatenate([quaternions.rotate_vector(-t[:3], q_inv), euler.quat2euler(q_inv, axes)])

    inverse.__name__ = "quat2euler_" + axes
    inverse.__doc__ = f"⊖t by quat2euler(qinverse(euler2quat(a, '{axes}')), '{axes}'), in '{AXES[axes]}'."
    return inverse


mat2euler_sxyz = _by_matrix("sxyz")
mat2euler_rzyx = _by_matrix("rzyx")
mat2euler_szyz = _by_matrix("szyz")
mat2euler_rzyz = _by_matrix("rzyz")
quat2euler_sxyz = _by_quaternion("sxyz")
quat2euler_rzyx = _by_quaternion("rzyx")
quat2euler_szyz = _by_quaternion("szyz")
quat2euler_rzyz = _by_quaternion("rzyz")

# name -> (function, convention): what ominus declares for each.
CONVENTIONS = conventions((globals()[way + "_" + axes], seq) for axes, seq in AXES.items()
                          for way in ("mat2euler", "quat2euler"))
