"""The Python entries beside C++ and scipy, measured side by side in one run.

  ominus.inverse(t, jacobian=True) on 10^5 poses / C++'s ominus::inverse_many
  the same / scipy's batch (-)t (Rotation on stacks, plus the translation)
  ominus.testing.check on a value-only Python function, the whole catalogue

Each repetition times every subject once, in turn, on the same poses; the
medians per pose are compared.  Writes Markdown (--out) and prints it.
Run with the module on PYTHONPATH: PYTHONPATH=build/main/python python3 bench/python_bench.py
"""

import argparse
import os
import statistics
import sys
import time

import numpy as np

import ominus
import ominus.testing
from ominus import _ominus


def generic_poses(count, seed=1):
    rng = np.random.default_rng(seed)
    t = np.empty((count, 6))
    t[:, :3] = rng.uniform(-10, 10, (count, 3))
    t[:, 3] = rng.uniform(-3.14, 3.14, count)
    t[:, 4] = rng.uniform(-1.3, 1.3, count)
    t[:, 5] = rng.uniform(-3.14, 3.14, count)
    return t


def seconds(fn):
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def scipy_inverse(t):
    from scipy.spatial.transform import Rotation
    inverse = Rotation.from_euler("xyz", t[:, 3:]).inv()
    return np.hstack([-inverse.apply(t[:, :3]), inverse.as_euler("xyz")])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=100_000)
    parser.add_argument("--repetitions", type=int, default=15)
    parser.add_argument("--out", help="Markdown file to write")
    args = parser.parse_args()

    t = generic_poses(args.poses)
    reused = ominus.inverse(t, jacobian=True)
    subjects = {
        "ominus.inverse(t, jacobian=True)": lambda: ominus.inverse(t, jacobian=True),
        "ominus.inverse(t, jacobian=True, out=...)": lambda: ominus.inverse(t, jacobian=True, out=reused),
        "ominus.inverse(t)": lambda: ominus.inverse(t),
        "C++ ominus::inverse_many, with J": None,
        "C++ ominus::inverse_many, without J": None,
    }
    try:
        import scipy
        subjects[f"scipy {scipy.__version__} Rotation batch (-)t (no J)"] = lambda: scipy_inverse(t)
    except ImportError:
        scipy = None
    times = {name: [] for name in subjects}
    for _ in range(args.repetitions):
        for name, fn in subjects.items():
            if name.startswith("C++"):
                times[name].append(_ominus.cpp_inverse_many_seconds(t, "with J" in name))
            else:
                times[name].append(seconds(fn))
    ns = {name: statistics.median(v) / args.poses * 1e9 for name, v in times.items()}

    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "examples", "python"))
    from closed_form_inverse import inverse as closed_form
    with np.errstate(all="ignore"):
        catalogue = seconds(lambda: ominus.testing.check(closed_form))

    python, cpp = ns["ominus.inverse(t, jacobian=True)"], ns["C++ ominus::inverse_many, with J"]
    lines = [
        "# The Python entries beside C++ and scipy",
        "",
        f"{args.poses} generic poses (|pitch| <= 1.3), {args.repetitions} repetitions, each timing every subject "
        f"once in turn; medians. simd at level **{ominus.simd_level()}**; numpy {np.__version__}, "
        f"Python {sys.version.split()[0]}. Written by bench/python_bench.py.",
        "",
        "| subject | ns per pose |",
        "|---|---|",
        *[f"| {name} | {value:.1f} |" for name, value in ns.items()],
        "",
        "| what | target | measured | met |",
        "|---|---|---|---|",
        f"| ominus.inverse with J / C++ inverse_many with J | <= 1.3x | {python / cpp:.2f}x | "
        f"{'met' if python / cpp <= 1.3 else '**not met**'} |",
    ]
    if scipy is not None:
        name = next(n for n in ns if n.startswith("scipy"))
        lines.append(f"| ominus.inverse with J / scipy's batch (-)t without J | faster (< 1x) | "
                     f"{python / ns[name]:.2f}x | {'met' if python < ns[name] else '**not met**'} |")
    lines.append(f"| ominus.testing.check, value-only Python function, whole catalogue, default cases | <= 10 s | "
                 f"{catalogue:.2f} s | {'met' if catalogue <= 10 else '**not met**'} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
