#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""docs/images/grids_terrain.svg: a 9 x 7 terrain interpolated by splinekit's bicubic tensor
spline (`splinekit surface interpolate --function`), evaluated by `splinekit surface eval` on
a 120 x 90 grid, drawn as filled iso-lines with the grid points on top (matplotlib).

  generate_grids.py PATH/TO/splinekit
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

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    cli = sys.argv[1]
    x = np.array([0, 1, 2, 3.5, 4, 5, 6.5, 7, 8.0])
    y = np.array([0, 1, 1.5, 2.5, 4, 5, 6.0])
    X, Y = np.meshgrid(x, y, indexing="ij")
    z = np.sin(X / 2.0) * np.cos(Y / 1.7) + 0.3 * np.exp(-((X - 5) ** 2 + (Y - 3) ** 2) / 2)
    z = np.round(z, 3)
    with tempfile.TemporaryDirectory() as tmp:
        grid = os.path.join(tmp, "terrain.json")
        with open(grid, "w") as f:
            json.dump({"x": x.tolist(), "y": y.tolist(), "z": z.tolist()}, f)
        doc = os.path.join(tmp, "surface.json")
        subprocess.run([cli, "surface", "interpolate", "--function", grid, "-o", doc], check=True)
        gx, gy = np.linspace(x[0], x[-1], 120), np.linspace(y[0], y[-1], 90)
        at = ";".join("%r,%r" % (a, b) for a in gx for b in gy)
        at_file = os.path.join(tmp, "at.csv")
        with open(at_file, "w") as f:
            f.write(at.replace(";", "\n") + "\n")
        out = subprocess.run([cli, "surface", "eval", doc, "--at", "@" + at_file, "--format",
                              "json"], check=True, capture_output=True, text=True).stdout
        pts = np.array(json.loads(out)["points"]).reshape(len(gx), len(gy), 3)
    fig, ax = plt.subplots(figsize=(7, 5))
    cs = ax.contourf(pts[:, :, 0], pts[:, :, 1], pts[:, :, 2], levels=14, cmap="terrain")
    ax.contour(pts[:, :, 0], pts[:, :, 1], pts[:, :, 2], levels=14, colors="k", linewidths=0.5)
    ax.plot(X.ravel(), Y.ravel(), "o", ms=3, color="crimson", label="grid values")
    fig.colorbar(cs, ax=ax, label="z")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_title("bicubic tensor spline through a 9 x 7 grid (not-a-knot), iso-lines")
    ax.legend(loc="upper right")
    fig.tight_layout()
    matplotlib.rcParams["svg.hashsalt"] = "splinekit"
    fig.savefig(os.path.join(HERE, "grids_terrain.svg"), metadata={"Date": None})


if __name__ == "__main__":
    main()
