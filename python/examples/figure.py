# SPDX-License-Identifier: MIT
"""Draws docs/images/python_interpolants.png and docs/images/python_curves.png (run with
the installed package: python figure.py OUTDIR)."""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import splinekit as sk  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "."

x = np.array([0, 1, 2, 3, 4, 5, 6, 7, 8.0])
y = np.array([0, 0.2, 0.1, 0.3, 2.5, 2.6, 2.4, 2.7, 2.6])
xs = np.linspace(0, 8, 801)
fig, ax = plt.subplots(figsize=(7, 3.6))
ax.plot(x, y, "ko", label="data")
ax.plot(xs, sk.CubicSpline(x, y)(xs), label="CubicSpline (not-a-knot)")
ax.plot(xs, sk.CubicSpline(x, y, bc_type="natural")(xs), label="CubicSpline natural")
ax.plot(xs, sk.PchipInterpolator(x, y)(xs), label="PchipInterpolator")
ax.plot(xs, sk.Akima1DInterpolator(x, y)(xs), label="Akima1DInterpolator")
ax.plot(xs, sk.Akima1DInterpolator(x, y, method="makima")(xs), "--", label="makima")
ax.legend(fontsize=8, loc="upper left")
ax.set_title("splinekit: SciPy's interpolants on a step")
fig.tight_layout()
fig.savefig(f"{out}/python_interpolants.png", dpi=110)

P = np.array([[0, 0], [1, 2], [2.2, 2.1], [3, 0.2], [4.5, 0.1], [5, 2], [6.5, 2.2]])
fig, ax = plt.subplots(figsize=(7, 3.6))
ax.plot(*P.T, "ko--", lw=0.6, label="points")
for alpha in (0.0, 0.5, 1.0):
    c = sk.catmull_rom(P, alpha=alpha)
    ax.plot(*c(np.linspace(*c.domain, 600)).T, label=f"catmull_rom alpha={alpha}")
kb = sk.kochanek_bartels(P, tension=0.5, bias=0.3)
ax.plot(*kb(np.linspace(*kb.domain, 600)).T, ":", label="kochanek_bartels T=0.5 B=0.3")
c = sk.catmull_rom(P)
u, q, d = c.closest_point([3.5, 1.5])
ax.plot([3.5, q[0]], [1.5, q[1]], "r-", lw=1)
ax.plot([3.5], [1.5], "rx")
ax.set_title(f"centripetal length {c.arc_length():.4f}; closest point at u = {u:.4f}")
ax.legend(fontsize=8, loc="lower right")
ax.set_aspect("equal")
fig.tight_layout()
fig.savefig(f"{out}/python_curves.png", dpi=110)
