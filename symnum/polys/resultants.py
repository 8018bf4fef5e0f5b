"""Resultant matrices: Sylvester (eq. 1.1), Macaulay (§1.2.3) and the Bézoutian (eqs. 1.4–1.6).

Bondyfalat 2000, Part I ch. 1 §1.2; spec ``bondyfalat2000-part1-solving.md`` §2.2–2.5.
"""

from dataclasses import dataclass, field
from math import prod

import numpy as np
import sympy as sp

from symnum.numbers import SYMBOLIC

from . import _core, _linalg


@dataclass
class MacaulayMatrix:
    """The Macaulay matrix S of (f_0, f_1..f_n) with its labels (Bondyfalat 2000, §1.2.3, Def. 3).

    Attributes
    ----------
    matrix : sympy.Matrix, numpy.ndarray, scipy.sparse matrix or mpmath.matrix
        S, of size N × N; entry (m, (i, α)) is the coefficient of the monomial m in x^α f_i.
    rows : list of tuple
        Exponents of the row monomials: x^{E_0} first (the quotient basis), then the others.
    cols : list of (int, tuple)
        Column labels (i, α): the column holds x^α f_i; the f_0-columns come first.
    multipliers : list of list of tuple
        E_0, E_1, ..., E_n.
    nu : int
        The degree ν = Σ_{i=0}^n (d_i − 1) + 1.
    degrees : tuple of int
        (d_0, d_1, ..., d_n).
    gens : tuple of sympy.Symbol
    context : symnum.numbers.NumberContext
        The number context of the entries (``EXACT``, ``SYMBOLIC``, ``FLOAT`` or ``MPMATH``), to pass on.
    kind : {"exact", "float", "mpmath", "symbolic"}
        The context's name (read-only).
    """

    matrix: object
    rows: list
    cols: list
    multipliers: list
    nu: int
    degrees: tuple
    gens: tuple
    context: object
    terms: list = field(repr=False, default=None)

    @property
    def kind(self):
        return self.context.name

    @property
    def size(self):
        return len(self.rows)

    @property
    def delta(self):
        """|E_0| = Π_{i≥1} d_i: the size of the quotient basis x^{E_0} (Prop. 2)."""
        return len(self.multipliers[0])

    @property
    def basis(self):
        """Exponents of the quotient basis x^{E_0}."""
        return list(self.rows[: self.delta])

    def nnz(self):
        """Number of nonzero entries of S."""
        m = self.matrix
        if hasattr(m, "nnz"):
            return int(m.count_nonzero())
        if isinstance(m, np.ndarray):
            return int(np.count_nonzero(m))
        return sum(1 for i in range(m.rows) for j in range(m.cols) if m[i, j] != 0)

    def blocks(self):
        """The blocks A, B, C, D of S = [[A, B], [C, D]] (§1.2.3, Prop. 3)."""
        s, d = self.matrix, self.delta
        return s[:d, :d], s[:d, d:], s[d:, :d], s[d:, d:]

    def d_order(self):
        """Row and column permutations of D sorting both by decreasing degree, the column x^α f_i in the
        place of its row x^α x_i^{d_i}.

        In that order D is block lower triangular; its diagonal blocks are top-form matrices (Remark 4,
        proof of Prop. 2), so a sparse LU that keeps the order has almost no fill
        (:class:`symnum.polys._linalg.SparseLU`). None when the labels do not pair up.

        Examples
        --------
        >>> x, y = sp.symbols("x y")
        >>> mac = macaulay_matrix([x**2 - 1, y**2 - x], [x, y], f0=x + y)
        >>> rows, cols = mac.d_order()
        >>> [mac.rows[mac.delta + k] for k in rows] == [mac.shifted(mac.delta + k) for k in cols]
        True
        """
        d = self.delta
        rows = self.rows[d:]
        shifted = [self.shifted(j) for j in range(d, len(self.cols))]
        if sorted(shifted) != sorted(rows):
            return None
        r = _linalg.degree_order(rows)
        pos = {m: k for k, m in enumerate(shifted)}
        return r, np.array([pos[rows[k]] for k in r], dtype=np.int64)

    def shifted(self, j):
        """The monomial x^α x_i^{d_i} of column j = (i, α), i ≥ 1 (its row in the construction, §1.2.3)."""
        i, a = self.cols[j]
        return _core.add_exp(a, tuple(self.degrees[i] if k_ == i - 1 else 0 for k_ in range(len(a))))

    def row_monomials(self):
        """The row labels as sympy monomials."""
        return [_core.monomial_expr(e, self.gens) for e in self.rows]

    def reorder(self, rows=None, cols=None):
        """The same matrix with rows and/or columns permuted to the given label order.

        `rows` is a list of exponent tuples (or sympy monomials); `cols` a list of (i, α) labels. The first
        δ rows must still be x^{E_0} and the first δ columns the f_0-multiples, so the blocks keep their
        meaning. Used to compare with the thesis's printed order (Example 1).
        """
        rows = [self._exp(r) for r in rows] if rows is not None else self.rows
        cols = [(i, self._exp(a)) for i, a in cols] if cols is not None else self.cols
        r_index = {m: k for k, m in enumerate(self.rows)}
        c_index = {c: k for k, c in enumerate(self.cols)}
        if sorted(rows) != sorted(self.rows) or sorted(cols) != sorted(self.cols):
            raise ValueError("reorder: the labels must be a permutation of the current ones")
        if set(rows[: self.delta]) != set(self.basis) or any(i != 0 for i, _ in cols[: self.delta]):
            raise ValueError("reorder: x^E0 rows and f0-columns must stay first")
        pr = [r_index[m] for m in rows]
        pc = [c_index[c] for c in cols]
        m = self.matrix
        if isinstance(m, sp.MatrixBase):
            new = m.extract(pr, pc)
        elif hasattr(m, "tocsr"):
            new = m.tocsr()[pr][:, pc]
        elif isinstance(m, np.ndarray):
            new = m[np.ix_(pr, pc)]
        else:  # mpmath
            import mpmath

            new = mpmath.matrix([[m[i, j] for j in pc] for i in pr])
        multipliers = [[a for i, a in cols if i == k] for k in range(len(self.multipliers))]
        return MacaulayMatrix(
            new, rows, cols, multipliers, self.nu, self.degrees, self.gens, self.context, self.terms
        )

    def _exp(self, m):
        if isinstance(m, tuple):
            return m
        return tuple(sp.Poly(m, *self.gens).monoms()[0])


