# SPDX-License-Identifier: MIT
"""The CLI's JSON spline document (docs/format.md, version 1), written and read."""

import json
from fractions import Fraction

import numpy as np

from ._forms import NURBS, BSpline, PPoly, _rebuild_ppoly

__all__ = ["to_json", "from_json"]


def _num(v):
    """A JSON number with round-trip precision; integers without a decimal point."""
    v = float(v)
    if v.is_integer() and abs(v) < 2.0**53:
        return int(v)
    return v


def _points(a, dim_is_one):
    a = np.asarray(a, dtype=float)
    if dim_is_one:
        return [_num(v) for v in a.reshape(-1)]
    return [[_num(v) for v in row] for row in a.reshape(a.shape[0], -1)]


def to_json(curve, meta=None):
    """The document of a BSpline, NURBS or PPoly (values of any trailing shape are flattened
    to points of dim coordinates)."""
    one = curve._trailing == ()
    if isinstance(curve, NURBS):
        doc = {"version": 1, "type": "nurbs", "degree": curve.k,
               "knots": [_num(v) for v in curve.t],
               "control_points": _points(curve._core.control_points(), one),
               "weights": [_num(v) for v in curve.w]}
    elif isinstance(curve, BSpline):
        doc = {"version": 1, "type": "bspline", "degree": curve.k,
               "knots": [_num(v) for v in curve.t],
               "control_points": _points(curve._core.control_points(), one)}
    elif isinstance(curve, PPoly):
        a = curve._core.coefficients()  # (segments, order, dim), ascending powers
        doc = {"version": 1, "type": "ppoly", "breakpoints": [_num(v) for v in curve.x],
               "coefficients": [_points(seg, one) for seg in a]}
    else:
        raise TypeError(f"to_json: cannot write {type(curve).__name__}")
    if meta:
        doc["meta"] = meta
    return json.dumps(doc)


class _Reader:
    def __init__(self, doc):
        self.doc = doc

    def field(self, obj, name, where=""):
        if name not in obj:
            raise ValueError(f"missing field '{where}{name}'")
        return obj[name]

    @staticmethod
    def number(v, where):
        if isinstance(v, bool) or not isinstance(v, (int, float, str)):
            raise ValueError(f"field '{where}': expected a number, got {type(v).__name__}")
        if isinstance(v, str):
            try:
                v = Fraction(v.strip())
            except (ValueError, ZeroDivisionError):
                raise ValueError(f"field '{where}': {v!r} is not an exact decimal or fraction") \
                    from None
        try:
            f = float(v)
        except OverflowError:
            raise ValueError(f"field '{where}': {v} overflows a double") from None
        if not np.isfinite(f):
            raise ValueError(f"field '{where}': {v} is not finite")
        return f

    def numbers(self, v, where):
        if not isinstance(v, list):
            raise ValueError(f"field '{where}': expected an array")
        return np.array([self.number(x, f"{where}[{i}]") for i, x in enumerate(v)], dtype=float)

    def points(self, v, where):
        """(array (n, dim), plain) from a list of points or of plain numbers."""
        if not isinstance(v, list) or not v:
            raise ValueError(f"field '{where}': expected a non-empty array of points")
        if all(not isinstance(p, list) for p in v):
            return self.numbers(v, where)[:, None], True
        rows = []
        for i, p in enumerate(v):
            if not isinstance(p, list):
                raise ValueError(f"field '{where}[{i}]': expected a point (array)")
            rows.append(self.numbers(p, f"{where}[{i}]"))
            if len(rows[-1]) != len(rows[0]) or not rows[-1].size:
                raise ValueError(f"field '{where}[{i}]': every point needs {len(rows[0])} "
                                 "coordinates")
        return np.array(rows), False


def _check_fields(doc, allowed):
    for key in doc:
        if key not in allowed:
            raise ValueError(f"unknown field '{key}'")


