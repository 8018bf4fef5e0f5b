"""Grassmann–Cayley operations on extensors (Bondyfalat 2000, Part II ch. 1).

Notation: the thesis writes ∨ for the join (union, Def. 10) and ∧ for the meet (intersection, Def. 12).
Our operators follow the geometric-algebra convention instead: ``^`` is the join (thesis ∨) and ``&`` the
meet (thesis ∧). Every function below says which one it is.

Points are vectors (1-extensors); a hyperplane with equation ``π`` (a covector) is the ``(n−1)``-extensor
``*π`` (Hodge, Def. 15), so that ``M ^ *π = ⟨π, M⟩ e`` (thesis: ``M ∨ *π``).
"""

import itertools
from functools import reduce

from symnum._compat import deprecated_alias

from .algebras import Algebra
from .multivector import Multivector, _is_zero, _scalar_value


def _as_vectors(vectors, algebra=None):
    """Multivectors of grade 1 (coordinate sequences become vectors of ``Algebra(len)``)."""
    out = []
    for v in vectors:
        if not isinstance(v, Multivector):
            alg = algebra if algebra is not None else Algebra(len(v))
            v = alg.vector(v)
        out.append(v)
    return out


def _symbolic(args):
    """True when the operands are named points / GC expressions rather than coordinates."""
    from .bracket_gc import GCExpression

    return bool(args) and all(isinstance(a, (str, GCExpression)) for a in args)


def bracket(*vectors, rank=None):
    """The bracket ``|a_1, …, a_n|``: determinant of the coordinates (exact when they are).

    Computed as the coefficient of ``a_1 ^ … ^ a_n`` on ``e_1 ^ … ^ e_n`` (Bondyfalat 2000 Prop. 27 (iii)).
    Given point *names* instead of coordinates, returns the symbolic bracket, a
    :class:`~symnum.algebra.brackets.BracketPolynomial` (see :func:`symnum.algebra.brackets.bracket`).

    Examples
    --------
    >>> bracket([1, 0, 0], [0, 2, 0], [1, 1, 3])
    6
    >>> print(bracket("c", "a", "b") - bracket("abc"))
    0
    """
    if _symbolic(vectors):
        from .brackets import bracket as symbolic_bracket

        return symbolic_bracket(*vectors, rank=rank)
    vs = _as_vectors(vectors)
    n = vs[0].algebra.n
    if len(vs) != n:
        raise ValueError(f"bracket: {vs[0].algebra!r} needs {n} vectors, got {len(vs)}")
    return _scalar_value(reduce(lambda a, b: a ^ b, vs).hodge_inverse())


def join(*extensors, rank=None):
    """Join (thesis ∨, our ``^``) of extensors: zero when their spans meet (Bondyfalat 2000 Def. 10).

    Multivectors are joined numerically; named points (``"ab"``) or GC expressions are expanded
    symbolically (:func:`symnum.algebra.bracket_gc.join`).

    Examples
    --------
    >>> print(join("ab", "c"))
    abc
    """
    if _symbolic(extensors):
        from .bracket_gc import join as symbolic_join

        return symbolic_join(*extensors, rank=rank)
    return reduce(lambda a, b: a ^ b, extensors)


def meet(*extensors, rank=None):
    """Meet (thesis ∧, our ``&``), left to right: the intersection of the spans (Def. 12, Prop. 25).

    Multivectors meet numerically; named extensors or GC expressions expand into brackets by the
    shuffle formula (:func:`symnum.algebra.bracket_gc.meet`).

    Examples
    --------
    >>> print(meet("ab", "cd"))
    -[bcd] a + [acd] b
    """
    if _symbolic(extensors):
        from .bracket_gc import meet as symbolic_meet

        return reduce(lambda a, b: symbolic_meet(a, b, rank=rank), extensors)
    return reduce(lambda a, b: a & b, extensors)


def extensor(*vectors):
    """The extensor ``a_1 ∨ … ∨ a_k`` (thesis notation; our ``a_1 ^ … ^ a_k``), Def. 7 / Prop. 20."""
    return join(*_as_vectors(vectors))


def hyperplane(algebra, covector):
    """The ``(n−1)``-extensor ``*π`` of the hyperplane with equation ``π`` (a plane of ℙ³ when ``n = 4``).

    Examples
    --------
    >>> alg = Algebra(4)
    >>> pi = [1, 0, 0, -2]   # the plane X = 2 T
    >>> plane = hyperplane(alg, pi)
    >>> (alg.vector([2, 5, 7, 1]) ^ plane).grade(4).coefficients()   # ⟨π, M⟩ e: M on the plane
    [0]
    >>> (alg.vector([3, 5, 7, 1]) ^ plane).grade(4).coefficients()
    [1]
    """
    return algebra.vector(covector).hodge()


