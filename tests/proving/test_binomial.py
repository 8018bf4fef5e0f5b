"""The binomial bracket method on FLINT (issue 14): exact instances, the span of the exponent vectors."""

import itertools
import random

import flint
import sympy

from symnum.proving import Binomial, bracket_index, load_corpus, parse_statement, prove_binomial
from symnum.proving.binomial import (
    Span,
    _det3,
    _facts,
    collinear_relations,
    midpoint_relations,
    random_instance,
)

CORPUS = {s.name: s for s in load_corpus()}


def _sympy_solve(relations, target, index):
    """The baseline: the particular solution of rref([H | t]) by SymPy's exact Matrix."""
    rows = [r.vector(index)[0] for r in relations]
    tv = target.vector(index)[0]
    M = sympy.Matrix([[rows[j][i] for j in range(len(rows))] + [tv[i]] for i in range(len(tv))])
    rref, pivots = M.rref()
    if len(rows) in pivots:
        return None
    x = [sympy.Integer(0)] * len(rows)
    for r, col in enumerate(pivots):
        x[col] = rref[r, -1]
    return x


def test_random_instance_is_exact_and_satisfies_every_fact():
    st = CORPUS["desargues"]
    names, col, mid = _facts(st)
    pts = random_instance(st)
    assert all(isinstance(c, flint.fmpq) for p in pts.values() for c in p)
    assert all(_det3([pts[p] for p in fact]) == 0 for fact in col)
    relations = [r for fact in col for r in collinear_relations(*fact, names)]
    relations += [r for fact in mid for r in midpoint_relations(*fact, names)]
    assert relations and all(r.holds(pts) for r in relations)


def test_span_solution_is_the_rref_particular_solution():
    """Span.solve gives the particular solution of SymPy's rref of [H | t], for targets in and out of the
    span (the medians' relations of Example 3 and their combinations)."""
    st = CORPUS["medians"]
    names, col, mid = _facts(st)
    index = bracket_index(names)
    hyps = [r for f in col for r in collinear_relations(*f, names)]
    hyps += [r for f in mid for r in midpoint_relations(*f, names)]
    span = Span(hyps, index)
    rnd = random.Random(4)
    triples = list(itertools.combinations(names, 3))
    targets = []
    for _ in range(30):  # random binomials: mostly outside the span
        left, right = rnd.sample(triples, 2), rnd.sample(triples, 2)
        targets.append(Binomial(tuple(left), tuple(right), rnd.choice((1, -1))))
    for _ in range(30):  # products and quotients of two hypotheses: inside
        g, h = rnd.sample(hyps, 2)
        if rnd.random() < 0.5:
            targets.append(Binomial(g.left + h.left, g.right + h.right, g.sign * h.sign))
        else:
            targets.append(Binomial(g.left + h.right, g.right + h.left, g.sign * h.sign))
    inside = 0
    for target in targets:
        x = _sympy_solve(hyps, target, index)
        sol = span.solve(target)
        if x is None:
            assert sol is None
            continue
        inside += 1
        den = sympy.ilcm(*[v.q for v in x])
        alpha = [int(v * den) for v in x]
        parity = sum(a * p for a, (_, p) in zip(alpha, span.rows, strict=True)) % 2
        ok = den % 2 == 1 and (den * target.vector(index)[1]) % 2 == parity
        assert (sol == (den, alpha)) if ok else sol is None
    assert inside >= 30


def test_thesis_examples_proved_with_certificates():
    for name in ("medians", "pappus", "desargues"):
        p = prove_binomial(CORPUS[name])
        assert p.status == "proved" and any(" = h" in line for line in p.certificate), p


def test_unsupported_statements_are_unknown_with_a_reason():
    nested = parse_statement(
        "expect: true\npoints A B C\nP = midpoint(A, rotate270(A, B))\nshow collinear(A, B, P)"
    )
    p = prove_binomial(nested)
    assert p.status == "unknown" and "named points" in p.reason
    alg = parse_statement("expect: true\nparam u\nvar x\nhyp h: x - u\nconcl c: x^2 - u^2")
    p = prove_binomial(alg)
    assert p.status == "unknown" and "algebraic" in p.reason


def test_false_statement_not_proved():
    p = prove_binomial(CORPUS["desargues-broken"])
    assert p.status == "unknown"
