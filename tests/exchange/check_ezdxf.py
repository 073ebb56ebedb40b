#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""DXF checked by an independent reader and writer, ezdxf (Debian's python3-ezdxf).

1. splinekit writes SPLINE entities (`splinekit export --to dxf`): ezdxf reads the file,
   `audit()` finds no error and keeps every spline, and ezdxf's own B-spline evaluation
   (`construction_tool().point(u)`) agrees with `splinekit eval` at 33 parameters per curve.
2. ezdxf writes splines (`add_open_spline`, `add_rational_spline`): `splinekit import` reads
   them and `splinekit eval` agrees with ezdxf's evaluation.

Curves: degrees 1..5, 2-D and 3-D, polynomial and rational, non-uniform knots with a double
knot, coordinates up to 3e7 from the origin (fixed seeds). Tolerance: 1e-12 of the largest
coordinate magnitude (both sides evaluate with a few ulps of rounding; a knot or weight
convention error moves points by the curve's size).

usage: check_ezdxf.py SPLINEKIT_CLI WORKDIR    (exit 77: ezdxf is not installed)
"""
import json
import os
import random
import subprocess
import sys

try:
    import ezdxf
except ImportError:
    print("SKIPPED: ezdxf not found; apt-get install python3-ezdxf")
    sys.exit(77)

CLI, WORK = sys.argv[1], sys.argv[2]
os.makedirs(WORK, exist_ok=True)
failures = []
worst = 0.0


def random_curve(rng, dim, rational, offset):
    p = rng.randint(1, 5)
    n = p + 1 + rng.randint(0, 7)
    a = offset * 1e-2 * rng.random()
    span = 0.5 + 3 * rng.random()
    interior = sorted(a + span * rng.random() for _ in range(n - p - 1))
    if len(interior) >= 2 and p >= 2:
        interior[1] = interior[0]  # a double knot
    knots = [a] * (p + 1) + interior + [a + span] * (p + 1)
    pts = [[offset + 10 * (rng.random() - 0.5) for _ in range(dim)] for _ in range(n)]
    doc = {"version": 1, "type": "nurbs" if rational else "bspline", "degree": p,
           "knots": knots, "control_points": pts}
    if rational:
        doc["weights"] = [0.2 + 3 * rng.random() for _ in range(n)]
    return doc


def run(*args):
    r = subprocess.run([CLI, *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"splinekit {' '.join(args)} failed: {r.stderr.strip()}")
    return r.stdout


def splinekit_points(doc_path, us):
    out = json.loads(run("eval", doc_path, "--at=" + ",".join(repr(u) for u in us),
                         "--format", "json"))
    rows = out["points"] if isinstance(out, dict) and "points" in out else out
    return [r["point"] if isinstance(r, dict) else r for r in rows]


def magnitude(points):
    flat = [abs(x) for p in points for x in p]
    return max(flat) if flat else 1.0


def compare(what, ours, theirs, mag):
    global worst
    tol = 1e-12 * mag
    for u, (a, b) in ours_theirs(ours, theirs):
        for k in range(max(len(a), len(b))):
            x = a[k] if k < len(a) else 0.0
            y = b[k] if k < len(b) else 0.0
            worst = max(worst, abs(x - y) / mag)
            if not abs(x - y) <= tol:
                failures.append(f"{what}: u = {u!r}, coordinate {k}: splinekit {x!r}, "
                                f"ezdxf {y!r} (tolerance {tol:g})")
                return


def ours_theirs(ours, theirs):
    return [(u, (o, t)) for u, o, t in zip(ours[0], ours[1], theirs)]


def params(knots, p):
    lo, hi = knots[p], knots[-p - 1]
    return [lo + (hi - lo) * i / 32 for i in range(32)] + [hi]


def ezdxf_points(spline, knots, us, dim):
    """ezdxf's evaluation at our parameters u: its construction tool normalizes a knot
    vector that does not start at 0 to [0, 1] (ezdxf.math.BSpline), so u is mapped affinely
    from [t_0, t_last] onto the tool's knot range."""
    ct = spline.construction_tool()
    t0, t1 = knots[0], knots[-1]
    k = list(ct.knots())
    if k[0] == t0 and k[-1] == t1:
        return [list(ct.point(u))[:dim] for u in us]
    return [list(ct.point(min(k[-1], max(k[0], k[0] + (k[-1] - k[0]) * (u - t0) / (t1 - t0)))))[:dim]
            for u in us]


# --- 1. splinekit writes, ezdxf reads ----------------------------------------------------------
rng = random.Random(17)
docs = []
for i in range(20):
    docs.append(random_curve(rng, 2 + i % 2, (i // 2) % 2 == 1, [0, 1e6, -3e7][i % 3]))
paths = []
for i, d in enumerate(docs):
    path = os.path.join(WORK, f"curve{i}.json")
    with open(path, "w") as f:
        json.dump(d, f)
    paths.append(path)
dxf_path = os.path.join(WORK, "ours.dxf")
run("export", *paths, "--to", "dxf", "-o", dxf_path)
dxf = ezdxf.readfile(dxf_path)
auditor = dxf.audit()
if auditor.has_errors:
    failures.append(f"ezdxf audit() of our file: {[str(e) for e in auditor.errors]}")
splines = dxf.modelspace().query("SPLINE")
if len(splines) != len(docs):
    failures.append(f"ezdxf kept {len(splines)} of our {len(docs)} splines after audit()")
degrees = set()
for i, (d, s) in enumerate(zip(docs, splines)):
    degrees.add(d["degree"])
    ct = s.construction_tool()
    if ct.degree != d["degree"]:
        failures.append(f"curve {i}: ezdxf degree {ct.degree}, ours {d['degree']}")
    # The entity's own data (not normalized) is the file's: bit for bit ours.
    dim = len(d["control_points"][0])
    if list(s.knots) != d["knots"]:
        failures.append(f"curve {i}: ezdxf reads the knots {list(s.knots)}, ours {d['knots']}")
    if [list(p)[:dim] for p in s.control_points] != d["control_points"]:
        failures.append(f"curve {i}: ezdxf reads other control points")
    if list(s.weights) != d.get("weights", []):
        failures.append(f"curve {i}: ezdxf reads the weights {list(s.weights)}")
    us = params(d["knots"], d["degree"])
    theirs = ezdxf_points(s, d["knots"], us, dim)
    ours = splinekit_points(paths[i], us)
    compare(f"our DXF, curve {i}", (us, ours), theirs, magnitude(d["control_points"]))
if degrees != {1, 2, 3, 4, 5}:
    failures.append(f"degrees covered: {sorted(degrees)}")

# --- 2. ezdxf writes, splinekit reads ----------------------------------------------------------
rng = random.Random(29)
theirs_doc = ezdxf.new("R2000")
msp = theirs_doc.modelspace()
made = []
for i in range(10):
    d = random_curve(rng, 3, i % 2 == 1, [0, 1e6, -3e7][i % 3])
    pts = d["control_points"]
    if "weights" in d:
        s = msp.add_rational_spline(pts, d["weights"], degree=d["degree"], knots=d["knots"])
    else:
        s = msp.add_open_spline(pts, degree=d["degree"], knots=d["knots"])
    made.append(d)
ezdxf_path = os.path.join(WORK, "ezdxf.dxf")
theirs_doc.audit()
theirs_doc.saveas(ezdxf_path)
reread = ezdxf.readfile(ezdxf_path).modelspace().query("SPLINE")
imported = json.loads(run("import", ezdxf_path))
if not isinstance(imported, list) or len(imported) != len(made) or len(reread) != len(made):
    failures.append(f"import of ezdxf's file: {len(imported)} documents for {len(made)} splines")
else:
    for i, (doc, s) in enumerate(zip(imported, reread)):
        path = os.path.join(WORK, f"imported{i}.json")
        with open(path, "w") as f:
            json.dump(doc, f)
        if doc["knots"] != list(s.knots):
            failures.append(f"ezdxf curve {i}: imported knots {doc['knots']}, file {list(s.knots)}")
        us = params(doc["knots"], doc["degree"])
        theirs = ezdxf_points(s, doc["knots"], us, 3)
        ours = splinekit_points(path, us)
        if ("weights" in doc) != ("weights" in made[i]):
            failures.append(f"ezdxf curve {i}: rational {('weights' in made[i])}, "
                            f"imported {('weights' in doc)}")
        compare(f"ezdxf's DXF, curve {i}", (us, ours), theirs, magnitude(made[i]["control_points"]))

print(f"[ measure  ] largest |ezdxf - splinekit| / magnitude = {worst:.3g}")
if failures:
    print("\n".join(failures[:20]))
    sys.exit(1)
print(f"ok: {len(docs)} splinekit splines read by ezdxf, {len(made)} ezdxf splines read by splinekit")
