# SPDX-License-Identifier: MIT
"""glTF 2.0 animation files (docs/gltf.md): read_gltf and write_gltf.

The conversions between samplers and splinekit forms are the C++ library's (gltf.hpp: exact
for STEP, LINEAR and CUBICSPLINE, with glTF's tangent scaling); this module is the file layer,
with the same layout as the CLI's ``splinekit gltf export``: ``.gltf`` JSON with one buffer
embedded as a base64 data URI, or binary ``.glb``; one node per distinct channel node name
(all in the default scene), one animation, one sampler per channel, FLOAT accessors.
"""

import base64
import json
import os
import struct
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import _core
from ._core import InvalidInputError
from ._forms import Curve, _wrap
from ._rotation import RotationSpline

__all__ = ["GltfChannel", "read_gltf", "write_gltf", "gltf_bytes"]

_URI = "data:application/octet-stream;base64,"
_COMPS = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}
_PATHS = ("translation", "rotation", "scale", "weights")


@dataclass
class GltfChannel:
    """One animated property of one node.

    value: a 3-D curve (translation, scale; read: a PPoly, or one column per morph target
    for weights) or a RotationSpline (rotation). Reading also fills node_index,
    interpolation and the sampler's float32 ``input`` and ``output`` as stored; writing fills
    them with what was written, and ``exact`` / ``max_error`` (0 when exact)."""

    node: str
    path: str
    value: Any
    node_index: int = 0
    interpolation: str = ""
    input: np.ndarray = field(default=None, repr=False)
    output: np.ndarray = field(default=None, repr=False)
    exact: bool = True
    max_error: float = 0.0


def _channel(c):
    if isinstance(c, GltfChannel):
        return c
    if isinstance(c, dict):
        return GltfChannel(c["node"], c["path"], c["value"])
    node, path, value = c
    return GltfChannel(node, path, value)


def _sampler(ch, tolerance):
    if ch.path not in _PATHS:
        raise InvalidInputError(f"node '{ch.node}': unknown path {ch.path!r} (expected "
                                "translation, rotation or scale)")
    if ch.path == "weights":
        raise InvalidInputError("weights channels need a mesh with morph targets, which this "
                                "writer does not write; write translation, rotation or scale")
    if isinstance(ch.value, RotationSpline):
        if ch.path != "rotation":
            raise InvalidInputError(f"node '{ch.node}': a rotation spline can only be a "
                                    "rotation channel")
        return _core.gltf_sampler_of_rotation(ch.value._core, tolerance)
    if ch.path == "rotation":
        raise InvalidInputError(f"node '{ch.node}': a rotation channel needs a RotationSpline")
    if not isinstance(ch.value, Curve):
        raise TypeError(f"node '{ch.node}': the value must be a splinekit curve or a "
                        f"RotationSpline, got {type(ch.value).__name__}")
    if ch.value.dim != 3:
        raise InvalidInputError(f"node '{ch.node}': a {ch.path} channel needs a 3-D curve, "
                                f"got dim = {ch.value.dim}")
    return _core.gltf_sampler_of_curve(ch.value._core, ch.path, tolerance)


