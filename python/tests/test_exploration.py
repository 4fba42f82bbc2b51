# ominus.sweep and ominus.plot: the sweep's points as arrays, the same as the
# ominus tool's, on ominus's implementations and on a Python function.
import csv
import os
import subprocess

import numpy as np
import pytest

import ominus
import ominus.plot


def ours_in(sequence):
    return lambda t: ominus.inverse(t, sequence=sequence).pose


def test_a_sweep_of_analytic_holds_its_targets_to_the_limit_of_doubles():
    s = ominus.sweep(approaches=["output_lock", "pitch_family"], points_per_decade=1)
    assert s.implementations == ["analytic"] and s.approaches == ["output_lock", "pitch_family"]
    assert s["target"].min() <= 1e-31 and len(s) == len(s["distance"])
    assert np.nanmax(s["rotation_error_ulps"]) <= 16
    assert np.nanmax(s["jacobian_error"]) <= 2e-14


def test_the_points_are_the_tools_bit_for_bit(tool, tmp_path):
    path = os.environ["OMINUS_TOOL"]
    subprocess.run([path, "sweep", "--impl", "analytic", "--approach", "output_lock", "--sequence", "ZYZ",
                    "--points-per-decade", "1", "--out", str(tmp_path), "--no-plots"], check=True,
                   capture_output=True)
    with open(tmp_path / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    s = ominus.sweep(approaches=["output_lock"], sequence="ZYZ", points_per_decade=1)
    assert len(rows) == len(s)
    for name in ("distance", "x", "theta", "rotation_error_ulps", "jacobian_error"):
        assert [float(r[name]) for r in rows] == pytest.approx(list(s[name]), rel=0, abs=0, nan_ok=True)


def test_a_python_function_is_walked_beside_analytic_in_its_convention():
    s = ominus.sweep(ours_in("zyz"), name="mine", convention=ominus.Convention(sequence="zyz"),
                     approaches=["output_lock"], points_per_decade=1)
    assert s.implementations == ["analytic", "mine"]
    mine, analytic = s.of("mine"), s.of("analytic")
    assert np.array_equal(mine["rotation_error_ulps"], analytic["rotation_error_ulps"])
    assert np.isnan(mine["jacobian_error"]).all()  # value only


def test_a_wrong_function_shows_in_the_sweep():
    def axes_reversed(t):
        return ominus.inverse(t, sequence="XYZ").pose  # intrinsic read as extrinsic

    s = ominus.sweep(axes_reversed, approaches=["output_lock"], points_per_decade=1)
    errors = s.of("axes_reversed")["rotation_error_ulps"]
    assert np.mean(errors > 1e6) > 0.5  # (some directions are poses whose two readings agree)


def test_bad_requests_are_refused_by_name():
    with pytest.raises(ValueError, match="unknown approach 'sideways'"):
        ominus.sweep(approaches=["sideways"])
    with pytest.raises(ValueError, match="unknown implementation 'nothing'"):
        ominus.sweep(implementations=["nothing"])
    with pytest.raises(ValueError, match="also the name of an implementation"):
        ominus.sweep(ours_in("xyz"), name="analytic")
    assert "output_lock" in ominus.approaches("ZYZ")


def test_the_three_plots_are_drawn(tmp_path):
    pytest.importorskip("matplotlib")
    s = ominus.sweep(ours_in("xyz"), name="mine", approaches=["output_lock", "input_lock"], points_per_decade=1)
    figures = ominus.plot.sweep_plots(s, str(tmp_path))
    assert len(figures) == 3
    for name in ("sweep-jacobian.png", "sweep-norm.png", "sweep-rotation.png"):
        assert (tmp_path / name).stat().st_size > 10_000
