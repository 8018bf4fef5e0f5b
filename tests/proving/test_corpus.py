"""The corpus: every true theorem proved by one method, no false statement ever proved."""

import itertools

import numpy as np
import pytest
import sympy

from symnum.polys.triangular import TriangularSet, rank
from symnum.proving import METHODS, coordinate_model, corpus_statement, parse_statement, prove, wu_components
from symnum.proving.corpora import CorpusNotFoundError
from symnum.proving.methods import chain_values, evaluate, wu_remainders
from symnum.proving.runner import corpus_paths, load_corpus

CORPUS = load_corpus()
TRUE = [s for s in CORPUS if s.expect]
FALSE = [s for s in CORPUS if not s.expect]
#: the fastest method of the statements Wu does not prove quickly (none since Wu runs on the exact engine:
#: segments-on-circle and miquel, once Gröbner's and the area method's, take Wu 0.2 s and 0.05 s)
FASTEST = {}


def test_corpus_statement_is_the_loaded_file_of_that_name():
    by_name = {st.name: st for st in CORPUS}
    assert sorted(by_name) == sorted(p.stem for p in corpus_paths())
    for name in ("midline", "medians", "reflection-equidistant"):
        st = corpus_statement(name)
        assert st == by_name[name] and st.path.endswith(f"{name}.thm")


def test_corpus_statement_unknown_name_lists_the_closest():
    with pytest.raises(CorpusNotFoundError, match=r"no corpus statement 'midlin'; closest: midline\b"):
        corpus_statement("midlin")
    with pytest.raises(LookupError, match=f"lists all {len(CORPUS)} "):
        corpus_statement("../corpus/midline")


@pytest.mark.parametrize("st", TRUE, ids=[s.name for s in TRUE])
def test_true_theorem_proved_by_its_fastest_method(st):
    # a generous budget: the machine is shared; speed is measured in benchmarks/proving.py, not here
    p = prove(st, FASTEST.get(st.name, "wu"), timeout=60)
    assert p.status == "proved", p


@pytest.mark.parametrize("st", FALSE, ids=[s.name for s in FALSE])
def test_false_statement_never_proved_fast_methods(st):
    for method, budget in (("numeric", 10), ("wu", 3)):
        p = prove(st, method, timeout=budget)
        assert p.status != "proved", p


def test_numeric_finds_counterexamples_for_constructive_false_statements():
    constructive = [s for s in FALSE if not s.is_algebraic]
    assert all(prove(s, "numeric").status == "disproved" for s in constructive)


def test_wu_and_groebner_agree_on_small_theorems():
    names = {"orthocentre", "euler-line", "midline", "circumcentre", "nine-point-wrong", "isosceles-wrong"}
    for st in (s for s in CORPUS if s.name in names):
        assert prove(st, "wu").status == prove(st, "groebner").status


def test_wu_drops_the_component_where_the_new_point_is_an_earlier_one():
    """Lemma 27 / Definition 21: X on line QA and on the circle through A can be A itself (a root over
    the tower: A is a quadratic point too); that component is degenerate and dropped, the cofactor kept."""
    st = parse_statement(
        "expect: true\npoints O B P Q\nA = intersection(line(O, P), circle(O, B))\n"
        "X = intersection(line(Q, A), circle(O, B))\nshow collinear(Q, A, X)\n"
    )
    order, comps, ndg, concl, total = wu_components(st)
    assert (len(comps), total) == (1, 2) and "X ≠ A (degenerate component dropped)" in ndg
    t_x = comps[0][-3]
    assert rank(t_x) == (order.index(sympy.Symbol("t_X")) + 1, 1)  # the cofactor of t_X − t_A: linear
    assert prove(st, "wu").status == "proved"


