"""symnum.numbers' contexts of the FLINT rings' domains (ZZ, QQ, GF(p)): exact conversion that refuses what
is outside the domain, exact square roots of squares only, FLINT solves that agree with the exact context,
and eig refused; and the parameters the multivector algebra's contexts take (Exact's simplify and int
roots, a relative tolerance)."""

import re
from fractions import Fraction

import flint
import mpmath
import numpy as np
import pytest
import sympy

from symnum.numbers import (
    EXACT,
    FLOAT,
    GF,
    MPMATH,
    QQ,
    ZZ,
    Exact,
    Float,
    MPMath,
    RationalFunctionField,
    domain_context,
    matrix_context,
)

A_ROWS = [[4, 1, 0], [1, 3, 1], [0, 1, 2]]
B_ROWS = [[1, 2], [0, 1], [3, -1]]


def test_conversions_keep_the_value_and_refuse_other_domains():
    half = Fraction(1, 2)
    assert QQ.convert(half) == flint.fmpq(1, 2) and QQ.convert(sympy.Rational(-3, 9)) == flint.fmpq(-1, 3)
    assert ZZ.convert(sympy.Integer(6)) == 6 and isinstance(ZZ.convert(6), flint.fmpz)
    assert ZZ.convert(flint.fmpq(8, 4)) == 2 and QQ.convert(flint.fmpz(5)) == 5
    assert GF(7).convert(half) * 2 == 1 and GF(7).convert(-1) == 6
    with pytest.raises(ValueError, match=r"1/2 is not an integer \(domain ZZ\)"):
        ZZ.convert(half)
    with pytest.raises(ZeroDivisionError, match="denominator vanishes in GF"):
        GF(7).convert(Fraction(1, 14))
    for bad in (0.5, True, sympy.sqrt(2), "1"):
        with pytest.raises(TypeError, match="not .*rational number"):
            QQ.convert(bad)


def test_square_roots_are_exact_or_refused():
    assert ZZ.sqrt(49) == 7 and QQ.sqrt(Fraction(4, 9)) == flint.fmpq(2, 3)
    root = GF(7).sqrt(2)
    assert root * root == 2  # 3 or 4: both square to 2 mod 7
    for ctx, x in ((ZZ, 15), (QQ, Fraction(2, 9)), (GF(7), 3)):
        with pytest.raises(ValueError, match=f"sqrt: .* is not a square in {re.escape(repr(ctx))}"):
            ctx.sqrt(x)


def test_flint_solves_agree_with_the_exact_context():
    exact = EXACT.solve(sympy.Matrix(A_ROWS), sympy.Matrix(B_ROWS))
    for ctx in (ZZ, QQ):
        x = ctx.solve(A_ROWS, B_ROWS)  # over ZZ the solution lies in QQ, its fraction field
        assert [[sympy.Rational(int(v.p), int(v.q)) for v in row] for row in x.tolist()] == exact.tolist()
    p = 10007
    x = GF(p).solve(A_ROWS, B_ROWS)
    residual = GF(p).matrix(A_ROWS) * x - GF(p).matrix(B_ROWS)
    assert all(v == 0 for v in residual.entries())
    assert [int(v) for v in x.entries()] == [int(GF(p).convert(v)) for v in exact]  # the reduction mod p
    with pytest.raises(ZeroDivisionError, match="singular"):
        QQ.solve([[1, 2], [2, 4]], [[1], [0]])


def test_eig_is_refused_outside_the_numeric_and_algebraic_contexts():
    for ctx in (ZZ, QQ, GF(5)):
        with pytest.raises(ValueError, match="algebraic numbers.*use EXACT.eig"):
            ctx.eig([[2, 1], [1, 2]])
    with pytest.raises(ValueError, match="not ordered"):
        GF(5).size(GF(5).convert(2))


