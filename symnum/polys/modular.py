"""Exact rank decisions modulo a prime, with float64 BLAS doing the arithmetic.

The null-space route of :mod:`.solve` must decide ranks of Macaulay matrices of multiples at several degrees
(spec §2.8 [R] step 2: "do the rank decisions exactly (rationals, or modulo a large prime)"). For rational
coefficients we reduce the matrix modulo the prime p = 2^20 − 3 and eliminate there: the residues are kept
as integers of magnitude ≤ p/2 < 2^19 in float64, so a dot product of up to 8192 of their products is exact
and the elimination runs as matrix products (``@``, BLAS) followed by a reduction. A rank mod p never
exceeds the rank over Q; it drops below it only when p divides every maximal minor, which for a fixed
matrix has probability about 1/p ≈ 1e-6 (and the float roots are checked afterwards anyway).
"""

import numpy as np
import sympy as sp

from . import _core

PRIME = 1048573  # 2^20 − 3: products below 2^40, sums of 2^13 of them below 2^53 (exact in float64)
_MAX_INNER = 8192
_BASE = 8  # columns eliminated one by one at the leaves of the recursion


class NotModular(ValueError):
    """A coefficient is not rational, or its denominator vanishes modulo the prime."""


def residue(c, p=PRIME):
    """The residue of a rational `c` modulo `p` (a/b ↦ a·b⁻¹).

    Examples
    --------
    >>> residue(sp.Rational(1, 2), 7), residue(-3, 7)
    (4, 4)
    """
    c = sp.Rational(c) if isinstance(c, int) else c
    if not isinstance(c, sp.Rational):
        raise NotModular(f"coefficient {c!r} is not rational")
    q = int(c.q) % p
    if q == 0:
        raise NotModular(f"the denominator of {c} is divisible by {p}")
    return int(c.p) % p * pow(q, p - 2, p) % p


def residue_terms(polys_terms, p=PRIME):
    """Term dicts with every coefficient replaced by its residue mod `p` (as a float, exact below 2^53)."""
    return [{m: float(residue(c, p)) for m, c in t.items()} for t in polys_terms]


def multiples_mod_p(polys_terms, cols, rows, p=PRIME, *, transpose=False, row_order=None):
    """The matrix of multiples (:func:`symnum.polys._core.multiples`) reduced mod `p`, dense float64.

    With ``transpose=True`` the transpose (multiples × monomials); `row_order` permutes the monomials
    first (``rows[row_order]`` become the monomial axis), in one pass without copies of the dense matrix.
    """
    mat = _core.multiples(residue_terms(polys_terms, p), cols, rows, "sparse").tocoo()
    r, c = mat.row, mat.col
    if row_order is not None:
        where = np.empty(len(rows), dtype=np.int64)
        where[np.asarray(row_order)] = np.arange(len(rows))
        r = where[r]
    shape = (len(rows), len(cols))
    if transpose:
        r, c, shape = c, r, shape[::-1]
    out = np.zeros(shape)
    np.add.at(out, (r, c), mat.data)
    return _reduce(out, p)


def column_rank_profile(a, p=PRIME):
    """Pivot columns and pivot rows of the row echelon form of `a` modulo `p` (Gaussian elimination that
    takes the columns in their order).

    The pivot columns are the lexicographically first maximal set of independent columns, so the rank of
    ``a[:, :j]`` is the number of pivots below j, for every j at once. The elimination is recursive on the
    columns (halves), so that almost all of the work is in matrix products; rows whose multipliers vanish
    are left out of the updates (Macaulay matrices are sparse and graded: most rows do not meet a given
    column block).

    Parameters
    ----------
    a : (m, n) array of integers (any sign; they are reduced mod p)

    Returns
    -------
    columns : int array (rank,), increasing
    rows : int array (rank,)
        Rows of `a` that the elimination used as pivots: ``a[rows][:, columns]`` is invertible mod p.

    Examples
    --------
    >>> a = np.array([[1, 2, 3], [2, 4, 7], [1, 2, 4]])
    >>> [c.tolist() for c in column_rank_profile(a, 11)]
    [[0, 2], [0, 1]]
    """
    if p * p * _MAX_INNER >= 2.0**53:
        raise ValueError(f"prime {p} is too large for exact float64 products (need p² · {_MAX_INNER} < 2^53)")
    a = _reduce(np.array(a, dtype=np.float64), p)
    perm, cols, _ = _profile(a, p)
    return np.array(cols, dtype=np.int64), perm[: len(cols)]


def _reduce(x, p):
    """x mod p in the symmetric range (|x| ≤ p/2, in place): fast (no float ``np.mod``), and any value of
    magnitude below p may enter a product (|products| < 2^40)."""
    q = x * (1.0 / p)
    np.rint(q, out=q)
    q *= p
    x -= q
    return x


