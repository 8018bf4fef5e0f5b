"""Property tests of :mod:`symnum.vision.p3p` (Bondyfalat 2000 §2.1) on the hard inputs.

Scenes: generic, nearly collinear world points, world points nearly coplanar with the optical centre
(coplanar rays: the Macaulay denominator 1 − p² − q² − r² + 2pqr vanishes), far points (depth ≫ size),
tiny and huge scales. The property: every pose with ``mask`` True satisfies the constraints to the stated
tolerance, every masked-out slot says why, and a well-conditioned true pose is found.
"""

import numpy as np
from hypothesis import assume, given
from hypothesis import strategies as st

from symnum.vision import p3p

SCENES = ("generic", "collinear", "coplanar_rays", "far", "scaled", "offset")


def _rotation(rng):
    q = rng.standard_normal(4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


@st.composite
def scenes(draw):
    """(world points, bearings, R, t, kind): camera-frame points built first, then moved to the world."""
    kind = draw(st.sampled_from(SCENES))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    eps = 10.0 ** -draw(st.integers(2, 14))
    cam = np.concatenate([rng.uniform(-1, 1, (3, 2)), np.ones((3, 1))], axis=1) * rng.uniform(0.5, 5, (3, 1))
    if kind == "collinear":
        cam[2] = cam[0] + rng.uniform(-2, 2) * (cam[1] - cam[0]) + eps * rng.standard_normal(3)
    elif kind == "coplanar_rays":
        normal = np.cross(cam[0], cam[1])
        normal /= np.linalg.norm(normal)
        cam[2] = rng.uniform(-1, 1) * cam[0] + rng.uniform(0.2, 1) * cam[1]
        cam[2] += eps * np.linalg.norm(cam[2]) * normal
    elif kind == "far":
        cam[:, 2] += 10.0 ** draw(st.integers(2, 7))
    elif kind == "scaled":
        cam *= 10.0 ** draw(st.integers(-6, 6))
    offset = 10.0 ** draw(st.integers(2, 9)) if kind == "offset" else 1.0  # world origin far away
    assume(np.all(cam[:, 2] > 0))
    R, t = _rotation(rng), rng.uniform(-5, 5, 3) * np.linalg.norm(cam, axis=1).mean() * offset
    world = (cam - t) @ R  # X = Rᵀ (x − t), rows
    y = cam / np.linalg.norm(cam, axis=1, keepdims=True)
    return world, y, R, t, kind


def _found(Rs, ts, mask, R, t):
    scale = max(np.linalg.norm(t), 1e-300)
    close = (np.abs(Rs - R).max(axis=(-2, -1)) < 1e-6) & (np.linalg.norm(ts - t, axis=-1) < 1e-6 * scale)
    return bool((mask & close).any())


@given(scenes(), st.sampled_from(p3p.METHODS))
def test_valid_poses_satisfy_the_constraints(scene, method):
    world, y, R, t, kind = scene
    out = p3p.poses(world, y, method=method)
    Rs, ts, mask = out
    viol = p3p.pose_residuals(Rs, ts, world, y)
    assert np.all(viol[mask] <= 1e-9), (kind, viol[mask])
    # the stated residual bounds the violation, up to the rounding of R X_i + t
    # (symnum.vision._p3p_poses._pose_and_bound)
    assert np.all(out.residual[mask] >= viol[mask] - 1e-13)
    assert np.all(np.isnan(Rs[~mask])) and np.all(np.isnan(ts[~mask]))
    assert all(str(why) == "" for why in out.reason[mask])
    assert all(str(why) != "" for why in out.reason[~mask])
    if kind == "generic" or (kind == "offset" and p3p.REASONS[p3p.UNVERIFIABLE] not in out.reason):
        assert _found(Rs, ts, mask, R, t), (out.reason, viol)


@given(scenes(), st.sampled_from(p3p.METHODS))
def test_valid_distances_satisfy_system_2_1(scene, method):
    world, y, _, _, kind = scene
    d = world[[1, 0, 0]] - world[[2, 2, 1]]
    a, b, c = np.linalg.norm(d, axis=1)
    cosines = y[[1, 0, 0]] @ np.zeros(3) + np.sum(y[[1, 0, 0]] * y[[2, 2, 1]], axis=1)
    alpha, beta, gamma = np.arccos(np.clip(cosines, -1, 1))
    out = p3p.distances(a, b, c, alpha, beta, gamma, method=method)
    x, mask = out
    res = p3p.residuals(x, a, b, c, alpha, beta, gamma)
    assert np.all(res[mask] <= 1e-10), (kind, res[mask])
    assert np.all(x[mask] > 0)
    assert all(str(why) != "" for why in out.reason[~mask])


def test_fast_poses_far_from_the_world_origin_are_not_accepted_unchecked():
    """Found: with the world origin 1e8 from the points, the fast path accepted 29 502 of 33 834 poses whose
    violation was up to 1.5e-5 > tol = 1e-9: its cheap bound left out the rounding of R X_i + t. Now that
    rounding is part of the bound, and what float64 cannot check to `tol` is masked with its reason."""
    world, y, R, t = p3p.random_instances(2000, 3)
    for offset in (1e4, 1e6, 1e8):
        shift = offset * np.array([1.0, -0.7, 0.4])
        out = p3p.poses(world + shift, y)
        Rs, ts, mask = out
        viol = p3p.pose_residuals(Rs, ts, (world + shift)[:, None], y[:, None])
        assert np.all(viol[mask] <= 1e-9)
        lost = ~mask.any(axis=1)
        assert all(p3p.REASONS[p3p.UNVERIFIABLE] in why for why in out.reason[lost])
        if offset == 1e4:
            assert mask.any(axis=1).mean() > 0.999
