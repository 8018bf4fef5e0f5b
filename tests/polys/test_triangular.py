"""Triangular sets on the exact engine (Bondyfalat 2000, III §1.1.2): pseudo-division against SymPy, the
thesis's characteristic sets and components, and the defining properties of remainders (hypothesis)."""

import functools
import operator

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from symnum.polys.ring import PolyRing, split_by_degree
from symnum.polys.ring import prem_raw as ring_prem_raw
from symnum.polys.triangular import (
    TriangularSet,
    basic_set,
    characteristic_set,
    coefficients_raw,
    factor_member,
    initial,
    is_ascending_chain,
    pclass,
    pdiv_raw,
    prem,
    remainder,
    split,
)

Y, X, U, V = sympy.symbols("y x u v")
R = PolyRing([Y, X, U, V], "ZZ")  # y > x > u > v: classes 4, 3, 2, 1
Q = PolyRing([Y, X, U, V], "QQ")


# ---- strategies ---------------------------------------------------------------------------------------
def _poly(ring, terms):
    return ring.from_dict({m: c for m, c in terms.items() if c}) if terms else ring.zero


monomials = st.tuples(*[st.integers(0, 2)] * 4)
coeffs = st.integers(-4, 4)
polys = st.dictionaries(monomials, coeffs, max_size=6).map(lambda t: _poly(R, t))


@st.composite
def members(draw, var, generic=False):
    """A polynomial of class `var` (ring index 0: y, 1: x) of degree 1 or 2, free of the larger variables;
    `generic`: its initial is a polynomial in the parameters u, v only (never a zero divisor)."""
    i = var
    degree = draw(st.integers(1, 2))
    lower = st.tuples(*[st.just(0)] * (i + 1), *[st.integers(0, 2)] * (3 - i))
    params = st.tuples(st.just(0), st.just(0), st.integers(0, 2), st.integers(0, 2))
    parts = []
    for k in range(degree + 1):
        c = draw(st.dictionaries(params if generic and k == degree else lower, coeffs, max_size=3))
        if k == degree and not any(c.values()):
            c = {(0,) * 4: 1}
        parts.append(_poly(R, c) * R.gens[i] ** k)
    return functools.reduce(operator.add, parts)


chains = st.tuples(members(1), members(0)).map(list)  # A_1 of class x, A_2 of class y
#: chains whose initials are polynomials in u, v: the NDG conditions hold generically, so stripping the
#: initials' factors (valid under them) keeps every property of the plain remainders
generic_chains = st.tuples(members(1, True), members(0, True)).map(list)


def _sympy_prem_chain(f, chain):
    e = f.to_sympy()
    for a in reversed(chain):
        v = R.symbols[R.nvars - pclass(a)]
        if sympy.degree(e, v) >= sympy.degree(a.to_sympy(), v):
            e = sympy.prem(e, a.to_sympy(), v)
        e = sympy.expand(e)
    return e


# ---- agreement with SymPy -------------------------------------------------------------------------------
@given(polys, chains)
def test_remainder_agrees_with_sympy_prem_chain(f, chain):
    ours = remainder(f, chain)
    assert sympy.expand(ours.to_sympy() - _sympy_prem_chain(f, chain)) == 0


@given(polys, members(0))
def test_prem_agrees_with_sympy_and_the_ring_helper(f, g):
    expected = sympy.prem(f.to_sympy(), g.to_sympy(), Y) if f.degree(Y) >= g.degree(Y) else f.to_sympy()
    assert sympy.expand(prem(f, g).to_sympy() - expected) == 0
    assert prem(f, g).raw == ring_prem_raw(f.raw, g.raw, 0)  # the chains' Horner and the ring's loop


@given(polys, members(1))
def test_pseudo_division_agrees_with_sympy_pdiv(f, g):
    if f.degree(X) < g.degree(X):
        return
    q, r = pdiv_raw(f.raw, g.raw, 1)
    sq, sr = sympy.pdiv(f.to_sympy(), g.to_sympy(), X)
    assert R._new(q).to_sympy() - sympy.expand(sq) == 0 and R._new(r).to_sympy() - sympy.expand(sr) == 0


@given(polys, st.integers(0, 3))
def test_coefficients_are_the_terms_of_each_power(f, i):
    coefficients = coefficients_raw(f.raw, i)
    parts = split_by_degree(f.raw, i) if not f.is_zero() else {0: f.raw}
    assert {k: c for k, c in enumerate(coefficients) if not c.is_zero()} == {
        k: c for k, c in parts.items() if not c.is_zero()
    } or (f.is_zero() and coefficients[0].is_zero())


def test_rational_coefficients_give_sympys_remainder():
    f, g = Q.from_sympy(Y**2 / 3 - X), Q.from_sympy(X * Y / 2 - U)
    expected = sympy.prem(f.to_sympy(), g.to_sympy(), Y)
    assert sympy.expand(prem(f, g).to_sympy() - expected) == 0


# ---- properties of remainders ---------------------------------------------------------------------------
@given(chains, generic_chains)
def test_remainder_of_a_member_is_zero(chain, generic):
    assert all(TriangularSet(chain).remainder(a).is_zero() for a in chain)
    assert all(TriangularSet(generic).remainder(a, strip=True).is_zero() for a in generic)


@given(polys, chains, generic_chains, st.integers(0, 1))
def test_remainder_of_a_multiple_of_a_member_is_zero(f, chain, generic, k):
    assert TriangularSet(chain).remainder(f * chain[k]).is_zero()
    assert TriangularSet(generic).remainder(f * generic[k], strip=True).is_zero()


