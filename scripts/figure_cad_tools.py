#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The figures of docs/cad_tools.md, drawn from the CLI's own output.

  /usr/bin/python3 scripts/figure_cad_tools.py build/ci/apps/cli/splinekit
writes docs/images/cad_offset.svg (a cubic B-spline and its offsets at d = +-0.2, +-0.4, +-0.6,
tolerance 1e-4) and docs/images/cad_join.svg (the same two cubics joined with G1 and with C2).
"""
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

cli = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))
images = os.path.join(here, "..", "docs", "images")


def run(*args):
    return subprocess.run([cli, *args], check=True, capture_output=True, text=True).stdout


def points(doc, n=400):
    """n + 1 points of the document's curve (splinekit eval at evenly spaced parameters)."""
    d = json.load(open(doc))
    knots = d.get("knots")
    lo, hi = (knots[d["degree"]], knots[-d["degree"] - 1]) if knots else (0.0, 1.0)
    us = ",".join(repr(lo + (hi - lo) * i / n) for i in range(n + 1))
    rows = run("eval", doc, "--at", us, "--format", "csv").strip().split("\n")
    xy = [list(map(float, r.split(","))) for r in rows if r and r[0] not in "ux"]
    return [p[-2] for p in xy], [p[-1] for p in xy]


def bspline(path, degree, knots, cp):
    json.dump({"version": 1, "type": "bspline", "degree": degree, "knots": knots,
               "control_points": cp}, open(path, "w"))


with tempfile.TemporaryDirectory() as tmp:
    base = os.path.join(tmp, "base.json")
    bspline(base, 3, [0, 0, 0, 0, 1, 2, 3, 3, 3, 3],
            [[0, 0], [1, 1.5], [2.5, 1.8], [3.2, 0.2], [4.5, -0.3], [5.5, 1.0]])
    fig, ax = plt.subplots(figsize=(7, 3.6))
    x, y = points(base)
    ax.plot(x, y, "k", lw=2, label="curve")
    for d in (-0.6, -0.4, -0.2, 0.2, 0.4, 0.6):
        out = os.path.join(tmp, f"o{d}.json")
        run("offset", base, "--distance", str(d), "--tolerance", "1e-4", "-o", out)
        meta = json.load(open(out))["meta"]["offset"]
        x, y = points(out)
        ax.plot(x, y, lw=1, label=f"d = {d:+} ({meta['spans']} spans)")
    ax.set_aspect("equal")
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title("offsets within 1e-4 (d > 0: left of the direction of travel)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(images, "cad_offset.svg"), metadata={"Date": None})

    a = os.path.join(tmp, "a.json")
    b = os.path.join(tmp, "b.json")
    bspline(a, 3, [0, 0, 0, 0, 1, 1, 1, 1], [[0, 0], [1, 1.2], [2, 1.2], [3, 0.5]])
    bspline(b, 3, [0, 0, 0, 0, 1, 1, 1, 1], [[3, 0.5], [3.9, 1.0], [4.6, 0.2], [5.5, 0.6]])
    fig, axes = plt.subplots(1, 2, figsize=(8, 2.8), sharey=True)
    for ax, c in zip(axes, ("g1", "c2")):
        j = os.path.join(tmp, f"j{c}.json")
        run("join", a, b, "--continuity", c, "-o", j)
        doc = json.load(open(j))
        x, y = points(b)
        ax.plot(x, y, ":", color="gray", label="b as given")
        x, y = points(j)
        ax.plot(x, y, "C0", lw=2, label=f"join {c}")
        cp = doc["control_points"]
        ax.plot([p[0] for p in cp], [p[1] for p in cp], "o--", color="C1", ms=3, lw=0.7,
                label="control polygon")
        ax.set_title(f"{c}: moved {doc['meta']['join']['moved']:.3g}", fontsize=9)
        ax.set_aspect("equal")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(images, "cad_join.svg"), metadata={"Date": None})
