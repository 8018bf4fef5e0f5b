"""Linear algebra over our number systems: one call per operation, dispatched on the matrix type (the
number context of the matrix, :func:`symnum.numbers.matrix_context`).

The algorithms (Schur complement, power iterations) are written once against these few functions.
"""

import mpmath
import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla
import sympy as sp

from symnum.numbers import matrix_context


def is_exact(m):
    return isinstance(m, sp.MatrixBase)


def is_mpmath(m):
    return isinstance(m, mpmath.matrix)


def solve(a, b):
    """a⁻¹ b by a solve (never by forming the inverse) in the context of `a`'s matrix type: exact LU, mpmath
    LU, dense LU or sparse ``splu``."""
    return matrix_context(a).solve(a, b)


def real_if_possible(m):
    """A CSC copy of sparse `m`, with float data when every imaginary part is zero (SuperLU is much faster
    in real arithmetic, and f_1..f_n are usually real even when f_0 is complex)."""
    m = sps.csc_matrix(m, copy=True)
    m.sum_duplicates()
    if np.iscomplexobj(m.data) and not np.any(m.data.imag):
        m = sps.csc_matrix((np.ascontiguousarray(m.data.real), m.indices, m.indptr), shape=m.shape)
    m.sort_indices()
    return m


def degree_order(labels):
    """Indices sorting exponent tuples by decreasing total degree (ties: lexicographic).

    Examples
    --------
    >>> degree_order([(0, 1), (2, 0), (1, 1), (0, 0)]).tolist()
    [2, 1, 0, 3]
    """
    return np.array(sorted(range(len(labels)), key=lambda k: (-sum(labels[k]), labels[k])), dtype=np.int64)


class SparseLU:
    """One SuperLU factorisation of a square sparse matrix, for solves with it or its transpose.

    With ``order = (rows, cols)``, permutations after which the matrix is lower triangular with a nonzero
    diagonal, SuperLU keeps that order without pivoting: the factors are the matrix itself, no fill. The D
    block of a Macaulay matrix with rows and columns sorted by decreasing degree of their monomial (column
    x^α f_i ↔ row x^α x_i^{d_i}) is block lower triangular, its diagonal blocks being the top-form matrices
    of Remark 4 (Bondyfalat 2000, proof of Prop. 2); when the top forms are x_i^{d_i} (Table 1.1's sXYZ…
    families) those blocks are diagonal and D is triangular. Otherwise COLAMD with partial pivoting. (Only a
    matrix known to be nonsingular gets a pivoting threshold below 1: SuperLU can crash on singular input
    then, xiaoyeli/superlu#178.)

    Examples
    --------
    >>> a = sps.csc_matrix(np.array([[1.0, 0, 0], [2, 1, 0], [0, 3, 1]]))
    >>> lu = SparseLU(a, order=(np.arange(3), np.arange(3)))
    >>> lu.ordered, lu.solve(np.array([1.0, 2, 6])).tolist(), lu.solve(np.ones(3), trans="T").tolist()
    (True, [1.0, 0.0, 6.0], [5.0, -2.0, 1.0])
    >>> SparseLU(a.T, order=(np.arange(3), np.arange(3))).ordered  # not triangular in that order: COLAMD
    False
    """

    def __init__(self, a, order=None):
        a = real_if_possible(a)
        self.complex = np.iscomplexobj(a.data)
        self.rows = self.cols = None
        if order is not None:
            rows, cols = (np.asarray(p, dtype=np.int64) for p in order)
            ap = sps.csc_matrix(a[rows][:, cols])
            ap.sort_indices()
            if sps.triu(ap, 1).nnz == 0 and np.all(ap.diagonal() != 0):
                self.lu = spla.splu(ap, permc_spec="NATURAL", diag_pivot_thresh=0.0)
                self.rows, self.cols = rows, cols
                return
        self.lu = spla.splu(a, permc_spec="COLAMD")

    @property
    def ordered(self):
        """True when the given order was kept (no COLAMD fallback)."""
        return self.rows is not None

    def solve(self, b, trans="N"):
        """a⁻¹ b (``trans="N"``) or a⁻ᵀ b (``"T"``); `b` is a vector or a (dense) block of columns."""
        b = b.toarray() if sps.issparse(b) else np.asarray(b)
        if np.iscomplexobj(b) and not np.any(b.imag):
            b = b.real
        if np.iscomplexobj(b) and not self.complex:
            return self.solve(b.real, trans) + 1j * self.solve(b.imag, trans)
        if not self.complex:
            b = b.astype(float, copy=False)
        if self.rows is None:
            return self.lu.solve(np.ascontiguousarray(b), trans=trans)
        # ap = a[rows][:, cols]:  a x = b  ⇔  ap x[cols] = b[rows];  aᵀ y = b  ⇔  apᵀ y[rows] = b[cols].
        src, dst = (self.rows, self.cols) if trans == "N" else (self.cols, self.rows)
        out = np.empty(b.shape, dtype=complex if self.complex else float)
        out[dst] = self.lu.solve(np.ascontiguousarray(b[src]), trans=trans)
        return out


def matmul(a, b):
    if is_exact(a) or is_mpmath(a):
        return a * b
    return a @ b


def sub(a, b):
    out = a - b
    return out.toarray() if sps.issparse(out) else np.asarray(out) if isinstance(out, np.matrix) else out


def to_dense(m):
    """A complex/float numpy array from any of our matrix types."""
    if is_exact(m):
        # float() of an exact entry is the nearest float (evalf(17) then float() rounds twice: 1 ulp off for
        # some rationals, 764590/78780); a complex entry part by part (complex() of one is evalf(15)'s)
        if not m.has(sp.I):
            return np.array(m.tolist(), dtype=float)
        re, im = m.as_real_imag()
        return np.array(re.tolist(), dtype=float) + 1j * np.array(im.tolist(), dtype=float)
    if is_mpmath(m):
        return np.array(m.tolist(), dtype=complex)
    if sps.issparse(m):
        return m.toarray()
    return np.asarray(m)