def multiplier_sets(degrees, nu):
    """E_0, E_1..E_n of §1.2.3 step 3 (they depend only on the degrees, Remark 2).

    E_0 = {α : α_l < d_l, l = 1..n}; E_i = {α : |α| + d_i ≤ ν and (α + d_i e_i)_l < d_l for l > i}.

    Examples
    --------
    >>> [sorted(e) for e in multiplier_sets((1, 2, 2), 3)]
    [[(0, 0), (0, 1), (1, 0), (1, 1)], [(0, 0), (0, 1), (1, 0)], [(0, 0), (0, 1), (1, 0)]]
    """
    d = degrees[1:]
    n = len(d)
    F = _core.monomials(n, nu)
    e0 = [a for a in F if all(a[k_] < d[k_] for k_ in range(n))]
    sets = [e0]
    for i in range(n):
        sets.append(
            [
                a
                for a in F
                if sum(a) + d[i] <= nu
                and all(a[k_] + (d[i] if k_ == i else 0) < d[k_] for k_ in range(i + 1, n))
            ]
        )
    return sets


def macaulay_matrix(polys, gens, f0=None, *, format="auto", rng=None, params=None):
    """The Macaulay matrix S of (f_0, f_1..f_n) (Bondyfalat 2000, §1.2.3, Def. 3 and Prop. 3).

    Parameters
    ----------
    polys : sequence of n polynomials f_1..f_n in n variables
        sympy expressions, Polys or ``{exponent: coefficient}`` dicts; rational, float or mpmath coefficients.
    gens : sequence of n sympy Symbols
        The variables; f_i is attached to x_i (its multipliers avoid x_l^{d_l} for l > i).
    f0 : polynomial, optional
        Usually a linear form; default a random linear form (``rng``).
    format : {"auto", "sympy", "dense", "sparse", "mpmath"}
        ``auto``: exact sympy Matrix for small rational input, numpy when small, scipy CSR when large.
    rng : seed or numpy Generator, optional
        For the random f_0.
    params : sequence of sympy Symbols, optional
        Parameters the coefficients may contain (a parametric family, as in :func:`compile_solver`); the
        matrix is then a sympy Matrix of expressions in them (kind ``"symbolic"``).

    Returns
    -------
    MacaulayMatrix
        S with row monomials (x^{E_0} first), column labels (i, α), the sets E_i and ν.

    Examples
    --------
    Example 1 of the thesis (§1.2.3): f attached to x, g to y, f_0 = x, ν = 3, N = 10.

    >>> x, y = sp.symbols("x y")
    >>> f = 13*x**2 + 8*x*y + 4*y**2 - 8*x - 8*y + 2
    >>> g = x**2 + x*y - x - sp.Rational(1, 6)
    >>> S = macaulay_matrix([f, g], [x, y], f0=x)
    >>> S.nu, S.size, S.delta, S.row_monomials()[:4]
    (3, 10, 4, [1, y, x, x*y])
    >>> abs(S.matrix.det())  # 16/9 in the thesis's order (Example 1)
    16/9

    With a parameter in the coefficients (symbolic once):

    >>> t = sp.Symbol("t")
    >>> P = macaulay_matrix([x**2 - t, y**2 - 2*t*x], [x, y], f0=x, params=[t])
    >>> P.context, P.kind, P.size, P.matrix.free_symbols == {t}
    (SYMBOLIC, 'symbolic', 10, True)
    """
    gens = _core.as_gens(gens)
    if len(polys) != len(gens):
        raise ValueError(
            f"a square system needs n polynomials in n variables, got {len(polys)} and {len(gens)}"
        )
    if f0 is None:
        # integer coefficients keep an exact (or symbolic) system exact
        f0 = _core.random_linear_form(gens, rng, _core.number_context(_core.terms(polys, gens, params)))
    t = _core.terms([f0, *polys], gens, params)
    degrees = tuple(_core.degree(p) for p in t)
    if min(degrees[1:]) < 1 or degrees[0] < 0:
        raise ValueError("f_1..f_n must be non-constant and f_0 nonzero")
    nu = sum(di - 1 for di in degrees) + 1
    sets = multiplier_sets(degrees, nu)
    n = len(gens)
    cols = [(i, a) for i, e in enumerate(sets) for a in e]
    shifted = [_core.add_exp(a, tuple(degrees[i] if k_ == i - 1 else 0 for k_ in range(n))) for i, a in cols]
    rows = list(sets[0]) + shifted[len(sets[0]) :]
    if len(set(rows)) != len(rows) or len(rows) != len(_core.monomials(n, nu)):
        raise AssertionError(
            "Macaulay construction: the monomial sets do not partition x^F"
        )  # pragma: no cover
    ctx = _core.number_context(t)
    fmt = _core.default_format(ctx, len(rows)) if format == "auto" else format
    if fmt == "sympy" and not ctx.exact:
        raise ValueError("format='sympy' needs rational (or symbolic) coefficients")
    if ctx is SYMBOLIC and fmt != "sympy":
        raise ValueError(f"symbolic coefficients need format='sympy' (or 'auto'), got {format!r}")
    matrix = _core.multiples(t, cols, rows, fmt)
    return MacaulayMatrix(matrix, rows, cols, sets, nu, degrees, gens, ctx, t)


