"""Gröbner bases on the engine (symnum.polys.groebner) against SymPy's reduced bases and the basis check."""

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from symnum.polys import systems
from symnum.polys.groebner import (
    eliminate,
    groebner,
    ideal_member,
    is_groebner,
    normal_form,
    saturation,
)
from symnum.polys.ring import PolyRing, RingError

P = 32003
x, y, z, t, u, v = sympy.symbols("x y z t u v")
TWISTED = ([y - x**2, z - x**3], [x, y, z])  # the twisted cubic (t, t², t³), x = t largest


def _sympy_basis(polys, gens, domain, order):
    if domain == "QQ":
        return [
            sympy.Poly(e, *gens, domain="QQ") for e in sympy.groebner(polys, *gens, order=order, domain="QQ")
        ]
    basis = sympy.groebner(polys, *gens, order=order, modulus=P)
    return [sympy.Poly(e, *gens, modulus=P) for e in basis.exprs]


def _ours(polys, gens, domain, order, **kw):
    R = PolyRing(gens, domain, order)
    basis = groebner(R.from_sympy_list(polys), **kw)
    if domain == "QQ":
        return [sympy.Poly(g.to_sympy(), *gens, domain="QQ") for g in basis]
    return [sympy.Poly(g.to_sympy(), *gens, modulus=P) for g in basis]


SYSTEMS = {
    "katsura-4": systems.katsura(4),
    "cyclic-4": systems.cyclic(4),
    "cyclic-5": systems.cyclic(5),
    "twisted-cubic": TWISTED,
}
# SymPy needs 5–45 s for these lex bases: in the slow run only
SLOW_FOR_SYMPY = {("katsura-4", "QQ", "lex"), ("cyclic-5", "QQ", "lex")}
SLOW_FOR_SYMPY |= {("katsura-4", f"GF({P})", "lex"), ("cyclic-5", f"GF({P})", "lex")}
CASES = [
    pytest.param(name, dom, order, marks=[pytest.mark.slow] if (name, dom, order) in SLOW_FOR_SYMPY else [])
    for name in SYSTEMS
    for dom in ("QQ", f"GF({P})")
    for order in ("grevlex", "lex")
]


@pytest.mark.parametrize("name, domain, order", CASES)
def test_reduced_basis_is_sympys(name, domain, order):
    polys, gens = SYSTEMS[name]
    ours = _ours(polys, gens, domain, order)
    assert ours == _sympy_basis(polys, gens, "QQ" if domain == "QQ" else "GF", order)


@pytest.mark.parametrize("order", ["grevlex", "lex"])
def test_our_loop_and_flints_agree(order):
    # two independent algorithms (Gebauer–Möller loop, FLINT's naive Buchberger) give one reduced basis
    polys, gens = systems.cyclic(5)
    assert _ours(polys, gens, "QQ", order, method="buchberger") == _ours(
        polys, gens, "QQ", order, method="flint"
    )


def test_lex_katsura4_over_qq_by_both_routes_in_the_default_run():
    polys, gens = systems.katsura(4)
    R = PolyRing(gens, "QQ", "lex")
    basis = groebner(R.from_sympy_list(polys))
    assert is_groebner(basis) and all(ideal_member(p, basis) for p in R.from_sympy_list(polys))
    # the last element is the eliminant in x4: its degree is the number of solutions, 2^4
    assert basis[-1].variables() == ["x4"] and basis[-1].degree("x4") == 16
    # the same ideal from its grevlex basis
    G = PolyRing(gens, "QQ", "grevlex")
    again = groebner([g.set_ring(R) for g in groebner(G.from_sympy_list(polys))])
    assert again == basis


def test_zz_basis_is_the_primitive_qq_basis():
    polys, gens = systems.katsura(4)
    Q, Z = PolyRing(gens, "QQ", "grevlex"), PolyRing(gens, "ZZ", "grevlex")
    over_q = groebner(Q.from_sympy_list(polys))
    over_z = groebner(Z.from_sympy_list(polys))
    assert len(over_q) == len(over_z)
    for a, b in zip(over_q, over_z, strict=True):
        assert b.raw.content() == 1 and b.raw.leading_coefficient() > 0
        assert b.set_ring(Q) == a * b.raw.leading_coefficient()


