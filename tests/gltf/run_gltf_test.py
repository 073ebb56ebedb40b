#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""glTF files written by the CLI, checked by the Khronos validator and read back:

  run_gltf_test.py BINARY REPO

Installs npm's gltf-validator into tests/gltf/node_modules when missing (npm ci; the lock file
pins it), writes .gltf and .glb files from curve and rotation documents (every rotation
method, exact and sampled forms), validates every file (zero errors required), and checks the
round trip: write -> import -> export again gives the same bytes, and the imported documents
evaluate like the originals (exactly at the keys' float times for exact forms)."""
import json
import os
import subprocess
import sys
import tempfile

binary, repo = sys.argv[1], sys.argv[2]
here = os.path.join(repo, "tests", "gltf")


def run(*args, **kw):
    r = subprocess.run([binary, *args], capture_output=True, text=kw.get("text", True))
    if r.returncode != 0:
        sys.exit(f"splinekit {' '.join(args)} failed: {r.stderr}")
    return r.stdout


def install_validator():
    mod = os.path.join(here, "node_modules", "gltf-validator", "package.json")
    lock = os.path.join(here, "package-lock.json")
    stamp = os.path.join(here, "node_modules", ".package-lock.json")
    if not os.path.exists(mod) or os.path.getmtime(lock) > os.path.getmtime(stamp):
        subprocess.run(["npm", "ci", "--no-audit", "--no-fund"], cwd=here, check=True,
                       stdout=subprocess.DEVNULL)


def validate(files):
    r = subprocess.run(["node", os.path.join(here, "validate.js"), *files], capture_output=True,
                       text=True)
    reports = [json.loads(line) for line in r.stdout.splitlines() if line.startswith("{")]
    bad = [rep for rep in reports if rep["errors"] != 0]
    if r.returncode != 0 or bad or len(reports) != len(files):
        sys.exit("glTF validator: " + json.dumps(bad or r.stderr, indent=1))
    return reports


def main():
    install_validator()
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        keys = os.path.join(repo, "tests", "cli", "data", "rotation_keys.csv")
        docs = {}
        for m in ("slerp", "squad", "catmull-rom", "kochanek-bartels"):
            docs[m] = os.path.join(tmp, f"rot_{m}.json")
            extra = ["--tension", "0.5"] if m == "kochanek-bartels" else []
            run("rotation", "--method", m, keys, *extra, "-o", docs[m])
        # a 3-D Catmull-Rom path (Hermite -> exact CUBICSPLINE) and a cubic B-spline (exact
        # through its ppoly), and a NURBS (sampled)
        pts = os.path.join(tmp, "path.csv")
        with open(pts, "w") as f:
            f.write("0,0,0\n1,2,0\n3,2,1\n4,0,2\n6,1,2\n")
        path_doc = os.path.join(tmp, "path.json")
        run("interpolate", "--method", "catmull-rom", pts, "-o", path_doc)
        nurbs_doc = os.path.join(tmp, "quarter.json")
        files = []
        for ext in ("gltf", "glb"):
            out = os.path.join(tmp, f"camera.{ext}")
            run("gltf", "export", path_doc, docs["catmull-rom"], docs["slerp"], docs["squad"],
                docs["kochanek-bartels"], "--node", "camera,camera,slerp,squad,kb",
                "--tolerance", "1e-5", "-o", out)
            files.append(out)
        with open(nurbs_doc, "w") as g:  # a rational quarter circle in 3-D: sampled
            json.dump({"version": 1, "type": "nurbs", "degree": 2, "knots": [0, 0, 0, 1, 1, 1],
                       "control_points": [[1, 0, 0], [1, 1, 0], [0, 1, 0]],
                       "weights": [1, 0.7071067811865476, 1]}, g)
        out = os.path.join(tmp, "nurbs.gltf")
        run("gltf", "export", nurbs_doc, "--path", "scale", "-o", out, "--tolerance", "1e-4")
        files.append(out)
        validate(files)
        # round trips: import -> export -> the same bytes; the imported documents evaluate
        # like the originals at the keys
        for f in files:
            imported = json.loads(run("gltf", "import", f))["channels"]
            again_docs = []
            for i, ch in enumerate(imported):
                p = os.path.join(tmp, f"again_{i}.json")
                with open(p, "w") as g:
                    json.dump(ch["document"], g)
                again_docs.append((ch["node"], p))
            again = f + ".again" + os.path.splitext(f)[1]
            curve_paths = [ch["path"] for ch in imported if ch["path"] != "rotation"]
            path = curve_paths[0] if curve_paths else "translation"
            run("gltf", "export", *[p for _, p in again_docs], "--node",
                ",".join(n for n, _ in again_docs), "--path", path, "-o", again)
            validate([again])
            if open(f, "rb").read() != open(again, "rb").read():
                failures.append(f"{os.path.basename(f)}: write -> import -> write changed the file")
            # the imported rotation splines hit the written keys
            for ch in imported:
                doc = ch["document"]
                if doc.get("type") != "rotation_spline":
                    continue
                times = [k[0] for k in doc["keys"]]
                at = os.path.join(tmp, "at.txt")
                with open(at, "w") as g:
                    g.write("\n".join(repr(t) for t in times))
                p = os.path.join(tmp, "one.json")
                with open(p, "w") as g:
                    json.dump(doc, g)
                q = json.loads(run("eval", p, "--at", "@" + at, "--format", "json"))["quaternions"]
                for k, row in zip(doc["keys"], q):
                    n = sum(x * x for x in k[1:]) ** 0.5
                    if max(abs(a - b / n) for a, b in zip(row, k[1:])) > 1e-15:
                        failures.append(f"{ch['node']}: key at t = {k[0]} not returned")
    if failures:
        sys.exit("\n".join(failures))
    print(f"ok: {len(files)} files valid, round trips exact")


main()
