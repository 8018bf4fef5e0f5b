"""The exact engine (symnum.polys.ring) against SymPy on random polynomials (hypothesis): products, exact
quotients, pseudo-remainders, gcds, resultants, discriminants and factorisations over ℤ, ℚ, 𝔽ₚ and ℚ(u);
conversions; errors."""

import itertools
import math
from fractions import Fraction

import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from symnum.polys.ring import (
    ExactDivisionError,
    NotPolynomialError,
    PolyElement,
    PolyRing,
    RingError,
    UnknownVariableError,
)

P = 1000003
X, Y, Z = sympy.symbols("x y z")
U, V = sympy.symbols("u v")
RINGS = {
    "ZZ": PolyRing([X, Y, Z], "ZZ"),
    "QQ": PolyRing([X, Y, Z], "QQ", "grevlex"),
    "GF": PolyRing([X, Y, Z], f"GF({P})", "deglex"),
    "QQ(u)": PolyRing([X, Y], params=[U, V]),
}
KINDS = list(RINGS)
SYMS = {k: R.symbols + R.param_symbols for k, R in RINGS.items()}

small = st.integers(-6, 6)
large = st.integers(-(2**80), 2**80)
fractions = st.fractions(min_value=-20, max_value=20, max_denominator=12)


def _coefficients(kind, big):
    ints = st.one_of(small, large) if big else small
    return st.one_of(ints, fractions) if kind == "QQ" else ints


@st.composite
def polys(draw, kind, big=True, max_deg=3, max_terms=6, allow_zero=True):
    """A random element: zero, a constant, sparse (a few terms of any degree) or dense (every monomial of
    degree ≤ 2 in two of the variables); over ℚ(u) the parameters are exponents like the variables."""
    R = RINGS[kind]
    n = len(SYMS[kind])
    coeff = _coefficients(kind, big)
    shape = draw(st.sampled_from(["zero", "constant", "sparse", "sparse", "dense"] if allow_zero else
                                 ["constant", "sparse", "sparse", "dense"]))  # fmt: skip
    if shape == "zero":
        return R.zero
    if shape == "constant":
        return R(draw(coeff.filter(bool)))
    if shape == "sparse":
        mono = st.tuples(*[st.integers(0, max_deg)] * n)
        terms = draw(st.dictionaries(mono, coeff, min_size=1, max_size=max_terms))
    else:
        a, b = draw(st.lists(st.integers(0, n - 1), min_size=2, max_size=2, unique=True))
        terms = {}
        for i in range(3):
            for j in range(3 - i):
                m = [0] * n
                m[a], m[b] = i, j
                terms[tuple(m)] = draw(coeff)
    f = _element(R, terms)
    return f if allow_zero or not f.is_zero() else R.one


def _element(R, terms):
    """An element from exponents over the variables and parameters (integers or fractions)."""
    if R.kind != "QQ(u)":
        return R.from_dict(terms)
    den = math.lcm(*(Fraction(c).denominator for c in terms.values()))
    raw = R.ctx.from_dict({m: int(Fraction(c) * den) for m, c in terms.items()})
    return PolyElement(R, raw, None if den == 1 else R.ctx.constant(den))


def _sympy_poly(kind, e, gens=None):
    gens = gens or SYMS[kind]
    if kind == "GF":
        return sympy.Poly(e, *gens, modulus=P)
    return sympy.Poly(e, *gens, domain="QQ")


def _equal(kind, ours, expr):
    """An engine element equals a SymPy expression (exactly; modulo p over GF(p))."""
    if kind == "GF":
        return _sympy_poly(kind, ours.to_sympy()) == _sympy_poly(kind, expr)
    return sympy.expand(ours.to_sympy() - expr) == 0


def _unit_ratio(kind, a, b):
    """a / b is a unit of the domain: a non-zero number, or over ℚ(u) a function of u alone."""
    if a.is_zero() or b == 0:
        return a.is_zero() and b == 0
    if kind == "GF":
        pa, pb = _sympy_poly(kind, a.to_sympy()), _sympy_poly(kind, b)
        return pa.monic() == pb.monic()
    ratio = sympy.cancel(a.to_sympy() / b)
    return not (ratio.free_symbols & set(RINGS[kind].symbols)) and ratio != 0


kinds = st.sampled_from(KINDS)


