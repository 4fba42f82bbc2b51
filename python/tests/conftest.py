import os
import subprocess

import numpy as np
import pytest

import ominus

SEQUENCES_TESTED = ["xyz", "ZYX", "xzy", "YXZ", "zyz", "ZXZ", "xyx", "YZY"]


def poses_in(sequence, count, seed=1):
    """Generic poses, and poses at and next to the sequence's lock (a2 near
    +-pi/2 for Tait-Bryan angles, near 0 and pi for proper Euler ones)."""
    rng = np.random.default_rng(seed)
    t = np.empty((count, 6))
    t[:, :3] = rng.uniform(-10, 10, (count, 3))
    t[:, 3:] = rng.uniform(-np.pi, np.pi, (count, 3))
    delta = 10.0 ** -rng.uniform(0, 16, count)
    proper = sequence[0].lower() == sequence[2].lower()
    locks = np.where(rng.integers(0, 2, count) == 0, 0.0, np.pi) if proper else \
        np.where(rng.integers(0, 2, count) == 0, -np.pi / 2, np.pi / 2)
    near = rng.integers(0, 3, count)
    t[near == 1, 4] = (locks + np.where(locks > 0, -1, 1) * delta)[near == 1] if proper else \
        (locks - np.sign(locks) * delta)[near == 1]
    t[near == 2, 4] = locks[near == 2]
    # Half of them through (-)t, whose output lock is then the drawn pose's.
    half = rng.integers(0, 2, count) == 1
    t[half] = ominus.inverse(t[half], sequence=sequence).pose
    return t


@pytest.fixture(scope="session")
def tool():
    """The ominus command-line tool of the same build: C++'s own results."""
    path = os.environ.get("OMINUS_TOOL")
    if not path:
        pytest.skip("OMINUS_TOOL (the ominus tool of this build) is not set")

    def columns(sequence, suffix=""):
        angles = ["psi", "theta", "phi"] if sequence == "xyz" else ["a1", "a2", "a3"]
        return [c + suffix for c in ["x", "y", "z"] + angles]

    def run(*args, rows, sequence="xyz"):
        text = "\n".join(",".join(repr(float(v)) for v in row) for row in rows)
        pairs = len(rows[0]) == 12
        header = ",".join(columns(sequence, "1") + columns(sequence, "2") if pairs else columns(sequence))
        args = [*args, "--sequence", sequence]
        out = subprocess.run([path, "eval", *args], input=header + "\n" + text + "\n", capture_output=True,
                             text=True, check=True).stdout.splitlines()
        names = out[0].split(",")
        return names, [line.split(",") for line in out[1:]]

    return run
