"""Straightening of bracket polynomials to the standard-tableau normal form, and identity tests.

A monomial ``[α¹][α²]…[αᵏ]`` is a *tableau*: one row per bracket, letters increasing along each row (for a
fixed letter order), rows sorted lexicographically. It is *standard* when every column is weakly
increasing. Standard tableaux form a basis of the bracket ring (Sturmfels, *Algorithms in Invariant
Theory*, Thm 3.1.7), so the straightened form of a polynomial is a normal form: a polynomial is an
identity (zero on every configuration) iff its normal form is 0.

Straightening (Sturmfels, Alg. 3.5.6) rewrites a non-standard pair of rows ``α ≤ β`` whose first
violation is at column ``s`` (``α_s > β_s``) by the van der Waerden syzygy (a Grassmann–Plücker relation,
Bondyfalat 2000, II Prop. 21 / Remark 13)::

    Σ_{S ⊂ W, |S| = d-s+1}  sign(S, W∖S) · [α_1 … α_{s-1} S] [W∖S β_{s+1} … β_d]  =  0,
    W = (α_s, …, α_d, β_1, …, β_s)   (d + 1 letters: an alternating form of d + 1 vectors in dimension d)

The term ``S = {α_s … α_d}`` is the original pair; every other term has a lexicographically smaller first
row, so the sorted row list decreases and the rewriting terminates. Processing the largest tableau first
means a tableau is never produced again after it has been rewritten.

𝓗 atoms are brackets with the virtual ∞ points (they are straightened too); 𝓠 atoms are carried along as
commuting indeterminates.

Examples
--------
>>> from symnum.algebra.brackets import parse
>>> from symnum.algebra.straighten import straighten, is_identity
>>> print(straighten(parse("[acd][bef]")))   # standard: columns a<b, c<e, d<f
[acd][bef]
>>> print(straighten(parse("[ade][bcf]")))   # d > c in the second column
-[abc][def] + [abd][cef] - [abe][cdf] - [acd][bef] + [ace][bdf]
>>> is_identity(parse("[abc][ade] - [abd][ace] + [abe][acd]"))
True
"""

import heapq
import itertools

import sympy

from symnum._compat import python_random, renamed_keywords
from symnum._sympy import as_sympy
from symnum.algebra.bracket_points import point_key, sort_with_sign
from symnum.algebra.bracket_ring import BracketPolynomial, _is_zero, _split, bracket

__all__ = [
    "straighten",
    "is_standard",
    "grassmann_plucker",
    "is_identity",
    "is_identity_normal_form",
    "is_identity_random",
    "letter_order",
]


def letter_order(p, order=None):
    """The letter order used by straightening: ``order`` first, then the other points in natural order.

    Examples
    --------
    >>> from symnum.algebra.brackets import parse
    >>> letter_order(parse("[abc][ade]"), order="ed")
    ('e', 'd', 'a', 'b', 'c')
    """
    first = tuple(_split(order)) if order is not None else ()
    rest = sorted(p.points() - set(first), key=point_key)
    return first + tuple(rest)


def _to_ranks(p, order):
    """``{(rows, dots): coeff}`` with letters as ranks in ``order`` and rows sorted (with sign)."""
    rank = {name: i for i, name in enumerate(order)}
    out = {}
    for (brackets, dots), c in p.terms.items():
        sign, rows = 1, []
        for b in brackets:
            s, row = sort_with_sign(tuple(rank[x] for x in b), key=int)
            sign *= s
            rows.append(row)
        key = (tuple(sorted(rows)), dots)
        out[key] = out.get(key, 0) + sign * c
    return out


def _from_ranks(terms, order, rank):
    result = BracketPolynomial({}, rank)
    for (rows, dots), c in terms.items():
        result._add_term([tuple(order[i] for i in row) for row in rows], dots, c)
    return result


def _violation(rows):
    """(i, s) of the first adjacent row pair i, i+1 not weakly increasing at column s, or None."""
    for i in range(len(rows) - 1):
        for s, (x, y) in enumerate(zip(rows[i], rows[i + 1], strict=True)):
            if x > y:
                return i, s
    return None


