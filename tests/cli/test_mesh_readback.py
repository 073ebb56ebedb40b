#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The meshes of `splinekit surface tessellate` read back by an independent reader, Debian's
python3-meshio: OBJ, binary STL and ASCII PLY of a sphere and a torus.

  test_mesh_readback.py CLI

Checks per format: meshio parses it; one triangle cell block; the same triangle count in all
three; every vertex on the surface (sphere: at radius R to 1e-12 relative in OBJ/PLY, which
carry round-trip decimals; to 1e-6 in STL, which holds float32); the welded OBJ mesh is
closed with Euler characteristic 2 (sphere) and 0 (torus); the PLY/OBJ normals point
outwards. Exits non-zero with a message on the first failure.
"""

import math
import os
import subprocess
import sys
import tempfile

import meshio


def run(cli, *args):
    p = subprocess.run([cli, *args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}: {p.stderr}")


def check(cond, what):
    if not cond:
        sys.exit("FAIL: " + what)


def triangles(mesh):
    blocks = [c for c in mesh.cells if c.type == "triangle"]
    check(len(blocks) == 1 and len(mesh.cells) == 1, f"one triangle block, got {mesh.cells}")
    return blocks[0].data


def euler(tris, npoints):
    edges = {}
    for t in tris:
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            e = (min(a, b), max(a, b))
            edges[e] = edges.get(e, 0) + 1
    closed = all(n == 2 for n in edges.values())
    return npoints - len(edges) + len(tris), closed


def main():
    cli = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        doc = os.path.join(tmp, "sphere.json")
        R, c = 2.0, (1e3, -2.0, 3.0)
        run(cli, "surface", "primitive", "sphere", "--radius", str(R), "--center",
            ",".join(map(str, c)), "-o", doc)
        counts = {}
        for ext in ("obj", "stl", "ply"):
            out = os.path.join(tmp, "sphere." + ext)
            run(cli, "surface", "tessellate", doc, "--tolerance", "1e-3", "-o", out)
            m = meshio.read(out)
            tris = triangles(m)
            counts[ext] = len(tris)
            rel = 1e-6 if ext == "stl" else 1e-12
            for p in m.points:
                r = math.dist(p, c)
                check(abs(r - R) <= rel * (R + math.hypot(*c)), f"{ext}: vertex {p} at radius {r}")
            if ext == "obj":
                chi, closed = euler(tris, len(m.points))
                check(chi == 2 and closed, f"obj sphere: Euler characteristic {chi}, closed {closed}")
            normals = None
            if ext == "ply" and "nx" in m.point_data:
                normals = list(zip(m.point_data["nx"], m.point_data["ny"], m.point_data["nz"]))
            if ext == "obj" and "obj:vn" in m.point_data:
                normals = m.point_data["obj:vn"]
            if ext != "stl":
                check(normals is not None, f"{ext}: no normals read back ({list(m.point_data)})")
                for p, n in zip(m.points, normals):
                    radial = [(p[k] - c[k]) / R for k in range(3)]
                    check(sum(a * b for a, b in zip(radial, n)) > 1 - 1e-5, f"{ext}: normal {n} at {p}")
        check(len(set(counts.values())) == 1, f"triangle counts differ: {counts}")
        tdoc = os.path.join(tmp, "torus.json")
        run(cli, "surface", "primitive", "torus", "--radius", "3", "--minor-radius", "1", "-o", tdoc)
        out = os.path.join(tmp, "torus.obj")
        run(cli, "surface", "tessellate", tdoc, "--tolerance", "1e-2", "-o", out)
        m = meshio.read(out)
        chi, closed = euler(triangles(m), len(m.points))
        check(chi == 0 and closed, f"obj torus: Euler characteristic {chi}, closed {closed}")
        for p in m.points:
            rr = math.hypot(p[0], p[1])
            check(abs(math.hypot(rr - 3, p[2]) - 1) <= 1e-12 * 4, f"torus vertex {p}")
    print("mesh read-back: OK", counts)


if __name__ == "__main__":
    main()
