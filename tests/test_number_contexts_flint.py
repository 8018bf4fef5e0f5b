"""The exact engine's number contexts beside the others: context_of on FLINT numbers (ZZ, QQ, GF(p), and the
smallest domain of a mix), and the context of ℚ(u), a ring with parameters' coefficients: its conversions,
exact zero test and square roots, its fraction-free solve against SymPy's on seeded random systems, and the
ring's numbers through it."""

import random
from fractions import Fraction

import flint
import mpmath
import pytest
import sympy
from sympy.polys.matrices import DomainMatrix

from symnum.numbers import (
    EXACT,
    FLOAT,
    GF,
    MPMATH,
    QQ,
    SYMBOLIC,
    ZZ,
    MPMath,
    RationalFunctionField,
    context_of,
    domain_of,
)
from symnum.polys.fraction import FracField
from symnum.polys.ring import NotPolynomialError, PolyRing, RingError

U, V, X = sympy.symbols("u v x")


def field(params=(U, V)):
    return PolyRing([X], params=params).number_context


def random_function(rng, params=(U, V), fraction=False):
    """A random polynomial of degree ≤ 2 in the parameters (over a random one when `fraction`)."""
    monomials = [sympy.Integer(1), *params, *(p * q for p in params for q in params)]
    poly = sum(rng.randint(-3, 3) * m for m in monomials)
    if fraction:
        den = sum(rng.randint(-2, 2) * m for m in monomials)
        return poly / den if den != 0 else poly
    return poly


# context_of ---------------------------------------------------------------------------------------


def test_flint_numbers_give_their_domain_and_a_mix_the_smallest_holding_all():
    z, q, n = flint.fmpz(2), flint.fmpq(1, 3), flint.nmod(3, 7)
    m = flint.fmpz_mod(3, flint.fmpz_mod_ctx(7))
    assert [domain_of(v) for v in (z, q, n, m, 2, Fraction(1, 2))] == [ZZ, QQ, GF(7), GF(7), None, None]
    cases = [
        ([z], ZZ),
        ([z, 3, sympy.Integer(-4), Fraction(6, 3)], ZZ),  # integers stay in ZZ, whatever their type
        ([z, q], QQ),
        ([z, Fraction(1, 2)], QQ),
        ([z, sympy.Rational(-5, 3)], QQ),
        ([q, flint.fmpq(4, 2)], QQ),  # an fmpq is QQ's even when integral
        (
            [n, 1, z, Fraction(1, 2), flint.fmpq(1, 3)],
            GF(7),
        ),  # rationals reduce mod p (as FLINT's arithmetic)
        ([m, n], GF(7)),
        ([z, sympy.sqrt(2)], EXACT),
        ([q, 0.5], FLOAT),
        ([q, mpmath.mpf(1)], MPMATH),
        ([z, 2 * U], SYMBOLIC),
        ([z, 2 * U, mpmath.mpf(1)], SYMBOLIC),
    ]
    for values, expected in cases:
        assert context_of(values) == expected, values
        assert context_of(iter(values)) == expected  # any iterable, read once
    plain = [([2, 3], EXACT), ([Fraction(1, 2), sympy.sqrt(3)], EXACT), ([1, 0.5], FLOAT), ([True], FLOAT),
             ([mpmath.mpf(1), 0.5], MPMATH), ([0.5, U], SYMBOLIC)]  # fmt: skip
    for values, expected in plain:  # without FLINT numbers: as before
        assert context_of(values) == expected, values


def test_a_prime_field_holds_rationals_only():
    with pytest.raises(ValueError, match=r"numbers of GF\(5\) and GF\(7\): no common field"):
        context_of([flint.nmod(1, 5), flint.nmod(1, 7)])
    for stranger in (0.5, sympy.sqrt(2), mpmath.mpf(1), U):
        with pytest.raises(ValueError, match=r"no number context holds both GF\(7\) and"):
            context_of([flint.nmod(1, 7), stranger])
    with pytest.raises(ValueError, match="GF\\(p\\) needs a prime"):
        context_of([flint.nmod(1, 8)])  # Z/8Z is not a field
    with pytest.raises(ValueError, match=r"3 is a number of GF\(5\), not of GF\(7\)"):
        GF(7).convert(flint.nmod(3, 5))
    assert GF(7).convert(flint.fmpz_mod(3, flint.fmpz_mod_ctx(7))) == 3


