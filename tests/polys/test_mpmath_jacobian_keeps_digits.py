"""`PolyEval` at mpmath points (the `dps` polishing of solve_system): the values and the Jacobian are
mpmath numbers with the working digits, equal to SymPy's exact values and Jacobian evaluated at 50
digits."""

import mpmath
import numpy as np
import sympy as sp

from symnum.polys import _core
from symnum.polys.evaluate import PolyEval

X, Y = sp.symbols("x y")
SYSTEM = [X**3 - 2 * X * Y + sp.Rational(1, 3), Y**2 + X * Y - 5]


def _close(ours, exact):
    """|ours - exact| < 1e-45 with `exact` a SymPy number evaluated at 50 digits (mpmath reads its _mpf_)."""
    re, im = (mpmath.mpf(part) for part in exact.as_real_imag())
    return (
        isinstance(ours, (mpmath.mpf, mpmath.mpc)) and abs(ours - mpmath.mpc(re, im)) < mpmath.mpf(10) ** -45
    )


def test_values_and_jacobian_at_fifty_digits():
    with mpmath.workdps(50):
        point = [mpmath.mpf(1) / 3 + mpmath.mpc(0, 1) / 7, mpmath.sqrt(2)]
        ev = PolyEval(_core.terms(SYSTEM, [X, Y]), 2)
        x = np.array([point], dtype=object)
        values, jac = ev.values(x), ev.jacobian(x)
        at = {X: sp.Rational(1, 3) + sp.I / 7, Y: sp.sqrt(2)}
        exact_jac = sp.Matrix(SYSTEM).jacobian([X, Y])
        for i, f in enumerate(SYSTEM):
            assert _close(values[0, i], sp.N(f.subs(at), 50))
            for j in range(2):
                assert _close(jac[0, i, j], sp.N(exact_jac[i, j].subs(at), 50)), (i, j)
