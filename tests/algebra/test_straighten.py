"""Straightening (Sturmfels Alg. 3.5.6): normal form of Grassmann–Plücker relations, Pappus, Desargues."""

import itertools
import random

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from symnum.algebra.bracket_gc import points
from symnum.algebra.brackets import BracketPolynomial, bracket, dot, hyperplane, parse
from symnum.algebra.straighten import (
    grassmann_plucker,
    is_identity,
    is_identity_normal_form,
    is_identity_random,
    is_standard,
    letter_order,
    straighten,
)


def random_points(names, rank, rng, size=30):
    return {n: tuple(rng.randint(-size, size) for _ in range(rank)) for n in names}


# --- Grassmann–Plücker relations ----------------------------------------------------------------------
@pytest.mark.parametrize("rank", [3, 4])
def test_every_van_der_waerden_syzygy_straightens_to_zero(rank):
    letters = "abcdefghij"
    count = 0
    for s in range(rank):  # prefix size s, suffix size rank - 1 - s
        prefix = letters[:s]
        suffix = letters[s : rank - 1]
        w = letters[rank - 1 : 2 * rank]
        relation = grassmann_plucker(prefix, w, suffix)
        assert relation != 0
        assert straighten(relation) == 0
        assert is_identity(relation)
        count += 1
    assert count == rank


def test_syzygies_with_repeated_letters():
    assert grassmann_plucker("a", "bcde", "a") == 2 * parse("[abc][ade] - [abd][ace] + [abe][acd]")
    assert straighten(grassmann_plucker("ab", "acdef", "b")) == 0


def test_plucker_three_term_relations_rank3_and_rank4():
    assert straighten(parse("[abc][ade] - [abd][ace] + [abe][acd]")) == 0
    assert straighten(parse("[abcd][abef] - [abce][abdf] + [abcf][abde]")) == 0
    non_identity = parse("[abcd][abef] + [abce][abdf] + [abcf][abde]")
    assert not is_identity(non_identity)


def test_prop21_relations_on_all_index_sets():
    """Prop. 21: Σ_l (−1)^l Δ(i_1..î_l..i_{k+1}) Δ(i_l j_1..j_{k-1}) = 0, rank 3, 6 points."""
    names = "abcdef"
    for i_set in itertools.combinations(names, 4):
        for j_set in itertools.combinations(names, 2):
            relation = BracketPolynomial({}, 3)
            for idx in range(4):
                rest = i_set[:idx] + i_set[idx + 1 :]
                relation = relation + (-1) ** idx * bracket(*rest) * bracket(i_set[idx], *j_set)
            assert straighten(relation) == 0


def test_normal_form_is_standard_and_unique():
    p = parse("[ade][bcf] + [aef][bcd] - 3[adf][bce]")
    nf = straighten(p)
    assert is_standard(nf)
    assert not is_standard(p)
    assert straighten(nf) == nf
    # another presentation of the same element has the same normal form
    q = p + grassmann_plucker("", "abcd", "ef") * 5 - grassmann_plucker("a", "bcde", "f")
    assert q != p and straighten(q) == nf


def test_custom_letter_order():
    p = parse("[abe][acd]")
    assert letter_order(p, "eab") == tuple("eabcd")
    assert not is_standard(p) and is_standard(p, order="eabcd")  # rows (e,a,b), (a,c,d) in that order
    assert straighten(p, order="eabcd") == p
    assert straighten(p) == parse("-[abc][ade] + [abd][ace]")  # the normal form depends on the order
    nf = straighten(p, order="edcba")
    assert is_standard(nf, order="edcba")
    assert straighten(nf) == straighten(p)


def test_hyperplane_forms_straighten_too():
    """𝓗 applied to the Cramer relation (four points of the plane) is the zero polynomial."""
    h = {x: hyperplane(x) for x in "abcd"}
    relation = (
        h["a"] * bracket("bcd") - h["b"] * bracket("acd") + h["c"] * bracket("abd") - h["d"] * bracket("abc")
    )
    assert relation != 0
    assert straighten(relation) == 0
    assert is_identity(relation)


def test_metric_atoms_are_carried_along():
    p = dot("a", "b") * parse("[abe][acd]") - dot("a", "b") * parse("[abd][ace]")
    assert straighten(p) == -dot("a", "b") * parse("[abc][ade]")
    assert is_identity(p + dot("a", "b") * parse("[abc][ade]"))


