"""The measurements behind study.md: each Python peer's ⊖ against the exact one.

Run with Debian's Python: /usr/bin/python3 peers/python/measure_for_study.py
[--samples N]. Prints, per peer function, the sweep toward the output's lock,
the summary (where the closed form's claim 16 u / c' first breaks, the worst
error below, where 1e-12 rad stops holding), the ranges of the returned angles
and the worst point of the sweep as a reproduction.
"""

import argparse
import importlib
import math
import os
import sys
import warnings

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exact_reference_for_study as ref  # noqa: E402
mp = ref.mp

PEERS = ("scipy_rotation", "transforms3d_euler", "pykdl_rotation")
CLAIM_ULPS = 16  # the closed form's rotation claim, 16 u / c'
SAFE = 1e-12  # rad, the "safe down to" threshold of reports/peers.md
DELTAS = [10.0 ** -k for k in range(1, 16)] + [1e-16, 1e-17, 1e-20]
# Output (a1', a3') of the approaches from the output: small, large, mixed signs.
# Their inputs have roll and yaw near ±π/2, where the entries of R of size c' are
# sums of small products.
DIRECTIONS = ((0.3, 0.2), (2.6, -1.9), (-2.9, 1.2), (-0.7, -2.4))
# Tait-Bryan inputs near their own lock with generic roll = ±yaw = g: the output
# nears lock too (c' about |cos g| d), and there the entries of size c' are
# differences of products of size 1.
INPUT_LOCK_ROLLS = (1.0, -2.2)
TRANSLATION = (1.5, -2.25, 0.75)


def poles(seq, delta):
    d = mp.mpf(delta)
    if ref.proper(seq):
        return (("a2=d", d), ("a2=pi-d", ref.PI - d))
    return (("a2=pi/2-d", ref.PI / 2 - d), ("a2=-pi/2+d", -ref.PI / 2 + d))


_INPUTS = {}


def approach_inputs(seq):
    """(delta, pole, direction, input pose, exact p', angles', R', c') along every approach."""
    if seq not in _INPUTS:
        points = []
        for delta in DELTAS:
            for pole, a2 in poles(seq, delta):
                for a1, a3 in DIRECTIONS:
                    angles = ref.input_for_output(seq, (mp.mpf(a1), a2, mp.mpf(a3)))
                    t = np.array(TRANSLATION + tuple(angles))
                    points.append((delta, pole, (a1, a3), t) + tuple(ref.inverse(t, seq)))
            if not ref.proper(seq):
                for sign in (1, -1):
                    for g in INPUT_LOCK_ROLLS:
                        xyz = (g, sign * (math.pi / 2 - delta), sign * g)
                        t = np.array(TRANSLATION + (xyz if seq.islower() else xyz[::-1]))
                        label = f"input a2={'' if sign > 0 else '-'}(pi/2-d)", f"input roll {g:+}, yaw {sign * g:+}"
                        points.append((delta,) + label + (t,) + tuple(ref.inverse(t, seq)))
        _INPUTS[seq] = points
    return _INPUTS[seq]


def call(function, t):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = function(t)
    return out, [str(w.message) for w in caught]


def canonical_flags(seq, a):
    """Which slots are outside the canonical ranges; −π counts as outside."""
    lo2, hi2 = (0.0, math.pi) if ref.proper(seq) else (-math.pi / 2, math.pi / 2)
    return [not (-math.pi < a[0] <= math.pi), not (lo2 <= a[1] <= hi2), not (-math.pi < a[2] <= math.pi)]


def fmt(v):
    return format(float(v), ".17g")


def where(direction):
    return f"output (a1', a3') = {direction}" if isinstance(direction, tuple) else direction


