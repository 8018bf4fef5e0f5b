"""The area method on the exact engine (issue 14): steps agree with SymPy, quadratic constructions."""

import random

import flint
import pytest
import sympy

from symnum.polys.fraction import FracElement
from symnum.proving import eliminate, parse_statement, prove_area, vector_model
from symnum.proving.area import _coefficients, _eliminate, _norm, _reduce, _split
from symnum.proving.corpora import corpus_path
from symnum.proving.gclc import read_gclc, swapped_conjecture
from symnum.proving.proof import Deadline

MEDIANS = """expect: true
points A B C
A1 = midpoint(B, C)
B1 = midpoint(A, C)
C1 = midpoint(A, B)
G = intersection(line(B, B1), line(C, C1))
show collinear(A, G, A1)
"""
#: power of a point: a secant through P and Q meets the circle at X1 (quadratic) and Y1 (the other
#: intersection, rational), a second one through a point B of the circle at Y2: PX1·PY1 = PB·PY2
POWER = """expect: {expect}
points O A P Q
k = circle(O, A)
X1 = intersection(line(P, Q), k)
Y1 = other_intersection(line(P, Q), k, X1)
B = on_circle(k)
Y2 = other_intersection(line(P, B), k, B)
show {show}
"""
EQUILATERAL = """expect: true
points A B
C = intersection(circle(A, B), bisector(A, B))
G = centroid(A, B, C)
H = orthocentre(A, B, C)
show equal_point(G, H)
"""


def _sym(f, names="t y z"):
    """A FLINT polynomial as a SymPy expression (its terms; no parsing of text)."""
    syms = sympy.symbols(names)
    return sympy.Add(
        *[int(c) * sympy.Mul(*[s**e for s, e in zip(syms, m, strict=True)]) for m, c in f.terms()]
    )


def _sympy_steps(st):
    backend, (concl, *_) = vector_model(st, capacity=200)  # room for the invariants of the elimination
    steps = _eliminate(backend, concl, Deadline(None))
    return backend, [(name, backend.to_sympy(e)) for name, e in steps]


@pytest.mark.parametrize(
    "text", [MEDIANS, EQUILATERAL, POWER.format(expect="true", show="cocyclic(A, X1, Y1, B)")]
)
def test_each_step_is_the_sympy_substitution_of_the_rule(text):
    """Step k = step k−1 with the invariants of the point replaced by their expansions (SymPy's
    ``cancel`` as the oracle); for a quadratic point, equal modulo its quadratic, of degree ≤ 1 in t."""
    backend, steps = _sympy_steps(parse_statement(text))
    sym = {slot: sympy.Symbol(backend.names[slot]) for slot in backend.atoms}
    for (_, before), (name, after) in zip(steps, steps[1:], strict=False):
        subs = {
            sym[s]: backend.to_sympy(backend.expansions[s])
            for s in backend.slots_of(name)
            if s in backend.expansions
        }
        expected = sympy.cancel(before.xreplace(subs))
        if name not in backend.quadratics:
            assert sympy.cancel(after - expected) == 0, name
            continue
        slot, *coeffs = backend.quadratics[name]
        t = sympy.Symbol(backend.names[slot])
        a, b, c = (backend.to_sympy(FracElement(backend.field, p, backend.one.num)) for p in coeffs)
        q = a * t**2 + b * t + c
        diff = sympy.numer(sympy.together(after - expected))
        assert sympy.rem(sympy.expand(diff), sympy.expand(q), t) == 0, name
        assert sympy.degree(sympy.numer(after), t) <= 1 and sympy.degree(sympy.denom(after), t) <= 1


def test_medians_steps_and_engine_elements():
    st = parse_statement(MEDIANS)
    steps = dict(eliminate(st))
    BA1, CA1 = sympy.Symbol("[B,A1]"), sympy.Symbol("[C,A1]")
    assert steps["B1"] == (BA1 + CA1) / 3 and steps["A1"] == 0
    backend, (concl,) = vector_model(st)
    final = _eliminate(backend, concl, Deadline(None))[-1][1]
    assert final.is_zero() and final.field == backend.field


def test_a_small_field_grows_and_gives_the_same_steps():
    st = parse_statement(EQUILATERAL)
    small, (c_small, _) = vector_model(st, capacity=2)
    default, (c_default, _) = vector_model(st)
    assert 2 < small.capacity and len(small.names) <= small.capacity and small.names == default.names
    steps = [
        [(n, b.to_sympy(e)) for n, e in _eliminate(b, c, Deadline(None))]
        for b, c in ((small, c_small), (default, c_default))
    ]
    assert steps[0] == steps[1] and steps[0][-1][1] == 0


