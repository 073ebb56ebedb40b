# SPDX-License-Identifier: MIT
"""Rotations on unit quaternions (docs/rotation.md): rotation splines (slerp, squad,
Catmull-Rom, Kochanek-Bartels, step, glTF's cubic) with analytic angular velocity and
acceleration, quaternion helpers and a camera rig.

**Quaternion order: (w, x, y, z), scalar first**, as splinekit's C++ ``quaternion``. SciPy's
``scipy.spatial.transform.Rotation`` uses (x, y, z, w), scalar last: :func:`quat_from_scipy`
and :func:`quat_to_scipy` convert, and every argument that takes quaternions also takes a
``Rotation`` object (converted with ``as_quat()``, then reordered).
"""

import numbers

import numpy as np

from . import _core
from ._forms import Curve, _as_float_array

__all__ = ["RotationSpline", "rotation_spline", "CameraRig", "camera_rig", "slerp",
           "quat_from_scipy", "quat_to_scipy", "quat_from_axis_angle", "quat_to_matrix",
           "quat_from_matrix"]

_BOUNDARY = {"raise": 0, "clamp": 1, True: 2, "extrapolate": 2, "periodic": 3}
_METHODS = ("slerp", "squad", "catmull-rom", "kochanek-bartels", "step", "gltf-cubic")


def _is_scipy_rotation(obj):
    t = type(obj)
    return t.__name__ == "Rotation" and t.__module__.startswith("scipy.spatial.transform")


def quat_from_scipy(rotation):
    """The (w, x, y, z) quaternions of a scipy.spatial.transform.Rotation: shape (4,) for a
    single rotation, (n, 4) for a stack (SciPy's (x, y, z, w) rolled to scalar first)."""
    if not _is_scipy_rotation(rotation):
        raise TypeError(f"expected a scipy.spatial.transform.Rotation, got {type(rotation).__name__}")
    return np.roll(np.asarray(rotation.as_quat(), dtype=np.float64), 1, axis=-1)


def quat_to_scipy(q):
    """A scipy.spatial.transform.Rotation from (w, x, y, z) quaternions (..., 4)."""
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(np.roll(_quats(q, "q"), -1, axis=-1))


def _from_scipy_rotation(obj):
    """splinekit.from_scipy for scipy.spatial.transform: a Rotation gives its (w, x, y, z)
    quaternions, a Slerp the slerp RotationSpline of the same keys; None for anything else."""
    if _is_scipy_rotation(obj):
        return quat_from_scipy(obj)
    t = type(obj)
    if t.__name__ == "Slerp" and t.__module__.startswith("scipy.spatial.transform"):
        # Slerp keeps the keys but the last, and the rotation vectors of the steps
        from scipy.spatial.transform import Rotation

        last = obj.rotations[-1] * Rotation.from_rotvec(obj.rotvecs[-1])
        keys = np.vstack([quat_from_scipy(obj.rotations), quat_from_scipy(last)[None]])
        return RotationSpline(obj.times, keys, "slerp")
    return None


def _quats(q, name):
    """q as a float64 (..., 4) array of (w, x, y, z); a SciPy Rotation is converted."""
    if _is_scipy_rotation(q):
        return quat_from_scipy(q)
    a = _as_float_array(q, name)
    if a.ndim == 0 or a.shape[-1] != 4:
        raise ValueError(f"{name} must have a last axis of 4 (w, x, y, z), got shape {a.shape}")
    return a


def _boundary(extrapolate):
    try:
        return _BOUNDARY[extrapolate]
    except (KeyError, TypeError):
        raise ValueError(f"extrapolate = {extrapolate!r}: expected 'raise', 'clamp', True "
                         "(extrapolate) or 'periodic'") from None


def slerp(q0, q1, h):
    """Spherical linear interpolation from q0 to q1 at h (broadcast: q0, q1 (..., 4), h (...)).

    As splinekit's slerp, q0 (q0* q1)^h for unit quaternions: the great arc from q0 to q1 as
    given (no sign flip to the shorter arc; negate q1 where dot(q0, q1) < 0 for that)."""
    a, b = _quats(q0, "q0"), _quats(q1, "q1")
    h = _as_float_array(h, "h").reshape(np.shape(h))  # a scalar stays 0-d
    shape = np.broadcast_shapes(a.shape[:-1], b.shape[:-1], h.shape)
    a = np.broadcast_to(a, shape + (4,)).reshape(-1, 4)
    b = np.broadcast_to(b, shape + (4,)).reshape(-1, 4)
    h = np.broadcast_to(h, shape).reshape(-1)
    return _core.quat_slerp(np.ascontiguousarray(a), np.ascontiguousarray(b),
                            np.ascontiguousarray(h)).reshape(shape + (4,))


