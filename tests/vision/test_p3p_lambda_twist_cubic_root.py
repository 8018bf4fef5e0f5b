"""Lambda Twist's cubic (Persson & Nordberg 2018; the root that makes the pencil of the quadrics of (2.1),
Bondyfalat 2000 §2.1, degenerate): ``_cubic_root`` of the batched path
(:mod:`symnum.vision._p3p_lambda_twist`) and its scalar twin (:mod:`symnum.vision._p3p_single`) on cubics
with an exact double root, whose roots SymPy gives exactly.

- A double root right of the simple root: the trigonometric branch's argument −Q / (2 m³) is −1 exactly in
  exact arithmetic and rounds to −1 − 2⁻⁵² on many of them; its clip to [−1, 1] keeps arccos defined, so the
  leftmost root (the simple one) comes out exactly, not NaN.
- A double root left of the simple root: f and f' are both rounding noise there, so the Newton quotient
  f f' / f'² is anything; each step is bounded by 1e-2 (1 + |g|), which keeps g next to the root.
- The same steps do not take an accurate start away from the double root: a step that raises |f| above its
  rounding level is rejected (they moved a start exact to 1e-14 by up to 0.5 %: s25 V5); at a simple root a
  step at rounding level is still taken, and polishes the last bits.
"""

import numpy as np
import pytest
import sympy as sp

from symnum.vision import _p3p_lambda_twist, _p3p_single


def _batched(b, c, d, iterations=2):
    return float(_p3p_lambda_twist._cubic_root(np.array([b]), np.array([c]), np.array([d]), iterations)[0])


def _scalar(b, c, d, iterations=2):
    return float(_p3p_single._cubic_root(b, c, d, iterations))


SOLVERS = [pytest.param(_batched, id="batched"), pytest.param(_scalar, id="scalar")]


def _double_root_cubic(r, s):
    """(g − r)² (g − s) = g³ + b g² + c g + d for integers r, s (exact in float64), and its real roots by
    SymPy (the double root r and the simple root s, exactly)."""
    g = sp.Symbol("g")
    poly = sp.Poly(sp.expand((g - r) ** 2 * (g - s)), g)
    _, b, c, d = (int(k) for k in poly.all_coeffs())
    assert sp.roots(poly) == {sp.Integer(r): 2, sp.Integer(s): 1}
    return float(b), float(c), float(d)


# double root right of the simple one, where −Q / (2 m³) rounds below −1 (checked in the test)
LEFT_SIMPLE = [(0, -1), (0, -8), (0, -32), (1, -1), (1, -31), (2, -2), (3, -5), (4, -12), (-5, -40)]


def _trig_argument(b, c, d):
    """−Q / (2 m³) of _cubic_root (the depressed cubic's P, Q as there)."""
    P = c - b * b / 3
    Q = (2 * b * b - 9 * c) * b / 27 + d
    m = np.sqrt(max(-P / 3, 0.0))
    return Q * Q / 4 + P * P * P / 27, -Q / (2 * max(m**3, 1e-300))


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize(("r", "s"), LEFT_SIMPLE)
def test_the_simple_root_left_of_a_double_root_is_found_exactly(solver, r, s):
    b, c, d = _double_root_cubic(r, s)
    disc, arg = _trig_argument(b, c, d)
    assert disc <= 0 and arg < -1  # the trigonometric branch, its argument rounded out of [−1, 1]
    g = solver(b, c, d)
    assert abs(g - s) <= 1e-12 * (1 + abs(s))  # the leftmost root (Lambda Twist's choice), not NaN


# double root left of the simple one: the start is exact to rounding, then f and f' are noise
LEFT_DOUBLE = [(-40, -25), (-26, -14), (-29, -9), (-21, -12), (-25, -16), (-31, -16)]


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize(("r", "s"), LEFT_DOUBLE)
def test_newton_steps_stay_bounded_at_a_double_root(solver, r, s):
    b, c, d = _double_root_cubic(r, s)
    start = solver(b, c, d, iterations=0)
    assert abs(start - r) <= 1e-12 * (1 + abs(r))  # the trigonometric start: the leftmost root
    previous = start
    for k in (1, 2, 3):
        g = solver(b, c, d, iterations=k)
        # each Newton step moves g by at most 1e-2 (1 + |g|) (ulps for the update's own rounding)
        assert abs(g - previous) <= 1e-2 * (1 + abs(previous)) * (1 + 1e-12), k
        previous = g
    # so two steps leave the result within 2 % (1 + |r|) of the exact double root: not run off to a non-root
    assert abs(solver(b, c, d) - r) <= 2.01e-2 * (1 + abs(r))


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize(("r", "s"), LEFT_DOUBLE)
def test_newton_steps_keep_an_exact_start_at_a_double_root(solver, r, s):
    b, c, d = _double_root_cubic(r, s)
    assert abs(solver(b, c, d, iterations=0) - r) <= 1e-12 * (1 + abs(r))
    # a double root of a float cubic is defined to √eps relative: the polish must not lose more
    assert abs(solver(b, c, d) - r) <= 1e-7 * (1 + abs(r))


def test_every_exact_start_at_an_integer_double_root_is_kept():
    """(g − r)² (g − s) for every pair of integers −30 ≤ r < s ≤ 30 (coefficients exact in float64): where
    the start is the double root to 1e-12 (724 of 1830), the two Newton steps keep it to √eps (they moved 245
    of them by up to 0.5 %), batched and scalar alike."""
    r, s = (k.ravel().astype(float) for k in np.meshgrid(np.arange(-30, 31), np.arange(-30, 31)))
    r, s = r[r < s], s[r < s]
    b, c, d = -(2 * r + s), r * r + 2 * r * s, -(r * r * s)  # (g − r)² (g − s) expanded
    start = _p3p_lambda_twist._cubic_root(b, c, d, 0)
    exact = np.abs(start - r) <= 1e-12 * (1 + np.abs(r))
    assert exact.sum() >= 500
    g = _p3p_lambda_twist._cubic_root(b, c, d)
    assert np.all(np.abs(g - r)[exact] <= 1e-7 * (1 + np.abs(r[exact])))
    assert [_p3p_single._cubic_root(*k) for k in zip(b, c, d, strict=True)] == g.tolist()


# (g + 1)(g² + c) = g³ + g² + c g + c exactly for a float c: −1 is a simple root (leftmost for −1 < c < 0),
# the start comes out one ulp below it. c = p1 / p3 of the tie instance TIE (a2, b2, c2, p, q, r) =
# (90, 41, 49, 2/3, 2/3, 0) of test_p3p_single_bound_and_order, and −k / 150 for k = 8, 9, 11.
SIMPLE_ONE_ULP_OFF = [-0.13279132791327913, -8 / 150, -9 / 150, -11 / 150]


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("c", SIMPLE_ONE_ULP_OFF)
def test_a_step_at_rounding_level_still_polishes_a_simple_root(solver, c):
    """At a simple root the Newton step with f at its rounding level is accurate and is still taken: the
    start −1 − 2⁻⁵² comes out −1 exactly (skipping every such step instead changed the last bits of about
    half the cubics of generic P3P instances, and 30 poses in 10⁴ by more than 1e-12)."""
    g = sp.Symbol("g")
    assert sp.Poly(g**3 + g**2 + sp.Rational(c) * g + sp.Rational(c), g).eval(-1) == 0
    assert solver(1.0, c, c, iterations=0) == np.nextafter(-1.0, -2.0)
    assert solver(1.0, c, c) == -1.0
