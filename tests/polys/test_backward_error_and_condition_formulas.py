"""The quality figures of `Solutions` are the formulas their docstrings print, recomputed here in exact
arithmetic with SymPy: the equations' scales Σ_α |c_α| ρ^{|α|} (ρ = max(1, ‖x‖_∞)), the relative backward
error max_i |f_i(x)| / scale_i, and the condition √n ‖(D⁻¹ J)⁻¹‖₂ / ρ = √n / (σ_min(D⁻¹ J) ρ)."""

import mpmath
import numpy as np
import pytest
import sympy as sp

from symnum import polys
from symnum.polys import _core
from symnum.polys.evaluate import PolyEval

X, Y = sp.symbols("x y")
SYSTEM = [X**2 + Y**2 - 1, X - Y]  # the unit circle and the diagonal: (±1/√2, ±1/√2)
# a point inside the unit box (ρ = 1) and one outside (ρ = 3): ρ^{|α|} is 1 for every term only in the first
POINTS = [(sp.Rational(1, 2), sp.Rational(-1, 4)), (sp.Integer(2), sp.Integer(-3))]


def _rho(point):
    return max(sp.Integer(1), *(abs(v) for v in point))


def _scales(point):
    """Σ_α |c_α| ρ^{|α|} per equation, from SymPy's terms of each polynomial."""
    rho = _rho(point)
    return [sum(abs(c) * rho ** sum(m) for m, c in sp.Poly(f, X, Y).terms()) for f in SYSTEM]


@pytest.mark.parametrize("point", POINTS)
def test_scale_and_backward_error_are_the_printed_formulas(point):
    ev = PolyEval(_core.terms(SYSTEM, [X, Y]), 2)
    x = np.array([[complex(v) for v in point]])
    scales = _scales(point)
    np.testing.assert_allclose(ev.scale(x)[0], [float(s) for s in scales], rtol=1e-15)
    at = dict(zip((X, Y), point, strict=True))
    exact = max(abs(f.subs(at)) / s for f, s in zip(SYSTEM, scales, strict=True))
    np.testing.assert_allclose(ev.backward_error(x), [float(exact)], rtol=1e-15)


@pytest.mark.parametrize("point", POINTS)
def test_scale_at_mpmath_points_is_the_printed_formula(point):
    ev = PolyEval(_core.terms(SYSTEM, [X, Y]), 2)
    with mpmath.workdps(30):
        x = np.array([[mpmath.mpc(sp.Float(v, 30)) for v in point]], dtype=object)
        ours = ev.scale(x)[0]
    for got, want in zip(ours, _scales(point), strict=True):
        assert abs(complex(got) - float(want)) <= 1e-14 * float(want)


def test_condition_of_a_root_inside_the_unit_box():
    # at ζ = ±(1/√2, 1/√2), ρ = 1: D = diag(3, 2), and D⁻¹ J has orthogonal rows of norms 2/3 and 1/√2
    sol = polys.solve_system(SYSTEM, [X, Y])
    assert len(sol) == 2 and sol.mask.all()
    a = 1 / sp.sqrt(2)
    for sign in (1, -1):
        zeta = (sign * a, sign * a)
        jac = sp.Matrix(SYSTEM).jacobian([X, Y]).subs(dict(zip((X, Y), zeta, strict=True)))
        djac = sp.diag(*[1 / s for s in _scales(zeta)]) * jac
        smallest = min(sp.sqrt(e) for e in (djac.T * djac).eigenvals())
        want = sp.sqrt(2) / smallest / _rho(zeta)
        assert sp.simplify(want - 3 / sp.sqrt(2)) == 0
        i = int(np.argmin(np.abs(sol.roots - float(zeta[0])).max(axis=1)))
        np.testing.assert_allclose(sol.condition[i], float(want), rtol=1e-12)
