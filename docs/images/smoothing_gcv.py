#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Draws docs/images/smoothing_gcv.svg: examples/data/noisy.csv (samples of sin(0.6x) + 0.1x
plus noise, sigma 0.25) with its cubic smoothing spline by GCV, the natural interpolant
(lambda = 0) and a heavy smoothing (lambda = 100), all computed by the CLI:
    docs/images/smoothing_gcv.py build/release/bin/splinekit"""
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

cli = sys.argv[1]
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
data = os.path.join(root, "examples", "data", "noisy.csv")
xy = np.loadtxt(data, delimiter=",")
u = np.linspace(xy[0, 0], xy[-1, 0], 600)


def curve(*args):
    with tempfile.TemporaryDirectory() as tmp:
        doc = os.path.join(tmp, "s.json")
        at = os.path.join(tmp, "at.txt")
        np.savetxt(at, u, fmt="%.17g")
        subprocess.run([cli, "smooth", "--function", *args, data, "-o", doc], check=True)
        meta = json.load(open(doc))["meta"]
        out = subprocess.run([cli, "eval", doc, "--at", "@" + at, "--format", "csv"], check=True,
                             capture_output=True, text=True).stdout
    return np.array([float(v) for v in out.split()]), meta


fig, ax = plt.subplots(figsize=(8, 4))
ax.plot(u, np.sin(0.6 * u) + 0.1 * u, color="0.6", lw=1, ls="--", label="sin(0.6x) + 0.1x")
s0, _ = curve("--lambda", "0")
ax.plot(u, s0, color="tab:orange", lw=0.8, alpha=0.6, label="λ = 0 (natural interpolant)")
s100, _ = curve("--lambda", "100")
ax.plot(u, s100, color="tab:green", lw=1, label="λ = 100")
sg, meta = curve("--gcv")
ax.plot(u, sg, color="tab:blue", lw=2,
        label=f"GCV: λ = {meta['lambda']:.4g}, dof = {meta['dof']:.3g}")
ax.plot(xy[:, 0], xy[:, 1], "k.", ms=5, label="data (σ = 0.25)")
ax.set_ylim(-1.6, 2.4)
ax.legend(loc="upper left", fontsize=8, ncol=2)
ax.set_title("splinekit smooth --function --gcv examples/data/noisy.csv")
fig.tight_layout()
out = os.path.join(root, "docs", "images", "smoothing_gcv.svg")
plt.rcParams["svg.hashsalt"] = "splinekit"
fig.savefig(out, metadata={"Date": None})
print(out)