def quat_from_axis_angle(axis, angle):
    """Unit quaternions (..., 4) of the rotations by `angle` (radians) about `axis` (..., 3)."""
    ax = _as_float_array(axis, "axis")
    an = _as_float_array(angle, "angle").reshape(np.shape(angle))
    shape = np.broadcast_shapes(ax.shape[:-1], an.shape)
    ax = np.ascontiguousarray(np.broadcast_to(ax, shape + (3,)).reshape(-1, 3))
    an = np.ascontiguousarray(np.broadcast_to(an, shape).reshape(-1))
    return _core.quat_from_axis_angle(ax, an).reshape(shape + (4,))


def quat_to_matrix(q):
    """The rotation matrices (..., 3, 3) of quaternions (..., 4) (normalized first)."""
    a = _quats(q, "q")
    return _core.quat_to_matrix(a.reshape(-1, 4)).reshape(a.shape[:-1] + (3, 3))


def quat_from_matrix(m):
    """The unit quaternions (..., 4), w >= 0, of rotation matrices (..., 3, 3)."""
    a = _as_float_array(m, "m")
    if a.ndim < 2 or a.shape[-2:] != (3, 3):
        raise ValueError(f"m must have shape (..., 3, 3), got {a.shape}")
    return _core.quat_from_matrix(a.reshape(-1, 3, 3)).reshape(a.shape[:-2] + (4,))


def _tcb(v, n, name):
    a = _as_float_array(v, name).reshape(-1)
    if a.size == 1 and float(a[0]) == 0.0:
        return np.zeros(0)
    return a