# --- Pappus and Desargues -----------------------------------------------------------------------------
def pappus():
    """a, b, c on one line, d, e, f on another; X = ae∩db, Y = af∩dc, Z = bf∩ec collinear."""
    a, b, c, d, e, f = points("abcdef")
    x, y, z = (a ^ e) & (d ^ b), (a ^ f) & (d ^ c), (b ^ f) & (e ^ c)
    return (x ^ y ^ z).to_brackets()


def test_pappus_conclusion_reduces_to_the_hypotheses():
    conclusion = pappus()
    nf = straighten(conclusion)
    assert str(nf) == "-[abc][ade][bdf][cef] + [abd][ace][bcf][def]"
    hypotheses = {("a", "b", "c"), ("d", "e", "f")}
    # every standard monomial contains a hypothesis bracket: the conclusion is in <[abc], [def]>
    assert all(hypotheses & set(brackets) for brackets, _ in nf.terms)
    assert not is_identity(conclusion)


def test_pappus_on_an_exact_configuration():
    rng = random.Random(5)
    cfg = random_points("abde", 3, rng)
    for new, (u, v), t in (("c", ("a", "b"), 3), ("f", ("d", "e"), -2)):
        cfg[new] = tuple(x + t * y for x, y in zip(cfg[u], cfg[v], strict=True))
    assert pappus().evaluate(cfg) == 0
    cfg["f"] = tuple(x + 1 for x in cfg["f"])
    assert pappus().evaluate(cfg) != 0


def test_desargues_factors_as_in_macaulay2():
    """Macaulay2 `Brackets`: normalForm(linePerspective) has the factor
    [bdf][ace]-[bef][acd]-[cdf][abe]-[def][abc]; here it is [abc][def] times that factor."""
    a, b, c, d, e, f = points("abcdef")
    line_perspective = (((a ^ b) & (d ^ e)) ^ ((b ^ c) & (e ^ f)) ^ ((a ^ c) & (d ^ f))).to_brackets()
    point_perspective = ((a ^ d) & (b ^ e) & (c ^ f)).to_brackets()
    factor = parse("[bdf][ace]-[bef][acd]-[cdf][abe]-[def][abc]")
    assert straighten(line_perspective) == straighten(parse("[abc][def]") * factor)
    assert str(point_perspective) == "-[abe][cdf] + [acf][bde]"  # M2: 2*[bde]*[acf]-2*[cdf]*[abe]
    assert straighten(point_perspective) == straighten(factor)
    assert is_identity(line_perspective - parse("[abc][def]") * point_perspective)


# --- identity tests agree, straightening preserves values ------------------------------------------------
def random_polynomial(rng, rank, n_terms, letters):
    p = BracketPolynomial({}, rank)
    for _ in range(n_terms):
        term = sympy.Integer(rng.randint(-5, 5))
        for _ in range(rng.randint(1, 3)):
            term = term * bracket(*rng.sample(letters, rank))
        p = p + term
    return p


@settings(max_examples=30, deadline=None, database=None)
@given(st.integers(0, 10**9), st.sampled_from([3, 4]))
def test_straightening_preserves_values_at_random_rational_points(seed, rank):
    rng = random.Random(seed)
    letters = list("abcdefg")[: rank + 3]
    p = random_polynomial(rng, rank, 4, letters)
    nf = straighten(p)
    assert is_standard(nf)
    for _ in range(2):
        cfg = {
            n: tuple(sympy.Rational(rng.randint(-20, 20), rng.randint(1, 9)) for _ in range(rank))
            for n in p.points()
        }
        assert nf.evaluate(cfg) == p.evaluate(cfg)


@settings(max_examples=25, deadline=None, database=None)
@given(st.integers(0, 10**9))
def test_both_identity_tests_agree(seed):
    rng = random.Random(seed)
    p = random_polynomial(rng, 3, 3, list("abcdef"))
    relation = grassmann_plucker("", "".join(rng.sample("abcdef", 4)), "".join(rng.sample("abcdef", 2)))
    for candidate in (p, relation, p * relation, relation * rng.randint(1, 4) + p - p):
        assert is_identity_normal_form(candidate) == is_identity_random(candidate, rng=seed)
        assert is_identity(candidate) == is_identity_normal_form(candidate)


def test_is_identity_rejects_unknown_method():
    with pytest.raises(ValueError, match="method"):
        is_identity(bracket("abc"), method="guess")
