"""Each Python peer's ⊖ agrees with the exact inverse away from lock.

Rotations are compared as rotations (geodesic angle), never angle by angle: the
peers need not return canonical angles. The same check must fail when the
angles are read in a sibling sequence (same letters, the other kind of axes),
so that a wrong declared convention cannot pass.
"""

import importlib
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

np = pytest.importorskip("numpy")
pytest.importorskip("mpmath")
import exact_reference_for_study as ref  # noqa: E402

PEERS = ("scipy_rotation", "transforms3d_euler", "pykdl_rotation")

# Generic poses: roll, pitch and yaw differ, far from the input's and output's lock.
POSES = (
    (1.5, -2.25, 0.75, 0.3, -0.7, 1.9),
    (-0.5, 2.0, 1.25, 2.6, 1.1, -0.4),
    (3.0, 0.125, -7.5, -2.9, 0.45, 1.2),
)


def _functions(name):
    try:
        module = importlib.import_module(name)
    except ImportError as error:
        pytest.skip(f"{name}: {error}")
    return module.CONVENTIONS


def _sibling(seq):
    return seq.swapcase()


@pytest.mark.parametrize("peer", PEERS)
@pytest.mark.parametrize("pose", POSES)
def test_inverse_matches_exact(peer, pose):
    for name, (function, convention) in _functions(peer).items():
        seq = convention["sequence"]
        assert convention["unit"] == "radians"
        t = np.array(pose)
        if ref.proper(seq):
            t[4] = abs(t[4]) + 0.3  # a generic middle angle of a proper sequence
        out = function(t)
        assert out.shape == (6,), name
        p, _, r_exact, c = ref.inverse(t, seq)
        assert c > 0.1, name  # the output is generic too
        assert ref.rotation_error(seq, r_exact, out[3:]) < 1e-12, name
        assert ref.translation_error(p, out[:3]) < 1e-12, name
        assert ref.rotation_error(_sibling(seq), r_exact, out[3:]) > 1e-3, name