class RotationSpline:
    """A rotation spline q(t) through keys (times[i], quaternions[i]), docs/rotation.md.

    RotationSpline(times, quaternions, method='catmull-rom', tension=0, continuity=0, bias=0,
    extrapolate='raise')

    quaternions: (n, 4) in (w, x, y, z) order, any non-zero norm, or a SciPy Rotation stack.
    Keys are normalized and flipped to the hemisphere of their predecessor (the same
    rotations). method: 'slerp', 'squad', 'catmull-rom', 'kochanek-bartels' (tension,
    continuity, bias: one value or one per key) or 'step'. extrapolate: 'raise'
    (OutOfDomainError outside [times[0], times[-1]], as SciPy's Slerp), 'clamp', True
    (continue the end pieces) or 'periodic'.
    """

    __slots__ = ("_core", "extrapolate")

    def __init__(self, times, quaternions, method="catmull-rom", tension=0.0, continuity=0.0,
                 bias=0.0, extrapolate="raise"):
        t = _as_float_array(times, "times").reshape(-1)
        q = _quats(quaternions, "quaternions")
        if q.ndim != 2:
            raise ValueError(f"quaternions must be an (n, 4) array, got shape {q.shape}")
        if method not in _METHODS[:5]:
            raise ValueError(f"method = {method!r}: expected one of {', '.join(_METHODS[:5])} "
                             "(glTF's cubic: RotationSpline.gltf_cubic)")
        n = t.size
        self._core = _core.RotationSpline(t, q, method, _tcb(tension, n, "tension"),
                                          _tcb(continuity, n, "continuity"),
                                          _tcb(bias, n, "bias"))
        _boundary(extrapolate)
        self.extrapolate = extrapolate

    @classmethod
    def gltf_cubic(cls, times, in_tangents, values, out_tangents, extrapolate="raise"):
        """glTF's CUBICSPLINE rotation: per key an in-tangent, a value and an out-tangent
        ((n, 4) each, derivatives d/dt); the cubic on the components, then normalized."""
        obj = cls.__new__(cls)
        obj._core = _core.RotationSpline.gltf_cubic(
            _as_float_array(times, "times").reshape(-1), _quats(in_tangents, "in_tangents"),
            _quats(values, "values"), _quats(out_tangents, "out_tangents"))
        _boundary(extrapolate)
        obj.extrapolate = extrapolate
        return obj

    @classmethod
    def _from_core(cls, core, extrapolate="raise"):
        obj = cls.__new__(cls)
        obj._core = core
        obj.extrapolate = extrapolate
        return obj

    def _times(self, t, extrapolate):
        ta = np.asarray(t)
        if ta.dtype.kind not in "fiub":
            raise TypeError(f"t must hold real numbers, got dtype {ta.dtype}")
        b = _boundary(self.extrapolate if extrapolate is None else extrapolate)
        return ta.shape, np.ascontiguousarray(ta, dtype=np.float64).reshape(-1), b

    def __call__(self, t, extrapolate=None):
        """The unit quaternions q(t), shape t.shape + (4,), (w, x, y, z); the keys bit for
        bit at the key times."""
        shape, tf, b = self._times(t, extrapolate)
        return self._core.eval(tf, b).reshape(shape + (4,))

    def derivative(self, t, nu=1, extrapolate=None):
        """d^nu q / dt^nu of the components (nu = 0, 1, 2; analytic), shape t.shape + (4,)."""
        if isinstance(nu, (bool, np.bool_)) or not isinstance(nu, numbers.Integral):
            raise TypeError(f"nu must be an integer, got {nu!r}")
        shape, tf, b = self._times(t, extrapolate)
        return self._core.derivative(tf, int(nu), b).reshape(shape + (4,))

    def angular_velocity(self, t, frame="world", extrapolate=None):
        """omega(t) in radians per unit of t, shape t.shape + (3,): frame 'world' (fixed axes,
        2 q' q*) or 'body' (the rotating axes, 2 q* q')."""
        shape, tf, b = self._times(t, extrapolate)
        return self._core.angular_velocity(tf, frame, b).reshape(shape + (3,))

    def angular_acceleration(self, t, frame="world", extrapolate=None):
        """d omega / dt, shape t.shape + (3,), in the world or body frame."""
        shape, tf, b = self._times(t, extrapolate)
        return self._core.angular_acceleration(tf, frame, b).reshape(shape + (3,))

    def as_matrix(self, t, extrapolate=None):
        """The rotation matrices R(t), shape t.shape + (3, 3)."""
        return quat_to_matrix(self(t, extrapolate))

    def rotations(self, t, extrapolate=None):
        """q(t) as a scipy.spatial.transform.Rotation."""
        return quat_to_scipy(self(t, extrapolate))

    def to_scipy(self):
        """scipy.spatial.transform.Slerp of a slerp spline (the same rotations; SciPy's Slerp
        has no other method)."""
        if self.method != "slerp":
            raise TypeError(f"to_scipy: SciPy has no {self.method} rotation spline (only Slerp)")
        from scipy.spatial.transform import Slerp

        return Slerp(self.times, quat_to_scipy(self.keys))

    domain = property(lambda self: self._core.domain, doc="(t_first, t_last).")
    method = property(lambda self: self._core.method, doc="The method's name.")
    times = property(lambda self: self._core.times(), doc="Key times (n,).")
    keys = property(lambda self: self._core.keys(),
                    doc="The keys (n, 4): unit, hemisphere-consistent (w, x, y, z).")
    input_keys = property(lambda self: self._core.input_keys(),
                          doc="The keys as given (not normalized), negated where keys is.")
    tension = property(lambda self: self._core.tension())
    continuity = property(lambda self: self._core.continuity())
    bias = property(lambda self: self._core.bias())
    in_tangents = property(lambda self: self._core.in_tangents(), doc="gltf-cubic only.")
    out_tangents = property(lambda self: self._core.out_tangents(), doc="gltf-cubic only.")

    def to_json(self, **meta):
        """The CLI's rotation document (docs/format.md, "Rotation documents"): keys
        [t, w, x, y, z] as given (negated where needed for one hemisphere), the method, and
        the per-key tension, continuity, bias (Kochanek-Bartels) or tangents (gltf-cubic);
        `splinekit eval` evaluates it, splinekit.from_json reads it back."""
        import json

        doc = {"version": 1, "type": "rotation_spline", "method": self.method,
               "keys": np.c_[self.times, self.input_keys].tolist()}
        if self.method == "kochanek-bartels":
            n = self.times.size
            for name in ("tension", "continuity", "bias"):
                v = getattr(self, name)
                doc[name] = (v if v.size else np.zeros(n)).tolist()
        if self.method == "gltf-cubic":
            doc["in_tangents"] = self.in_tangents.tolist()
            doc["out_tangents"] = self.out_tangents.tolist()
        if meta:
            doc["meta"] = meta
        return json.dumps(doc)

    def __reduce__(self):
        if self.method == "gltf-cubic":
            return (_rebuild_gltf_cubic, (self.times, self.in_tangents, self.input_keys,
                                          self.out_tangents, self.extrapolate))
        return (_rebuild, (self.times, self.input_keys, self.method, self.tension,
                           self.continuity, self.bias, self.extrapolate))

    def __copy__(self):
        return RotationSpline._from_core(self._core, self.extrapolate)

    def __deepcopy__(self, memo):
        f, args = self.__reduce__()
        return f(*args)

    def __repr__(self):
        lo, hi = self.domain
        return f"RotationSpline(method={self.method!r}, keys={self.times.size}, domain=[{lo!r}, {hi!r}])"