def test_parametric_basis_is_sympys_over_the_fraction_field():
    # a circle through the origin met by a line (coefficients in u, v), and a point built on it
    polys = [x**2 + y**2 - 2 * u * x, v * x - y, (u + v) * z - x * y]
    gens = [z, y, x]
    R = PolyRing(gens, params=[u, v])
    ours = groebner(R.from_sympy_list(polys))
    ref = sympy.groebner(polys, *gens, order="lex", domain=sympy.QQ.frac_field(u, v))
    assert len(ours) == len(ref.exprs)
    for g, h in zip(ours, ref.exprs, strict=True):
        lc = g.to_dict()[max(g.to_dict())]  # the x-leading coefficient, an element of QQ(u, v)
        assert sympy.cancel((g / lc).to_sympy() - h) == 0
        # primitive over ZZ[u, v]: no factor free of the variables left
        assert g.content() == R.one


def test_parametric_unit_ideal_and_generic_membership():
    R = PolyRing([x, y], params=[u])
    X, Y = R.gens
    (U,) = R.params
    assert groebner([U * X - 1, U * X - 2]) == [R.one]  # 1/u = 2/u has no solution over QQ(u)
    assert ideal_member(Y - U**2, [U * X - 1, X * Y - U])
    assert not ideal_member(Y - U, [U * X - 1, X * Y - U])


def test_normal_form_over_qq_of_u_is_exact():
    R = PolyRing([x, y], params=[u])
    X, Y = R.gens
    (U,) = R.params
    basis = groebner([U * X - 1, Y**2 - U])
    nf = normal_form(X**3 * Y + X, basis)
    assert nf == Y / U**3 + 1 / U  # x = 1/u; y stays (y² = u)
    ref = sympy.groebner([u * x - 1, y**2 - u], x, y, order="lex", domain=sympy.QQ.frac_field(u))
    assert sympy.cancel(nf.to_sympy() - ref.reduce(x**3 * y + x)[1]) == 0


@pytest.mark.parametrize("domain", ["QQ", f"GF({P})"])
def test_is_groebner_on_katsura6(domain):
    polys, gens = systems.katsura(6)
    R = PolyRing(gens, domain, "grevlex")
    F = R.from_sympy_list(polys)
    basis = groebner(F)
    assert len(basis) == 41 and is_groebner(basis)
    assert not is_groebner(F)
    assert all(normal_form(f, basis).is_zero() for f in F)
    loop = groebner(F, reduced=False)  # the loop's basis before inter-reduction: a basis too
    assert is_groebner(loop) and groebner(loop) == basis


def test_is_groebner_on_eco6_and_noon4():
    for polys, gens in (systems.eco(6), systems.noon(4)):
        R = PolyRing(gens, "QQ", "grevlex")
        basis = groebner(R.from_sympy_list(polys))
        assert is_groebner(basis)
        assert all(normal_form(f, basis).is_zero() for f in R.from_sympy_list(polys))


def _s_pairs_reduce_to_zero(basis):
    """Buchberger's criterion checked naively: every S-polynomial's normal form is 0 (no criteria)."""
    R = basis[0].ring
    for i, f in enumerate(basis):
        for g in basis[i + 1 :]:
            mf, mg = f.raw.monomial(0), g.raw.monomial(0)
            m = tuple(max(a, b) for a, b in zip(mf, mg, strict=True))
            sf = (
                R.from_dict({tuple(a - b for a, b in zip(m, mf, strict=True)): 1})
                * g.raw.leading_coefficient()
            )
            sg = (
                R.from_dict({tuple(a - b for a, b in zip(m, mg, strict=True)): 1})
                * f.raw.leading_coefficient()
            )
            if not normal_form(sf * f - sg * g, basis).is_zero():
                return False
    return True


_polys3 = st.lists(
    st.dictionaries(
        st.tuples(*[st.integers(0, 2)] * 3), st.integers(-3, 3).filter(bool), min_size=1, max_size=4
    ),
    min_size=1,
    max_size=3,
)


@settings(max_examples=60, deadline=None)
@given(_polys3, st.sampled_from(["lex", "deglex"]))
def test_random_ideals_basis_check_and_sympy(terms, order):
    R = PolyRing([x, y, z], f"GF({P})", order)
    polys = [R.from_dict(d) for d in terms]
    polys = [p for p in polys if p]
    # the chain criterion of is_groebner decides as the naive check does, on bases and on non-bases
    assert is_groebner(polys) == _s_pairs_reduce_to_zero(polys)
    basis = groebner(polys)
    assert is_groebner(basis) and _s_pairs_reduce_to_zero(basis)
    assert all(normal_form(p, basis).is_zero() for p in polys)
    exprs = [p.to_sympy() for p in polys]
    if exprs:
        ref = sympy.groebner(exprs, x, y, z, order="grlex" if order == "deglex" else order, modulus=P)
        assert [sympy.Poly(g.to_sympy(), x, y, z, modulus=P) for g in basis] == [
            sympy.Poly(e, x, y, z, modulus=P) for e in ref.exprs
        ]


