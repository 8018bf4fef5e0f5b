"""Contracts of the P3P routes that no single-instance test sees: an instance's solutions do not depend on
its neighbours in the batch, the single-instance path rejects nearly collinear points exactly as the
batched one (the relative area test against the largest side, whichever it is), the representatives of
complex_roots are the principal ones also where the route swaps two vertices (the camera near A), and the
danger-cylinder scenes (a double root: candidates whose Newton step is not finite) run without a floating
point warning."""

import warnings

import numpy as np
import pytest

from symnum.vision import p3p


def _angles_and_sides(world, y):
    y = y / np.linalg.norm(y, axis=-1, keepdims=True)
    pairs = ((1, 2), (0, 2), (0, 1))
    sides = [np.linalg.norm(world[..., i, :] - world[..., j, :], axis=-1) for i, j in pairs]
    angles = [np.arccos(np.clip(np.sum(y[..., i, :] * y[..., j, :], axis=-1), -1, 1)) for i, j in pairs]
    return sides + angles


@pytest.mark.parametrize("method", ["fast", "macaulay"])
def test_an_instance_twice_in_a_batch_has_the_same_distances_both_times(method):
    world, y, _, _ = p3p.random_instances(50, 4)
    params = [np.repeat(v, 2) for v in _angles_and_sides(world, y)]  # each instance next to its copy
    out = p3p.distances(*params, method=method)
    assert out.mask.sum() >= 50
    np.testing.assert_array_equal(out.mask[0::2], out.mask[1::2])
    np.testing.assert_array_equal(out.x[0::2], out.x[1::2])


# A, C = (0, 0, 0), (2, 0, 0) and B = (1, h, 0): b = |AC| = 2 is the longest side, |AB × AC|² = 4h². The
# test 4h² > 1e-20 (max side²)² rejects h = 1e-10 (4e-20 <= 1.6e-19) and accepts h = 1e-9.
@pytest.mark.parametrize(("h", "collinear"), [(1e-10, True), (1e-9, False)])
def test_nearly_collinear_points_with_the_longest_side_ac_single_as_batched(h, collinear):
    world = np.array([[0.0, 0, 0], [1, h, 0], [2, 0, 0]])
    camera = np.array([0.3, -0.4, 5.0])
    y = (world - camera) / np.linalg.norm(world - camera, axis=1, keepdims=True)
    single, batched = p3p.poses(world, y), p3p.poses(world[None], y[None])
    assert (single.reason[0] == p3p.REASONS[p3p.COLLINEAR]) == collinear
    np.testing.assert_array_equal(single.reason, batched.reason[0])
    np.testing.assert_array_equal(single.mask, batched.mask[0])


def _camera_near_a(n=60, seed=1, offset=1e-6):
    """(a, b, c, α, β, γ) of n scenes with P near A: the route swaps two vertices for them."""
    rng = np.random.default_rng(seed)
    b, c = rng.uniform(1, 3, (2, n))
    alpha, beta, gamma = rng.uniform(0.3, 2.5, (3, n))
    a = np.sqrt(b * b + c * c - 2 * b * c * np.cos(alpha)) * (1 + offset)
    return a, b, c, alpha, beta, gamma


def test_complex_roots_are_the_principal_representatives_also_with_the_camera_near_a():
    """complex_roots' first 4 rows have x_1 = the principal √(x_1²) (Re x_1 > 0, or Re x_1 = 0 and
    Im x_1 >= 0), the last 4 their negatives, where the route reads the roots in a swapped order."""
    z = p3p.complex_roots(*_camera_near_a())
    x1 = z[:, :4, 0]
    principal = np.sqrt(x1 * x1)
    assert np.all(np.abs(x1 - principal) <= 1e-9 * np.abs(x1) + 1e-300)
    np.testing.assert_array_equal(z[:, 4:], -z[:, :4])


