"""Bondyfalat 2000, Part III: the checks of spec §11.2 (21–27) with their stated values."""

import itertools
import random
from fractions import Fraction

import pytest
import sympy

from symnum.proving import (
    Binomial,
    bracket_index,
    characteristic_set,
    collinear_relations,
    eliminate,
    elimination_ideal,
    load_statement,
    midpoint_relations,
    prove,
    rabinowitsch,
    remainder,
    split,
)
from symnum.proving.binomial import solve
from symnum.proving.runner import corpus_dir

X = sympy.symbols("x1:11")
x1, x2, x3, x4, x5, x6, x7, x8, x9, x10 = X
Z = sympy.Symbol("z")
H1 = (x3 - x1) * (x8 - x6) - (x4 - x2) * (x7 - x5)
H2 = (x1 - x7) * (x4 - x6) - (x2 - x8) * (x3 - x5)
H3 = (x9 - x3) * (x8 - x4) - (x10 - x4) * (x7 - x3)  # erratum III parallelogram h3: (x10 - x4), spec §12
H3_PRINTED = (x9 - x3) * (x8 - x4) - (x10 - x2) * (x7 - x3)
H4 = (x9 - x1) * (x6 - x2) - (x10 - x2) * (x5 - x1)
S1 = (x5 - x1) * (x8 - x4) - (x6 - x2) * (x7 - x3)
S2 = x3 - x1
C = (x9 - x1) ** 2 + (x10 - x2) ** 2 - (x5 - x9) ** 2 - (x6 - x10) ** 2


# ---- check 21: parallelogram ------------------------------------------------------------------------
def test_21_parallelogram_rabinowitsch_with_ndg():
    ok, basis = rabinowitsch([H1, H2, H3, H4], C, [S1, S2], gens=list(X))
    assert ok and list(basis.exprs) == [1]


def test_21_parallelogram_without_ndg_is_not_proved():
    ok, _ = rabinowitsch([H1, H2, H3, H4], C, gens=list(X))
    assert not ok


def test_21_printed_h3_is_refuted_by_wu():
    st = load_statement(corpus_dir() / "parallelogram-printed-h3.thm")
    assert prove(st, "wu").status == "disproved"


@pytest.mark.slow
def test_21_printed_h3_groebner_is_false():  # ≈ 21 s in sympy (spec performance note)
    ok, _ = rabinowitsch([H1, H2, H3_PRINTED, H4], C, [S1, S2], gens=list(X))
    assert not ok


def test_21_elimination_ideal_is_the_area_of_abc():
    J = [H1, H2, H3, H4, 1 - Z * C]
    keep = [x6, x5, x4, x3, x2, x1]
    gens = elimination_ideal(J, [Z, x10, x9, x8, x7], keep)
    area = x1 * x4 - x1 * x6 - x2 * x3 + x2 * x5 + x3 * x6 - x4 * x5
    assert len(gens) == 1 and sympy.expand(gens[0] - area) == 0 or sympy.expand(gens[0] + area) == 0


# ---- check 22: two squares ------------------------------------------------------------------------
U = sympy.symbols("u1:5")
u1, u2, u3, u4 = U
SQ = [x1 * u1 + x2 * u2, x1**2 + x2**2 - u1**2 - u2**2, x3 * u3 + x4 * u4, x3**2 + x4**2 - u3**2 - u4**2]
SQ_C = (x1 - x3) ** 2 + (x2 - x4) ** 2 - (u1 + u3) ** 2 - (u2 + u4) ** 2
SQ_ORDER = [u1, u2, u3, u4, x2, x1, x4, x3]


