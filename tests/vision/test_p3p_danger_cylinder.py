"""P3P with the optical centre on the danger cylinder (the cylinder through A, B, C perpendicular to their
plane): there (2.1) has a double root (Bondyfalat 2000, §2.1.2, the régionnement's boundary), float64
gives it only to about √ε, and Lambda Twist's degenerate conic has two coinciding lines. The fast route
must still return the true pose: the τ quadratic's discriminant at rounding level is a double root
(``_p3p_lambda_twist.DOUBLE_ROOT``), a candidate whose Newton step is not finite is retried from itself, and
an instance with a candidate the polish cannot verify is solved by the Macaulay route where that route
verifies more poses. Measured before these: the fast route found the true pose on 138 of the 300 scenes
below (PoseLib's p3p on 227), now on all."""

import numpy as np
import pytest

from symnum.vision import _p3p_distances, _p3p_lambda_twist, _p3p_single, p3p

# A, B, C with a right angle at A: the circumcircle of the triangle passes through A, and the camera at the
# origin (identity pose) lies on the cylinder, over A
TRIANGLE = np.array([[0.0, 0, 1], [-100, 0, 1], [0, 1, 1]])


def _on_cylinder(n, seed):
    """n scenes: A, B, C uniform in [-2, 2]^3, the centre on their cylinder 2..6 off the plane, a random
    rotation. Returns world points, unit bearings, R, t."""
    rng = np.random.default_rng(seed)
    world, y, rot, trans = [], [], [], []
    for _ in range(n):
        A, B, C = rng.uniform(-2, 2, (3, 3))
        u, v = B - A, C - A
        normal = np.cross(u, v)
        centre = A + (v @ v * np.cross(normal, u) + u @ u * np.cross(v, normal)) / (2 * normal @ normal)
        radius, axis = np.linalg.norm(A - centre), normal / np.linalg.norm(normal)
        e1 = (A - centre) / radius
        angle = rng.uniform(0, 2 * np.pi)
        on_circle = centre + radius * (np.cos(angle) * e1 + np.sin(angle) * np.cross(axis, e1))
        camera = on_circle + rng.uniform(2, 6) * rng.choice([-1, 1]) * axis
        Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        Q *= np.sign(np.linalg.det(Q))
        points = np.array([A, B, C])
        rays = (points - camera) @ Q.T
        world.append(points), y.append(rays / np.linalg.norm(rays, axis=1, keepdims=True))
        rot.append(Q), trans.append(-Q @ camera)
    return (np.array(v) for v in (world, y, rot, trans))


def _pose_error(out, R, t):
    """Per scene, the distance of the nearest valid pose to (R, t) (inf if none)."""
    err = np.abs(out[0] - R[:, None]).max(axis=(-2, -1)) + np.abs(out[1] - t[:, None]).max(axis=-1)
    return np.where(out[2], err, np.inf).min(axis=-1)


@pytest.mark.parametrize("method", ["fast", "macaulay"])
def test_the_identity_pose_over_a_right_angle_is_found(method):
    y = TRIANGLE / np.linalg.norm(TRIANGLE, axis=1, keepdims=True)
    out = p3p.poses(TRIANGLE, y, method=method)
    assert out.mask.sum() >= 1
    # a double root: √ε-accurate (the Macaulay route's and PoseLib's are 1.2e-6 and 1.7e-6 off)
    err = _pose_error(tuple(v[None] for v in out[:3]), np.eye(3)[None], np.zeros((1, 3)))
    assert err[0] <= 1e-5
    assert (out.residual[out.mask] <= 1e-9).all()
    batched = p3p.poses(TRIANGLE[None], y[None], method=method)
    for single, batch in zip(out[:3], batched[:3], strict=True):
        np.testing.assert_array_equal(single, batch[0])


def test_the_distances_of_the_double_root_are_found():
    y = TRIANGLE / np.linalg.norm(TRIANGLE, axis=1, keepdims=True)
    a, b, c = (np.linalg.norm(TRIANGLE[i] - TRIANGLE[j]) for i, j in ((1, 2), (0, 2), (0, 1)))
    angles = (np.arccos(y[i] @ y[j]) for i, j in ((1, 2), (0, 2), (0, 1)))
    out = p3p.distances(a, b, c, *angles)
    true = np.linalg.norm(TRIANGLE, axis=1)  # the centre at the origin
    err = np.abs(out.x - true).max(axis=-1) / true.max()
    assert np.where(out.mask, err, np.inf).min() <= 1e-5