def _syzygy_terms(alpha, beta, s):
    """The pair ``[α][β]`` as a combination of pairs with smaller first rows: [(sign, row1, row2), ...]."""
    d = len(alpha)
    prefix, suffix = alpha[:s], beta[s + 1 :]
    w = alpha[s:] + beta[: s + 1]
    size = d - s
    out = []
    for chosen in itertools.combinations(range(d + 1), size):
        if chosen == tuple(range(size)):
            continue  # the original pair, moved to the other side
        rest = [j for j in range(d + 1) if j not in chosen]
        shuffle_sign = (-1) ** (sum(chosen) - size * (size - 1) // 2)
        s1, row1 = sort_with_sign(prefix + tuple(w[j] for j in chosen), key=int)
        s2, row2 = sort_with_sign(tuple(w[j] for j in rest) + suffix, key=int)
        if s1 and s2:
            out.append((-shuffle_sign * s1 * s2, row1, row2))
    return out


class _Largest:
    """Heap entry ordering tableaux from the largest down (heapq is a min-heap)."""

    __slots__ = ("key",)

    def __init__(self, key):
        self.key = key

    def __lt__(self, other):
        return self.key > other.key


def _straighten_ranks(terms):
    pending = {k: c for k, c in terms.items() if not _is_zero(as_sympy(c))}
    heap = [_Largest(k) for k in pending]
    heapq.heapify(heap)
    result = {}
    while heap:
        key = heapq.heappop(heap).key
        c = pending.pop(key, None)
        if c is None or _is_zero(as_sympy(c)):
            continue
        rows, dots = key
        where = _violation(rows)
        if where is None:
            result[key] = result.get(key, 0) + c
            continue
        i, s = where
        others = rows[:i] + rows[i + 2 :]
        for sign, r1, r2 in _syzygy_terms(rows[i], rows[i + 1], s):
            new = (tuple(sorted(others + (r1, r2))), dots)
            if new not in pending:
                heapq.heappush(heap, _Largest(new))
                pending[new] = sign * c
            else:
                pending[new] += sign * c
    return {k: c for k, c in result.items() if not _is_zero(as_sympy(c))}


def straighten(p, order=None):
    """Normal form of a bracket polynomial: a combination of standard tableaux (Sturmfels, Alg. 3.5.6).

    Parameters
    ----------
    p : BracketPolynomial
    order : sequence of str, optional
        Letter order (first letters smallest); unlisted points follow in natural order, the virtual ∞
        points of 𝓗 last. The normal form depends on the order; whether it is 0 does not.

    Returns
    -------
    BracketPolynomial
        Equal to ``p`` in the bracket ring (same value at every configuration), every monomial standard
        for ``order`` (the stored brackets keep their canonical letter order; see :func:`is_standard`).

    Examples
    --------
    >>> from symnum.algebra.brackets import parse
    >>> print(straighten(parse("[abe][acd]")))   # e > d in the third column
    -[abc][ade] + [abd][ace]
    >>> straighten(parse("[abc][ade] - [abd][ace] + [abe][acd]"))   # a Grassmann-Plucker relation
    BracketPolynomial('0', rank=3)
    """
    names = letter_order(p, order)
    return _from_ranks(_straighten_ranks(_to_ranks(p, names)), names, p.rank)


def is_standard(p, order=None):
    """True when every monomial of ``p`` is a standard tableau for the letter order.

    Examples
    --------
    >>> from symnum.algebra.brackets import parse
    >>> is_standard(parse("[abc][ade]")), is_standard(parse("[abe][acd]"))
    (True, False)
    """
    names = letter_order(p, order)
    return all(_violation(rows) is None for rows, _ in _to_ranks(p, names))


def grassmann_plucker(prefix, w, suffix):
    """The van der Waerden syzygy ``Σ_S sign · [prefix S][W∖S suffix]`` (≡ 0; II Prop. 21, Remark 13).

    Parameters
    ----------
    prefix, suffix : sequence of str
        Fixed points of the first and of the second bracket; ``len(prefix) + len(suffix) = d - 1``.
    w : sequence of str
        The ``d + 1`` points that are shuffled.

    Examples
    --------
    >>> print(grassmann_plucker("", "abcd", "e,f"))
    [abc][def] - [abd][cef] + [acd][bef] - [aef][bcd]
    >>> straighten(grassmann_plucker("ab", "cdefg", "h")) == 0
    True
    """
    prefix, w, suffix = _split(prefix), _split(w), _split(suffix)
    d = len(prefix) + len(suffix) + 1
    if len(w) != d + 1:
        raise ValueError(f"a rank-{d} relation shuffles {d + 1} points, got {len(w)}")
    size = d - len(prefix)
    total = BracketPolynomial({}, d)
    for chosen in itertools.combinations(range(d + 1), size):
        rest = [j for j in range(d + 1) if j not in chosen]
        sign = (-1) ** (sum(chosen) - size * (size - 1) // 2)
        first = bracket(*prefix, *(w[j] for j in chosen))
        total = total + sign * first * bracket(*(w[j] for j in rest), *suffix)
    return total


def is_identity_normal_form(p, order=None):
    """True when the straightened form of ``p`` is 0 (exact; complete for brackets and 𝓗).

    Examples
    --------
    >>> from symnum.algebra.brackets import parse
    >>> is_identity_normal_form(parse("[abc][ade] - [abd][ace]"))
    False
    """
    return straighten(p, order) == 0


def _random_configuration(p, rng, size):
    coords = {x: tuple(rng.randint(-size, size) for _ in range(p.rank)) for x in p.points()}
    return coords


def _random_metric(rank, rng, size):
    m = sympy.zeros(rank, rank)
    for i, j in itertools.combinations_with_replacement(range(rank), 2):
        m[i, j] = m[j, i] = rng.randint(-size, size)
    return m


@renamed_keywords(seed="rng")
def is_identity_random(p, trials=3, rng=0, size=10**6, metric=None):
    """True when ``p`` vanishes at ``trials`` random integer configurations (exact arithmetic).

    Schwartz–Zippel: a non-identity of degree ``k`` in the coordinates vanishes at one random point with
    probability at most ``k / (2·size + 1)``. 𝓗 atoms get random ∞ points (a random hyperplane), 𝓠
    atoms a random symmetric metric unless ``metric`` is given. The configurations are drawn from ``rng``
    (a seed or a numpy Generator; an integer seeds Python's :class:`random.Random`; ``seed=`` is its
    deprecated alias).

    Examples
    --------
    >>> from symnum.algebra.brackets import parse
    >>> is_identity_random(parse("[abc][ade] - [abd][ace] + [abe][acd]"))
    True
    """
    rng = python_random(rng)
    for _ in range(trials):
        q = metric if metric is not None else _random_metric(p.rank, rng, 100)
        if p.evaluate(_random_configuration(p, rng, size), metric=q) != 0:
            return False
    return True


@renamed_keywords(seed="rng")
def is_identity(p, method="both", order=None, trials=3, rng=0):
    """Is ``p`` zero on every configuration? By normal form, by random evaluation, or both.

    Parameters
    ----------
    p : BracketPolynomial
    method : {"both", "normal_form", "random"}
        ``"both"`` runs both tests and raises if they disagree (which would be a bug, or a relation
        involving 𝓠 that straightening does not know, e.g. a Gram determinant).
    order, trials, rng : optional
        Passed to :func:`straighten` / :func:`is_identity_random` (``seed=`` is the deprecated alias of
        ``rng``).

    Returns
    -------
    bool

    Raises
    ------
    ArithmeticError
        When ``method="both"`` and the two tests disagree.

    Examples
    --------
    >>> from symnum.algebra.brackets import parse
    >>> is_identity(parse("[abc][aef] - [abe][acf] + [abf][ace]"))   # Lemma 8, corrected
    True
    >>> is_identity(parse("[abc][aef] + [abe][acf] - [abf][ace]"))   # Lemma 8, as printed
    False
    """
    if method == "normal_form":
        return is_identity_normal_form(p, order)
    if method == "random":
        return is_identity_random(p, trials, rng)
    if method != "both":
        raise ValueError(f"method must be 'both', 'normal_form' or 'random', got {method!r}")
    by_form, by_value = is_identity_normal_form(p, order), is_identity_random(p, trials, rng)
    if by_form != by_value:
        raise ArithmeticError(f"normal form says {by_form}, random evaluation says {by_value} for {p}")
    return by_form
