# SPDX-License-Identifier: MIT
"""Rotation splines from Python: unit norm, keys exact, closed forms (constant angular velocity
about one axis), SciPy's Rotation and Slerp as independent references, analytic derivatives
against central differences, the camera rig's frames, pickling and errors."""
import copy
import pickle

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

import splinekit as sk
from conftest import cli as _cli

METHODS = ["slerp", "squad", "catmull-rom", "kochanek-bartels", "step"]


def random_keys(rng, n, t0=0.0):
    t = t0 + np.cumsum(rng.uniform(0.2, 1.5, n))
    q = rng.normal(size=(n, 4)) * rng.uniform(0.5, 3.0, (n, 1))  # any non-zero norm
    return t, q


def same_rotation(a, b):
    """a and b as rotations: q and -q are the same rotation; the sign of the larger |dot|."""
    s = np.sign(np.sum(a * b, axis=-1, keepdims=True))
    return np.max(np.abs(a - s * b))


@pytest.mark.parametrize("method", METHODS)
def test_unit_norm_and_keys_exact(rng, method):
    for trial in range(10):
        t, q = random_keys(rng, 7, t0=1e6 if trial % 2 else 0.0)
        r = sk.RotationSpline(t, q, method, tension=0.3 if method == "kochanek-bartels" else 0.0)
        u = np.linspace(t[0], t[-1], 301)
        v = r(u)
        assert v.shape == (301, 4)
        # unit norm to 1e-15 (the C++ contract: a few ulps; 1e-15 is 4.5 ulps of 1)
        assert np.max(np.abs(np.linalg.norm(v, axis=1) - 1)) <= 1e-15
        # the keys bit for bit at the key times
        assert np.array_equal(r(t), r.keys)
        # keys: the inputs normalized, each the input or its negation (hemisphere-consistent)
        qn = q / np.linalg.norm(q, axis=1, keepdims=True)
        assert same_rotation(r.keys, qn) <= 2e-16 * 4
        assert np.all(np.sum(r.keys[1:] * r.keys[:-1], axis=1) >= 0)


def test_shapes_and_scalar():
    r = sk.RotationSpline([0, 1, 2], [[1, 0, 0, 0], [0, 0, 0, 1], [0, 1, 0, 0]], "squad")
    assert r(0.5).shape == (4,)
    assert r(np.zeros((2, 3))).shape == (2, 3, 4)
    assert r.angular_velocity(np.zeros((5, 1))).shape == (5, 1, 3)
    assert r.as_matrix([0.1, 0.2]).shape == (2, 3, 3)


@pytest.mark.parametrize("method", ["slerp", "squad", "catmull-rom", "kochanek-bartels"])
def test_constant_angular_velocity_about_one_axis(method):
    # evenly spaced rotations about one axis: q_i = exp(theta_i / 2 axis), theta_i = w t_i;
    # every method gives the uniform rotation: omega = w axis everywhere, acceleration 0
    axis = np.array([1.0, -2.0, 0.5]) / np.linalg.norm([1.0, -2.0, 0.5])
    w, h = 0.7, 0.25
    t = 3.0 + h * np.arange(9)
    q = sk.quat_from_axis_angle(axis, w * t)
    r = sk.RotationSpline(t, q, method)
    u = np.linspace(t[0], t[-1], 97)
    om = r.angular_velocity(u)
    # 1e-13: omega from the analytic jets of exp/log, a few hundred ulps of w through the
    # cumulative products
    assert np.max(np.abs(om - w * axis)) <= 1e-13
    assert np.max(np.abs(r.angular_velocity(u, frame="body") - w * axis)) <= 1e-13
    assert np.max(np.abs(r.angular_acceleration(u))) <= 1e-12
    # and the value is the closed form itself
    assert same_rotation(r(u), sk.quat_from_axis_angle(axis, w * u)) <= 1e-14


def test_slerp_against_scipy(rng):
    for trial in range(20):
        t, q = random_keys(rng, 6)
        r = sk.RotationSpline(t, q, "slerp")
        ref = Slerp(t, sk.quat_to_scipy(q))
        u = np.sort(rng.uniform(t[0], t[-1], 200))
        # SciPy composes rotation vectors (its own formulas): equal to 1e-14 as rotations
        assert same_rotation(r(u), sk.quat_from_scipy(ref(u))) <= 1e-14
        assert np.max(np.abs(r.as_matrix(u) - ref(u).as_matrix())) <= 1e-14
        # the angular velocity of a slerp piece: the step's rotation vector over its duration
        steps = (ref.rotations.inv() * Rotation.from_quat(np.roll(r.keys[1:], -1, 1))).as_rotvec()
        i = np.searchsorted(t, u, side="right") - 1
        i = np.minimum(i, len(t) - 2)
        body = steps[i] / np.diff(t)[i, None]
        assert np.max(np.abs(r.angular_velocity(u, frame="body") - body)) <= 1e-12
    # to_scipy / from_scipy of the Slerp object
    back = sk.from_scipy(r.to_scipy())
    assert back.method == "slerp"
    assert same_rotation(back(u), r(u)) <= 1e-14


