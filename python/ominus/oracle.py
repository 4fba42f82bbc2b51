"""The oracle: (-)t, J(-), t1 (+) t2, J1 and J2 in 113-bit floating point (332
bits next to gimbal lock), each entry rounded once to float64.  Slow (a
high-precision evaluation per pose): the reference to judge results by, not a
way to compute them."""

from typing import NamedTuple

import numpy as np

from . import _ominus

__all__ = ["Inverse", "Compose", "inverse", "compose"]


class Inverse(NamedTuple):
    pose: np.ndarray
    cos_pitch: np.ndarray
    jacobian: np.ndarray


class Compose(NamedTuple):
    pose: np.ndarray
    cos_pitch: np.ndarray
    jacobian_1: np.ndarray
    jacobian_2: np.ndarray


def inverse(t, sequence: str = "xyz") -> Inverse:
    """The exact (-)t of every pose of t (..., 6) and its Jacobian, rounded once."""
    return Inverse(*_ominus.oracle_inverse(t, sequence))


def compose(t1, t2, sequence: str = "xyz") -> Compose:
    """The exact t1 (+) t2 (broadcast like numpy) and both Jacobians, rounded once."""
    return Compose(*_ominus.oracle_compose(t1, t2, sequence))
