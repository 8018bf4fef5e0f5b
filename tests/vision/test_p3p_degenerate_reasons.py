"""P3P on degenerate and unusual input (Bondyfalat 2000, §2.1, system (2.1)): each degenerate case is
rejected with its own reason, the degeneracy tests do not depend on the unit of length, exact or
integer input gives the float answer, and a pose that puts a point behind the camera is a violation."""

from fractions import Fraction

import numpy as np
import pytest

from symnum.vision import p3p

ILL_POSED = p3p.REASONS[3]
COLLINEAR = p3p.REASONS[4]
# Table 2.1's first set (a, b, c, α, β, γ) in degrees: two real positive solutions
SET1 = (150, 140, 170, 30, 30, 45)


def _instance():
    world, y, _, _ = p3p.random_instances(1, 3)
    return world[0], y[0]


@pytest.mark.parametrize("method", p3p.METHODS)
@pytest.mark.parametrize("pair", [(0, 1), (0, 2), (1, 2)])
def test_each_pair_of_parallel_bearings_is_ill_posed(method, pair):
    world, y = _instance()
    assert p3p.poses(world, y, method=method).mask.any()
    y = y.copy()
    y[pair[1]] = y[pair[0]]
    result = p3p.poses(world, y, method=method)
    assert not result.mask.any()
    assert set(result.reason.tolist()) == {ILL_POSED}


@pytest.mark.parametrize("method", p3p.METHODS)
@pytest.mark.parametrize("pair", [(0, 1), (0, 2), (1, 2)])
def test_exactly_parallel_unit_bearings_are_ill_posed(method, pair):
    """Two bearings (0, 0, 1): their cosine is exactly 1 (no rounding past it), still ill-posed."""
    world = np.array([[0.0, 0, 5], [1, 0, 6], [0, 1, 4]])
    y = world / np.linalg.norm(world, axis=1, keepdims=True)
    y[list(pair)] = [0.0, 0.0, 1.0]
    result = p3p.poses(world, y, method=method)
    assert not result.mask.any()
    assert set(result.reason.tolist()) == {ILL_POSED}


@pytest.mark.parametrize("method", p3p.METHODS)
@pytest.mark.parametrize("unit", [1e-3, 1.0, 1e3])
def test_nearly_collinear_points_are_collinear_in_every_unit(method, unit):
    """Relative area |d12 × d13|² / max side⁴ = 1e-24 (below the 1e-20 of the test) in mm, m or km."""
    world = unit * (np.array([[0.0, 0, 0], [1, 0, 0], [2, 1e-12, 0]]) + [0.3, 0.2, 5.0])
    y = world / np.linalg.norm(world, axis=1, keepdims=True)  # the identity pose
    result = p3p.poses(world, y, method=method)
    assert not result.mask.any()
    assert set(result.reason.tolist()) == {COLLINEAR}


@pytest.mark.parametrize("method", p3p.METHODS)
@pytest.mark.parametrize("unit", [1e-3, 1.0, 1e3])
def test_a_proper_triangle_is_solved_in_every_unit(method, unit):
    world = unit * np.array([[0.0, 0, 5], [1, 0, 6], [0, 1, 4]])
    y = world / np.linalg.norm(world, axis=1, keepdims=True)
    R, t, mask = p3p.poses(world, y, method=method)
    err = np.where(mask, np.abs(R - np.eye(3)).max(axis=(-2, -1)), np.inf)
    assert err.min() < 1e-9
    assert np.abs(t[np.argmin(err)]).max() < 1e-9 * unit


@pytest.mark.parametrize("method", p3p.METHODS)
def test_fractions_and_integers_give_the_float_roots(method):
    a, b, c, *angles = SET1
    alpha, beta, gamma = np.radians(angles)
    x, mask = p3p.distances(float(a), float(b), float(c), alpha, beta, gamma, method=method)
    exact = p3p.distances(Fraction(a), Fraction(b), Fraction(c), alpha, beta, gamma, method=method)
    integer = p3p.distances(a, b, c, alpha, beta, gamma, method=method)
    assert mask.sum() == 2
    for other in (exact, integer):
        assert np.array_equal(other[1], mask)
        assert np.allclose(other[0][mask], x[mask], rtol=1e-12)


@pytest.mark.parametrize("method", p3p.METHODS)
def test_integer_sides_whose_squares_overflow_int64(method):
    """Sides of 4·10⁹ (a² > 2⁶³) as Python or NumPy integers: the roots scale with the sides."""
    scale = 4 * 10**9 // 200
    a, b, c, *angles = SET1
    alpha, beta, gamma = np.radians(angles)
    x, mask = p3p.distances(a, b, c, alpha, beta, gamma, method=method)
    big = np.array([a, b, c], dtype=np.int64) * scale
    assert int(big.max()) ** 2 > np.iinfo(np.int64).max  # in NumPy's int64, a² would wrap around
    xb, maskb = p3p.distances(*big, alpha, beta, gamma, method=method)
    assert np.array_equal(maskb, mask)
    assert np.allclose(xb[mask] / scale, x[mask], rtol=1e-9)


@pytest.mark.parametrize("k", [0, 1, 2])
def test_a_point_behind_the_camera_is_a_violation_of_one_whichever_it_is(k):
    """pose_residuals: the bearing of point k points away from it (the point is behind the camera):
    the violation is 1 (not the distance 2 between opposite unit vectors), for each of the three."""
    X = np.array([[0.0, 0, 5], [1, 0, 6], [0, 1, 4]])
    y = X / np.linalg.norm(X, axis=1, keepdims=True)
    assert p3p.pose_residuals(np.eye(3), np.zeros(3), X, y) == 0.0
    y[k] = -y[k]
    assert p3p.pose_residuals(np.eye(3), np.zeros(3), X, y) == 1.0