def gltf_bytes(channels, glb=False, tolerance=1e-6):
    """The bytes of the glTF file write_gltf writes (binary GLB when glb). Returns
    (bytes, channels): the channels with the written samplers filled in."""
    chans = [_channel(c) for c in channels]
    if not chans:
        raise InvalidInputError("no animation channels to write")
    gltf = {"asset": {"version": "2.0", "generator": "splinekit"}, "scene": 0,
            "scenes": [{}], "nodes": [], "bufferViews": [], "accessors": []}
    node_of = {}
    bin_ = bytearray()
    anim = {"samplers": [], "channels": []}

    def accessor(values, comps, minmax):
        offset = len(bin_)
        bin_.extend(np.asarray(values, dtype="<f4").tobytes())
        gltf["bufferViews"].append({"buffer": 0, "byteOffset": offset,
                                    "byteLength": 4 * len(values)})
        acc = {"bufferView": len(gltf["bufferViews"]) - 1, "componentType": 5126,
               "count": len(values) // comps,
               "type": {1: "SCALAR", 3: "VEC3"}.get(comps, "VEC4")}
        if minmax:  # the input accessor needs min and max (glTF 2.0, 3.11)
            acc["min"] = [float(np.min(values))]
            acc["max"] = [float(np.max(values))]
        gltf["accessors"].append(acc)
        return len(gltf["accessors"]) - 1

    out = []
    for c in chans:
        if c.node not in node_of:
            node_of[c.node] = len(gltf["nodes"])
            gltf["nodes"].append({"name": c.node})
            gltf["scenes"][0].setdefault("nodes", []).append(node_of[c.node])
        inp, outp, interp, comps, exact, err = _sampler(c, tolerance)
        i = accessor(inp, 1, True)
        o = accessor(outp, comps, False)
        anim["samplers"].append({"input": i, "output": o, "interpolation": interp})
        anim["channels"].append({"sampler": len(anim["samplers"]) - 1,
                                 "target": {"node": node_of[c.node], "path": c.path}})
        out.append(GltfChannel(c.node, c.path, c.value, node_of[c.node], interp, inp, outp,
                               bool(exact), float(err)))
    gltf["animations"] = [anim]
    buffer = {"byteLength": len(bin_)}
    if not glb:
        buffer["uri"] = _URI + base64.b64encode(bytes(bin_)).decode("ascii")
    gltf["buffers"] = [buffer]
    # insertion order and compact separators: the bytes of the CLI's writer for the same data
    text = json.dumps(gltf, separators=(",", ":"), ensure_ascii=False).encode()
    if not glb:
        return text + b"\n", out
    text += b" " * (-len(text) % 4)
    bin_ += b"\0" * (-len(bin_) % 4)
    total = 12 + 8 + len(text) + 8 + len(bin_)
    data = (struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(text), 0x4E4F534A)
            + text + struct.pack("<II", len(bin_), 0x004E4942) + bytes(bin_))
    return data, out


def write_gltf(path, channels, tolerance=1e-6):
    """Writes animation channels to `path` (binary when it ends in .glb, else .gltf JSON).

    channels: GltfChannel objects, (node, path, value) tuples or dicts with those keys;
    value a 3-D curve (path translation or scale) or a RotationSpline (path rotation).
    Forms no sampler holds exactly (NURBS, degree > 3, squad, Catmull-Rom, ...) are sampled
    as CUBICSPLINE within `tolerance` (distance; radians for rotations). Nothing is written
    when a channel is refused. Returns the written channels (exact, max_error, samplers)."""
    path = os.fspath(path)
    data, out = gltf_bytes(channels, path.endswith(".glb"), tolerance)
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, path)
    return out


