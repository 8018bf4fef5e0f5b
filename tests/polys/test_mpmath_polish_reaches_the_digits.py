"""`newton_polish(..., dps=d)` returns the roots to d digits (what ``Solutions.roots_mp`` promises), also
where double precision cannot see the error of the start (F evaluated in doubles is exactly 0 there) and
for an over-determined system (Newton's step is then the least-squares one, mpmath's QR)."""

from fractions import Fraction

import mpmath
import numpy as np
import sympy as sp

from symnum.polys import _core, newton_polish
from symnum.polys.evaluate import PolyEval

X, Y = sp.symbols("x y")
DPS = 40


def _error(got, want):
    """max |got - want| over the coordinates, at 50 digits (`want`: SymPy exact numbers)."""
    with mpmath.workdps(50):
        return max(abs(g - sp.N(w, 50)._to_mpmath(mpmath.mp.prec)) for g, w in zip(got, want, strict=True))


def test_a_start_whose_double_residual_is_exactly_zero_is_still_polished():
    # x0 = fl(√2) and a = fl(x0²): x0² - a is 0 in doubles but not exactly (x0² needs 106 bits), so x0 is
    # 6e-17 away from the root √a, which only an evaluation at more digits than a double's sees
    x0 = 1.4142135623730951
    a = sp.Rational(Fraction(x0 * x0))
    assert x0 * x0 - float(a) == 0 and Fraction(x0) ** 2 != Fraction(x0 * x0)
    ev = PolyEval(_core.terms([X**2 - a], [X]), 1)
    roots, step = newton_polish(ev, np.array([[x0]]), dps=DPS)
    assert _error([mpmath.mpf(x0)], [sp.sqrt(a)]) > 1e-17  # the start is a double's accuracy away
    assert _error(roots[0], [sp.sqrt(a)]) < mpmath.mpf(10) ** (5 - DPS)


def test_an_over_determined_system_is_polished_to_the_digits():
    system = [X**2 - 2, Y - X, X * Y - 2]  # three equations, one root (√2, √2) and its opposite
    ev = PolyEval(_core.terms(system, [X, Y]), 2)
    start = np.array([[1.4142135623730951, 1.4142135623730951], [-1.41421356, -1.41421357]])
    roots, step = newton_polish(ev, start, dps=DPS)
    for root, sign in zip(roots, (1, -1), strict=True):
        assert _error(root, [sign * sp.sqrt(2)] * 2) < mpmath.mpf(10) ** (5 - DPS)
    assert np.all(step < 10.0 ** (5 - DPS))