def _rebuild(times, keys, method, tension, continuity, bias, extrapolate):
    return RotationSpline(times, keys, method, tension if tension.size else 0.0,
                          continuity if continuity.size else 0.0, bias if bias.size else 0.0,
                          extrapolate)


def _rebuild_gltf_cubic(times, a, v, b, extrapolate):
    return RotationSpline.gltf_cubic(times, a, v, b, extrapolate)


def rotation_spline(times, quaternions, method="catmull-rom", tension=0.0, continuity=0.0,
                    bias=0.0, extrapolate="raise"):
    """RotationSpline(...) (the C++ name)."""
    return RotationSpline(times, quaternions, method, tension, continuity, bias, extrapolate)


class CameraRig:
    """A camera: a position curve (3-D) and a RotationSpline of the same parameter.

    rig(t) -> (positions t.shape + (3,), quaternions t.shape + (4,)). The orientation maps the
    camera's x, y, z axes to the world (from rotation-minimizing frames: x the tangent, y the
    normal, z the binormal)."""

    __slots__ = ("position", "orientation")

    def __init__(self, position, orientation):
        if not isinstance(position, Curve):
            raise TypeError("position must be a splinekit curve")
        if not isinstance(orientation, RotationSpline):
            raise TypeError("orientation must be a RotationSpline")
        self.position = position
        self.orientation = orientation

    def __call__(self, t, extrapolate=None):
        return self.position(t), self.orientation(t, extrapolate)

    def __repr__(self):
        return f"CameraRig(position={self.position!r}, orientation={self.orientation!r})"


def camera_rig(position, orientation=None, u=None, method="catmull-rom"):
    """A CameraRig: `position` (a 3-D curve) with `orientation` (a RotationSpline), or, when
    orientation is None, a rotation spline of `method` through the position curve's
    rotation-minimizing frames at the parameters u (default: 33 equal steps over its domain;
    C++ camera_rig_from_frames)."""
    if orientation is None:
        if u is None:
            lo, hi = position.domain
            u = np.linspace(lo, hi, 33)
        uf = _as_float_array(u, "u").reshape(-1)
        orientation = RotationSpline._from_core(
            _core.rotation_from_frames(position._core, uf, method))
    return CameraRig(position, orientation)


def _from_document(doc):
    """The RotationSpline of a parsed rotation document (splinekit.from_json)."""
    allowed = {"version", "type", "method", "keys", "tension", "continuity", "bias",
               "in_tangents", "out_tangents", "meta"}
    for key in doc:
        if key not in allowed:
            raise ValueError(f"unknown field '{key}' in a rotation document")

    def rows(name, width):
        v = doc.get(name)
        try:
            a = np.array(v, dtype=np.float64)
        except (TypeError, ValueError):
            a = None
        if a is None or a.ndim != 2 or a.shape[1] != width:
            raise ValueError(f"field '{name}': expected an array of rows of {width} numbers")
        return a

    method = doc.get("method")
    if method not in _METHODS:
        raise ValueError(f"field 'method': expected one of {', '.join(_METHODS)}, got {method!r}")
    keys = rows("keys", 5)
    if method == "gltf-cubic":
        return RotationSpline.gltf_cubic(keys[:, 0], rows("in_tangents", 4), keys[:, 1:],
                                         rows("out_tangents", 4))
    tcb = [np.asarray(doc.get(n, 0.0), dtype=np.float64) for n in ("tension", "continuity", "bias")]
    return RotationSpline(keys[:, 0], keys[:, 1:], method, *tcb)
