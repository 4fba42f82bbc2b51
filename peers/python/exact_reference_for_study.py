"""Exact ⊖ for the study of the Python peers (mpmath, 50 digits).

A pose is t = [x y z a1 a2 a3] in one of scipy's sequence names: lower case
extrinsic 'ijk' (R = R_k(a3) R_j(a2) R_i(a1)), upper case intrinsic 'IJK'
(R = R_I(a1) R_J(a2) R_K(a3)). Double inputs are taken as exact binary
values; R, Rᵀ, −Rᵀp and the canonical angles of Rᵀ are computed at 50
digits, so the reference's own error is far below a double's ulp. Angles are
extracted for the two cores ('xyz', 'zyz') and for the intrinsic names with
the same rotation ('ZYX' is 'xyz' reversed, 'ZYZ' is 'zyz' reversed).
"""

import mpmath as mp

mp.mp.dps = 50

U = mp.mpf(2) ** -53  # unit roundoff of double
PI = mp.pi
_AXIS = {"x": 0, "y": 1, "z": 2}


def exact(v):
    """A double (or int) as the exact binary value it holds."""
    return mp.mpf(float(v))


def elementary(axis, angle):
    c, s = mp.cos(angle), mp.sin(angle)
    i = _AXIS[axis]
    j, k = (i + 1) % 3, (i + 2) % 3
    m = mp.eye(3)
    m[j, j], m[j, k], m[k, j], m[k, k] = c, -s, s, c
    return m


def rotation(seq, angles):
    """R of any of the 24 names, from exact angles."""
    a = [mp.mpf(x) for x in angles]
    if seq.islower():  # fixed axes: the first angle is applied first
        return elementary(seq[2], a[2]) * elementary(seq[1], a[1]) * elementary(seq[0], a[0])
    s = seq.lower()
    return elementary(s[0], a[0]) * elementary(s[1], a[1]) * elementary(s[2], a[2])


def _angles_xyz(r):
    # R = Rz(a3) Ry(a2) Rx(a1); row 2 is (-s2, c2 s1, c1 c2), column 0 (c2 c3, c2 s3, -s2)
    cp = mp.sqrt(r[0, 0] ** 2 + r[1, 0] ** 2)
    a2 = mp.atan2(-r[2, 0], cp)
    if cp == 0:  # lock: a3 = 0, R = Ry(±π/2) Rx(a1), whose row 1 is (0, c1, -s1)
        return [mp.atan2(-r[1, 2], r[1, 1]), a2, mp.mpf(0)]
    return [mp.atan2(r[2, 1], r[2, 2]), a2, mp.atan2(r[1, 0], r[0, 0])]


def _angles_zyz(r):
    # R = Rz(a3) Ry(a2) Rz(a1); row 2 is (-c1 s2, s1 s2, c2), column 2 (c3 s2, s2 s3, c2)
    s2 = mp.sqrt(r[2, 0] ** 2 + r[2, 1] ** 2)
    a2 = mp.atan2(s2, r[2, 2])
    if s2 == 0:  # lock: a3 = 0, R = Rz(a1) or diag(-1, 1, -1) Rz(a1)
        a1 = mp.atan2(r[1, 0], r[0, 0]) if r[2, 2] > 0 else mp.atan2(r[1, 0], r[1, 1])
        return [a1, a2, mp.mpf(0)]
    return [mp.atan2(r[2, 1], -r[2, 0]), a2, mp.atan2(r[1, 2], r[0, 2])]


def canonical(a):
    """(−π, π] for an angle from atan2 (mpmath's atan2 already is)."""
    return a if a > -PI else a + 2 * PI


def angles_of(seq, r):
    """Canonical angles of R in seq; at exact lock the angle applied last about fixed axes is 0."""
    core = {"xyz": _angles_xyz, "zyz": _angles_zyz}
    if seq in core:
        return [canonical(a) for a in core[seq](r)]
    if seq in ("ZYX", "ZYZ"):
        a = core[seq.lower()[::-1]](r)
        return [canonical(x) for x in a[::-1]]
    raise ValueError("no exact angles for " + seq)


def proper(seq):
    return seq[0].lower() == seq[2].lower()


def distance_to_lock(seq, r_out):
    """c' of the output: cos a2' for Tait-Bryan, sin a2' for proper Euler (both >= 0)."""
    a = angles_of(seq, r_out)
    return abs(mp.sin(a[1])) if proper(seq) else abs(mp.cos(a[1]))


def inverse(t, seq):
    """Exact ⊖t for a double pose: (p', angles', R', c')."""
    p = mp.matrix([exact(v) for v in t[:3]])
    r = rotation(seq, [exact(v) for v in t[3:]])
    rt = r.T
    p_out = -(rt * p)
    return [p_out[i] for i in range(3)], angles_of(seq, rt), rt, distance_to_lock(seq, rt)


def geodesic(a, b):
    """Angle between two rotations: |A − B|_F = 2√2 sin(α/2)."""
    f = mp.sqrt(sum((a[i, j] - b[i, j]) ** 2 for i in range(3) for j in range(3)))
    return 2 * mp.asin(min(f / (2 * mp.sqrt(2)), mp.mpf(1)))


def rotation_error(seq, r_exact, angles):
    """Geodesic error of a peer's double angles (read in seq) against the exact R'."""
    return geodesic(rotation(seq, [exact(a) for a in angles]), r_exact)


def translation_error(p_exact, p):
    """|p − p_exact| / max(|p_exact|, smallest normal)."""
    d = mp.sqrt(sum((exact(p[i]) - p_exact[i]) ** 2 for i in range(3)))
    n = mp.sqrt(sum(v ** 2 for v in p_exact))
    return d / max(n, mp.mpf(2) ** -1022)


def input_for_output(seq, out_angles):
    """A double input whose exact ⊖ has (about) the given output angles.

    The input's rotation is the transpose of the output's; its exact angles are
    rounded to doubles, so the output's c' moves by about u: the measurements
    take c' from the rounded input, exactly.
    """
    r_out = rotation(seq, [mp.mpf(a) for a in out_angles])
    return [float(a) for a in angles_of(seq, r_out.T)]
