# SPDX-License-Identifier: MIT
"""CAD curve exchange (docs/exchange.md): B-spline and NURBS curves to and from STEP, IGES and
DXF text, and SVG path import. Readers return a list of BSpline / NURBS objects (one per
curve in the file, in its order); writers take a list of BSpline, NURBS or PPoly objects (a
PPoly as its exact B-spline form) and return the file's text. Malformed files raise
InvalidInputError (a ValueError) naming the entity, line, record or column."""

from . import _core
from ._forms import _wrap

__all__ = ["read_step", "write_step", "read_iges", "write_iges", "read_dxf", "write_dxf",
           "read_svg", "read_svg_path"]


def _text(text):
    if isinstance(text, (bytes, bytearray)):
        return text.decode("latin-1")
    if not isinstance(text, str):
        raise TypeError(f"expected the file's text (str or bytes), got {type(text).__name__}")
    return text


def _read(fmt, text):
    return [_wrap(c) for c in _core.read_exchange(fmt, _text(text))]


def _write(fmt, curves):
    try:
        cores = [c._core for c in curves]
    except AttributeError:
        raise TypeError("write_* takes a list of splinekit curves (BSpline, NURBS, PPoly)") from None
    return _core.write_exchange(fmt, cores)


def read_step(text):
    """The B-spline curves of a STEP (ISO 10303-21) file's text."""
    return _read("step", text)


def write_step(curves):
    """An AP214 STEP file with the curves (2-D curves as 3-D with z = 0)."""
    return _write("step", curves)


def read_iges(text):
    """The entity-126 curves of an IGES file's text."""
    return _read("iges", text)


def write_iges(curves):
    """An IGES 5.3 file with one entity 126 per curve."""
    return _write("iges", curves)


def read_dxf(text):
    """The SPLINE entities of a DXF file's text."""
    return _read("dxf", text)


def write_dxf(curves):
    """A minimal R2000 DXF file with one SPLINE per curve."""
    return _write("dxf", curves)


def read_svg(text):
    """The curves of every <path> of an SVG file's text (one per subpath)."""
    return _read("svg", text)


def read_svg_path(d):
    """The curves of an SVG path's d attribute (one per subpath; arcs exact as NURBS)."""
    return _read("svg-path", d)
