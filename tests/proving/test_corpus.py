"""The corpus: every true theorem proved by one method, no false statement ever proved."""

import pytest

from symnum.proving import METHODS, prove
from symnum.proving.runner import load_corpus

CORPUS = load_corpus()
TRUE = [s for s in CORPUS if s.expect]
FALSE = [s for s in CORPUS if not s.expect]
#: the fastest method of the statements Wu does not prove quickly (every other one: Wu)
FASTEST = {"segments-on-circle": "groebner", "miquel": "area"}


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
