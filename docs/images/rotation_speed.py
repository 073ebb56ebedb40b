#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Draws docs/images/rotation_speed.svg: the angular speed |omega(t)| of the four rotation
methods through tests/cli/data/rotation_keys.csv (uneven key times), all computed by the CLI
(splinekit rotation, then eval --derivative 1):
    docs/images/rotation_speed.py build/ci/bin/splinekit"""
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
keys = os.path.join(root, "tests", "cli", "data", "rotation_keys.csv")
key_t = np.loadtxt(keys, delimiter=",", skiprows=1)[:, 0]
t = np.linspace(key_t[0], key_t[-1], 801)

fig, ax = plt.subplots(figsize=(7, 3.2))
with tempfile.TemporaryDirectory() as tmp:
    at = os.path.join(tmp, "at.txt")
    np.savetxt(at, t, fmt="%.17g")
    for method, extra, style in [("slerp", [], "-"), ("squad", [], "--"),
                                 ("catmull-rom", [], "-"),
                                 ("kochanek-bartels", ["--tension", "0.5"], ":")]:
        doc = os.path.join(tmp, method + ".json")
        subprocess.run([cli, "rotation", "--method", method, keys, *extra, "-o", doc], check=True)
        out = subprocess.run([cli, "eval", doc, "--at", "@" + at, "--derivative", "1", "--format",
                              "json"], check=True, capture_output=True, text=True).stdout
        w = np.array(json.loads(out)["angular_velocity"])
        label = method + (" (T = 0.5)" if extra else "")
        ax.plot(t, np.linalg.norm(w, axis=1), style, label=label, lw=1.4)
for k in key_t:
    ax.axvline(k, color="0.85", lw=0.8, zorder=0)
ax.set_xlabel("t (key times marked)")
ax.set_ylabel("|angular velocity| (rad / unit t)")
ax.legend(fontsize=8, ncol=2)
fig.tight_layout()
fig.savefig(os.path.join(root, "docs", "images", "rotation_speed.svg"), metadata={"Date": None})
