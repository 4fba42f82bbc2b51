"""ominus.plot: the three plots of a sweep that `ominus report` draws (the
Jacobian's error, its norm, the rotation's error, each against the distance
to lock, one panel per family of approach, the worst over its directions),
with matplotlib, which only this module needs."""

from typing import Optional

import numpy as np

__all__ = ["sweep_plots"]

_PLOTS = [
    ("sweep-jacobian.png", "jacobian_error", "J error by output block (relative)", True),
    ("sweep-norm.png", "jacobian_norm", "|J|_F", True),
    ("sweep-rotation.png", "rotation_error_ulps", "rotation error (u)", False),
]


def _pyplot():
    try:
        import matplotlib
        import matplotlib.pyplot as plt
    except ImportError as error:
        raise ImportError("ominus.plot needs matplotlib (Debian: python3-matplotlib)") from error
    return plt


def _worst_by_step(points, column):
    """(distance, worst value) per grid step: the worst over directions and poles."""
    steps = np.unique(points["step"])
    distance = np.array([np.nanmedian(points["distance"][points["step"] == k]) for k in steps])
    values = points[column]
    worst = []
    for k in steps:
        v = values[points["step"] == k]
        worst.append(np.inf if np.isinf(v).any() else (np.nanmax(v) if np.isfinite(v).any() else np.nan))
    return distance, np.array(worst)


def sweep_plots(points, directory: Optional[str] = None):
    """The three figures of a Sweep (ominus.sweep), as matplotlib Figures;
    saved as sweep-jacobian.png, sweep-norm.png and sweep-rotation.png into
    `directory` when given."""
    plt = _pyplot()
    figures = []
    approaches = points.approaches
    for file, column, label, needs_jacobian in _PLOTS:
        columns = min(3, len(approaches))
        rows = -(-len(approaches) // columns)
        figure, axes = plt.subplots(rows, columns, figsize=(5 * columns, 4 * rows), squeeze=False)
        for axis in axes.flat[len(approaches):]:
            axis.set_visible(False)
        for axis, approach in zip(axes.flat, approaches):
            for impl in points.implementations:
                rows = points.of(impl, approach)
                if len(rows) == 0 or (needs_jacobian and np.isnan(rows[column]).all()):
                    continue
                distance, worst = _worst_by_step(rows, column)
                axis.loglog(distance, np.maximum(worst, 1e-18 if column == "jacobian_error" else 1e-3),
                            marker=".", label=impl)
            axis.set_title(approach)
            axis.set_xlabel("distance to lock, 1 - |a_x|")
            axis.invert_xaxis()
            axis.grid(True, which="major", alpha=0.3)
            axis.set_ylabel(label)
        labelled = {}
        for axis in axes.flat:
            for line in axis.get_lines():
                labelled.setdefault(line.get_label(), line)
        figure.legend(labelled.values(), labelled.keys(), loc="upper right", fontsize="small")
        figure.suptitle(f"{label}, worst over the directions ('{points.sequence}')")
        figure.tight_layout(rect=(0, 0, 0.9, 0.95))
        if directory is not None:
            figure.savefig(f"{directory}/{file}", dpi=100)
        figures.append(figure)
    return figures