# ---- arithmetic --------------------------------------------------------------------------------------
@given(st.data(), kinds)
def test_product_and_sum_agree_with_sympy(data, kind):
    f, g = data.draw(polys(kind)), data.draw(polys(kind))
    F, G = f.to_sympy(), g.to_sympy()
    if kind == "QQ(u)":  # denominators in u: compare as rational functions
        assert sympy.cancel((f * g).to_sympy() - F * G) == 0
        assert sympy.cancel((f - g).to_sympy() - (F - G)) == 0
        return
    assert _equal(kind, f * g, F * G)
    assert _equal(kind, f + g, F + G) and _equal(kind, f - g, F - G)
    assert _equal(kind, f**2, F**2)


@given(st.data(), kinds)
def test_exact_quotient_of_a_product(data, kind):
    f = data.draw(polys(kind))
    g = data.draw(polys(kind, allow_zero=False))
    assert (f * g).exquo(g) == f
    if kind != "QQ(u)":
        q, r = sympy.div(_sympy_poly(kind, (f * g).to_sympy()), _sympy_poly(kind, g.to_sympy()))
        assert r.is_zero and _equal(kind, f, q.as_expr())
    if not g.is_coefficient() and not f.is_zero():
        with pytest.raises(ExactDivisionError):
            (f * g + 1).exquo(g)


@given(st.data(), st.sampled_from(["ZZ", "QQ", "GF", "QQ(u)"]), st.sampled_from([0, 1]))
def test_pseudo_remainder_is_sympys(data, kind, var):
    R = RINGS[kind]
    f = data.draw(polys(kind, allow_zero=False))
    g = data.draw(polys(kind, big=False, allow_zero=False, max_deg=2, max_terms=4))
    if kind == "QQ(u)":  # prem of the numerators in ℤ[x, u] (the denominators are units)
        f, g = R._new(f.raw), R._new(g.raw)
    x = R.symbols[var]
    r = f.prem(g, x)
    if f.degree(x) < g.degree(x):  # nothing to divide (sympy.prem fails here: a negative power of lc)
        assert r == f
    elif kind == "GF":
        gens = [x] + [s for s in SYMS[kind] if s != x]
        ref = _sympy_poly(kind, f.to_sympy(), gens).prem(_sympy_poly(kind, g.to_sympy(), gens))
        assert _sympy_poly(kind, r.to_sympy()) == _sympy_poly(kind, ref.as_expr())
    else:
        assert sympy.expand(r.to_sympy() - sympy.prem(f.to_sympy(), g.to_sympy(), x)) == 0
    if g.degree(x) > 0:
        assert r.degree(x) < g.degree(x)


@settings(max_examples=120)  # sympy.gcd is the slow side
@given(st.data(), kinds)
def test_gcd_up_to_units(data, kind):
    a, b = data.draw(polys(kind, big=False)), data.draw(polys(kind, big=False))
    c = data.draw(polys(kind, big=False, max_deg=2, allow_zero=False))
    f, g = a * c, b * c
    h = f.gcd(g)
    if kind == "GF":
        ref = sympy.gcd(_sympy_poly(kind, f.to_sympy()), _sympy_poly(kind, g.to_sympy())).as_expr()
    else:
        ref = sympy.gcd(f.to_sympy(), g.to_sympy())
    assert _unit_ratio(kind, h, ref)
    if not h.is_zero():
        f.exquo(h), g.exquo(h)  # a common divisor: exact quotients


def _sylvester(f, g, x):
    """The Sylvester matrix of f and g in x (rows: x^(n−1)·f … f, x^(m−1)·g … g)."""
    a, b = sympy.Poly(f, x).all_coeffs(), sympy.Poly(g, x).all_coeffs()
    m, n = len(a) - 1, len(b) - 1
    rows = [[0] * i + a + [0] * (n - 1 - i) for i in range(n)]
    rows += [[0] * i + b + [0] * (m - 1 - i) for i in range(m)]
    return sympy.Matrix(rows)


def _determinant(kind, matrix):
    """Leibniz's formula on SymPy polynomials (the Sylvester matrices here are at most 4×4)."""
    n = matrix.rows
    total = _sympy_poly(kind, 0)
    for perm in itertools.permutations(range(n)):
        sign = (-1) ** sum(1 for i in range(n) for j in range(i + 1, n) if perm[i] > perm[j])
        term = _sympy_poly(kind, sign)
        for i, j in enumerate(perm):
            term = term * _sympy_poly(kind, matrix[i, j])
        total = total + term
    return total.as_expr()