def integral(algebra):
    """The integral ``e = e_1 ∨ … ∨ e_n`` (Bondyfalat 2000 §1.1.3; our ``e_1 ^ … ^ e_n``)."""
    return algebra.pseudoscalar


def cap(a, b):
    """Cap product ``(A, B)_k = A ∧ B`` (thesis meet, our ``&``), steps ``k`` and ``n − k`` (Prop.-Def. 4)."""
    n = a.algebra.n
    if len(a.grades) > 1 or len(b.grades) > 1 or sum(a.grades + b.grades) != n:
        raise ValueError(f"cap: the steps must add up to {n}: left {a.grades}, right {b.grades}")
    return _scalar_value(a & b)


def shuffles(*sizes):
    """The shuffles ``𝔖_{l_1,…,l_r}(k)`` with their signs (Bondyfalat 2000 Def. 11).

    Returns
    -------
    list of (tuple of int, int)
        ``(σ(1), …, σ(k))`` (0-based values), increasing on each block of sizes ``l_1, …, l_r``, and
        ``sign(σ)``.

    Examples
    --------
    >>> shuffles(1, 2)
    [((0, 1, 2), 1), ((1, 0, 2), -1), ((2, 0, 1), 1)]
    """
    out = []
    for sigma in _blocks(tuple(range(sum(sizes))), sizes):
        inversions = sum(1 for i, j in itertools.combinations(range(len(sigma)), 2) if sigma[i] > sigma[j])
        out.append((sigma, -1 if inversions % 2 else 1))
    return out


def _blocks(items, sizes):
    if not sizes:
        yield ()
        return
    for first in itertools.combinations(items, sizes[0]):
        rest = tuple(i for i in items if i not in first)
        for tail in _blocks(rest, sizes[1:]):
            yield first + tail


def meet_shuffle(a_vectors, b_vectors):
    """Meet ``A ∧ B`` (thesis ∧, our ``&``) by the shuffle formula of Bondyfalat 2000 Def. 12 (split ``A``).

    ``A ∧ B = Σ_{σ ∈ 𝔖_{n−h, k+h−n}(k)} sign(σ) |a_σ(1), …, a_σ(n−h), b_1, …, b_h| a_σ(n−h+1) ∨ … ∨ a_σ(k)``
    for ``A = a_1 ∨ … ∨ a_k``, ``B = b_1 ∨ … ∨ b_h``; zero when ``k + h < n``.

    Examples
    --------
    >>> alg = Algebra(3)
    >>> e1, e2, e3 = alg.e1, alg.e2, alg.e3
    >>> meet_shuffle([e1, e2], [e2, e3])   # two lines of the plane meet in a point
    Multivector(Algebra(3): e2)
    """
    # Split A: the first n − h vectors of each shuffle go into the bracket with B, the rest are joined.
    return _shuffle_sum(a_vectors, b_vectors, split_b=False, bracketed_first=True)


def meet_split_b(a_vectors, b_vectors):
    """Meet by splitting ``B``, the corrected Prop. 24 (spec §1.3 [FIX], Barnabei–Brini–Rota).

    ``A ∧ B = Σ_{σ ∈ 𝔖_{k+h−n, n−k}(h)} sign(σ) |a_1, …, a_k, b_σ(k+h−n+1), …, b_σ(h)|``
    ``· b_σ(1) ∨ … ∨ b_σ(k+h−n)``.
    """
    # Split B: the last n − k vectors go into the bracket after A, the first k + h − n are joined.
    return _shuffle_sum(a_vectors, b_vectors, split_b=True, bracketed_first=False)


def meet_printed(a_vectors, b_vectors):
    """The meet as the thesis prints it, bracketed block first (Bondyfalat 2000, Prop. 24 as printed).

    ``(−1)^{(n−k)(k+h−n)}`` times the meet.

    Kept only to document the erratum (spec §12, "II Prop. 24").
    """
    # Split B with the bracketed block first: the first n − k vectors go into the bracket.
    return _shuffle_sum(a_vectors, b_vectors, split_b=True, bracketed_first=True)


