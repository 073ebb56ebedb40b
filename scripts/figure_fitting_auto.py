#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The figure of docs/fitting_auto.md: the knots a tolerance fit chose (and, for comparison, a
smoothing fit's), drawn from the CLI's own output.

  /usr/bin/python3 scripts/figure_fitting_auto.py build/release/bin/splinekit
writes docs/images/fitting_auto_knots.svg. Data: 300 samples of a smooth step with a narrow
bump (fixed seed, noise 0.002), so that the knots must crowd where the curve bends.
"""
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.interpolate import BSpline  # noqa: E402

cli = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))
out = os.path.join(here, "..", "docs", "images", "fitting_auto_knots.svg")
rng = np.random.default_rng(5)
x = np.linspace(0, 10, 300)
y = np.tanh(3 * (x - 3)) + 0.8 * np.exp(-((x - 7) / 0.25) ** 2) + rng.normal(0, 0.002, x.size)
with tempfile.TemporaryDirectory() as tmp:
    data = os.path.join(tmp, "d.csv")
    np.savetxt(data, np.c_[x, y], delimiter=",", fmt="%.17g")

    def run(*args):
        return json.loads(subprocess.run([cli, "fit", "--function", *args, data], check=True,
                                         capture_output=True, text=True).stdout)

    tol = run("--degree", "3", "--tolerance", "0.01")
    smo = run("--degree", "3", "--smoothing", str(300 * 0.002 ** 2))
fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
for ax, doc, title in [
        (axes[0], tol, "fit --tolerance 0.01: %d control points, max error %.4f"
         % (tol["meta"]["control_points"], tol["meta"]["max_error"])),
        (axes[1], smo, "fit --smoothing %.3g (splrep's s): %d knots, residual %.3g"
         % (300 * 0.002 ** 2, smo["meta"]["knots"], smo["meta"]["residual"]))]:
    t = np.array(doc["knots"])
    c = np.array(doc["control_points"])
    s = BSpline(t, c, doc["degree"])
    u = np.linspace(x[0], x[-1], 2000)
    ax.plot(x, y, ".", ms=2, color="0.6", label="data")
    ax.plot(u, s(u), color="C0", lw=1.2, label="fit")
    inner = np.unique(t)
    ax.plot(inner, s(inner), "|", ms=14, mew=1.5, color="C3", label="knots")
    ax.set_title(title, fontsize=10)
    ax.legend(loc="upper left", fontsize=8)
axes[1].set_xlabel("x")
fig.tight_layout()
fig.savefig(out, metadata={"Date": None})
print(out)
