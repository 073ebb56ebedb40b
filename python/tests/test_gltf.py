# SPDX-License-Identifier: MIT
"""glTF animation files from Python: write then read back (exact for the exact forms, within
the stated tolerance for sampled ones), the specification's CUBICSPLINE tangent scaling on a
hand-made file, the same bytes as the CLI's writer, files the CLI reads, the Khronos
validator when it is installed (tests/gltf/node_modules), and errors that name the member."""
import base64
import json
import pathlib
import shutil
import struct
import subprocess

import numpy as np
import pytest

import splinekit as sk
from conftest import cli

ROOT = pathlib.Path(__file__).resolve().parents[2]
f32 = np.float32




def validator():
    mod = ROOT / "tests" / "gltf" / "node_modules" / "gltf-validator"
    return shutil.which("node") and mod.exists()


def float_keys(rng, n):
    """Key times exactly representable in float32 (the file's precision), from 0."""
    return np.cumsum(rng.uniform(0.25, 1.0, n)).astype(f32).astype(float) - 0.0


def hermite_path(rng, n=6):
    t = np.r_[0.0, float_keys(rng, n - 1)]
    p = rng.uniform(-3, 3, (n, 3)).astype(f32).astype(float)
    m = rng.uniform(-2, 2, (n, 3)).astype(f32).astype(float)
    return sk.hermite(p, m, keys=t)


def test_roundtrip_exact_forms(rng, tmp_path):
    for ext in (".gltf", ".glb"):
        h = hermite_path(rng)
        t = np.r_[0.0, float_keys(rng, 4)]
        rot = sk.RotationSpline(t, sk.quat_from_axis_angle(
            rng.normal(size=(5, 3)), rng.uniform(-2, 2, 5)).astype(f32).astype(float), "slerp")
        f = tmp_path / ("a" + ext)
        written = sk.write_gltf(f, [("cam", "translation", h), ("cam", "rotation", rot),
                                    {"node": "box", "path": "scale", "value": h}])
        assert all(w.exact and w.max_error == 0 for w in written)
        back = sk.read_gltf(f)
        assert [(c.node, c.path, c.interpolation) for c in back] == [
            ("cam", "translation", "CUBICSPLINE"), ("cam", "rotation", "LINEAR"),
            ("box", "scale", "CUBICSPLINE")]
        assert [c.node_index for c in back] == [0, 0, 1]
        u = np.linspace(*h.domain, 101)
        # float32 data that was double-exact before: the same Hermite spline, so the same
        # values to rounding of the ppoly conversion (1e-14 of the data's size 10)
        assert np.max(np.abs(back[0].value(u) - h(u))) <= 1e-13
        v = np.linspace(*rot.domain, 101)
        assert isinstance(back[1].value, sk.RotationSpline) and back[1].value.method == "slerp"
        assert np.array_equal(back[1].value.times, rot.times)
        assert np.max(np.abs(back[1].value(v) - rot(v))) <= 1e-15 * 4
        # the samplers read are those written, bit for bit
        for w, b in zip(written, back):
            assert np.array_equal(w.input, b.input) and np.array_equal(w.output, b.output)
        # and bytes -> read -> write gives the same bytes
        data = f.read_bytes()
        again, _ = sk.gltf_bytes([(c.node, c.path, c.value) for c in back], glb=ext == ".glb")
        assert again == data


@pytest.mark.parametrize("method", ["squad", "catmull-rom", "kochanek-bartels"])
def test_sampled_rotation_within_tolerance(rng, method, tmp_path):
    t = np.r_[0.0, float_keys(rng, 5)]
    r = sk.RotationSpline(t, rng.normal(size=(6, 4)), method, tension=0.4)
    (w,) = sk.write_gltf(tmp_path / "r.glb", [("n", "rotation", r)], tolerance=1e-4)
    assert not w.exact and 0 < w.max_error <= 1e-4
    (b,) = sk.read_gltf(tmp_path / "r.glb")
    assert b.interpolation == "CUBICSPLINE" and b.value.method == "gltf-cubic"
    u = np.linspace(*r.domain, 400)
    # the angle between the rotations, 2 acos |q1 . q2|: within the tolerance, plus float32
    # rounding of the stored values (1e-6 rad)
    ang = 2 * np.arccos(np.clip(np.abs(np.sum(b.value(u) * r(u), axis=1)), 0, 1))
    assert ang.max() <= 1e-4 + 1e-6


def test_sampled_nurbs_curve(tmp_path):
    arc = sk.elliptic_arc([0, 0, 1], [2, 0, 0], [0, 2, 0], 0, 270, degrees=True)
    (w,) = sk.write_gltf(tmp_path / "c.gltf", [("n", "translation", arc)], tolerance=1e-5)
    assert not w.exact and w.max_error <= 1e-5
    (b,) = sk.read_gltf(tmp_path / "c.gltf")
    u = np.linspace(0, 1, 500)
    assert np.max(np.abs(b.value(u) - arc(u))) <= 1e-5 + 1e-6  # + float32 rounding