def test_every_random_pose_on_the_cylinder_is_found_and_single_calls_agree():
    world, y, R, t = _on_cylinder(300, 0)
    for method in ("fast", "macaulay"):
        assert (_pose_error(p3p.poses(world, y, method=method), R, t) <= 1e-4).all(), method
    batched = p3p.poses(world, y)
    for k in range(40):
        single = p3p.poses(world[k], y[k])
        for s, b in zip(single[:3], batched[:3], strict=True):
            np.testing.assert_array_equal(s, b[k])


@pytest.mark.parametrize("method", ["fast", "macaulay"])
def test_an_instance_does_not_depend_on_its_batch(method):
    """Bit for bit, an instance solved alone or among others: np.linalg.eig returns real arrays where
    every eigenvalue of the batch is real, and the Macaulay route's complex arithmetic on them differed
    from real arithmetic in the last bits, which a double root amplified to 1e-8."""
    world, y, _, _ = _on_cylinder(40, 0)
    batched = p3p.poses(world, y, method=method)
    for k in range(40):
        alone = p3p.poses(world[k : k + 1], y[k : k + 1], method=method)
        for s, b in zip(alone[:3], batched[:3], strict=True):
            np.testing.assert_array_equal(s[0], b[k])


@pytest.mark.parametrize("factor", [0.95, 1.05])
def test_the_double_root_threshold_on_both_paths(factor):
    """τ² + b τ + c with b² − 4c = −factor · DOUBLE_ROOT · (b² + 4|c|): a double root just inside the
    threshold, complex just outside; the scalar twin (_p3p_single) decides as the batched one."""
    b = np.array([-0.02828, 3.0, 1.0, -7.5])
    c0 = b * b / 4  # the exact double root's c (b² = 4c, so b² + 4|c| = 2b²)
    c = c0 + factor * _p3p_lambda_twist.DOUBLE_ROOT * (2 * b * b) / 4
    tau = _p3p_lambda_twist._quadratic_roots(b, c)
    if factor < 1:
        np.testing.assert_allclose(tau, np.broadcast_to(-b / 2, tau.shape), rtol=1e-9)
    else:
        assert np.isnan(tau).all()
    scalar = np.array([_p3p_single._quadratic_roots(u, v) for u, v in zip(b, c, strict=True)]).T
    np.testing.assert_array_equal(scalar, tau)


def test_the_scalar_quadratic_is_the_batched_one():
    rng = np.random.default_rng(2)
    b, c = rng.normal(size=(2, 2000)) * rng.choice([1e-3, 1, 1e3], (2, 2000))
    b[:500] = 2 * np.sqrt(np.abs(c[:500])) * np.sign(b[:500])  # near double roots
    scalar = np.array([_p3p_single._quadratic_roots(u, v) for u, v in zip(b, c, strict=True)]).T
    np.testing.assert_array_equal(scalar, _p3p_lambda_twist._quadratic_roots(b, c))


def test_an_instance_takes_the_macaulay_roots_only_where_they_verify_more(monkeypatch):
    """_p3p_distances._rescue: of the lost instances 0 and 1, 0 has two fast roots and one from the
    Macaulay route (kept), 1 has one fast root and two from it (taken); instance 2 is not lost."""
    fast = (np.array([0, 0, 1, 2]), *np.array([[1.0, 2, 3, 4]] * 3), np.zeros(4))
    other = (np.array([0, 1, 1]), *np.array([[5.0, 6, 7]] * 3), np.zeros(3))  # instances of `lost`
    monkeypatch.setattr(_p3p_distances, "_macaulay_roots", lambda vals, ok: other)
    vals, ok = [np.ones(3)] * 6, np.ones(3, dtype=bool)
    inst, l1, *_ = _p3p_distances._rescue(fast, np.array([0, 1]), vals, ok, 1e-10)
    kept = sorted(zip(inst.tolist(), l1.tolist(), strict=True))
    assert kept == [(0, 1.0), (0, 2.0), (1, 6.0), (1, 7.0), (2, 4.0)]
