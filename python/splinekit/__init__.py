# SPDX-License-Identifier: MIT
"""splinekit: splines with SciPy's names and conventions, on splinekit's C++ core.

``from splinekit import X`` replaces ``from scipy.interpolate import X`` for BSpline, PPoly,
CubicSpline, PchipInterpolator, Akima1DInterpolator, make_interp_spline and make_lsq_spline
(same signatures, values and shapes). splinekit's own families (hermite, cardinal,
catmull_rom, kochanek_bartels, nurbs, bezier, uniform_cubic) and, on every curve, geometry
(arc_length, closest_point, curvature, bounding_box, flatten, intersections), conversions
(to_ppoly, to_bspline, to_scipy), knot operations (insert_knot, refine, split, elevate,
remove_knot) and the CLI's JSON document (to_json, from_json).

>>> import numpy as np, splinekit
>>> s = splinekit.make_interp_spline([0, 1, 2, 3, 4], [0, 1, 4, 9, 16])
>>> float(s(2.5))
6.25
"""

from ._core import InvalidInputError, NumericalError, OutOfDomainError
from ._core import release_buffers
from ._core import version as __version__
from ._families import (bezier, cardinal, catmull_rom, hermite, kochanek_bartels, nurbs,
                        uniform_cubic)
from ._fitting import fit_tolerance, fit_tolerance_curve, reduce, splprep, splrep
from ._forms import NURBS, BSpline, Bezier, Curve, PPoly
from ._interp import (Akima1DInterpolator, CubicSpline, PchipInterpolator, fit_periodic,
                      interpolate_closed_curve, make_interp_spline, make_lsq_spline)
from ._exchange import (read_dxf, read_iges, read_step, read_svg, read_svg_path, write_dxf,
                        write_iges, write_step)
from ._json import from_json
from ._scipy import from_scipy
from ._smoothing import make_smoothing_spline, smoothing_curve

__all__ = [
    "BSpline", "PPoly", "NURBS", "Bezier", "Curve", "CubicSpline", "PchipInterpolator",
    "Akima1DInterpolator", "make_interp_spline", "make_lsq_spline", "hermite", "cardinal",
    "catmull_rom", "kochanek_bartels", "nurbs", "bezier", "uniform_cubic", "from_json",
    "from_scipy", "InvalidInputError", "OutOfDomainError", "NumericalError", "__version__",
    "interpolate_closed_curve", "fit_periodic", "make_smoothing_spline", "smoothing_curve",
]
__all__ += ["release_buffers"]
__all__ += ["splrep", "splprep", "fit_tolerance", "fit_tolerance_curve", "reduce"]
__all__ += ["read_step", "write_step", "read_iges", "write_iges", "read_dxf", "write_dxf",
            "read_svg", "read_svg_path"]
from ._rotation import (CameraRig, RotationSpline, camera_rig, quat_from_axis_angle,
                        quat_from_matrix, quat_from_scipy, quat_to_matrix, quat_to_scipy,
                        rotation_spline, slerp)
from ._gltf import GltfChannel, gltf_bytes, read_gltf, write_gltf
from ._cad import arc, circular_arc, ellipse, ellipse_arc, elliptic_arc, join

__all__ += ["RotationSpline", "rotation_spline", "CameraRig", "camera_rig", "slerp",
            "quat_from_scipy", "quat_to_scipy", "quat_from_axis_angle", "quat_to_matrix",
            "quat_from_matrix", "GltfChannel", "read_gltf", "write_gltf", "gltf_bytes", "join",
            "circular_arc", "arc", "ellipse", "ellipse_arc", "elliptic_arc"]
from . import surfaces  # primitives, constructions, grids of points (splinekit.surfaces.*)
from ._grids import GridSpline, RectBivariateSpline, RegularGridInterpolator, interpolate_grid
from ._surfaces import BSplineSurface, write_mesh
from .surfaces import fit_surface, interpolate_surface

__all__ += ["BSplineSurface", "surfaces", "write_mesh", "interpolate_surface", "fit_surface",
            "RectBivariateSpline", "RegularGridInterpolator", "GridSpline", "interpolate_grid"]