def test_domains_by_name_and_by_matrix_type():
    assert domain_context("ZZ") is ZZ and domain_context("QQ") is QQ
    assert domain_context("GF", 7) is GF(7) and GF(7) == GF(7) and GF(7) != GF(11) and repr(GF(7)) == "GF(7)"
    assert [ctx.exact and ctx.tol == 0 for ctx in (ZZ, QQ, GF(7))] == [True] * 3
    for ctx in (ZZ, QQ, GF(7)):
        z = ctx.zeros(2, 3)
        assert matrix_context(z) == ctx and (z.nrows(), z.ncols()) == (2, 3) and ctx.is_zero(z[1, 2])
    with pytest.raises(ValueError, match="GF\\(p\\) needs a prime"):
        GF(8)
    with pytest.raises(ValueError, match="kind must be 'ZZ', 'QQ' or 'GF'"):
        domain_context("RR")


def test_polynomial_rings_convert_through_their_domain_context():
    from symnum.polys.ring import NotPolynomialError, PolyRing, RingError

    for domain, ctx in (("ZZ", ZZ), ("QQ", QQ), ("GF(7)", GF(7))):
        R = PolyRing(["x"], domain)
        assert R.number_context == ctx and R.number(sympy.Integer(3)) == ctx.convert(3)
    K = PolyRing(["x"], params=["u"])
    assert K.number_context == RationalFunctionField(K) and K.number(Fraction(1, 2)) == K.constant(
        Fraction(1, 2)
    )
    with pytest.raises(RingError, match="not an integer"):
        PolyRing(["x"], "ZZ").number(Fraction(1, 2))
    with pytest.raises(NotPolynomialError, match="not a rational number"):
        PolyRing(["x"], "QQ").number(sympy.sqrt(2))


def test_exact_context_options():
    x = sympy.Symbol("x")
    trig = sympy.sin(x) ** 2 + sympy.cos(x) ** 2 - 1
    expanding = Exact(simplify=sympy.expand, int_roots=True)
    assert EXACT.is_zero(trig) and not expanding.is_zero(trig)  # expansion decides polynomials only
    assert expanding.is_zero((x + sympy.sqrt(2)) ** 2 - x**2 - 2 * sympy.sqrt(2) * x - 2)
    assert expanding.is_zero(Fraction(0)) and not expanding.is_zero(Fraction(1, 10**30))
    assert type(expanding.sqrt(49)) is int and expanding.sqrt(49) == 7
    assert expanding.sqrt(Fraction(4, 9)) == sympy.Rational(2, 3) and expanding.sqrt(2) == sympy.sqrt(2)
    assert EXACT.sqrt(49) == 7 and isinstance(EXACT.sqrt(49), sympy.Integer)  # EXACT keeps SymPy numbers
    assert repr(EXACT) == "EXACT" and "expand" in repr(expanding)


def test_relative_tolerances():
    loose = Float(tol=1e-9)
    assert loose != FLOAT and loose == Float(tol=1e-9) and hash(loose) == hash(Float(tol=1e-9))
    assert repr(FLOAT) == "FLOAT" and repr(loose) == "Float(tol=1e-09)"
    assert loose.is_zero(1e-3, scale=1e6) and not loose.is_zero(2e-3, scale=1e6)
    assert loose.is_zero(1e-9, scale=0) and not loose.is_zero(2e-9, scale=0)  # a zero scale counts as 1
    values = np.array([0.0, 1.0])
    assert not loose.is_zero(values) and loose.is_zero(values, anywhere=True)
    mp = MPMath(tol=1e-9)
    assert mp != MPMATH and mp.tol == 1e-9 and repr(mp) == "MPMath(tol=1e-09)"
    assert mp.is_zero(mpmath.mpf("1e-3"), scale=mpmath.mpf(10) ** 6) and not mp.is_zero(mpmath.mpf("1e-8"))
    with mpmath.workdps(40):
        assert mp.dps == 40 and mp.tol == 1e-9  # the tolerance given, whatever the precision
