"""⊖ of a pose by scipy.spatial.transform.Rotation, the two ways users take it.

Every function has the signature ``inverse(t) -> ndarray (6,)`` and is value only.
Convention of every function (``CONVENTIONS``): the 6-vector is
``[x y z a1 a2 a3]``, radians, the angles in the order of the sequence name, in
scipy's own naming, which ominus uses too:

- ``*_xyz``: extrinsic 'xyz', R = Rz(a3) Ry(a2) Rx(a1): [x y z roll pitch yaw];
- ``*_ZYX``: intrinsic 'ZYX', R = Rz(a1) Ry(a2) Rx(a3): [x y z yaw pitch roll]
  (the same rotation as 'xyz' with the angles reversed);
- ``*_zyz``: extrinsic 'zyz', R = Rz(a3) Ry(a2) Rz(a1);
- ``*_ZYZ``: intrinsic 'ZYZ', R = Rz(a1) Ry(a2) Rz(a3).

The two ways:

- ``from_matrix_<seq>``: the user holds R (here ``from_euler(seq, a).as_matrix()``)
  and takes the angles of its transpose, ``from_matrix(R.T).as_euler(seq)``; the
  translation is ``-R.T @ p``.
- ``inv_<seq>``: ``from_euler(seq, a).inv()``, its ``as_euler(seq)``, and the
  translation ``-r.inv().apply(p)``.

Where scipy takes the output to be at lock it warns ("Gimbal lock detected");
these functions leave that warning to the caller.
"""

import numpy as np

from peer_conventions import conventions

try:
    from scipy.spatial.transform import Rotation
except ImportError as error:  # the study skips this peer without scipy
    raise ImportError("scipy_rotation needs scipy.spatial.transform (Debian: python3-scipy)") from error

SEQUENCES = ("xyz", "ZYX", "zyz", "ZYZ")


def _by_matrix(seq):
    def inverse(t):
        t = np.asarray(t, dtype=float)
        r = Rotation.from_euler(seq, t[3:]).as_matrix()
        angles = Rotation.from_matrix(r.T).as_euler(seq)
        return np.concatenate([-r.T @ t[:3], angles])

    inverse.__name__ = "from_matrix_" + seq
    inverse.__doc__ = f"⊖t by from_matrix(R.T).as_euler('{seq}'), in '{seq}'."
    return inverse


def _by_inv(seq):
    def inverse(t):
        t = np.asarray(t, dtype=float)
        r_inv = Rotation.from_euler(seq, t[3:]).inv()
        return np.concatenate([-r_inv.apply(t[:3]), r_inv.as_euler(seq)])

    inverse.__name__ = "inv_" + seq
    inverse.__doc__ = f"⊖t by from_euler('{seq}', a).inv().as_euler('{seq}'), in '{seq}'."
    return inverse


from_matrix_xyz = _by_matrix("xyz")
from_matrix_ZYX = _by_matrix("ZYX")
from_matrix_zyz = _by_matrix("zyz")
from_matrix_ZYZ = _by_matrix("ZYZ")
inv_xyz = _by_inv("xyz")
inv_ZYX = _by_inv("ZYX")
inv_zyz = _by_inv("zyz")
inv_ZYZ = _by_inv("ZYZ")

# name -> (function, convention): what ominus declares for each.
CONVENTIONS = conventions((globals()[way + "_" + seq], seq) for seq in SEQUENCES for way in ("from_matrix", "inv"))