def test_the_danger_cylinder_scenes_raise_no_floating_point_warning():
    X = np.array([[0.0, 0, 1], [-100, 0, 1], [0, 1, 1]])  # the camera at the origin is on their cylinder
    y = X / np.linalg.norm(X, axis=1, keepdims=True)
    world = np.stack([X, X * 2, X + 1])
    bearings = np.stack([y, y, (X + 1) / np.linalg.norm(X + 1, axis=1, keepdims=True)])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for method in ("fast", "macaulay"):
            p3p.poses(world, bearings, method=method)
            p3p.distances(*_angles_and_sides(world, bearings), method=method)


def _rotated_scene():
    """An exact pose (R a rotation with rational entries, t rational) and its float twin, points, bearings."""
    import sympy as sp

    X = np.array([[0.0, 0, 5], [1, 0, 6], [0, 1, 4]])
    c, s = sp.Rational(3, 5), sp.Rational(4, 5)
    R = sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    t = [sp.Rational(1, 3), sp.Integer(0), sp.Integer(2)]
    Rf, tf = np.array(R.tolist(), dtype=float), np.array([float(v) for v in t])
    y = X @ Rf.T + tf
    return (
        (np.array(R.tolist()), np.array(t, dtype=object)),
        (Rf, tf),
        X,
        y / np.linalg.norm(y, axis=1)[:, None],
    )


def test_pose_residuals_reads_exact_poses_as_floats():
    exact, floats, X, y = _rotated_scene()
    assert p3p.pose_residuals(*exact, X, y) == p3p.pose_residuals(*floats, X, y) <= 1e-15


def test_pose_residuals_normalises_the_bearings():
    _, floats, X, y = _rotated_scene()
    assert p3p.pose_residuals(*floats, X, 3 * y) == p3p.pose_residuals(*floats, X, y) <= 1e-15


@pytest.mark.parametrize("side", [0, 1, 2])
def test_residuals_of_a_zero_side_are_nan_as_for_a_negative_one(side):
    """A side <= 0 is ill-posed in distances; residuals says so with NaN, without a division warning."""
    sides = [150.0, 140.0, 170.0]
    sides[side] = 0.0
    x = np.array([[100.0, 120.0, 90.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = p3p.residuals(x, *sides, *np.radians([40, 39, 45]))
    assert np.isnan(res).all()
    assert not p3p.distances(*sides, *np.radians([40, 39, 45])).mask.any()


def test_generic_instances_rarely_take_the_camera_on_a_route(monkeypatch):
    """The vertex swap of _p3p_macaulay._camera_on_a is for roots with x_1 ≈ 0: of 300 random scenes
    (Lambda Twist's protocol) one has such a root (x_1² / |x2x3| = 1.9e-9); the others are solved by the
    route with f_0 = x_1 itself, and the swap changes none of the real positive solutions."""
    from symnum.vision import _p3p_macaulay

    original, sizes = _p3p_macaulay._camera_on_a, []

    def counted(lam, *args):
        sizes.append(len(lam))
        return original(lam, *args)

    world, y, _, _ = p3p.random_instances(300, 12)
    monkeypatch.setattr(_p3p_macaulay, "_camera_on_a", counted)
    out = p3p.distances(*_angles_and_sides(world, y), method="macaulay")
    assert sum(sizes) <= 3
    np.testing.assert_array_equal(
        out.mask.sum(axis=-1), p3p.distances(*_angles_and_sides(world, y)).mask.sum(axis=-1)
    )


def test_a_triple_root_cubic_single_as_batched():
    """(g + 1)³ = g³ + 3g² + 3g + 1: P = Q = 0, the trigonometric branch with m = √0 = 0; both paths give
    −1 (the scalar one must take √0 as 0, not NaN)."""
    from symnum.vision import _p3p_lambda_twist, _p3p_single

    batched = _p3p_lambda_twist._cubic_root(np.array([3.0]), np.array([3.0]), np.array([1.0]))
    assert batched[0] == -1.0
    assert _p3p_single._cubic_root(3.0, 3.0, 1.0) == batched[0]