def sylvester(f0, f1, x, *, format="auto"):
    """The Sylvester matrix of eq. (1.1) (Bondyfalat 2000, §1.2.1): rows 1, x, …, x^{d0+d1−1}; column j < d1
    holds x^j f0, column d1 + j holds x^j f1. det S = 0 iff f0, f1 have a common root (Prop. 1).

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> S = sylvester(x**2 - 1, x - 1, x)
    >>> S
    Matrix([
    [-1, -1,  0],
    [ 0,  1, -1],
    [ 1,  0,  1]])
    >>> S.det()
    0
    """
    t0, t1 = _core.terms([f0, f1], [x])
    d0, d1 = _core.degree(t0), _core.degree(t1)
    fmt = _core.default_format(_core.number_context([t0, t1]), d0 + d1) if format == "auto" else format
    triplets = [(m[0] + j, j, c) for j in range(d1) for m, c in t0.items()]
    triplets += [(m[0] + j, d1 + j, c) for j in range(d0) for m, c in t1.items()]
    return _core.assemble(triplets, (d0 + d1, d0 + d1), fmt)


def top_form_matrix(polys, gens, *, format="auto"):
    """S^T of Remark 4: the Macaulay matrix of the top-degree forms f_1^T..f_n^T in degree ν^T = Σ(d_i−1)+1.

    It is the degree-ν diagonal block of D; it is singular iff the f_i^T have a common zero in P^{n−1},
    i.e. the system has roots at infinity (generically; Bondyfalat 2000, §1.2.3, proof of Prop. 2).
    """
    gens = _core.as_gens(gens)
    t = _core.terms(polys, gens)
    degrees = [_core.degree(p) for p in t]
    tops = [{m: c for m, c in p.items() if sum(m) == d} for p, d in zip(t, degrees, strict=True)]
    nu = sum(d - 1 for d in degrees) + 1
    n = len(gens)
    sets = multiplier_sets((1, *degrees), nu)[1:]
    cols = [(i, a) for i, e in enumerate(sets) for a in e if sum(a) + degrees[i] == nu]
    rows = _core.monomials(n, nu, exact_degree=True)
    index = {m: k for k, m in enumerate(rows)}
    triplets = [
        (index[_core.add_exp(m, a)], j, c) for j, (i, a) in enumerate(cols) for m, c in tops[i].items()
    ]
    fmt = _core.default_format(_core.number_context(t), len(rows)) if format == "auto" else format
    return _core.assemble(triplets, (len(rows), len(cols)), fmt)