def test_22_two_squares_chain_factors_and_components():
    chain = characteristic_set(SQ, SQ_ORDER)
    assert sympy.expand(chain[0] - (x2 - u1) * (x2 + u1) * (u1**2 + u2**2)) == 0
    unsplit = remainder(SQ_C, chain, SQ_ORDER)
    expected = -2 * u1 * u3 * (u1**2 + u2**2) * (u3**2 + u4**2) * (u1 * u3 + u2 * u4) * (u1 * u3 + x2 * x4)
    assert sympy.expand(unsplit - expected) == 0
    comps = split(chain, SQ_ORDER)
    assert len(comps) == 4
    rems = [remainder(SQ_C, c, SQ_ORDER) for c in comps]
    zero = [c[0] for c, r in zip(comps, rems, strict=True) if r == 0]
    assert len(zero) == 2
    for r in rems:
        if r != 0:  # −4 u1² u3² (u1u3 + u2u4) up to the initials u1, u3 (our components are monic)
            q = sympy.factor(r / (-4 * (u1 * u3 + u2 * u4)))
            assert q.free_symbols <= {u1, u3} and sympy.Poly(q, u1, u3).is_monomial
    # the two good components: squares on opposite sides, x2 = u1 with x4 = -u3 and x2 = -u1 with x4 = u3
    good = [
        {str(sympy.solve(c[0], x2)[0]), str(sympy.solve(c[2], x4)[0])}
        for c, r in zip(comps, rems, strict=True)
        if r == 0
    ]
    assert {"u1", "-u3"} in good and {"-u1", "u3"} in good


# ---- check 23: butterfly --------------------------------------------------------------------------
def _col(p, q, r):
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])


def _d2(p, q):
    return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2


def test_23_butterfly_chou_four_components():
    E, O, A, B = (0, 0), (u1, 0), (u2, u3), (x1, u4)  # noqa: E741 (the thesis's names)
    Cc, D, F, G = (x2, x3), (x4, x5), (0, x6), (0, x7)
    hyps = [
        _d2(O, B) - _d2(O, A),
        _col(E, A, Cc),
        _d2(O, Cc) - _d2(O, A),
        _col(E, B, D),
        _d2(O, D) - _d2(O, A),
        _col(A, D, F),
        _col(B, Cc, G),
    ]
    order = [u1, u2, u3, u4, x1, x2, x3, x4, x5, x6, x7]
    comps = split(characteristic_set(hyps, order), order)
    assert len(comps) == 4
    proved = []
    for comp in comps:
        c_is_a = any(sympy.expand(a - (x2 - u2)) == 0 for a in comp)
        d_is_b = any(sympy.expand(a - (x4 - x1)) == 0 for a in comp)
        proved.append((c_is_a, d_is_b, remainder(x6 + x7, comp, order, strip=True) == 0))
    assert sorted(proved) == [
        (False, False, True),
        (False, True, False),
        (True, False, False),
        (True, True, False),
    ]


def test_23_butterfly_second_parametrisation_midpoints():
    y = sympy.symbols("y1:10")
    A, B, Cc, D = (0, 0), (u1, 0), (u2, u3), (y[0], u4)
    O, E, F, G = (y[1], y[2]), (y[3], y[4]), (y[5], y[6]), (y[7], y[8])  # noqa: E741
    dot = lambda p, q, r, s: (q[0] - p[0]) * (s[0] - r[0]) + (q[1] - p[1]) * (s[1] - r[1])  # noqa: E731
    hyps = [
        _d2(O, A) - _d2(O, B),
        _d2(O, A) - _d2(O, Cc),
        _d2(O, D) - _d2(O, A),
        _col(A, Cc, E),
        _col(B, D, E),
        _col(A, D, F),
        dot(E, F, O, E),
        _col(B, Cc, G),
        dot(E, G, O, E),
    ]
    order = [u1, u2, u3, u4, y[1], y[2], y[0], y[3], y[4], y[5], y[6], y[7], y[8]]
    chain = characteristic_set(hyps, order)
    assert [sympy.degree(a, v) for a, v in zip(chain, order[4:], strict=True)] == [1, 1, 2, 1, 1, 1, 1, 1, 1]
    assert remainder(y[5] + y[7] - 2 * y[3], chain, order, strip=True) == 0
    assert remainder(y[6] + y[8] - 2 * y[4], chain, order, strip=True) == 0


def _butterfly_second():
    y = sympy.symbols("y1:10")
    A, B, Cc, D = (0, 0), (u1, 0), (u2, u3), (y[0], u4)
    O, E, F, G = (y[1], y[2]), (y[3], y[4]), (y[5], y[6]), (y[7], y[8])  # noqa: E741
    dot = lambda p, q, r, s: (q[0] - p[0]) * (s[0] - r[0]) + (q[1] - p[1]) * (s[1] - r[1])  # noqa: E731
    hyps = [_d2(O, A) - _d2(O, B), _d2(O, A) - _d2(O, Cc), _d2(O, D) - _d2(O, A), _col(A, Cc, E)]
    hyps += [_col(B, D, E), _col(A, D, F), dot(E, F, O, E), _col(B, Cc, G), dot(E, G, O, E)]
    order = [u1, u2, u3, u4, y[1], y[2], y[0], y[3], y[4], y[5], y[6], y[7], y[8]]
    return characteristic_set(hyps, order), order, E, F, G