def test_the_contexts_context_of_picks_convert_the_flint_numbers():
    q = flint.fmpq(1, 3)
    for ctx in (EXACT, FLOAT, MPMATH):
        assert ctx.convert(q) == ctx.convert(sympy.Rational(1, 3)) and ctx.convert(flint.fmpz(5)) == 5
    assert isinstance(FLOAT.convert(q), float) and isinstance(MPMATH.convert(q), mpmath.mpf)
    with mpmath.workdps(40):
        assert abs(MPMath(dps=40).convert(q) * 3 - 1) < mpmath.mpf(10) ** -39
    big = flint.fmpq(10**30 + 1, 3)
    assert FLOAT.convert(big) == float(Fraction(10**30 + 1, 3))  # the nearest double, not int/int rounding


# ℚ(u): conversion, zero test, square roots ---------------------------------------------------------


def test_the_field_of_a_ring_with_parameters():
    R = PolyRing([X], params=[U, V])
    K = R.number_context
    assert isinstance(K, RationalFunctionField) and K.exact and K.tol == 0 and repr(K) == "QQ(u, v)"
    assert K == PolyRing([X], params=[U, V]).number_context and K != field((U,))
    assert hash(K) == hash(PolyRing([X], params=[U, V]).number_context)
    with pytest.raises(ValueError, match="has no parameters"):
        RationalFunctionField(PolyRing([X]))
    for bad in (0.5, True, "1"):
        with pytest.raises(TypeError, match="not an exact rational number"):
            K.convert(bad)
    with pytest.raises(ValueError, match=r"x\*u - 1 is not in QQ\(u, v\): it has the variables x"):
        K.convert(R.from_sympy(X * U - 1))
    with pytest.raises(NotPolynomialError):
        K.convert(sympy.sqrt(U))
    zeros = K.zeros(2, 3)
    assert [len(r) for r in zeros] == [3, 3] and all(K.is_zero(v) for r in zeros for v in r)


def test_conversions_agree_with_sympy_cancel():
    rng = random.Random(20261224)
    K = field()
    other = FracField([U, V])
    for _ in range(20):
        f = random_function(rng, fraction=True)
        e = K.convert(f)
        assert e.ring is K.ring and e.is_coefficient()
        assert sympy.cancel(e.to_sympy() - f) == 0
        assert K.convert(other.from_sympy(f)) == e  # a FracField element over the parameters
        assert K.convert(e) is e
    assert K.convert(Fraction(-6, 4)) == K.convert(sympy.Rational(-3, 2)) == K.convert(flint.fmpq(-3, 2))
    assert K.convert(PolyRing([U], "QQ").from_sympy(U / 2 + 1)).to_sympy() == U / 2 + 1  # another ring's


def test_zero_test_is_exact():
    rng = random.Random(7)
    K = field()
    for _ in range(10):
        f, g = random_function(rng, fraction=True), random_function(rng, fraction=True)
        same = sympy.together(f + g)  # another form of the same function
        assert K.is_zero(K.convert(f) + K.convert(g) - K.convert(same))
        assert K.is_zero(K.convert(f) * K.convert(g) - K.convert(sympy.together(f * g)))
    assert not K.is_zero(K.convert(U / V) - 1) and not K.is_zero(K.convert(sympy.Rational(1, 10**40)))


def test_square_roots_of_squares_and_refusals():
    rng = random.Random(11)
    K = field()
    for _ in range(15):
        f = random_function(rng, fraction=True)
        root = K.sqrt(K.convert(f**2))
        assert root * root == K.convert(f**2)
        assert sympy.cancel(root.to_sympy() - f) == 0 or sympy.cancel(root.to_sympy() + f) == 0
    assert K.sqrt(Fraction(9, 4)) == K.convert(Fraction(3, 2)) and K.sqrt(0) == 0
    for non_square in (U, 2, -1, Fraction(1, 2), U**2 + 1, -(U**2), (U + 1) / V):
        with pytest.raises(ValueError, match=r"sqrt: .* is not a square in QQ\(u, v\)"):
            K.sqrt(non_square)


def test_eig_and_order_are_refused():
    K = field()
    with pytest.raises(ValueError, match=r"eig: .*QQ\(u, v\) are algebraic functions.*use EXACT.eig"):
        K.eig([[U, 1], [1, V]])
    with pytest.raises(ValueError, match=r"QQ\(u, v\) is not ordered"):
        K.size(K.convert(U))
    with pytest.raises(ValueError, match="not ordered"):
        K.negative(K.convert(-1))