def test_scipy_rotation_conversions(rng):
    rot = Rotation.random(50, random_state=7)
    q = sk.quat_from_scipy(rot)
    assert np.array_equal(q[:, 0], rot.as_quat()[:, 3])  # scalar first: w = SciPy's last
    assert np.array_equal(q[:, 1:], rot.as_quat()[:, :3])
    assert np.array_equal(sk.from_scipy(rot), q)
    # SciPy normalizes what it is given (one rounding of a unit quaternion: 2 ulps)
    assert np.max(np.abs(sk.quat_to_scipy(q).as_quat() - rot.as_quat())) <= 4.5e-16
    # the matrices: SciPy's as_matrix is the independent reference (1e-15: a few ulps of 1)
    assert np.max(np.abs(sk.quat_to_matrix(q) - rot.as_matrix())) <= 1e-15
    assert same_rotation(sk.quat_from_matrix(rot.as_matrix()), q) <= 1e-15
    # axis-angle against SciPy's rotation vectors
    rv = rot.as_rotvec()
    ang = np.linalg.norm(rv, axis=1)
    assert same_rotation(sk.quat_from_axis_angle(rv / ang[:, None], ang), q) <= 1e-15
    # a Rotation stack is accepted wherever quaternions are
    r = sk.RotationSpline(np.arange(50.0), rot, "catmull-rom")
    assert same_rotation(r.keys, q) <= 4.5e-16  # normalized again: 2 ulps


def test_slerp_function():
    a = sk.quat_from_axis_angle([0, 0, 1], 0.0)
    b = sk.quat_from_axis_angle([0, 0, 1], 1.2)
    h = np.linspace(0, 1, 11)
    got = sk.slerp(a, b, h)
    assert got.shape == (11, 4)
    assert same_rotation(got, sk.quat_from_axis_angle([0, 0, 1], 1.2 * h)) <= 1e-15
    # scalars in, one quaternion out; arrays broadcast
    assert sk.slerp(a, b, 0.5).shape == (4,) and sk.quat_from_axis_angle([1, 0, 0], 0.1).shape == (4,)
    assert sk.slerp(np.stack([a, b]), b, [[0.5], [0.25]]).shape == (2, 2, 4)


@pytest.mark.parametrize("method", ["squad", "catmull-rom", "kochanek-bartels"])
def test_derivatives_against_central_differences(rng, method):
    t, q = random_keys(rng, 6)
    r = sk.RotationSpline(t, q, method, tension=[0.2, -0.3, 0.1, 0.4, 0, 0.2],
                          bias=0.1 if method == "kochanek-bartels" else 0.0)
    # strictly inside the pieces (the derivatives are one-sided at the keys)
    u = (t[:-1] + np.diff(t) * 0.37)
    e = 1e-5
    fd1 = (r(u + e) - r(u - e)) / (2 * e)
    fd2 = (r(u + e) - 2 * r(u) + r(u - e)) / e**2
    # central differences: O(e^2) truncation, O(eps / e) and O(eps / e^2) rounding
    assert np.max(np.abs(r.derivative(u, 1) - fd1)) <= 1e-8
    assert np.max(np.abs(r.derivative(u, 2) - fd2)) <= 1e-4
    # omega = 2 q' q* (world) and 2 q* q' (body), from the component derivatives
    qv, dq = r(u), r.derivative(u, 1)
    conj = qv * [1, -1, -1, -1]

    def mul(a, b):
        w1, x1, y1, z1 = np.moveaxis(a, -1, 0)
        w2, x2, y2, z2 = np.moveaxis(b, -1, 0)
        return np.stack([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                         w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2], -1)

    assert np.max(np.abs(2 * mul(dq, conj)[:, 1:] - r.angular_velocity(u))) <= 1e-12
    assert np.max(np.abs(2 * mul(conj, dq)[:, 1:] - r.angular_velocity(u, "body"))) <= 1e-12
    # body = R^T world
    R = r.as_matrix(u)
    assert np.max(np.abs(np.einsum("nji,nj->ni", R, r.angular_acceleration(u))
                         - r.angular_acceleration(u, "body"))) <= 1e-10


def test_boundary_policies():
    r = sk.RotationSpline([0, 1, 2], [[1, 0, 0, 0], [0, 0, 0, 1], [0, 1, 0, 0]], "slerp")
    with pytest.raises(sk.OutOfDomainError):
        r(2.5)
    assert np.array_equal(r(2.5, extrapolate="clamp"), r(2.0))
    assert same_rotation(r(2.5, extrapolate="periodic"), r(0.5)) <= 1e-15
    with pytest.raises(ValueError, match="extrapolate"):
        r(0.5, extrapolate="sideways")


