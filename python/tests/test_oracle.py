# ominus.oracle: bit for bit the C++ oracle, and what the recommended
# entries are judged by.
import numpy as np
import pytest

import ominus
from conftest import poses_in
from test_arrays import floats, same_bits


@pytest.mark.parametrize("sequence", ["xyz", "ZYX", "zyz", "YXY"])
def test_oracle_inverse_is_the_cpp_oracle_bit_for_bit(tool, sequence):
    t = poses_in(sequence, 60, seed=7)
    names, rows = tool("--impl", "oracle", "--jacobian", rows=t, sequence=sequence)
    exact = ominus.oracle.inverse(t, sequence=sequence)
    assert same_bits(exact.pose, floats(rows, 6, 6))
    assert same_bits(exact.jacobian, floats(rows, 12, 36).reshape(-1, 6, 6))
    assert same_bits(exact.cos_pitch, floats(rows, 49, 1)[:, 0])


@pytest.mark.parametrize("sequence", ["xyz", "zxz"])
def test_oracle_compose_is_the_cpp_oracle_bit_for_bit(tool, sequence):
    t1, t2 = poses_in(sequence, 40, seed=8), poses_in(sequence, 40, seed=9)
    names, rows = tool("--impl", "oracle", "--op", "compose", rows=np.hstack([t1, t2]), sequence=sequence)
    exact = ominus.oracle.compose(t1, t2, sequence=sequence)
    assert same_bits(exact.pose, floats(rows, 12, 6))
    assert same_bits(exact.jacobian_1, floats(rows, 18, 36).reshape(-1, 6, 6))
    assert same_bits(exact.jacobian_2, floats(rows, 54, 36).reshape(-1, 6, 6))


def test_oracle_broadcasts_and_keeps_the_shape():
    t = poses_in("xyz", 6, seed=10).reshape(2, 3, 6)
    exact = ominus.oracle.compose(t, t[0, 0])
    assert exact.pose.shape == (2, 3, 6) and exact.jacobian_1.shape == (2, 3, 6, 6) and exact.cos_pitch.shape == (2, 3)
    with pytest.raises(ValueError, match="unknown sequence"):
        ominus.oracle.inverse(t, sequence="abc")


def test_the_recommended_inverse_is_within_a_few_ulps_of_the_oracle_next_to_lock():
    # The inverse of poses at lock is next to the output's lock (c' ~ 1e-17).
    u = poses_in("xyz", 200, seed=11)
    u[:, 4] = np.pi / 2
    t = ominus.inverse(u).pose
    r, exact = ominus.inverse(t), ominus.oracle.inverse(t)
    assert exact.cos_pitch.max() < 1e-15
    rotation = lambda p: ominus.compose(np.zeros(6), p).pose  # canonical angles of p
    error = np.abs(rotation(r.pose)[:, :3] - exact.pose[:, :3]) / np.maximum(1, np.abs(exact.pose[:, :3]))
    assert error.max() <= 8 * np.finfo(float).eps
