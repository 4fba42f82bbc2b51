"""ominus.sweep (this module is ominus.exploration): implementations, and a Python function of one's own, walked
toward gimbal lock from every family and direction of approach, each point
judged against the oracle: `ominus sweep` (docs/cli.md), its points as numpy
arrays.  ominus.plot draws them."""

import csv
import os
import tempfile
from typing import Callable, Dict, Optional, Sequence

import numpy as np

from . import _ominus
from .conventions import Convention

__all__ = ["Sweep", "sweep", "approaches"]

_TEXT_COLUMNS = {"approach", "direction", "impl", "status"}


def approaches(sequence: str = "xyz"):
    """The families of approach to the sequence's lock that a sweep walks."""
    return list(_ominus.approach_names(sequence))


class Sweep:
    """The points of a sweep: one row per point and implementation, the
    columns of `ominus sweep`'s sweep.csv (docs/cli.md) as arrays, e.g.
    s["rotation_error_ulps"], s["distance"], s["impl"]."""

    def __init__(self, columns: Dict[str, np.ndarray], sequence: str):
        self.columns = columns
        self.sequence = sequence

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def __len__(self) -> int:
        return len(self.columns["impl"])

    @property
    def implementations(self):
        return list(dict.fromkeys(self.columns["impl"]))

    @property
    def approaches(self):
        return list(dict.fromkeys(self.columns["approach"]))

    def of(self, impl: str, approach: Optional[str] = None) -> "Sweep":
        """The rows of one implementation (and one approach)."""
        keep = self.columns["impl"] == impl
        if approach is not None:
            keep &= self.columns["approach"] == approach
        return Sweep({k: v[keep] for k, v in self.columns.items()}, self.sequence)


def _read(path: str, sequence: str) -> Sweep:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    columns = {}
    for name in rows[0].keys() if rows else []:
        values = [row[name] for row in rows]
        if name in _TEXT_COLUMNS:
            columns[name] = np.array(values)
        else:
            columns[name] = np.array([float(v) if v != "" else np.nan for v in values])
    return Sweep(columns, sequence)


def sweep(fn: Optional[Callable] = None, *, implementations: Sequence[str] = ("analytic",),
          name: Optional[str] = None, jacobian: bool = False, convention: Convention = Convention(),
          sequence: Optional[str] = None, approaches: Optional[Sequence[str]] = None, from_: float = 1e-1,
          to: float = 1e-32, points_per_decade: int = 2, directory: Optional[str] = None) -> Sweep:
    """Walks `implementations` (registered names: 'analytic', 'reference', ...)
    and fn, a Python (-)t in `convention` as ominus.testing takes it, toward
    the lock of `sequence` (the convention's unless given), on a grid of the
    distance 1 - |a_x| from `from_` to `to`.  Writes sweep.csv and sweep.md
    into `directory` (a temporary one unless given) and returns the points."""
    sequence = sequence or convention.sequence
    fn_name = name or (getattr(fn, "__name__", None) if fn is not None else None) or "python_function"
    if fn is not None and fn_name in implementations:
        raise ValueError(f"ominus.sweep: {fn_name!r} is also the name of an implementation; pass name=")
    with tempfile.TemporaryDirectory() as scratch:
        out = directory or scratch
        os.makedirs(out, exist_ok=True)
        _ominus.run_sweep(out, list(implementations), fn, fn_name, jacobian, convention._native(), sequence,
                          list(approaches or []), from_, to, points_per_decade)
        return _read(os.path.join(out, "sweep.csv"), sequence)