def has_roots_at_infinity(polys, gens, tol=1e-10):
    """True when f_1..f_n have a common zero at infinity, i.e. S^T (:func:`top_form_matrix`) is singular.

    Exact rank for rational coefficients, a relative singular-value test (`tol`) for floats. Then the
    Schur complement route (Alg. 2) fails: D is singular (Bondyfalat 2000, §1.2.3, Remark 4).

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> has_roots_at_infinity([x**2 + y**2 - 1, x - y], [x, y])
    False
    >>> has_roots_at_infinity([x*y - 1, x - 2], [x, y])
    True
    """
    m = top_form_matrix(polys, gens)
    if isinstance(m, sp.MatrixBase):
        return m.rank() < m.shape[0]
    dense = m.toarray() if hasattr(m, "toarray") else np.array(m.tolist(), dtype=complex)
    s = np.linalg.svd(dense, compute_uv=False)
    return bool(s[-1] <= tol * s[0])


def bezout_bound(polys, gens):
    """Π d_i: the Bézout number of a square system (an upper bound on the number of isolated roots)."""
    return prod(_core.degree(t) for t in _core.terms(polys, gens))


def _theta(t, i, n):
    """θ_i(f) of eq. (1.4) as a dict over (x-exponent, y-exponent): divided difference in the i-th variable.

    Denominator (x_i − y_i), the corrected sign of spec §8 erratum 3 (the text has y_i − x_i), so that
    f(x) − f(y) = Σ_i θ_i(f)(x_i − y_i) (Remark 5).
    """
    out = {}
    for m, c in t.items():
        k = m[i]
        for j in range(k):  # (x_i^k − y_i^k)/(x_i − y_i) = Σ_j x_i^j y_i^(k−1−j)
            xe = tuple(m[k_] if k_ > i else (j if k_ == i else 0) for k_ in range(n))
            ye = tuple(m[k_] if k_ < i else (k - 1 - j if k_ == i else 0) for k_ in range(n))
            out[xe, ye] = out.get((xe, ye), 0) + c
    return out