def test_23_butterfly_equal_lengths_by_a_certified_combination():
    # |FE|² − |GE|² = (F − G)·(F + G − 2E): with I^a·m_i ∈ ⟨chain⟩ for both midpoint conclusions m_i,
    # I^max(a)·(|FE|² − |GE|²) ∈ ⟨chain⟩ — the same certificate as prem = 0 (test below)
    chain, order, E, F, G = _butterfly_second()
    m = [F[0] + G[0] - 2 * E[0], F[1] + G[1] - 2 * E[1]]
    assert all(remainder(mi, chain, order, strip=True) == 0 for mi in m)
    identity = _d2(F, E) - _d2(G, E) - ((F[0] - G[0]) * m[0] + (F[1] - G[1]) * m[1])
    assert sympy.expand(identity) == 0


def test_23_butterfly_equal_lengths_prem_directly():  # spec: ≈ 140 s in sympy; < 1 s on the exact engine
    chain, order, E, F, G = _butterfly_second()
    assert remainder(_d2(F, E) - _d2(G, E), chain, order, strip=True) == 0


def test_23_butterfly_corpus_by_wu_within_10_s():
    p = prove(load_statement(corpus_dir() / "butterfly.thm"), "wu", timeout=10)
    assert p.status == "proved" and p.seconds < 10


# ---- check 24: Pappus, binomial ratios ------------------------------------------------------------
def _pappus_configuration(seed=3):
    rnd = random.Random(seed)
    q = lambda: Fraction(rnd.randint(-50, 50), rnd.randint(1, 9))  # noqa: E731
    A, B, G, Hh = (q(), q()), (q(), q()), (q(), q()), (q(), q())
    t, s = q(), q()
    Cc = (A[0] + t * (B[0] - A[0]), A[1] + t * (B[1] - A[1]))
    I = (G[0] + s * (Hh[0] - G[0]), G[1] + s * (Hh[1] - G[1]))  # noqa: E741

    def meet(p, p2, r, r2):
        d = (p2[0] - p[0]) * (r2[1] - r[1]) - (p2[1] - p[1]) * (r2[0] - r[0])
        k = ((r[0] - p[0]) * (r2[1] - r[1]) - (r[1] - p[1]) * (r2[0] - r[0])) / d
        return (p[0] + k * (p2[0] - p[0]), p[1] + k * (p2[1] - p[1]))

    F, E, D = meet(A, Hh, B, G), meet(A, I, Cc, G), meet(B, I, Cc, Hh)
    return dict(A=A, B=B, C=Cc, D=D, E=E, F=F, G=G, H=Hh, I=I)


PAPPUS = {  # Bondyfalat 2000, III Example 2
    "h1": Binomial(("ABE", "DGH"), ("ABG", "DEH")),
    "h2": Binomial(("ADE", "BGH"), ("ABE", "DGH")),
    "h3": Binomial(("ABF", "EFH"), ("AEF", "BFH")),
    "h4": Binomial(("ABG", "BFH"), ("ABF", "BGH")),
    "c": Binomial(("ADE", "EFH"), ("AEF", "DEH")),
}


def test_24_pappus_relations_and_ratio_identity():
    conf = _pappus_configuration()
    assert all(b.holds(conf) for b in PAPPUS.values())
    syms = {tuple(b): sympy.Symbol("".join(b)) for b in itertools.combinations("ABCDEFGHI", 3)}
    r = {k: b.ratio(syms) for k, b in PAPPUS.items()}
    assert sympy.cancel(r["h1"] * r["h2"] * r["h3"] * r["h4"] / r["c"]) == 1  # erratum: c = h1h2h3h4
    assert sympy.cancel(r["h1"] * r["h2"] / (r["h3"] * r["h4"]) / r["c"]) != 1  # the printed quotient


def test_24_pappus_binomial_proof():
    p = prove(load_statement(corpus_dir() / "pappus.thm"), "binomial", timeout=20)
    assert p.status == "proved" and any(" = h" in line for line in p.certificate)


# ---- check 25: medians, 36 binomials ---------------------------------------------------------------
MEDIAN_POINTS = ["A", "B", "C", "A'", "B'", "C'"]