def sweep(name, function, seq):
    rows = {}
    worst = None
    for delta, pole, direction, t, p, angles, r, c in approach_inputs(seq):
        out, warned = call(function, t)
        err = ref.rotation_error(seq, r, out[3:])
        terr = ref.translation_error(p, out[:3])
        ratio = err / (ref.U / c) if c > 0 else mp.inf
        row = rows.setdefault(delta, {"err": mp.mpf(0), "ratio": mp.mpf(0), "cmin": mp.inf, "cmax": mp.mpf(0),
                                      "terr": mp.mpf(0), "warned": 0, "noncanonical": 0, "n": 0})
        row["n"] += 1
        row["err"] = max(row["err"], err)
        row["ratio"] = max(row["ratio"], ratio)
        row["cmin"], row["cmax"] = min(row["cmin"], c), max(row["cmax"], c)
        row["terr"] = max(row["terr"], terr)
        row["warned"] += bool(warned)
        row["noncanonical"] += any(canonical_flags(seq, out[3:]))
        if worst is None or err > worst[0]:
            worst = (err, delta, pole, direction, t, out, p, angles, c, warned)
    print(f"\n### {name} ({seq})\n")
    print("| delta | c' (min..max) | max rotation error, rad | in u | in u/c' | max translation error | warned | not canonical |")
    print("|---|---|---|---|---|---|---|---|")
    broke = None
    safe_down_to = None
    for delta in DELTAS:
        row = rows[delta]
        print(f"| {delta:.0e} | {float(row['cmin']):.3g}..{float(row['cmax']):.3g} | {float(row['err']):.3g} | "
              f"{float(row['err'] / ref.U):.3g} | {float(row['ratio']):.3g} | {float(row['terr']):.3g} | "
              f"{row['warned']}/{row['n']} | {row['noncanonical']}/{row['n']} |")
        if broke is None and row["ratio"] > CLAIM_ULPS:
            broke = delta
        if safe_down_to is None and row["err"] > SAFE:
            i = DELTAS.index(delta)
            safe_down_to = f"{DELTAS[i - 1]:.0e}" if i > 0 else f"none (already {float(row['err']):.3g} at {delta:.0e})"
    safe_down_to = safe_down_to or f"{DELTAS[-1]:.0e} (every point)"
    if broke is None:
        print(f"\nclaim 16 u/c' holds at every delta; safe (1e-12 rad) down to delta {safe_down_to}")
    else:
        below = max(rows[d]["err"] for d in DELTAS if d <= broke)
        print(f"\nclaim 16 u/c' first broken at delta {broke:.0e} (c' {float(rows[broke]['cmin']):.3g}..), "
              f"worst error from there on {float(below):.3g} rad; safe (1e-12 rad) down to delta {safe_down_to}")
    err, delta, pole, direction, t, out, p, angles, c, warned = worst
    print(f"\nworst: delta {delta:.0e}, {pole}, {where(direction)}, c' = {float(c):.3g}, "
          f"error {float(err):.3g} rad{', warned' if warned else ''}")
    print("  t     = [" + ", ".join(fmt(v) for v in t) + "]")
    print("  peer  = [" + ", ".join(fmt(v) for v in out) + "]")
    print("  exact = [" + ", ".join(fmt(v) for v in list(p) + list(angles)) + "]")


def ranges(name, function, seq, samples, rng):
    """Ranges of the returned angles on random poses, and how many are not canonical."""
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    flags = np.zeros(3, dtype=int)
    minus_pi = 0
    for _ in range(samples):
        a = rng.uniform(-math.pi, math.pi, 3)
        a[1] = rng.uniform(0, math.pi) if ref.proper(seq) else rng.uniform(-math.pi / 2, math.pi / 2)
        out, _ = call(function, np.concatenate([TRANSLATION, a]))
        ang = out[3:]
        lo, hi = np.minimum(lo, ang), np.maximum(hi, ang)
        f = canonical_flags(seq, ang)
        flags += f
        minus_pi += any(v == -math.pi for v in ang)
    print(f"\nranges on {samples} random poses: " + ", ".join(f"a{i + 1} [{lo[i]:.17g}, {hi[i]:.17g}]" for i in range(3))
          + f"; not canonical per slot {flags.tolist()}, of them with an angle exactly -pi: {minus_pi}")


def extremes(name, function, seq):
    """Huge angles: the first has exact output angles of ±π for 'xyz'."""
    for t in (np.array([0, 0, 0, 0, 1e300, 0.0]), np.array([0, 0, 0, 1e300, 0.5, -1e300])):
        out, warned = call(function, t)
        p, angles, r, c = ref.inverse(t, seq)
        err = ref.rotation_error(seq, r, out[3:])
        print(f"  extreme t = [{', '.join(fmt(v) for v in t)}]: peer angles [{', '.join(fmt(v) for v in out[3:])}], "
              f"exact [{', '.join(fmt(v) for v in angles)}], error {float(err):.3g} rad{', warned' if warned else ''}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=2000)
    parser.add_argument("--only", default="")
    args = parser.parse_args()
    for peer in PEERS:
        try:
            module = importlib.import_module(peer)
        except ImportError as error:
            print(f"\n## {peer}: skipped ({error})")
            continue
        print(f"\n## {peer}")
        for name, (function, convention) in module.CONVENTIONS.items():
            if args.only and args.only not in name:
                continue
            seq = convention["sequence"]
            sweep(name, function, seq)
            ranges(name, function, seq, args.samples, np.random.default_rng(1))
            extremes(name, function, seq)


if __name__ == "__main__":
    main()