# ℚ(u): the fraction-free solve ----------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(8))
def test_solve_agrees_with_sympy_on_random_systems(seed):
    """Against SymPy's LU over its own fraction field ZZ(u, v) (DomainMatrix: SymPy's sparse polynomials),
    compared exactly: both in lowest terms, as elements of the ring's field."""
    rng = random.Random(seed)
    n, k = rng.choice([(1, 1), (2, 1), (2, 2), (3, 1), (3, 2)])
    K = field()
    while True:
        a = sympy.Matrix(n, n, lambda i, j: random_function(rng, fraction=rng.random() < 0.3))
        b = sympy.Matrix(n, k, lambda i, j: random_function(rng, fraction=rng.random() < 0.3))
        da, db = (m.to_field() for m in DomainMatrix.from_Matrix(a).unify(DomainMatrix.from_Matrix(b)))
        if da.det() != 0:
            break
    expected = da.lu_solve(db).to_Matrix()
    x = K.solve(a.tolist(), b.tolist())
    assert x == [[K.convert(expected[i, j]) for j in range(k)] for i in range(n)]
    # and exactly a solution: a · x = b in the field's own arithmetic
    ka, kb = K.matrix(a.tolist()), K.matrix(b.tolist())
    for i in range(n):
        for j in range(k):
            assert sum((ka[i][t] * x[t][j] for t in range(n)), K.ring.zero) == kb[i][j]


def test_solve_pivots_past_zeros_and_refuses_singular_or_misshapen_systems():
    K = field((U,))
    x = K.solve([[0, U], [1, 1]], [[1], [0]])  # a zero first pivot: rows exchanged
    assert [v[0].to_sympy() for v in x] == [-1 / U, 1 / U]
    assert K.solve([], []) == []
    with pytest.raises(ZeroDivisionError, match=r"singular over QQ\(u\)"):
        K.solve([[U, U**2], [1, U]], [[1], [0]])
    with pytest.raises(ValueError, match="a must be square"):
        K.solve([[U, 1]], [[1]])
    with pytest.raises(ValueError, match="as many rows"):
        K.solve([[U, 1], [1, U]], [[1]])


# the ring's numbers through its context -------------------------------------------------------------


def test_the_ring_converts_its_coefficients_through_the_context():
    R = PolyRing([X], params=[U, V])
    c = U / (U + V)
    assert R.number(c) == R.number_context.convert(c) and R.constant(c) == R.from_sympy(c)
    rng = random.Random(3)
    coefficients = {(k,): random_function(rng, fraction=True) for k in range(4)}
    poly = sum(c * X**k for (k,), c in coefficients.items())
    assert R.from_dict(coefficients) == R.from_sympy(poly)
    mixed = {(3,): 2, (2,): Fraction(1, 6), (1,): U / V, (0,): Fraction(-3, 4)}  # ints beside fractions
    assert R.from_dict(mixed) == R.from_sympy(2 * X**3 + X**2 / 6 + U / V * X - sympy.Rational(3, 4))
    assert R.from_dict({(2,): Fraction(1, 6), (0,): Fraction(-3, 4)}) == R.from_sympy(
        X**2 / 6 - sympy.Rational(3, 4)
    )
    for value in (sympy.Rational(2, 3), 5, c, (U**2 - 1) / V):
        assert R.from_sympy(poly).subs({X: value}) == R.from_sympy(poly.subs(X, value)), value
    with pytest.raises(RingError, match="not in QQ"):
        R.number(R.gens[0])
    with pytest.raises(NotPolynomialError):
        R.number(0.5)


def test_a_one_term_denominator_with_a_product_is_printed_in_parentheses():
    R = PolyRing([X], params=[U, V])
    assert (
        str(R.from_sympy((U + V) / (2 * V))) == "(u + v)/(2*v)"
        and str(R.from_sympy(X / (U * V))) == "x/(u*v)"
    )
    assert str(R.from_sympy(X / V**2)) == "x/v**2" and str(R.from_sympy(X / 2)) == "x/2"
    K = FracField([U, V])
    assert str(K.from_sympy(U / (2 * V))) == "u/(2*v)" and str(K.from_sympy(U / V**3)) == "u/v**3"