def _profile(a, p):
    """Recursive elimination of the columns of `a` (modified in place).

    Returns (perm, cols, g): the pivot rows are ``perm[:k]`` (k = len(cols)), and the other rows reduce to
    zero on every column of `a` as a[perm[k:]] − g · a[perm[:k]] (all mod p); g is (m − k) × k. Carrying g
    instead of the triangular factor L and L⁻¹ keeps every product of size (non-pivot rows) × k, small
    when the rank is close to the number of rows.
    """
    m, w = a.shape
    nonzero = np.any(a != 0, axis=1)
    live = np.flatnonzero(nonzero)
    if len(live) < 0.8 * m:  # graded matrices: most rows miss a narrow column block; work on the others
        perm, cols, g = _profile(a[live], p)
        full = np.zeros((m - len(cols), len(cols)))
        full[: len(g)] = g  # rows that are zero here need no reduction
        return np.concatenate([live[perm], np.flatnonzero(~nonzero)]), cols, full
    if w <= _BASE:
        return _profile_base(a, p)
    h = w // 2
    perm1, cols1, g1 = _profile(a[:, :h], p)
    k1 = len(cols1)
    right = a[perm1, h:]
    rest = right[k1:]
    if k1:
        # Reduce only where it changes something: rows with multipliers, columns where the pivot rows have
        # entries (Macaulay matrices are banded by degree).
        active = np.flatnonzero(np.any(g1 != 0, axis=1))
        reach = np.flatnonzero(np.any(right[:k1] != 0, axis=0))
        if len(active) and len(reach):
            block = rest[np.ix_(active, reach)]
            block -= _mulmod(g1[active], right[:k1, reach], p, reduce=False)
            rest[np.ix_(active, reach)] = _reduce(block, p)
    perm2, cols2, g2 = _profile(rest, p)
    k2 = len(cols2)
    perm = np.concatenate([perm1[:k1], perm1[k1:][perm2]])
    g1 = g1[perm2]  # rows: the new pivots first, then the remaining rows
    g = np.empty((len(g1) - k2, k1 + k2))
    g[:, k1:] = g2
    g[:, :k1] = g1[k2:]
    if k1 and k2:
        g[:, :k1] = _reduce(g[:, :k1] - _mulmod(g2, g1[:k2], p, reduce=False), p)
    return perm, cols1 + [h + c for c in cols2], g


def _profile_base(a, p):
    """Column-by-column elimination of a narrow block (the leaves of :func:`_profile`)."""
    m, w = a.shape
    b = a.copy()
    perm = np.arange(m)
    lower = np.zeros((m, min(m, w)))
    cols, k = [], 0
    for j in range(w):
        if k == m:
            break
        nz = np.flatnonzero(b[k:, j])
        if not len(nz):
            continue
        i = k + nz[0]
        if i != k:
            b[[k, i]], lower[[k, i]], perm[[k, i]] = b[[i, k]], lower[[i, k]], perm[[i, k]]
        factor = _reduce(b[k:, j] * pow(int(b[k, j]) % p, p - 2, p), p)  # column of L, 1 on the pivot
        lower[k:, k] = factor
        b[k + 1 :, j:] = _reduce(b[k + 1 :, j:] - _reduce(np.outer(factor[1:], b[k, j:]), p), p)
        cols.append(j)
        k += 1
    inv = _unit_lower_inverse(lower[:k, :k], p)
    return perm, cols, _mulmod(lower[k:, :k], inv, p)  # g = L₂₁ L₁₁⁻¹


def _unit_lower_inverse(low, p):
    k = len(low)
    inv = np.eye(k)
    for j in range(k):  # forward substitution, one column of the identity at a time (k ≤ _BASE)
        for i in range(j + 1, k):
            v = -float(np.dot(low[i, j:i], inv[j:i, j]))
            inv[i, j] = v - p * round(v / p)
    return inv


def _mulmod(x, y, p, reduce=True):
    """x @ y mod p, exact: inner products are split into chunks whose float64 sums stay below 2^53.

    With ``reduce=False`` a single chunk is returned unreduced (|entries| < 2^51 when the inputs are
    reduced: room to subtract it from a reduced matrix and reduce once)."""
    inner = x.shape[1]
    if inner <= _MAX_INNER:
        return _reduce(x @ y, p) if reduce else x @ y
    out = np.zeros((x.shape[0], y.shape[1]))
    for s in range(0, inner, _MAX_INNER):
        out = _reduce(out + _reduce(x[:, s : s + _MAX_INNER] @ y[s : s + _MAX_INNER], p), p)
    return out