def bezoutian(polys, gens, *, format="auto"):
    """The Bézoutian matrix B_{f0..fn} of eqs. (1.5)–(1.6) (Bondyfalat 2000, §1.2.3 "Autres formes").

    Θ(x, y) = det[[f_j(x), θ_1(f_j), …, θ_n(f_j)]]_{j=0..n} = Σ λ_{α,β} x^α y^β; the matrix is (λ_{α,β}).

    Parameters
    ----------
    polys : n + 1 polynomials f_0..f_n in n variables

    Returns
    -------
    matrix, row exponents α (in x), column exponents β (in y)

    Examples
    --------
    With n = 1 it is the classical Bézout matrix; f_0 = 1 gives the quotient's dimension as its rank.

    >>> x = sp.Symbol("x")
    >>> B, rows, cols = bezoutian([1, x**2 - 3*x + 2], [x])
    >>> B, rows, cols
    (Matrix([
    [-3, 1],
    [ 1, 0]]), [(0,), (1,)], [(0,), (1,)])
    """
    gens = _core.as_gens(gens)
    n = len(gens)
    if len(polys) != n + 1:
        raise ValueError("the Bézoutian needs n + 1 polynomials in n variables")
    t = _core.terms(polys, gens)
    zero = tuple([0] * n)
    columns = [[{(m, zero): c for m, c in tj.items()}] + [_theta(tj, i, n) for i in range(n)] for tj in t]
    theta = _det_dicts(columns, n)
    rows = sorted({a for a, _ in theta}, key=lambda e: (sum(e), e))
    cols = sorted({b for _, b in theta}, key=lambda e: (sum(e), e))
    ri, ci = {a: k for k, a in enumerate(rows)}, {b: k for k, b in enumerate(cols)}
    triplets = [(ri[a], ci[b], c) for (a, b), c in theta.items() if c != 0]
    size = max(len(rows), len(cols))
    fmt = _core.default_format(_core.number_context(t), size) if format == "auto" else format
    return _core.assemble(triplets, (len(rows), len(cols)), fmt), rows, cols


def _mul_dicts(p, q, n):
    out = {}
    for (a1, b1), c1 in p.items():
        for (a2, b2), c2 in q.items():
            key = (_core.add_exp(a1, a2), _core.add_exp(b1, b2))
            out[key] = out.get(key, 0) + c1 * c2
    return out


def _det_dicts(rows, n):
    """Determinant (Laplace along the first column) of a square array of polynomial dicts."""
    if len(rows) == 1:
        return dict(rows[0][0])
    out = {}
    for k, row in enumerate(rows):
        minor = [r[1:] for j, r in enumerate(rows) if j != k]
        term = _mul_dicts(row[0], _det_dicts(minor, n), n)
        sign = -1 if k % 2 else 1
        for key, c in term.items():
            out[key] = out.get(key, 0) + sign * c
    return {key: c for key, c in out.items() if c != 0}


def bezoutian_eigenvalues(polys, gens, f0, tol=1e-10):
    """Values f_0(ζ) at the roots from the compressed Bézoutian pencil (spec §2.5 [R] steps 1–3).

    B_0 = B_{1,f1..fn} and B_1 = B_{f0,f1..fn} on the same supports, projected on the row and column spaces
    of B_0 (SVD, numerical rank δ = dim A); the pencil B̃_1 u = λ B̃_0 u has eigenvalues f_0(ζ_i) (Prop. 5).

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> vals = bezoutian_eigenvalues([x**2 - 1, y - 2*x], [x, y], f0=y)
    >>> np.sort(vals.real).round(8)
    array([-2.,  2.])
    """
    b0, r0, c0 = bezoutian([1, *polys], gens, format="dense")
    b1, r1, c1 = bezoutian([f0, *polys], gens, format="dense")
    rows = sorted(set(r0) | set(r1), key=lambda e: (sum(e), e))
    cols = sorted(set(c0) | set(c1), key=lambda e: (sum(e), e))
    m0, m1 = _embed(b0, r0, c0, rows, cols), _embed(b1, r1, c1, rows, cols)
    u, s, vh = np.linalg.svd(m0)
    rank = int(np.sum(s > tol * s[0]))
    small0 = u[:, :rank].conj().T @ m0 @ vh[:rank].conj().T
    small1 = u[:, :rank].conj().T @ m1 @ vh[:rank].conj().T
    return np.linalg.eigvals(np.linalg.solve(small0, small1))


def _embed(m, rows, cols, all_rows, all_cols):
    out = np.zeros((len(all_rows), len(all_cols)), dtype=m.dtype)
    ri = [all_rows.index(r) for r in rows]
    ci = [all_cols.index(c) for c in cols]
    out[np.ix_(ri, ci)] = m
    return out