class _Reader:
    def __init__(self, data, name):
        self.name = name
        self.bin = None
        if data[:4] == b"glTF":
            if len(data) < 20:
                self.fail("", "a GLB file of fewer than 20 bytes")
            _, version, length, jlen, jtype = struct.unpack_from("<IIIII", data, 0)
            if version != 2:
                self.fail("", f"GLB version {version} (expected 2)")
            if length > len(data):
                self.fail("", "the GLB header's length exceeds the file")
            if jtype != 0x4E4F534A or 20 + jlen > len(data):
                self.fail("", "the first GLB chunk is not a JSON chunk inside the file")
            self.parse(data[20:20 + jlen])
            at = 20 + jlen
            if at + 8 <= len(data) and struct.unpack_from("<I", data, at + 4)[0] == 0x004E4942:
                blen = struct.unpack_from("<I", data, at)[0]
                if at + 8 + blen > len(data):
                    self.fail("", "the GLB BIN chunk exceeds the file")
                self.bin = data[at + 8:at + 8 + blen]
        else:
            self.parse(data)
        self.buffers = {}

    def fail(self, where, what):
        raise InvalidInputError(f"{self.name}: {where}: {what}" if where else f"{self.name}: {what}")

    def parse(self, text):
        try:
            self.j = json.loads(text)
        except (ValueError, UnicodeDecodeError) as e:
            self.fail("", f"invalid JSON: {e}")
        if not isinstance(self.j, dict):
            self.fail("", "expected a glTF object")
        asset = self.member(self.j, "asset", "")
        v = asset.get("version") if isinstance(asset, dict) else None
        if not isinstance(v, str) or not v.startswith("2."):
            self.fail("asset.version", "expected a glTF 2.x version string")

    def member(self, obj, key, where):
        if not isinstance(obj, dict) or key not in obj:
            self.fail(where, f"missing '{key}'")
        return obj[key]

    def index(self, v, where, size):
        if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v < size:
            self.fail(where, f"expected an index below {size}, got {json.dumps(v)}")
        return v

    def size(self, v, where):
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            self.fail(where, f"expected a non-negative integer, got {json.dumps(v)}")
        return v

    def buffer(self, i):
        if i in self.buffers:
            return self.buffers[i]
        where = f"buffers[{i}]"
        b = self.j["buffers"][i]
        if not isinstance(b, dict) or "uri" not in b:
            if i != 0 or self.bin is None:
                self.fail(where, "no uri and no GLB BIN chunk")
            data = self.bin
        else:
            u = b["uri"] if isinstance(b["uri"], str) else ""
            head, sep, payload = u.partition(",")
            if not u.startswith("data:") or not sep or not head.endswith(";base64"):
                self.fail(where, "only embedded base64 data URIs are supported (no external files)")
            try:
                data = base64.b64decode(payload, validate=True)
            except ValueError:
                self.fail(where, "the data URI is not valid base64")
        n = self.member(b, "byteLength", where)
        if isinstance(n, bool) or not isinstance(n, int) or not 0 <= n <= len(data):
            self.fail(where, f"byteLength {json.dumps(n)} exceeds the {len(data)} bytes of data")
        self.buffers[i] = data
        return data

    def floats(self, k):
        where = f"accessors[{k}]"
        a = self.j["accessors"][k]
        if self.member(a, "componentType", where) != 5126:
            self.fail(where, "only FLOAT (5126) accessors are supported")
        comps = _COMPS.get(self.member(a, "type", where), 0)
        if comps == 0:
            self.fail(where, f"type {json.dumps(a['type'])} is not SCALAR, VEC3 or VEC4")
        count = self.member(a, "count", where)
        if isinstance(count, bool) or not isinstance(count, int) or not 0 <= count < 2**28:
            self.fail(where, "count must be a non-negative integer below 2^28")
        if "sparse" in a:
            self.fail(where, "sparse accessors are not supported")
        vi = self.index(self.member(a, "bufferView", where), where + ".bufferView",
                        len(self.member(self.j, "bufferViews", "")))
        view = self.j["bufferViews"][vi]
        vwhere = f"bufferViews[{vi}]"
        buf = self.buffer(self.index(self.member(view, "buffer", vwhere), vwhere + ".buffer",
                                     len(self.member(self.j, "buffers", ""))))
        voff = self.size(view.get("byteOffset", 0), vwhere + ".byteOffset")
        vlen = self.size(self.member(view, "byteLength", vwhere), vwhere + ".byteLength")
        aoff = self.size(a.get("byteOffset", 0), where + ".byteOffset")
        stride = self.size(view.get("byteStride", 0), vwhere + ".byteStride")
        elem = 4 * comps
        step = stride or elem
        if stride and stride < elem:
            self.fail(vwhere, "byteStride is smaller than an element")
        if voff > len(buf) or vlen > len(buf) - voff:
            self.fail(vwhere, "the view exceeds its buffer")
        if count > 0 and (aoff > vlen or (count - 1) * step + elem > vlen - aoff):
            self.fail(where, "the accessor exceeds its buffer view")
        if count == 0:
            return np.zeros(0, dtype=np.float32)
        raw = np.frombuffer(buf, dtype="<f4", count=((count - 1) * step + elem) // 4,
                            offset=voff + aoff)
        rows = np.lib.stride_tricks.as_strided(raw, shape=(count, comps),
                                               strides=(step, 4), writeable=False)
        return np.ascontiguousarray(rows, dtype=np.float32).reshape(-1)

    def channels(self):
        out = []
        anims = self.j.get("animations", [])
        if not isinstance(anims, list):
            self.fail("animations", "expected an array")
        for ai, anim in enumerate(anims):
            aw = f"animations[{ai}]"
            samplers = self.member(anim, "samplers", aw)
            chans = self.member(anim, "channels", aw)
            if not isinstance(samplers, list) or not isinstance(chans, list):
                self.fail(aw, "samplers and channels must be arrays")
            for ci, ch in enumerate(chans):
                cw = f"{aw}.channels[{ci}]"
                si = self.index(self.member(ch, "sampler", cw), cw + ".sampler", len(samplers))
                target = self.member(ch, "target", cw)
                if not isinstance(target, dict) or "node" not in target:
                    continue  # no node: the channel may be ignored (spec)
                nodes = self.member(self.j, "nodes", "")
                ni = self.index(target["node"], cw + ".target.node", len(nodes))
                node = nodes[ni]
                name = node["name"] if isinstance(node, dict) and isinstance(
                    node.get("name"), str) else f"node{ni}"
                path = self.member(target, "path", cw + ".target")
                if path not in _PATHS:
                    self.fail(cw + ".target.path", f"unsupported path {json.dumps(path)}")
                sw = f"{aw}.samplers[{si}]"
                s = samplers[si]
                if not isinstance(s, dict):
                    self.fail(sw, "expected an object")
                interp = s.get("interpolation", "LINEAR")
                if interp not in ("STEP", "LINEAR", "CUBICSPLINE"):
                    self.fail(sw, f"unknown interpolation '{interp}'")
                naccs = len(self.member(self.j, "accessors", ""))
                inp = self.floats(self.index(self.member(s, "input", sw), sw + ".input", naccs))
                outp = self.floats(self.index(self.member(s, "output", sw), sw + ".output", naccs))
                groups = 3 if interp == "CUBICSPLINE" else 1
                per = outp.size // (inp.size * groups) if inp.size else 0
                comps = {"rotation": 4, "weights": max(per, 1)}.get(path, 3)
                try:
                    core = _core.gltf_sampler_to_form(inp, outp, interp, path, comps)
                except InvalidInputError as e:
                    self.fail(sw, str(e))
                value = (RotationSpline._from_core(core) if path == "rotation"
                         else _wrap(core, True))
                out.append(GltfChannel(name, path, value, ni, interp, inp, outp))
        return out


def read_gltf(source):
    """Every animation channel of a .gltf (embedded data URI buffers) or .glb file: a path,
    or the file's bytes. Translation and scale become PPoly curves (CUBICSPLINE: the Hermite
    data's PPoly), rotations RotationSpline objects (STEP: 'step', LINEAR: 'slerp',
    CUBICSPLINE: 'gltf-cubic'), weights curves of one column per morph target.

    Raises InvalidInputError naming the file and the member ("animations[0].samplers[1]: ...")
    for malformed or unsupported content."""
    if isinstance(source, (bytes, bytearray, memoryview)):
        data, name = bytes(source), "<bytes>"
    else:
        name = os.fspath(source)
        with open(name, "rb") as f:
            data = f.read()
    try:
        return _Reader(data, name).channels()
    except InvalidInputError:
        raise
    except (TypeError, ValueError, AttributeError, KeyError, IndexError, struct.error,
            RecursionError) as e:
        # a member of the wrong JSON type deep inside
        raise InvalidInputError(f"{name}: malformed glTF: {e!r}") from None