def test_pickle_copy_bit_identical(rng):
    t, q = random_keys(rng, 5)
    u = np.linspace(t[0], t[-1], 33)
    for method in METHODS:
        r = sk.RotationSpline(t, q, method, tension=[0.1, 0.2, 0.3, 0.4, 0.5])
        for back in (pickle.loads(pickle.dumps(r)), copy.deepcopy(r), copy.copy(r)):
            assert back.method == r.method
            assert np.array_equal(back(u), r(u))
    g = sk.RotationSpline.gltf_cubic([0, 1], np.zeros((2, 4)), [[1, 0, 0, 0], [0, 1, 0, 0]],
                                     np.zeros((2, 4)))
    assert np.array_equal(pickle.loads(pickle.dumps(g))(u / u[-1]), g(u / u[-1]))


def test_camera_rig_from_frames():
    # a helix: the rig's orientation maps the camera's x axis to the unit tangent at the
    # frame samples (the keys), and is a unit quaternion in between
    s = np.linspace(0, 4 * np.pi, 40)
    path = sk.make_interp_spline(s, np.c_[np.cos(s), np.sin(s), 0.3 * s])
    u = np.linspace(0, 4 * np.pi, 25)
    rig = sk.camera_rig(path, u=u)
    pos, ori = rig(u)
    assert np.array_equal(pos, path(u))
    d = path(u, 1)
    tangent = d / np.linalg.norm(d, axis=1, keepdims=True)
    x_axis = sk.quat_to_matrix(ori)[:, :, 0]
    assert np.max(np.abs(x_axis - tangent)) <= 1e-12  # from_matrix of an orthonormal frame
    mid = (u[:-1] + u[1:]) / 2
    assert np.max(np.abs(np.linalg.norm(rig.orientation(mid), axis=1) - 1)) <= 1e-15
    # a rig of a given orientation
    r = sk.RotationSpline(u, ori, "squad")
    assert sk.CameraRig(path, r).orientation is r


def test_errors_name_the_value():
    with pytest.raises(sk.InvalidInputError, match=r"keys\[1\]"):
        sk.RotationSpline([0, 1, 2], [[1, 0, 0, 0], [0, 0, 0, 0], [0, 1, 0, 0]], "slerp")
    with pytest.raises(sk.InvalidInputError, match=r"t\[2\]"):
        sk.RotationSpline([0, 1, 1], [[1, 0, 0, 0], [0, 0, 0, 1], [0, 1, 0, 0]], "slerp")
    with pytest.raises(ValueError, match="method"):
        sk.RotationSpline([0, 1], [[1, 0, 0, 0], [0, 0, 0, 1]], "bezier")
    with pytest.raises(ValueError, match="last axis of 4"):
        sk.RotationSpline([0, 1], [[1, 0, 0], [0, 0, 1]], "slerp")
    with pytest.raises(sk.InvalidInputError, match="frame"):
        sk.RotationSpline([0, 1], [[1, 0, 0, 0], [0, 0, 0, 1]], "slerp").angular_velocity(
            0.5, frame="camera")
    with pytest.raises(sk.InvalidInputError):
        sk.RotationSpline([0, 1], [[1, 0, 0, 0], [np.nan, 0, 0, 1]], "slerp")


def test_json_rotation_document_round_trip(rng):
    t, q = random_keys(rng, 5)
    u = np.linspace(t[0], t[-1], 41)
    for method in METHODS:
        r = sk.RotationSpline(t, q, method, tension=[0.1, -0.2, 0.3, 0, 0.5], bias=0.2)
        back = sk.from_json(r.to_json())
        assert isinstance(back, sk.RotationSpline) and back.method == method
        assert np.array_equal(back(u), r(u))  # the same doubles in the document (repr)
    g = sk.RotationSpline.gltf_cubic([0, 1], np.zeros((2, 4)), [[1, 0, 0, 0], [0, 1, 0, 0]],
                                     np.ones((2, 4)))
    assert np.array_equal(sk.from_json(g.to_json())(u / u[-1]), g(u / u[-1]))
    with pytest.raises(ValueError, match="method"):
        sk.from_json('{"version": 1, "type": "rotation_spline", "method": "x", "keys": []}')




@pytest.mark.skipif(_cli() is None, reason="the CLI is not built (set SPLINEKIT_CLI)")
def test_cli_evaluates_python_rotation_documents_identically(rng, tmp_path):
    import subprocess

    t, q = random_keys(rng, 5)
    u = np.linspace(t[0], t[-1], 23)
    for method in ["slerp", "squad", "catmull-rom", "kochanek-bartels"]:
        r = sk.RotationSpline(t, q, method, tension=0.25)
        f = tmp_path / f"{method}.json"
        f.write_text(r.to_json())
        out = subprocess.run([_cli(), "eval", str(f), "--at=" + ",".join(repr(v) for v in u),
                              "--format", "csv"], capture_output=True, text=True, check=True).stdout
        rows = [ln for ln in out.strip().splitlines() if ln and not ln[0].isalpha()]
        got = np.array([[float(v) for v in ln.split(",")] for ln in rows])
        # the same C++ code on the same doubles, printed as shortest round-trip text
        assert np.array_equal(got[:, -4:], r(u)), method
