# SPDX-License-Identifier: MIT
"""CAD exchange from Python: write/read round trips through STEP, IGES and DXF are exact
(the same knots, coefficients and weights, bit for bit), SVG arcs are exact circles, and a
malformed file raises InvalidInputError naming the place."""
import numpy as np
import pytest

import splinekit


def _curves():
    rng = np.random.default_rng(5)
    t = np.r_[[0.0] * 4, np.sort(rng.uniform(0, 3, 3)), [3.0] * 4]
    b = splinekit.BSpline(t, 1e6 + rng.uniform(-5, 5, (7, 3)), 3)
    w = rng.uniform(0.3, 2.0, 7)
    n = splinekit.nurbs(t, rng.uniform(-5, 5, (7, 2)), 3, w)
    return [b, n]


@pytest.mark.parametrize("fmt", ["iges", "dxf", "step"])
def test_round_trip_is_exact(fmt):
    curves = _curves()
    text = getattr(splinekit, "write_" + fmt)(curves)
    back = getattr(splinekit, "read_" + fmt)(text)
    assert len(back) == 2
    assert isinstance(back[0], splinekit.BSpline) and isinstance(back[1], splinekit.NURBS)
    for a, b in zip(curves, back):
        assert np.array_equal(a.t, b.t)
    u = np.linspace(0, 3, 97)
    assert np.array_equal(back[0](u), curves[0](u))  # 3-D everywhere: the same bits
    if fmt != "step":  # STEP writes 2-D curves with z = 0
        assert np.array_equal(back[1](u), curves[1](u))
    else:
        assert np.array_equal(back[1](u)[:, :2], curves[1](u))
        assert np.all(back[1](u)[:, 2] == 0)


def test_svg_circle_radius_error_below_1e_15():
    (c,) = splinekit.read_svg_path("M 3 2 A 2 2 0 1 1 -1 2 A 2 2 0 1 1 3 2 Z")
    u = np.linspace(*c.domain, 2049)
    p = c(u)
    r = np.hypot(p[:, 0] - 1, p[:, 1] - 2)
    assert np.max(np.abs(r - 2) / 2) <= 1e-15  # exact representation, a few ulps of rounding


def test_malformed_input_names_the_place():
    with pytest.raises(splinekit.InvalidInputError, match="column 10: command 'L' expects a number"):
        splinekit.read_svg_path("M 1 2 L 3")
    with pytest.raises(ValueError, match="does not start with ISO-10303-21"):
        splinekit.read_step("hello")
    with pytest.raises(TypeError):
        splinekit.write_dxf([1, 2])