@given(polys, chains)
def test_remainders_are_reduced(f, chain):
    T = TriangularSet(chain)
    for strip in (False, True):
        r = T.remainder(f, strip=strip)
        assert all(
            r.degree(R.symbols[R.nvars - pclass(a)]) < a.degree(R.symbols[R.nvars - pclass(a)]) for a in chain
        )


@given(polys, generic_chains)
def test_stripping_only_removes_factors_of_the_initials(f, chain):
    """Zero with strip iff zero without; otherwise the plain remainder is a multiple of the stripped one
    up to initial factors (same irreducible factors, except those of the initials and constants)."""
    T = TriangularSet(chain)
    plain, stripped = T.remainder(f), T.remainder(f, strip=True)
    assert plain.is_zero() == stripped.is_zero()
    if not plain.is_zero():
        allowed = {str(p) for p in T.initial_factors()}
        extra = {str(g) for g, _ in plain.factor()[1]} ^ {str(g) for g, _ in stripped.factor()[1]}
        assert extra <= allowed


@given(st.lists(polys, min_size=1, max_size=4))
def test_basic_set_is_an_ascending_chain_of_the_input(ps):
    if all(p.is_zero() for p in ps):
        return
    chain = basic_set(ps)
    assert all(any(a == p for p in ps) for a in chain)
    assert is_ascending_chain(chain) or pclass(chain[0]) == 0


@given(chains, polys)
def test_characteristic_set_reduces_every_hypothesis(chain, f):
    """Theorem 10's stopping rule: every hypothesis outside the chain reduces to 0 (initial factors
    stripped, as in the loop); the chain's own members reduce to 0 by plain pseudo-division."""
    hyps = chain + [f * chain[0] + chain[1], f * chain[1] - chain[0]]
    cs = characteristic_set(hyps)
    if pclass(cs[0]) == 0:
        return
    T = TriangularSet(cs)
    assert is_ascending_chain(cs)
    assert all(T.remainder(h, strip=h not in cs).is_zero() for h in hyps if not h.is_zero())


# ---- the thesis's examples ------------------------------------------------------------------------------
def _ring(order):
    return PolyRing(list(reversed(order)), "ZZ")


def test_two_squares_chain_factors_and_four_components():
    """Running example 2: the class-x2 member is (x2 − u1)(x2 + u1)(u1² + u2²); 4 components, prem = 0 on
    the two where the squares are on opposite sides (spec §4.1, check 22)."""
    u1, u2, u3, u4, x1, x2, x3, x4 = sympy.symbols("u1:5 x1:5")
    order = [u1, u2, u3, u4, x2, x1, x4, x3]
    S = _ring(order)
    hyps = [
        x1 * u1 + x2 * u2,
        x1**2 + x2**2 - u1**2 - u2**2,
        x3 * u3 + x4 * u4,
        x3**2 + x4**2 - u3**2 - u4**2,
    ]
    concl = S((x1 - x3) ** 2 + (x2 - x4) ** 2 - (u1 + u3) ** 2 - (u2 + u4) ** 2)
    chain = characteristic_set([S(h) for h in hyps])
    assert chain[0] == S((x2 - u1) * (x2 + u1) * (u1**2 + u2**2))
    assert factor_member(chain[0]) == [S(x2 - u1), S(x2 + u1)]
    comps = split(chain)
    assert len(comps) == 4
    zero = {(str(c[0]), str(c[2])) for c in comps if remainder(concl, c).is_zero()}
    assert zero == {("x2 - u1", "x4 + u3"), ("x2 + u1", "x4 - u3")}


def test_butterfly_chou_four_components_and_the_coincidences():
    """Running example 3, Chou's parametrisation: C = A and D = B are split off as components (the tower
    test); the conclusion x6 + x7 = 0 reduces to 0 only on the component without coincidence."""
    u1, u2, u3, u4 = sympy.symbols("u1:5")
    xs = sympy.symbols("x1:8")
    x1, x2, x3, x4, x5, x6, x7 = xs

    def col(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    def d2(p, q):
        return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2

    E, O, A, B = (0, 0), (u1, 0), (u2, u3), (x1, u4)  # noqa: E741 (the thesis's names)
    C, D, F, G = (x2, x3), (x4, x5), (0, x6), (0, x7)
    hyps = [d2(O, B) - d2(O, A), col(E, A, C), d2(O, C) - d2(O, A), col(E, B, D), d2(O, D) - d2(O, A)]
    hyps += [col(A, D, F), col(B, C, G)]
    S = _ring([u1, u2, u3, u4, *xs])
    comps = split(characteristic_set([S(h) for h in hyps]))
    assert len(comps) == 4
    flags = sorted(
        (S(x2 - u2) in c, S(x4 - x1) in c, remainder(S(x6 + x7), c, strip=True).is_zero()) for c in comps
    )
    assert flags == [(False, False, True), (False, True, False), (True, False, False), (True, True, False)]


def test_initials_and_classes_follow_the_ring_order():
    f = R.from_sympy(U * Y**2 + X * Y + V)
    assert pclass(f) == 4 and initial(f) == R(U) and pclass(R(V**3)) == 1 and pclass(R(5)) == 0
    assert TriangularSet([R(U * X - 1), f]).initial_factors() == [R(U)]


def test_contradictory_chain_is_a_constant():
    assert characteristic_set([R(X - U), R(X - U - 1)]) == [R.one]


@pytest.mark.parametrize("domain", ["ZZ", "QQ"])
def test_members_of_another_ring_are_refused(domain):
    other = PolyRing([Y, X], domain)
    with pytest.raises(TypeError):
        TriangularSet([R(X - U), other(Y - X)])
