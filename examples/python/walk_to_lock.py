# A user's own (-)t walked toward gimbal lock beside ominus's analytic, and
# the three plots of the walk (python3 walk_to_lock.py [DIRECTORY]).
import sys

import numpy as np

import ominus
import ominus.plot
from closed_form_inverse import inverse

directory = sys.argv[1] if len(sys.argv) > 1 else "."
with np.errstate(all="ignore"):  # the closed form's own warnings at lock
    walk = ominus.sweep(inverse, name="closed_form", approaches=["output_lock", "pitch_family"], directory=directory)
for impl in walk.implementations:
    mine = walk.of(impl)
    worst = {f"{d:.0e}": np.nanmax(mine["rotation_error_ulps"][mine["target"] == d]) for d in (1e-4, 1e-16, 1e-32)}
    print(impl, "worst rotation error (u) at 1 - |a_x| =", worst)
ominus.plot.sweep_plots(walk, directory)
print("plots in", directory)