@settings(max_examples=80)  # SymPy's side (Leibniz on polynomial entries) is the slow one
@given(st.data(), st.sampled_from(["ZZ", "QQ", "GF"]), st.sampled_from([0, 2]))
def test_resultant_is_the_sylvester_determinant(data, kind, var):
    R = RINGS[kind]
    x = R.symbols[var]
    xs = R.gens[var]
    # a + x·b with b ≠ 0: of positive degree in x
    f = data.draw(polys(kind, big=False, max_deg=1, max_terms=3))
    f = f + xs * data.draw(polys(kind, big=False, allow_zero=False, max_deg=1, max_terms=3))
    g = data.draw(polys(kind, max_deg=2, max_terms=3)) + xs * data.draw(
        polys(kind, allow_zero=False, max_deg=1, max_terms=2)
    )
    assume(f.degree(x) > 0 and g.degree(x) > 0)
    ours = f.resultant(g, x)
    # the definition, not sympy.resultant: it has the wrong sign when deg f < deg g and deg f·deg g
    # is odd (sympy.resultant(x + 2, x**3, x) == 8; the Sylvester determinant is −8)
    assert _equal(kind, ours, _determinant(kind, _sylvester(f.to_sympy(), g.to_sympy(), x)))
    if f.degree(x) >= g.degree(x) and kind != "GF":
        assert sympy.expand(ours.to_sympy() - sympy.resultant(f.to_sympy(), g.to_sympy(), x)) == 0


@given(st.data(), st.sampled_from(["ZZ", "QQ"]), st.sampled_from([0, 1]))
def test_discriminant_is_sympys(data, kind, var):
    R = RINGS[kind]
    f = data.draw(polys(kind, max_deg=3, max_terms=5))
    x = R.symbols[var]
    assert sympy.expand(f.discriminant(x).to_sympy() - sympy.discriminant(f.to_sympy(), x)) == 0


# ---- factorisation -------------------------------------------------------------------------------------
def _normal_factors(kind, factors, gens):
    """Factors as a multiset of primitive integer polynomials with a positive leading coefficient."""
    out = []
    for f, e in factors:
        p = sympy.Poly(f, *gens, domain="QQ")
        if p.is_ground or (kind == "QQ(u)" and not (p.free_symbols & {X, Y})):
            continue  # units (numbers; over ℚ(u) the factors free of x)
        _, q = p.clear_denoms(convert=True)
        q = q.primitive()[1]
        out.append((q if q.LC() > 0 else -q, e))
    return sorted(out, key=str)


@settings(max_examples=80)  # sympy.factor_list is the slow side
@given(st.data(), st.sampled_from(["ZZ", "QQ", "QQ(u)"]))
def test_factorisation_is_sympys(data, kind):
    R = RINGS[kind]
    parts = [data.draw(polys(kind, big=False, max_deg=2, max_terms=3, allow_zero=False)) for _ in range(3)]
    f = parts[0] * parts[1] * parts[1] * parts[2]
    if kind == "QQ(u)":
        f = R._new(f.raw)
    unit, factors = f.factor()
    product = unit
    for g, e in factors:
        product = product * g**e
    assert product == f
    ref = sympy.factor_list(f.to_sympy(), *SYMS[kind])[1]
    gens = SYMS[kind]
    ours = _normal_factors(kind, [(g.to_sympy(), e) for g, e in factors], gens)
    assert ours == _normal_factors(kind, ref, gens)


@settings(max_examples=80)
@given(st.data())
def test_factorisation_over_gf_p(data):
    """Multivariate: the product is the input (SymPy has no multivariate factorisation over 𝔽ₚ);
    univariate: the factors are SymPy's."""
    R = RINGS["GF"]
    parts = [data.draw(polys("GF", big=False, max_deg=2, allow_zero=False)) for _ in range(2)]
    f = parts[0] * parts[1] ** 2
    unit, factors = f.factor()
    product = unit
    for g, e in factors:
        product = product * g**e
    assert product == f
    x = R.symbols[0]
    h = f.subs({Y: 3, Z: 5})
    if h.degree(x) > 0:
        _, ref = sympy.Poly(h.to_sympy(), x, modulus=P).factor_list()
        mine = h.factor()[1]
        key = lambda fe: str(fe[0].monic()) + str(fe[1])  # noqa: E731
        assert sorted(((sympy.Poly(g.to_sympy(), x, modulus=P), e) for g, e in mine), key=key) == sorted(
            ref, key=key
        )


