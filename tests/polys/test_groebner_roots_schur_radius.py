"""Regression (found by tests/property/test_solve_system.py, hypothesis seed 0): on the Gröbner route a
simple root beside a double root was lost — the Schur reordering around the simple root's eigenvalue used
a radius of a few ulps, selected no eigenvalue (sdim = 0) and fell back to the double root's vector, so the
double root was returned twice and the simple root not at all."""

import numpy as np
import sympy as sp

from symnum.polys import solve_system

X, Y = sp.symbols("x y")


def _system(scale):
    # (x - a)^2 (x - b) = 0 and y = L(x), after a rational change of variables and a scaling of the roots
    a, b = sp.Rational(-9718767948, 10**6), sp.Rational(-10152775641, 10**6)
    ya, yb = sp.Rational(5519072436, 10**6), sp.Rational(-6237892949, 10**6)
    slope = (yb - ya) / (b - a)
    f1 = sp.expand((X / scale - a) ** 2 * (X / scale - b) / 10**9)
    f2 = sp.expand(Y / scale - ya - slope * (X / scale - a))
    return [f1, f2], np.array([[a, ya], [b, yb]], dtype=float) * scale


def test_simple_root_beside_a_double_root_is_found_at_every_scale():
    for scale in (sp.Integer(1), sp.Rational(1, 1000), sp.Integer(1000)):
        polys, true = _system(scale)
        sol = solve_system(polys, [X, Y], method="groebner", rng=0)
        assert sol.dimension == 3 and sorted(sol.multiplicity.tolist()) == [1, 2]
        for root, m in zip(true, (2, 1), strict=True):
            k = int(np.argmin(np.abs(sol.roots - root).max(axis=1)))
            rho = max(1.0, np.abs(root).max())
            assert np.abs(sol.roots[k] - root).max() <= 1e-6 * rho
            assert sol.multiplicity[k] == m
        simple = sol.multiplicity == 1
        assert sol.mask[simple].all() and not sol.mask[~simple].any()


def test_the_property_tests_falsifying_system():
    r = sp.Rational
    f1 = (X**3 / 1000000000000 + 3 * X**2 * Y / 1250000000000 + r(2575011, 100000000000000) * X**2
          + 3 * X * Y**2 / 1562500000000 + r(2575011, 62500000000000) * X * Y
          + r(1887502768119, 10000000000000000) * X + Y**3 / 1953125000000
          + r(2575011, 156250000000000) * Y**2 + r(1887502768119, 12500000000000000) * Y
          + r(425932998470923109, 1000000000000000000))  # fmt: skip
    f2 = -r(3056811, 16399300000) * X + r(56421, 8199650000) * Y - r(303312199439, 163993000000)
    true = np.array([[-9718.76794872, 5519.0724359], [-10152.77564103, -6237.89294872]])
    for method in ("groebner", "auto"):
        sol = solve_system([f1, f2], [X, Y], method=method, rng=0)
        dist = np.abs(sol.roots[:, None, :] - true[None]).max(axis=-1)
        k = int(np.argmin(dist[:, 1]))
        assert dist[k, 1] <= 1e-6 * 1e4 and sol.multiplicity[k] == 1 and sol.mask[k]
        assert sorted(sol.multiplicity.tolist()) == [1, 2]