def test_ideal_membership_twisted_cubic():
    R = PolyRing([x, y, z], "QQ", "grevlex")
    X, Y, Z = R.gens
    H = [Y - X**2, Z - X**3]
    assert ideal_member(Y**3 - Z**2, H)  # t⁶ − t⁶
    assert ideal_member(X * Z - Y**2, H)
    assert not ideal_member(X * Y - Z + 1, H)
    assert ideal_member(R.zero, H)


def test_elimination_twisted_cubic_implicitisation():
    # Cox–Little–O'Shea, Ch. 3 §3: the implicit equations of (t, t², t³)
    R = PolyRing([t, x, y, z], "QQ", "grevlex")
    T, X, Y, Z = R.gens
    gens = eliminate([X - T, Y - T**2, Z - T**3], [T])
    assert gens and all(g.degree(T) <= 0 for g in gens)
    S = PolyRing([x, y, z], "QQ", "lex")
    ours = groebner([g.set_ring(S) for g in gens])
    ref = sympy.groebner([y - x**2, z - x**3], x, y, z, order="lex", domain="QQ").exprs
    assert [g.to_sympy() for g in ours] == list(ref)


def test_elimination_over_zz_and_qq_of_u():
    R = PolyRing([t, x, y], "ZZ", "lex")
    T, X, Y = R.gens
    assert eliminate([2 * X - T**2, Y - T], [T]) == [2 * X - Y**2]  # primitive, positive in lex
    K = PolyRing([t, x], params=[u])
    T, X = K.gens
    (U,) = K.params
    assert eliminate([U * T - 1, X - T**2], [T]) == [U**2 * X - 1]


def test_saturation_removes_embedded_and_degenerate_components():
    R = PolyRing([x, y], "QQ", "grevlex")
    X, Y = R.gens
    assert saturation([X**2, X * Y], Y) == [X]  # the embedded point at the origin removed
    assert saturation([X**2 * Y, X * Y**2], X) == [Y]
    assert saturation([X * Y, X**2], X) == [R.one]
    # the saturation against SymPy's elimination of the Rabinowitsch variable
    H = [X**3 - X * Y**2, X**2 * Y - Y**3]
    w = sympy.Symbol("w")
    ref = sympy.groebner(
        [x**3 - x * y**2, x**2 * y - y**3, 1 - w * (x - y)], w, x, y, order="lex", domain="QQ"
    )
    kept = [e for e in ref.exprs if w not in e.free_symbols]
    S = PolyRing([x, y], "QQ", "lex")
    assert [g.set_ring(S) for g in groebner([g.set_ring(S) for g in saturation(H, X - Y)])] == groebner(
        S.from_sympy_list(kept)
    )


def test_saturation_over_qq_of_u_by_an_initial():
    # the degenerate component x = 0 of x·y = 0 is removed by saturating with the initial x
    K = PolyRing([x, y], params=[u])
    X, Y = K.gens
    (U,) = K.params
    assert saturation([X * Y, X**2 - U * X], X) == [X - U, Y]


def test_deadline_is_called_in_the_pair_loop():
    class Budget:
        calls = 0

        def check(self):
            self.calls += 1
            if self.calls > 3:
                raise TimeoutError("time is up")

    polys, gens = systems.katsura(5)
    R = PolyRing(gens, "QQ", "grevlex")
    with pytest.raises(TimeoutError, match="time is up"):
        groebner(R.from_sympy_list(polys), timeout=Budget())


def test_clear_errors():
    R, S = PolyRing([x, y], "QQ"), PolyRing([x, y], "GF(7)")
    with pytest.raises(RingError, match="mixed"):
        groebner([R.gens[0], S.gens[1]])
    with pytest.raises(ValueError, match="empty"):
        groebner([])
    with pytest.raises(TypeError, match="from_sympy"):
        groebner([x**2 - y])
    with pytest.raises(ValueError, match="unknown method"):
        groebner([R.gens[0]], method="f4")
    with pytest.raises(ValueError, match="QQ or ZZ"):
        groebner([S.gens[0]], method="flint")
    with pytest.raises(ValueError, match="lex"):
        PolyRing([x, y], order="grevlex", params=[u])
    assert groebner([R.zero]) == [] and groebner([R(3), R.gens[0]]) == [R.one]