# ---- conversions ---------------------------------------------------------------------------------------
@given(st.data(), kinds)
def test_sympy_round_trip(data, kind):
    R = RINGS[kind]
    f = data.draw(polys(kind))
    assert R.from_sympy(f.to_sympy()) == f
    assert R(f.to_sympy()) == f and R(f) == f
    if kind != "QQ(u)":
        assert R.from_dict(f.to_dict()) == f


@given(st.data(), st.sampled_from(["ZZ", "QQ", "GF"]))
def test_set_ring_round_trips(data, kind):
    R = RINGS[kind]
    f = data.draw(polys(kind))
    wider = PolyRing([Z, "w", Y, X], R.domain, "lex")  # another order and one more variable
    assert f.set_ring(wider).set_ring(R) == f
    assert _equal(kind, f.set_ring(wider), f.to_sympy())
    if kind == "ZZ":  # ℤ → ℚ → ℤ, and ℤ → 𝔽ₚ is reduction mod p
        q = f.set_ring(RINGS["QQ"])
        assert q.set_ring(R) == f
        assert _equal("GF", f.set_ring(RINGS["GF"]), f.to_sympy())
    if kind != "GF":  # x, y variables and z a parameter: the same polynomial over ℚ(z)
        K = PolyRing([X, Y], params=[Z])
        assert sympy.expand(f.set_ring(K).to_sympy() - f.to_sympy()) == 0
        assert f.set_ring(K).set_ring(RINGS["QQ"]) == f.set_ring(RINGS["QQ"])


def test_conversions_edge_cases():
    R = RINGS["QQ(u)"]
    x, y = R.gens
    u, v = R.params
    f = (x * u - 1) / (u**2 * v)
    assert R.from_sympy(f.to_sympy()) == f and f.den is not None
    assert R.from_sympy(sympy.Poly(X**2 + U * Y, X, Y, U)) == x**2 + u * y
    Q = RINGS["QQ"]
    assert Q.from_sympy(sympy.Rational(3, 7) * X**2).to_sympy() == sympy.Rational(3, 7) * X**2
    assert Q(Fraction(1, 3)) * 3 == Q.one and Q(0) == Q.zero
    big = 2**200 + 1
    assert RINGS["ZZ"](big * X - big).to_sympy() == big * X - big


# ---- errors --------------------------------------------------------------------------------------------
def test_clear_errors():
    ZZ, QQ, GF = RINGS["ZZ"], RINGS["QQ"], RINGS["GF"]
    w = sympy.Symbol("w")
    with pytest.raises(RingError, match="cannot combine"):
        ZZ.gens[0] + GF.gens[0]
    with pytest.raises(RingError, match="cannot combine"):
        QQ.gens[0] * ZZ.gens[0]
    with pytest.raises(UnknownVariableError, match="w is not a variable"):
        ZZ.from_sympy(X + w)
    with pytest.raises(UnknownVariableError, match="not a variable"):
        ZZ.gens[0].degree(w)
    with pytest.raises(UnknownVariableError, match="parameter"):
        RINGS["QQ(u)"].index(U)
    with pytest.raises(NotPolynomialError, match="float"):
        QQ.from_sympy(X + sympy.Float(0.5))
    with pytest.raises(NotPolynomialError):
        QQ(0.5)
    with pytest.raises(NotPolynomialError):
        QQ.from_sympy(sympy.sqrt(X))
    with pytest.raises(TypeError, match="text"):
        QQ("x + 1")
    with pytest.raises(TypeError, match="text"):
        QQ.from_sympy("x")
    with pytest.raises(RingError, match="not an integer"):
        ZZ(sympy.Rational(1, 2))
    with pytest.raises(ValueError, match="prime"):
        PolyRing([X], "GF(12)")
    with pytest.raises(ValueError, match="unknown domain"):
        PolyRing([X], "RR")
    with pytest.raises(ValueError, match="repeated"):
        PolyRing([X, X])
    with pytest.raises(ZeroDivisionError):
        QQ.gens[0] / QQ.zero
    with pytest.raises(ZeroDivisionError):
        QQ.gens[0].prem(QQ.zero, X)
    with pytest.raises(UnknownVariableError):
        ZZ.gens[0].set_ring(PolyRing([Y, Z], "ZZ"))
