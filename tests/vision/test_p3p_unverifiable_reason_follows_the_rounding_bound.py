"""The reason "world points too far from their origin" of P3P (Bondyfalat 2000, §2.1) is given exactly
where float64 cannot check a pose to `tol`, for both methods, one instance or a batch.

:func:`symnum.vision.p3p.pose_residuals` evaluates R X_i + t in float64: each component is within
3ε (|X_i| + |t|), so the reprojection |unit(R X_i + t) − y_i| carries a rounding of up to
ROUNDING_FACTOR · ε (|X|∞ + |t|∞) / min λ_i (``_p3p_poses._rounding_bound``). Points 2.5–3.6 cm in
front of the camera, in a world frame whose origin is 0, 1, 10 or 100 km away (geographic coordinates):
the bound crosses the default tol = 1e-9 between 1 km (≈ 3e-10) and 10 km (≈ 3e-9), and each method gives
the reason on that side only (centring the world coordinates, as the reason advises, removes it).
"""

import numpy as np
import pytest

from symnum.vision import p3p
from symnum.vision._p3p_common import EPS, ROUNDING_FACTOR

CAM = np.array([[0.0, 0.0, 0.03], [0.01, 0.0, 0.035], [0.0, 0.012, 0.025]])  # camera frame, metres
DIRECTION = np.array([0.6, -0.8, 0.0])  # where the world origin is (a unit vector)
TOL = 1e-9


def _bound(offset):
    """The rounding bound at the true pose R = I, t = −offset · DIRECTION."""
    world = CAM + offset * DIRECTION
    size = np.abs(world).max() + np.abs(offset * DIRECTION).max()
    return ROUNDING_FACTOR * EPS * size / np.linalg.norm(CAM, axis=1).min()


def test_the_offsets_bracket_the_tolerance():
    assert _bound(0.0) < _bound(1e3) < TOL / 3
    assert 2 * TOL < _bound(1e4) < _bound(1e5)


@pytest.mark.parametrize("method", p3p.METHODS)
@pytest.mark.parametrize("batch", [(), (2,)])
@pytest.mark.parametrize("offset", [0.0, 1e3, 1e4, 1e5])
def test_the_reason_is_given_where_the_rounding_exceeds_tol(method, batch, offset):
    world = np.broadcast_to(CAM + offset * DIRECTION, batch + (3, 3))
    y = np.broadcast_to(CAM / np.linalg.norm(CAM, axis=1, keepdims=True), batch + (3, 3))
    result = p3p.poses(world, y, method=method, tol=TOL)
    expected = p3p.UNVERIFIABLE if _bound(offset) > TOL else p3p.NO_MORE
    assert np.all(result.code == expected)
    # the poses themselves are still found (2 real positive solutions, the true one among them)
    assert np.all(result.mask.sum(axis=-1) == 2)
    err = np.where(result.mask, np.abs(result.R - np.eye(3)).max(axis=(-2, -1)), np.inf)
    assert np.all(err.min(axis=-1) < 1e-9)
