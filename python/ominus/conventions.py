"""How another implementation's 6-vector relates to ominus's, as C++'s
ominus::Convention says it (ominus/conventions.hpp): the order of its entries,
its angle unit, the order and layout of its Jacobian, its Euler-angle
sequence, or a quaternion pose; and the accuracy an implementation claims."""

from dataclasses import dataclass
from typing import Optional, Tuple

from . import _ominus

__all__ = ["X", "Y", "Z", "ROLL", "PITCH", "YAW", "A1", "A2", "A3", "ROLL_PITCH_YAW", "YAW_PITCH_ROLL",
           "ROTATION_FIRST", "ROTATION_FIRST_YAW_PITCH_ROLL", "Convention", "AccuracyClaim", "CLOSED_FORM",
           "CLOSED_FORM_COMPOSE"]

# Our components: entry i of another 6-vector is our component order[i].
X, Y, Z, ROLL, PITCH, YAW = range(6)
A1, A2, A3 = ROLL, PITCH, YAW  # in a sequence other than 'xyz'

ROLL_PITCH_YAW = (X, Y, Z, ROLL, PITCH, YAW)  # ours
YAW_PITCH_ROLL = (X, Y, Z, YAW, PITCH, ROLL)
ROTATION_FIRST = (ROLL, PITCH, YAW, X, Y, Z)
ROTATION_FIRST_YAW_PITCH_ROLL = (YAW, PITCH, ROLL, X, Y, Z)


@dataclass(frozen=True)
class Convention:
    """pose: where each entry of the other code's 6-vector comes from (a
    permutation of X..YAW); unit: 'radians' or 'degrees'; jacobian: the order
    of J's rows and columns (the pose's unless given); layout:
    'rows_are_outputs' (J[i, j] = d out_i / d in_j) or 'rows_are_inputs' (the
    transpose); sequence: its Euler-angle sequence, in scipy's names;
    quaternion: 'wxyz' or 'xyzw' for poses [x y z q] (value only, 'xyz')."""

    pose: Tuple[int, ...] = ROLL_PITCH_YAW
    unit: str = "radians"
    jacobian: Optional[Tuple[int, ...]] = None
    layout: str = "rows_are_outputs"
    sequence: str = "xyz"
    quaternion: Optional[str] = None

    def __post_init__(self):
        for name in ("pose", "jacobian"):
            order = getattr(self, name)
            if order is not None and sorted(order) != list(range(6)):
                raise ValueError(f"Convention.{name} must be a permutation of X, Y, Z, ROLL, PITCH, YAW: {order}")
        if self.unit not in ("radians", "degrees"):
            raise ValueError(f"Convention.unit must be 'radians' or 'degrees', not {self.unit!r}")
        if self.layout not in ("rows_are_outputs", "rows_are_inputs"):
            raise ValueError(f"Convention.layout must be 'rows_are_outputs' or 'rows_are_inputs', not {self.layout!r}")
        if self.quaternion not in (None, "wxyz", "xyzw"):
            raise ValueError(f"Convention.quaternion must be None, 'wxyz' or 'xyzw', not {self.quaternion!r}")
        _ominus.canonical_sequence_name(self.sequence)  # ValueError for an unknown one

    def _native(self):
        return _ominus._Convention(list(self.pose), self.unit == "degrees",
                                   list(self.jacobian if self.jacobian is not None else self.pose),
                                   self.layout == "rows_are_inputs", self.sequence, self.quaternion or "")


@dataclass(frozen=True)
class AccuracyClaim:
    """Bounds in units of u = 2^-53 against the exact result, growing toward
    lock as (1/c')^power, holding where c' >= min_cos_pitch (C++'s
    ominus::AccuracyClaim, docs/design.md §3)."""

    rotation_ulps: float
    rotation_lock_power: int
    jacobian_ulps: float
    jacobian_lock_power: int
    min_cos_pitch: float

    def _native(self):
        return (float(self.rotation_ulps), int(self.rotation_lock_power), float(self.jacobian_ulps),
                int(self.jacobian_lock_power), float(self.min_cos_pitch))


CLOSED_FORM = AccuracyClaim(*_ominus.closed_form_claim)
"""What the textbook closed form of (-)t achieves: a fair claim for one's own closed-form code."""
CLOSED_FORM_COMPOSE = AccuracyClaim(*_ominus.closed_form_compose_claim)
"""The same for (+)."""
