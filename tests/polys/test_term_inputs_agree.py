"""The three ways to give a polynomial (a sympy expression, a Poly, a term dict) read as the same term
dicts, with and without parameters in the coefficients."""

import sympy as sp

from symnum.polys import _core

X, Y, A, B = sp.symbols("x y a b")


def test_term_dicts_expressions_and_polys_agree_with_parameters():
    exprs = [A * X**2 - 2 * B * X * Y + 3, (A + B) * Y**2 - sp.Rational(1, 2)]
    dicts = [{tuple(m): c for m, c in sp.Poly(f, X, Y).terms()} for f in exprs]
    polys = [sp.Poly(f, X, Y) for f in exprs]
    from_exprs = _core.terms(exprs, [X, Y], params=[A, B])
    assert _core.terms(dicts, [X, Y], params=[A, B]) == from_exprs
    assert _core.terms(polys, [X, Y], params=[A, B]) == from_exprs
    # and each dict is the expression again
    for t, f in zip(from_exprs, exprs, strict=True):
        assert sp.expand(sum(c * X**i * Y**j for (i, j), c in t.items()) - f) == 0


def test_term_dicts_expressions_and_polys_agree_with_numbers():
    exprs = [X**2 - Y / 2, 0.25 * X * Y + 1]
    dicts = [{tuple(m): c for m, c in sp.Poly(f, X, Y).terms()} for f in exprs]
    assert _core.terms(dicts, [X, Y]) == _core.terms(exprs, [X, Y])
