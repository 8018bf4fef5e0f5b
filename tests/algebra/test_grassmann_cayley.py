"""Bondyfalat 2000 Part II ch. 1: the Grassmann–Cayley checks of spec part2-3 §11.2 items 1–5, exact.

Thesis notation: ∨ = join (our ``^``), ∧ = meet (our ``&``).
"""

import itertools
import random
from fractions import Fraction

import pytest

from symnum.algebra import (
    Algebra,
    bracket,
    cap,
    is_extensor,
    meet_printed,
    meet_shuffle,
    meet_split_b,
    plucker_relations,
)


def rational_vectors(rng, n, count):
    return [[Fraction(rng.randint(-9, 9), rng.randint(1, 5)) for _ in range(n)] for _ in range(count)]


def vectors(alg, rng, count):
    return [alg.vector(v) for v in rational_vectors(rng, alg.n, count)]


def wedge(alg, vs):
    out = alg.scalar(1)
    for v in vs:
        out = out ^ v
    return out


STEPS = [(n, k, h) for n in (3, 4) for k in range(1, n + 1) for h in range(1, n + 1) if k + h >= n]


@pytest.mark.parametrize("n, k, h", STEPS)
def test_meet_def12_equals_corrected_b_split_and_operator(n, k, h):
    # Spec §11.2 item 1: Def. 12 (split A) == corrected Prop. 24 (split B) == our `&`.
    alg, rng = Algebra(n), random.Random(100 * n + 10 * k + h)
    a, b = vectors(alg, rng, k), vectors(alg, rng, h)
    reference = meet_shuffle(a, b)
    assert meet_split_b(a, b) == reference
    assert (wedge(alg, a) & wedge(alg, b)) == reference
    assert reference.grades == ((k + h - n,) if reference.masks else ())


@pytest.mark.parametrize("n, k, h", STEPS)
def test_printed_prop24_differs_by_the_stated_sign(n, k, h):
    # Spec §11.2 item 1 / §12 erratum "II Prop. 24": printed = (-1)^{(n-k)(k+h-n)} × Def. 12.
    alg, rng = Algebra(n), random.Random(7 + 100 * n + 10 * k + h)
    a, b = vectors(alg, rng, k), vectors(alg, rng, h)
    sign = (-1) ** ((n - k) * (k + h - n))
    printed, reference = meet_printed(a, b), meet_shuffle(a, b)
    assert printed == sign * reference
    assert (printed == reference) == (sign == 1)


def test_printed_prop24_fails_exactly_on_the_listed_cases():
    failing = {(n, k, h) for n, k, h in STEPS if (-1) ** ((n - k) * (k + h - n)) == -1}
    assert failing == {(3, 2, 2), (4, 1, 4), (4, 3, 2), (4, 3, 4)}


@pytest.mark.parametrize("n, k, h", STEPS)
def test_graded_commutativity_of_meet(n, k, h):
    # Spec §11.2 item 2, Property 2: B ∧ A = (-1)^{(n-k)(n-h)} A ∧ B.
    alg, rng = Algebra(n), random.Random(11 * n + k + 5 * h)
    a, b = wedge(alg, vectors(alg, rng, k)), wedge(alg, vectors(alg, rng, h))
    assert (b & a) == (-1) ** ((n - k) * (n - h)) * (a & b)


@pytest.mark.parametrize("steps", [(3, 3, 3), (3, 3, 2), (2, 3, 3), (3, 2, 3), (4, 3, 2)])
def test_meet_is_associative(steps):
    # Spec §11.2 item 2, Prop. 26 in n = 4.
    alg, rng = Algebra(4), random.Random(sum(steps))
    a, b, c = (wedge(alg, vectors(alg, rng, s)) for s in steps)
    assert (a & (b & c)) == ((a & b) & c)


@pytest.mark.parametrize("k", [1, 2, 3])
def test_prop27_integral(k):
    # Spec §11.2 item 3, Prop. 27 (i): A ∨ e = 0 and A ∧ e = A for A of non-zero step.
    alg, rng = Algebra(4), random.Random(k)
    a, e = wedge(alg, vectors(alg, rng, k)), alg.pseudoscalar
    assert (a ^ e) == 0
    assert (a & e) == a
    assert (alg.scalar(5) ^ e) == 5 * e and (alg.scalar(5) & e) == 5


def test_prop27_bracket_times_integral():
    # Prop. 27 (iii): b_1 ∨ … ∨ b_4 = |b_1, …, b_4| e.
    alg = Algebra(4)
    bs = vectors(alg, random.Random(3), 4)
    assert wedge(alg, bs) == bracket(*bs) * alg.pseudoscalar
    assert bracket([1, 2], [3, 4]) == -2


def test_prop28_join_of_complementary_steps():
    # Spec §11.2 item 3, Prop. 28: A ∨ B = (A ∧ B) ∨ e for steps (2, 2).
    alg, rng = Algebra(4), random.Random(28)
    a, b = wedge(alg, vectors(alg, rng, 2)), wedge(alg, vectors(alg, rng, 2))
    assert (a ^ b) == ((a & b) ^ alg.pseudoscalar)
    assert cap(a, b) * alg.pseudoscalar == a ^ b