def _random_poly(ctx, rnd, nvars, degree, terms):
    gens = ctx.gens()
    out = ctx.from_dict({})
    for _ in range(terms):
        m = ctx.constant(rnd.randint(-9, 9))
        for _ in range(rnd.randint(0, degree)):
            m = m * gens[rnd.randrange(nvars)]
        out = out + m
    return out


def test_reduction_by_a_quadratic_is_sympy_prem_and_split_is_the_coefficients():
    rnd = random.Random(5)
    ctx = flint.fmpz_mpoly_ctx.get(["t", "y", "z"], "lex")
    t, y, z = sympy.symbols("t y z")
    for _ in range(30):
        f = _random_poly(ctx, rnd, 3, 6, 8)
        a, b, c = (_random_poly(ctx, rnd, 3, 2, 3).subs({0: 0}) for _ in range(3))
        if a.is_zero():
            continue
        r, k = _reduce(f, 0, a, b, c)
        fs, qs = _sym(f), _sym(a * ctx.gens()[0] ** 2 + b * ctx.gens()[0] + c)
        if sympy.degree(fs, t) >= 2:
            assert k == sympy.degree(fs, t) - 1
            assert sympy.expand(_sym(r) - sympy.prem(fs, qs, t)) == 0
        coeffs = _coefficients(f, 0)
        assert [_sym(p) for p in coeffs] == [sympy.expand(fs).coeff(t, j) for j in range(len(coeffs))]
        parts = _split(f, [0, 2])
        rebuilt = sum(_sym(p) * t**i * z**j for (i, j), p in parts.items())
        assert sympy.expand(rebuilt - fs) == 0


def test_norm_is_the_resultant_with_the_quadratic():
    """(g + h t)(g + h t̄)·a = a g² − b g h + c h² = Res_t(a t² + b t + c, g + h t)."""
    rnd = random.Random(8)
    ctx = flint.fmpz_mpoly_ctx.get(["t", "y", "z"], "lex")
    t = sympy.Symbol("t")
    for _ in range(20):
        a, b, c, g, h = (_random_poly(ctx, rnd, 3, 2, 3).subs({0: 0}) for _ in range(5))
        if a.is_zero():
            continue
        f = g + h * ctx.gens()[0]
        norm = _norm(f, [(0, a, b, c)], Deadline(None))
        q = a * ctx.gens()[0] ** 2 + b * ctx.gens()[0] + c
        assert sympy.expand(_sym(norm) - sympy.resultant(_sym(q), _sym(f), t)) == 0


def test_line_circle_intersection_theorem_proved_false_variants_disproved():
    true = prove_area(
        parse_statement(POWER.format(expect="true", show="equal_products(P, X1, P, Y1, P, B, P, Y2)"))
    )
    assert true.status == "proved" and "both roots" in true.certificate[0]
    for show in ("equal_products(P, X1, P, X1, P, B, P, Y2)", "equal_length(P, X1, P, Y1)"):
        false = prove_area(parse_statement(POWER.format(expect="false", show=show)))
        assert false.status == "disproved", false


def test_equilateral_triangle_centroid_is_orthocentre():
    p = prove_area(parse_statement(EQUILATERAL))
    assert p.status == "proved", p


def test_a_statement_true_on_one_choice_of_roots_is_not_disproved():
    """X and Y are the same intersection: equal when the same root is taken, not otherwise."""
    st = parse_statement(
        "expect: true\npoints O A P\nX = intersection(line(O, P), circle(O, A))\n"
        "Y = intersection(line(O, P), circle(O, A))\nshow equal_point(X, Y)\n"
    )
    p = prove_area(st)
    assert p.status == "unknown" and "some choices of the roots" in p.reason, p


GCLC_QUADRATIC = (
    "thm_0085_Incenter",  # the internal bisector: a hidden point at distance BA on BC (two roots)
    "thm_0170_ThreeSquares",  # t² = 1: the quadratic splits, both roots hold
    "thm_0235_Example35",  # the apex of an equilateral triangle
    "thm_0292_Example92",  # a line through the centre and a circle
)


@pytest.mark.parametrize("stem", GCLC_QUADRATIC)
def test_gclc_quadratic_constructions_proved_and_swapped_points_disproved(stem):
    th = read_gclc(corpus_path("gclc:GoranPredovicCollection") / f"{stem}.gcl")
    backend, _ = vector_model(th.statements[0])
    assert backend.quadratics
    assert prove_area(th.statements[0]).status == "proved"
    _, st, residual = swapped_conjecture(th, 0)
    assert residual > 1e-6 and prove_area(st).status == "disproved"