def _gltf_file(times, output, interpolation, path, comps):
    """A minimal glTF file written here by hand (independent of the package's writer)."""
    blob = np.asarray(times, "<f4").tobytes() + np.asarray(output, "<f4").tobytes()
    n = len(times)
    doc = {"asset": {"version": "2.0"}, "nodes": [{"name": "a"}],
           "buffers": [{"byteLength": len(blob),
                        "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
           "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 4 * n},
                           {"buffer": 0, "byteOffset": 4 * n, "byteLength": len(blob) - 4 * n}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": n, "type": "SCALAR"},
                         {"bufferView": 1, "componentType": 5126, "count": len(output) // comps,
                          "type": {1: "SCALAR", 3: "VEC3", 4: "VEC4"}[comps]}],
           "animations": [{"samplers": [{"input": 0, "output": 1, "interpolation": interpolation}],
                           "channels": [{"sampler": 0, "target": {"node": 0, "path": path}}]}]}
    return json.dumps(doc).encode()


def test_cubicspline_tangent_scaling_closed_form():
    # glTF: p(t) = h00 v_k + t_d h10 b_k + h01 v_k+1 + t_d h11 a_k+1 with t_d = 2; value 0 at
    # both keys, out-tangent b_0 = (1, 0, 0), all others 0: p(1) = 2 (1/8 - 1/2 + 1/2) = 0.25
    out = [0, 0, 0, 0, 0, 0, 1, 0, 0,   # key 0: in, value, out
           0, 0, 0, 0, 0, 0, 0, 0, 0]   # key 1
    (c,) = sk.read_gltf(_gltf_file([0, 2], out, "CUBICSPLINE", "translation", 3))
    assert np.array_equal(c.value(1.0), [0.25, 0, 0])
    # the specification's formula evaluated here on random data
    rng = np.random.default_rng(3)
    t = np.array([0.0, 0.5, 2.0, 2.25])
    o = rng.uniform(-1, 1, (4, 3, 3)).astype(f32)
    (c,) = sk.read_gltf(_gltf_file(t, o.reshape(-1), "CUBICSPLINE", "scale", 3))
    o = o.astype(float)
    for k in range(3):
        td = t[k + 1] - t[k]
        s = np.linspace(0, 1, 9)[:, None]
        ref = ((2 * s**3 - 3 * s**2 + 1) * o[k, 1] + td * (s**3 - 2 * s**2 + s) * o[k, 2]
               + (-2 * s**3 + 3 * s**2) * o[k + 1, 1] + td * (s**3 - s**2) * o[k + 1, 0])
        assert np.max(np.abs(c.value(t[k] + s[:, 0] * td) - ref)) <= 1e-14
    # STEP holds a key's value until the next; LINEAR rotation is slerp
    (c,) = sk.read_gltf(_gltf_file([0, 1, 2], np.arange(9.0), "STEP", "translation", 3))
    assert np.array_equal(c.value([0.5, 1.0, 1.5, 2.0]), [[0, 1, 2], [3, 4, 5], [3, 4, 5], [6, 7, 8]])
    q = [0, 0, 0, 1, 0, 0, 0.70710677, 0.70710677]  # glTF stores (x, y, z, w)
    (c,) = sk.read_gltf(_gltf_file([0, 1], q, "LINEAR", "rotation", 4))
    assert c.value.method == "slerp"


@pytest.mark.skipif(cli() is None, reason="the CLI is not built (set SPLINEKIT_CLI)")
def test_same_bytes_as_the_cli_and_the_cli_reads_ours(tmp_path):
    keys = tmp_path / "keys.csv"
    keys.write_text("t,w,x,y,z\n0,1,0,0,0\n1,0.7071067811865476,0,0,0.7071067811865476\n"
                    "2.5,0,0,0,1\n3,0.5,0.5,0.5,0.5\n")
    for method in ("slerp", "squad", "catmull-rom"):
        doc = tmp_path / f"{method}.json"
        subprocess.run([cli(), "rotation", "--method", method, str(keys), "-o", str(doc)],
                       check=True)
        theirs = tmp_path / f"{method}.glb"
        subprocess.run([cli(), "gltf", "export", str(doc), "--node", "camera", "-o", str(theirs)],
                       check=True)
        rows = np.loadtxt(keys, delimiter=",", skiprows=1)
        mine, _ = sk.gltf_bytes([("camera", "rotation",
                                  sk.RotationSpline(rows[:, 0], rows[:, 1:], method))], glb=True)
        assert mine == theirs.read_bytes(), method
    # a file written here, imported by the CLI: the same float32 keys
    h = hermite_path(np.random.default_rng(5))
    sk.write_gltf(tmp_path / "h.gltf", [("p", "translation", h)])
    out = json.loads(subprocess.run([cli(), "gltf", "import", str(tmp_path / "h.gltf")],
                                    capture_output=True, text=True, check=True).stdout)
    (ch,) = out["channels"]
    assert (ch["node"], ch["path"], ch["interpolation"]) == ("p", "translation", "CUBICSPLINE")
    back = sk.from_json(json.dumps(ch["document"]))
    u = np.linspace(*h.domain, 50)
    assert np.max(np.abs(back(u) - h(u))) <= 1e-13


@pytest.mark.skipif(not validator(), reason="npm gltf-validator not installed in tests/gltf")
def test_khronos_validator_zero_errors(rng, tmp_path):
    files = []
    r = sk.RotationSpline(np.r_[0.0, float_keys(rng, 4)], rng.normal(size=(5, 4)), "squad")
    h = hermite_path(rng)
    arc = sk.elliptic_arc([0, 0, 0], [1, 0, 0], [0, 0, 1], 0, 180, degrees=True)
    for ext in (".gltf", ".glb"):
        f = tmp_path / ("v" + ext)
        sk.write_gltf(f, [("a", "rotation", r), ("a", "translation", h), ("b", "scale", arc)])
        files.append(str(f))
    res = subprocess.run(["node", str(ROOT / "tests" / "gltf" / "validate.js"), *files],
                         capture_output=True, text=True)
    reports = [json.loads(line) for line in res.stdout.splitlines() if line.startswith("{")]
    assert len(reports) == 2 and all(rep["errors"] == 0 for rep in reports), res.stdout + res.stderr


def test_errors_name_the_member(tmp_path):
    with pytest.raises(sk.InvalidInputError, match="invalid JSON"):
        sk.read_gltf(b"{nope")
    with pytest.raises(sk.InvalidInputError, match="asset.version"):
        sk.read_gltf(b'{"asset": {"version": "1.0"}}')
    bad = _gltf_file([0, 1, 1], np.zeros(9), "LINEAR", "translation", 3)
    with pytest.raises(sk.InvalidInputError, match=r"animations\[0\]\.samplers\[0\]: input\[2\]"):
        sk.read_gltf(bad)
    doc = json.loads(_gltf_file([0, 1], np.zeros(6), "LINEAR", "translation", 3))
    doc["buffers"][0]["uri"] = "box.bin"
    with pytest.raises(sk.InvalidInputError, match=r"buffers\[0\]: only embedded base64"):
        sk.read_gltf(json.dumps(doc).encode())
    doc["accessors"][0]["componentType"] = 5123
    with pytest.raises(sk.InvalidInputError, match=r"accessors\[0\]: only FLOAT"):
        sk.read_gltf(json.dumps(doc).encode())
    glb = struct.pack("<III", 0x46546C67, 1, 20) + b"\0" * 8
    with pytest.raises(sk.InvalidInputError, match="GLB version 1"):
        sk.read_gltf(glb)
    # the writer refuses before writing anything
    f = tmp_path / "x.gltf"
    flat = sk.make_interp_spline([0, 1, 2, 3], np.zeros((4, 2)))
    with pytest.raises(sk.InvalidInputError, match="3-D curve, got dim = 2"):
        sk.write_gltf(f, [("n", "translation", flat)])
    neg = sk.make_interp_spline([-1, 0, 1, 2], np.zeros((4, 3)))
    with pytest.raises(sk.InvalidInputError):
        sk.write_gltf(f, [("n", "translation", neg)])
    assert not f.exists()


def test_weights_channel_reads_one_column_per_target():
    # 2 morph targets, LINEAR: a curve of dim 2 (one column per target)
    (c,) = sk.read_gltf(_gltf_file([0, 1, 3], [0, 1, 0.5, 0.5, 1, 0], "LINEAR", "weights", 1))
    assert c.path == "weights" and c.value.dim == 2
    assert np.array_equal(c.value([0.5, 2.0]), [[0.25, 0.75], [0.75, 0.25]])


def test_damaged_files_raise_invalid_input_only(rng, tmp_path):
    # bytes changed at random in valid files (fixed seed): every read either succeeds or raises
    # InvalidInputError naming the file; nothing else escapes
    r = sk.RotationSpline([0, 1, 2], [[1, 0, 0, 0], [0, 0, 0, 1], [0, 1, 0, 0]], "squad")
    h = hermite_path(rng, 3)
    for glb in (False, True):
        data, _ = sk.gltf_bytes([("a", "rotation", r), ("a", "translation", h)], glb=glb)
        for case in range(150):
            b = bytearray(data)
            for _ in range(1 + case % 4):
                b[int(rng.integers(len(b)))] = int(rng.integers(256))
            if case % 10 == 0:
                b = b[:int(rng.integers(len(b)))]  # truncated
            try:
                sk.read_gltf(bytes(b))
            except sk.InvalidInputError as e:
                assert str(e).startswith("<bytes>")