def test_worked_example_two_lines_of_the_plane():
    # §1.3: (E∨F)∧(C∨D) = |E,C,D| F − |F,C,D| E, and the point lies on both lines.
    alg, rng = Algebra(3), random.Random(5)
    c, d, e, f = vectors(alg, rng, 4)
    point = (e ^ f) & (c ^ d)
    assert point == bracket(e, c, d) * f - bracket(f, c, d) * e
    assert (point ^ c ^ d) == 0 and (point ^ e ^ f) == 0


def test_hodge_is_an_isomorphism_of_join_and_meet():
    # Spec §11.2 item 4, Theorem 7 (|e| = 1): *(A∨B) = *A ∧ *B and *(A∧B) = *A ∨ *B.
    alg, rng = Algebra(4), random.Random(4)
    for k, h in itertools.product(range(5), repeat=2):
        a, b = wedge(alg, vectors(alg, rng, k)), wedge(alg, vectors(alg, rng, h))
        if k + h <= 4:
            assert (a ^ b).hodge() == (a.hodge() & b.hodge())
        if k + h >= 4:
            assert (a & b).hodge() == (a.hodge() ^ b.hodge())


@pytest.mark.parametrize("k", range(5))
def test_double_hodge(k):
    alg = Algebra(4)
    a = wedge(alg, vectors(alg, random.Random(k), k))
    assert a.hodge().hodge() == (-1) ** (k * (4 - k)) * a
    assert a.hodge().hodge_inverse() == a


def alpha(alg, s):
    """α(s) = |e(s), e(∁s)|^{-1} e(∁s) (Def. 14), built from brackets of basis vectors."""
    comp = [i for i in range(1, alg.n + 1) if i not in s]
    basis = [alg.blade(i) for i in range(1, alg.n + 1)]
    sign = bracket(*(basis[i - 1] for i in (*s, *comp)))
    return Fraction(1, sign) * alg.blade(*comp)


def test_hodge_basis_alpha_and_duality():
    # Spec §11.2 item 4: *e(s) = α(s) = α_{i_1} ∧ … ∧ α_{i_k}, its sign, and (e(s), α(t)) = δ_st.
    alg = Algebra(4)
    alphas = {
        i: (-1) ** (i - 1) * alg.blade(*(j for j in range(1, 5) if j != i)) for i in range(1, 5)
    }  # Notation 5
    for k in range(1, 4):
        subsets = list(itertools.combinations(range(1, 5), k))
        for s in subsets:
            a_s = alpha(alg, s)
            assert alg.blade(*s).hodge() == a_s
            product = alphas[s[0]]
            for i in s[1:]:
                product = product & alphas[i]
            assert product == a_s  # Theorem 6
            comp = [i for i in range(1, 5) if i not in s]
            assert a_s == (-1) ** (sum(s) - k * (k + 1) // 2) * alg.blade(*comp)  # Remark 17
            for t in subsets:
                assert cap(alg.blade(*s), alpha(alg, t)) == (1 if s == t else 0)  # Prop. 31


PLUCKER_COUNTS = [((4, 2), 16), ((5, 2), 50), ((5, 3), 50), ((6, 3), 225)]


@pytest.mark.parametrize("nk, count", PLUCKER_COUNTS)
def test_plucker_relations_vanish_on_decomposable_vectors(nk, count):
    # Spec §11.2 item 5, Prop. 21.
    n, k = nk
    alg = Algebra(n)
    m = wedge(alg, vectors(alg, random.Random(n * k), k))
    relations = plucker_relations(m)
    assert len(relations) == count
    assert all(v == 0 for v in relations.values())
    assert is_extensor(m)


def test_plucker_relation_of_a_non_extensor():
    alg = Algebra(4)
    p = alg.multivector([1, 2, 3, 4, 5, 7], grade=2)  # order 12, 13, 14, 23, 24, 34
    relations = plucker_relations(p)
    assert relations[(2, 3, 4), (1,)] == 1 * 7 - 2 * 5 + 3 * 4 == 9
    assert {abs(v) for v in relations.values()} == {0, 9}
    assert not is_extensor(p)
    assert not is_extensor(alg.e12 + alg.e34)


def test_def10_join_vanishes_iff_spans_meet_beyond_zero():
    # Erratum II Def. 10 (spec part2-3 §12): the printed "= 0 if <a> ∩ <b> ≠ ∅" would make every join 0,
    # since every span contains 0; the join vanishes iff the spans share a non-zero vector.
    from symnum.algebra import Algebra, join

    alg = Algebra(4)
    a = alg.vector([1, 2, 0, 1]) ^ alg.vector([0, 1, 1, 0])
    b_free = alg.vector([0, 0, 1, 3]) ^ alg.vector([1, 0, 0, 2])
    b_shared = alg.vector([1, 3, 1, 1]) ^ alg.vector([1, 0, 0, 2])  # contains (1,2,0,1) + (0,1,1,0)
    assert join(a, b_free).grade(4).coefficients() == [-5]  # the determinant of the four vectors
    assert join(a, b_shared).grade(4).coefficients() == [0]