def _shuffle_sum(a_vectors, b_vectors, split_b, bracketed_first):
    """``Σ_σ sign(σ) |…bracketed…| ∨(kept)`` over the shuffles of the split operand (Def. 12, Prop. 24).

    The split operand (``B`` if `split_b`, else ``A``) is cut into the block that enters the bracket with
    the other operand (``n − k`` or ``n − h`` vectors) and the block that is joined; `bracketed_first`
    says whether the bracketed block is the first of the shuffle's two blocks.
    """
    a, b = _as_vectors(a_vectors), _as_vectors(b_vectors)
    alg = (a + b)[0].algebra
    n, k, h = alg.n, len(a), len(b)
    if k + h < n:
        return alg.scalar(0)
    split, other = (b, a) if split_b else (a, b)
    n_bracketed = n - len(other)
    n_kept = len(split) - n_bracketed
    sizes = (n_bracketed, n_kept) if bracketed_first else (n_kept, n_bracketed)
    total = alg.scalar(0)
    for sigma, sign in shuffles(*sizes):
        first, second = [split[i] for i in sigma[: sizes[0]]], [split[i] for i in sigma[sizes[0] :]]
        inside, kept = (first, second) if bracketed_first else (second, first)
        coef = bracket(*a, *inside) if split_b else bracket(*inside, *b)
        total = total + sign * coef * join(alg.scalar(1), *kept)
    return total


def plucker(m, k=None):
    """Plücker coordinates ``Δ_(i_1…i_k)`` of a k-vector, in lexicographic order (Bondyfalat 2000 Def. 9)."""
    if k is None:
        if len(m.grades) != 1:
            raise ValueError(f"plucker: give the step k of the {m.grades} multivector")
        k = m.grades[0]
    return m.grade(k).coefficients()


def _delta(m, indices):
    """``Δ`` with any (1-based) index sequence, by antisymmetry: 0 with a repeated index."""
    if len(set(indices)) < len(indices):
        return 0
    inversions = sum(1 for i, j in itertools.combinations(range(len(indices)), 2) if indices[i] > indices[j])
    value = m[sum(1 << (i - 1) for i in indices)]
    return -value if inversions % 2 else value


def plucker_relations(m, k=None):
    """The Plücker relations of Bondyfalat 2000 Prop. 21 evaluated on a k-vector ``m``.

    ``F_{I,J} = Σ_{l=1}^{k+1} (−1)^l Δ_(i_1, …, î_l, …, i_{k+1}) Δ_(i_l, j_1, …, j_{k−1})`` for every
    increasing ``I`` of size ``k+1`` and ``J`` of size ``k−1`` (1-based indices as in the thesis).

    Returns
    -------
    dict
        ``{(I, J): F_{I,J}}``; ``C(n, k+1) C(n, k−1)`` entries, all zero iff ``m`` is an extensor (Prop. 22).

    Examples
    --------
    >>> alg = Algebra(4)
    >>> p = alg.multivector([1, 2, 3, 4, 5, 7], grade=2)   # p12, p13, p14, p23, p24, p34
    >>> plucker_relations(p)[(2, 3, 4), (1,)]               # p12 p34 − p13 p24 + p14 p23
    9
    """
    alg = m.algebra
    if k is None:
        k = m.grades[0] if len(m.grades) == 1 else None
    if k is None:
        raise ValueError(f"plucker_relations: give the step k of the {m.grades} multivector")
    m = m.grade(k)
    idx = range(1, alg.n + 1)
    out = {}
    for big in itertools.combinations(idx, k + 1):
        for small in itertools.combinations(idx, k - 1):
            f = 0
            for pos, il in enumerate(big, start=1):
                rest = big[: pos - 1] + big[pos:]
                term = _delta(m, rest) * _delta(m, (il, *small))
                f = f + term if pos % 2 == 0 else f - term
            out[big, small] = f
    return out


def is_extensor(m, k=None, tol=1e-9):
    """True when the k-vector ``m`` is an extensor: all its Plücker relations vanish (Prop. 21–22).

    Float coefficients are compared with ``tol`` times the largest squared coordinate; a batch gives an
    array of booleans.

    Examples
    --------
    >>> alg = Algebra(4)
    >>> is_extensor(alg.e12 + alg.e34), is_extensor((alg.e1 + alg.e3) ^ (alg.e2 + alg.e3))
    (False, True)
    """
    import numpy as np

    values = list(plucker_relations(m, k).values())
    if m.exact:
        return all(_is_zero(v, True) for v in values)
    scale = np.max(np.abs(m.coefficients()), axis=-1) ** 2
    worst = np.max(np.abs(np.stack([np.broadcast_to(v, m.batch_shape) for v in values], -1)), axis=-1)
    result = worst <= tol * np.where(scale == 0, 1.0, scale)
    return bool(result) if result.ndim == 0 else result


# The thesis-numbered name (issue 18, item 5), importable where it was documented, with a DeprecationWarning.
meet_prop24_printed = deprecated_alias(meet_printed, "meet_prop24_printed")