def test_wu_splits_a_reducible_quadratic_into_components():
    """X on line AP and on a circle through A: the quadratic is t·(a t + b) over ℚ(u) (Lemma 27)."""
    st = parse_statement(
        "expect: true\npoints O A P\nX = intersection(line(A, P), circle(O, A))\nshow collinear(A, P, X)\n"
    )
    order, comps, _, _, total = wu_components(st)
    t_x = sympy.Symbol("t_X")
    assert total == 2 and sorted(str(c[0]) for c in comps)[0] == "t_X"
    assert all(rank(c[0]) == (order.index(t_x) + 1, 1) for c in comps)


#: a cheap subset for the default run of the remainder checks (all statements under --runslow)
QUICK_TRUE = (
    "midline",
    "orthocentre",
    "butterfly",
    "parallelogram-coordinates",
    "two-squares",
    "simson-line",
)
QUICK_FALSE = ("pythagoras-wrong", "thales-wrong", "simson-off-circle", "isosceles-wrong")
CONSTRUCTIVE_FALSE = [s for s in FALSE if not s.is_algebraic]


def _zero_remainders(st):
    """Issue 14: Wu's final remainder is exactly 0 for a true statement (on every component it uses)."""
    w = wu_remainders(st)
    assert w.remainders and all(r.is_zero() for rs in w.remainders for r in rs), st.name


def _nonzero_at_an_instance(st, seed=3):
    """A false constructive statement: at a random instance (every choice of roots of the quadratic
    elements), each conclusion's remainder by the triangular set vanishes exactly where the conclusion
    does (50 digits), and on some choice a conclusion fails: there its remainder is a non-zero
    polynomial that does not vanish."""
    m = coordinate_model(st)
    rng = np.random.default_rng(seed)
    params = {str(p): float(v) for p, v in zip(m.params, rng.standard_normal(len(m.params)), strict=True)}
    chain = TriangularSet([e.poly for e in m.chain], m.ring)
    rems = [chain.remainder(c, strip=True) for c in m.conclusions]
    quadratic = [str(e.var) for e in m.chain if e.degree == 2]
    failing = 0
    for choice in itertools.product((0, 1), repeat=len(quadratic)):
        at = chain_values(m, params, dict(zip(quadratic, choice, strict=True)))
        for c, r in zip(m.conclusions, rems, strict=True):
            (cv, cs), (rv, rs) = evaluate(c, at), evaluate(r, at)
            fails = abs(cv) > 1e-30 * cs
            assert fails == (abs(rv) > 1e-30 * max(rs, 1)), (st.name, choice, str(c))
            failing += fails
    assert failing, st.name


@pytest.mark.parametrize("name", QUICK_TRUE)
def test_wu_remainder_is_zero_for_true_statements(name):
    _zero_remainders(next(s for s in TRUE if s.name == name))


@pytest.mark.parametrize("name", QUICK_FALSE)
def test_wu_remainder_does_not_vanish_at_an_instance_of_false_statements(name):
    _nonzero_at_an_instance(next(s for s in CONSTRUCTIVE_FALSE if s.name == name))


@pytest.mark.slow
def test_wu_remainders_whole_corpus():
    for st in TRUE:
        _zero_remainders(st)
    for st in CONSTRUCTIVE_FALSE:
        _nonzero_at_an_instance(st)
    assert len(TRUE) + len(CONSTRUCTIVE_FALSE) == len(CORPUS) - 1  # one algebraic false statement


@pytest.mark.slow
def test_full_corpus_by_every_method():
    agree_failures, unproved = [], []
    for st in CORPUS:
        proofs = {m: prove(st, m, timeout=10) for m in METHODS}
        assert not (not st.expect and any(p.status == "proved" for p in proofs.values())), proofs
        if st.expect and not any(p.status == "proved" for p in proofs.values()):
            unproved.append(st.name)
        finished = {
            m: proofs[m].status for m in ("wu", "groebner") if proofs[m].status in ("proved", "disproved")
        }
        if len(finished) == 2 and len(set(finished.values())) == 2:
            agree_failures.append((st.name, finished))
    assert not unproved and not agree_failures, (unproved, agree_failures)