def _thesis_median_relations():
    """The 36 relations of Example 3, in the thesis's order (facts with the pivot named first)."""
    pts = MEDIAN_POINTS
    rel = []
    for pivot, a, b in [
        ("A", "B'", "C"),
        ("A", "C'", "B"),
        ("B", "C'", "A"),
        ("B", "A'", "C"),
        ("C", "A'", "B"),
        ("C", "B'", "A"),
        ("A'", "B", "C"),
    ]:
        rel += collinear_relations(pivot, a, b, pts, pivots=[pivot])
    rel += midpoint_relations("A'", "B", "C", pts)
    rel += collinear_relations("B'", "A", "C", pts, pivots=["B'"]) + midpoint_relations("B'", "A", "C", pts)
    rel += collinear_relations("C'", "A", "B", pts, pivots=["C'"]) + midpoint_relations("C'", "A", "B", pts)
    return rel


def test_25_medians_36_relations_rank_12_and_combination():
    rel = _thesis_median_relations()
    assert len(rel) == 36
    A, B, Cc = (Fraction(3), Fraction(1)), (Fraction(-2), Fraction(5)), (Fraction(7, 3), Fraction(-4))
    mid = lambda p, q: ((p[0] + q[0]) / 2, (p[1] + q[1]) / 2)  # noqa: E731
    conf = {"A": A, "B": B, "C": Cc, "A'": mid(B, Cc), "B'": mid(A, Cc), "C'": mid(A, B)}
    assert all(r.holds(conf) for r in rel)
    index = bracket_index(MEDIAN_POINTS)
    M = sympy.Matrix([r.vector(index)[0] for r in rel])
    assert M.shape == (36, 20) and M.rank() == 12
    c = Binomial((("A", "C", "A'"), ("B", "B'", "C'")), (("A", "A'", "C'"), ("B", "C", "B'")))
    assert c.holds(conf)
    vc, pc = c.vector(index)
    assert (
        vc == [0, 0, 0, 0, 1, 0, 0, 0, -1, 0, 0, -1, 0, 0, 0, 1, 0, 0, 0, 0] and pc == 0
    )  # printed vector c
    sol = solve(rel, c, index)
    assert sol is not None and sol[0] % 2 == 1
    # the thesis's combination, up to the orientation of each row:
    # F(c) = ±F(h4) ± F(h8) ± F(h22) ± F(h28) ± F(h34)
    rows = {k: sympy.Matrix(rel[k - 1].vector(index)[0]) for k in (4, 8, 22, 28, 34)}
    target = sympy.Matrix(vc)
    found = [
        s
        for s in itertools.product((1, -1), repeat=5)
        if sum((si * rows[k] for si, k in zip(s, rows, strict=True)), sympy.zeros(20, 1)) == target
    ]
    assert found


# ---- check 26: CGZ medians --------------------------------------------------------------------------
def test_26_area_method_medians_steps():
    st = load_statement(corpus_dir() / "medians.thm")
    from symnum.proving.statement import parse_statement

    st = parse_statement(
        "expect: true\npoints A B C\nA1 = midpoint(B, C)\nB1 = midpoint(A, C)\nC1 = midpoint(A, B)\n"
        "G = intersection(line(B, B1), line(C, C1))\nshow collinear(A, G, A1)"
    )
    steps = dict(eliminate(st))
    BA1, CA1 = sympy.Symbol("[B,A1]"), sympy.Symbol("[C,A1]")
    assert sympy.simplify(steps["B1"] - (BA1 + CA1) / 3) == 0  # |AG, AA'| after G, C', B' (sign [VER])
    assert steps["A1"] == 0


# ---- check 27: segments on a circle --------------------------------------------------------------
def test_27_segments_inconsistent_constraints():
    st = load_statement(corpus_dir() / "segments-on-circle.thm")
    assert prove(st, "groebner", timeout=20).status == "proved"


def test_27_linear_tests_leave_isotropic_solutions():
    hyps = [h for _, h in load_statement(corpus_dir() / "segments-on-circle.thm").hypotheses]
    linear = (
        (x3 - x1) * (x5 - x3) * (x7 - x5) * (x9 - x7)
    )  # "x-differences non-zero" instead of squared lengths
    ok, _ = rabinowitsch(hyps, sympy.Integer(1), [linear], gens=list(X))
    assert not ok