def from_json(text):
    """The curve of a JSON spline document: BSpline, NURBS or PPoly (a Bezier document gives
    the equal B-spline/NURBS curve)."""
    try:
        doc = json.loads(text) if isinstance(text, (str, bytes, bytearray)) else text
    except json.JSONDecodeError as e:
        raise ValueError(f"invalid JSON: {e}") from None
    if not isinstance(doc, dict):
        raise ValueError("a spline document is a JSON object")
    r = _Reader(doc)
    if "version" in doc and (isinstance(doc["version"], bool) or doc["version"] != 1):
        raise ValueError(f"field 'version': {doc['version']!r} is not the supported version 1")
    kind = r.field(doc, "type")
    if kind == "rotation_spline":  # the CLI's rotation document: a RotationSpline
        from ._rotation import _from_document

        return _from_document(doc)
    if kind in ("bspline_surface", "nurbs_surface"):  # the surface document (docs/surfaces.md)
        from ._surfaces import from_surface_json
        return from_surface_json(doc)
    common = {"version", "type", "meta"}
    if kind in ("bspline", "nurbs"):
        _check_fields(doc, common | {"degree", "knots", "control_points", "weights", "closed"})
        k = r.field(doc, "degree")
        if isinstance(k, bool) or not isinstance(k, int) or k < 0:
            raise ValueError(f"field 'degree': {k!r} must be an integer >= 0")
        t = r.numbers(r.field(doc, "knots"), "knots")
        c, plain = r.points(r.field(doc, "control_points"), "control_points")
        w = doc.get("weights")
        if kind == "nurbs" and w is None:
            raise ValueError("missing field 'weights'")
        trailing = () if plain else (c.shape[1],)
        if w is not None:
            return NURBS(t, c.reshape((c.shape[0],) + trailing), k, r.numbers(w, "weights"))
        return BSpline(t, c.reshape((c.shape[0],) + trailing), k)
    if kind == "ppoly":
        _check_fields(doc, common | {"breakpoints", "coefficients"})
        x = r.numbers(r.field(doc, "breakpoints"), "breakpoints")
        segs = r.field(doc, "coefficients")
        if not isinstance(segs, list) or not segs:
            raise ValueError("field 'coefficients': expected a non-empty array")
        parsed = [r.points(s, f"coefficients[{i}]") for i, s in enumerate(segs)]
        order, plain = parsed[0][0].shape[0], parsed[0][1]
        for i, (a, _) in enumerate(parsed):
            if a.shape != parsed[0][0].shape:
                raise ValueError(f"field 'coefficients[{i}]': every segment needs {order} "
                                 "coefficients of the same dimension")
        asc = np.array([a for a, _ in parsed])  # (m, order, dim)
        trailing = () if plain else (asc.shape[2],)
        c = np.moveaxis(asc, 1, 0)[::-1].reshape((order, asc.shape[0]) + trailing)
        return _rebuild_ppoly(PPoly, c, x, True, 0)
    if kind == "bezier":
        _check_fields(doc, common | {"control_points", "weights", "segments"})
        if "segments" in doc:
            segs = doc["segments"]
            if not isinstance(segs, list) or not segs:
                raise ValueError("field 'segments': expected a non-empty array")
            knots, cps, ws = [], [], []
            p = None
            for i, s in enumerate(segs):
                if not isinstance(s, dict):
                    raise ValueError(f"field 'segments[{i}]': expected an object")
                _check_fields(s, {"interval", "control_points", "weights"})
                iv = r.numbers(r.field(s, "interval", f"segments[{i}]."), f"segments[{i}].interval")
                c, plain = r.points(r.field(s, "control_points", f"segments[{i}]."),
                                    f"segments[{i}].control_points")
                if p is None:
                    p = c.shape[0] - 1
                    knots += [iv[0]] * (p + 1)
                elif c.shape[0] - 1 != p:
                    raise ValueError(f"field 'segments[{i}]': all segments need degree {p}")
                else:
                    if iv[0] != knots[-1]:
                        raise ValueError(f"field 'segments[{i}].interval': starts at {iv[0]}, "
                                         f"not where segment {i - 1} ends ({knots[-1]})")
                    if not np.array_equal(c[0], cps[-1]):
                        raise ValueError(f"field 'segments[{i}].control_points[0]': differs "
                                         f"from the last point of segment {i - 1}")
                    knots[-p - 1:] = [iv[0]] * p
                knots += [iv[1]] * (p + 1)
                start = 0 if not cps else 1
                cps.extend(c[start:])
                if "weights" in s:
                    ws.extend(r.numbers(s["weights"], f"segments[{i}].weights")[start:])
            knots = knots
            c = np.array(cps)
            trailing = () if plain else (c.shape[1],)
            c = c.reshape((c.shape[0],) + trailing)
            if ws:
                return NURBS(np.array(knots), c, p, np.array(ws))
            return BSpline(np.array(knots), c, p)
        c, plain = r.points(r.field(doc, "control_points"), "control_points")
        p = c.shape[0] - 1
        t = np.r_[np.zeros(p + 1), np.ones(p + 1)]
        trailing = () if plain else (c.shape[1],)
        c = c.reshape((c.shape[0],) + trailing)
        if "weights" in doc:
            return NURBS(t, c, p, r.numbers(doc["weights"], "weights"))
        return BSpline(t, c, p)
    raise ValueError(f"field 'type': {kind!r} is not one of 'bspline', 'nurbs', 'bezier', 'ppoly'")
