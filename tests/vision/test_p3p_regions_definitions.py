"""The régionnement of Bondyfalat 2000, §2.1.2 (Fig. 2.2), held to its definitions.

Each function of symnum.vision.p3p_regions is checked against what its docstring says it computes,
recomputed independently: the change points against a loop over the grid, a batch of roots against the
scalar calls, h_function's product over the 8 roots against h² (det J is odd in x), island_vertices against
the 4-count grid points themselves, det J_φ's closed form on a triangle away from the origin.
"""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from symnum.vision.p3p_regions import (
    change_points,
    complex_roots,
    count_grid,
    h_function,
    island_vertices,
    phi_jacobian_det,
)

ABC = (150, 140, 170)  # the triangle of Bondyfalat 2000, Table 2.1 / Fig. 2.2
GAMMA = np.radians(45)


def _change_points_by_loop(counts):
    counts = np.asarray(counts)
    out = np.zeros(counts.shape, dtype=bool)
    for i in range(counts.shape[0]):
        for j in range(counts.shape[1]):
            left = j > 0 and counts[i, j] != counts[i, j - 1]
            below = i > 0 and counts[i, j] != counts[i - 1, j]
            out[i, j] = left or below
    return out


def test_change_points_compare_each_point_with_its_own_left_and_lower_neighbour():
    # a row that changes once, then stays: only the change is marked (not "differs from the first column")
    assert change_points([[1, 2, 2]]).tolist() == [[False, True, False]]
    rng = np.random.default_rng(7)
    counts = rng.integers(0, 3, (9, 11))
    np.testing.assert_array_equal(change_points(counts), _change_points_by_loop(counts))


def test_complex_roots_of_a_batch_are_each_instances_roots():
    alphas, betas = np.radians([30, 40, 35]), np.radians([30, 39, 33])
    batch = complex_roots(*ABC, alphas, betas, GAMMA)
    assert batch.shape == (3, 8, 3)
    for k in range(3):
        np.testing.assert_allclose(batch[k], complex_roots(*ABC, alphas[k], betas[k], GAMMA), rtol=1e-12)
        # the last 4 are the negatives of the first 4 (the system is invariant under x -> -x)
        np.testing.assert_array_equal(batch[k, 4:], -batch[k, :4])


def test_count_grid_takes_exact_angles_on_both_axes():
    """Exact angles (Fractions, SymPy numbers) on either axis give the float grid's counts."""
    alphas, betas = [Fraction(1, 2), Fraction(7, 10)], [Fraction(1, 2), Fraction(2, 3)]
    floats = count_grid(*ABC, GAMMA, [float(v) for v in alphas], [float(v) for v in betas])
    np.testing.assert_array_equal(count_grid(*ABC, GAMMA, alphas, betas), floats)
    np.testing.assert_array_equal(count_grid(*ABC, GAMMA, [sp.Rational(1, 2), 0.7], betas), floats)


def test_h_function_full_product_is_h_squared():
    """det J is homogeneous of degree 3 in x, so det J(−ζ) = −det J(ζ) and Π_8 det J = Π_4 (−det J²) = h²
    (spec §8 erratum 13: the 8-root product is a perfect square)."""
    h, full = h_function(*ABC, np.radians([30, 40, 35, 47]), np.radians([30, 39, 33, 36]), GAMMA)
    np.testing.assert_allclose(full, h * h, rtol=1e-9)
    assert (full > 0).all()


def test_h_function_batch_over_beta_alone():
    betas = np.radians([30, 39, 33])
    h, full = h_function(*ABC, np.radians(40), betas, GAMMA)
    assert h.shape == full.shape == (3,)
    for k, beta in enumerate(betas):
        hk, fk = h_function(*ABC, np.radians(40), beta, GAMMA)
        np.testing.assert_allclose([h[k], full[k]], [hk, fk], rtol=1e-12)


@pytest.mark.parametrize("axis", ["gamma", "b", "c"])
def test_h_function_batch_over_gamma_or_b(axis):
    """h_function's batch shape is the broadcast of all six parameters (it was (a, alpha, beta) only)."""
    values = {
        "gamma": np.radians([45.0, 46.0]),
        "b": np.array([140.0, 141.0]),
        "c": np.array([170.0, 171.0]),
    }[axis]
    args = {"a": 150, "b": 140, "c": 170, "alpha": np.radians(40), "beta": np.radians(39), "gamma": GAMMA}
    h, _ = h_function(**{**args, axis: values})
    assert h.shape == (2,)
    for k, v in enumerate(values):
        np.testing.assert_allclose(h[k], h_function(**{**args, axis: v})[0], rtol=1e-12)


def test_island_vertices_are_the_extreme_four_count_grid_points():
    """Vertices = the 4-count grid points of smallest α, largest β, largest α, recomputed from count_grid
    (a scene where the lowest 4-count row does not hold the smallest α)."""
    a, b, c, gamma = 135, 180, 80, np.radians(27)
    window, step = (30.0, 70.0, 70.0, 100.0), 1.0
    alphas = np.arange(window[0], window[1], step) + step / 2
    betas = np.arange(window[2], window[3], step) + step / 2
    counts = count_grid(a, b, c, gamma, np.radians(alphas), np.radians(betas))
    four = [(alphas[j], betas[i]) for i, j in zip(*np.nonzero(counts == 4), strict=True)]
    lowest_row = min(four, key=lambda p: (p[1], p[0]))
    left, top, right = island_vertices(a, b, c, gamma, window=window, step=step)
    assert left[0] == min(p[0] for p in four) < lowest_row[0]
    assert top[1] == max(p[1] for p in four)
    assert right[0] == max(p[0] for p in four)
    for vertex in (left, top, right):
        assert tuple(vertex) in four


def test_phi_jacobian_det_closed_form_on_a_triangle_off_the_origin():
    """det J_φ equals its corrected closed form, and the bracket vanishes on the circumcircle (the
    doctest's triangle, moved by (1, 2, 0): no vertex at the origin)."""
    shift = sp.Matrix([1, 2, 0])
    A, B, C = (tuple(sp.Matrix(v) + shift) for v in ((0, 0, 0), (4, 0, 0), (1, 3, 0)))
    jac, formula, bracket, volume = phi_jacobian_det(A, B, C)
    x, y, z = sp.symbols("x y z")
    for point in ((sp.Rational(3, 10), sp.Rational(-6, 5), sp.Rational(7, 10)), (5, -1, 2)):
        subs = dict(zip((x, y, z), point, strict=True))
        assert sp.simplify(jac.subs(subs).det() - formula.subs(subs)) == 0
    # circumcircle of the moved triangle: centre (3, 3), radius √5, in the plane z = 0 (and above it)
    for t, height in ((sp.Rational(1, 3), 0), (sp.Rational(5, 7), 2)):
        cx, cy = 3 + sp.sqrt(5) * (1 - t**2) / (1 + t**2), 3 + sp.sqrt(5) * 2 * t / (1 + t**2)
        assert sp.simplify(bracket.subs({x: cx, y: cy, z: height})) == 0
    assert sp.expand(volume - 12 * z) == 0
