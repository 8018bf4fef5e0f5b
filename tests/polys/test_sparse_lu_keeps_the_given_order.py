"""`_linalg.SparseLU` with an order in which the matrix is lower triangular keeps that order without
pivoting, so its factors are the matrix itself (no fill); and `real_if_possible` works on a copy (the
caller's matrix, a block of a Macaulay matrix, is not touched)."""

import numpy as np
import scipy.sparse as sps

from symnum.polys import _linalg


def _permuted_lower(n, seed):
    rng = np.random.default_rng(seed)
    lower = np.tril(rng.standard_normal((n, n)) * (rng.random((n, n)) < 0.4), -1) + np.diag(2 + rng.random(n))
    rows, cols = rng.permutation(n), rng.permutation(n)
    a = np.zeros((n, n))
    a[np.ix_(rows, cols)] = lower
    return a, lower, rows, cols


def test_the_order_is_kept_and_the_factors_are_the_matrix():
    a, lower, rows, cols = _permuted_lower(12, 0)
    lu = _linalg.SparseLU(sps.csc_matrix(a), order=(rows, cols))
    assert lu.ordered
    n = len(a)
    np.testing.assert_array_equal(lu.lu.perm_c, np.arange(n))  # no column reordering
    np.testing.assert_array_equal(lu.lu.perm_r, np.arange(n))  # no row pivoting
    # L U = the triangular matrix: L its columns scaled by the diagonal (unit diagonal), U that diagonal
    assert lu.lu.L.nnz == np.count_nonzero(lower) and lu.lu.U.nnz == n
    np.testing.assert_allclose((lu.lu.L @ lu.lu.U).toarray(), lower, atol=1e-14)


def test_real_if_possible_leaves_its_argument_alone():
    # duplicates and unsorted indices: real_if_possible sums and sorts them, in its copy only
    data = np.array([1.0, 2.0, 3.0, 4.0])
    m = sps.csc_matrix((data, np.array([1, 0, 1, 0]), np.array([0, 3, 4])), shape=(2, 2))
    before = (m.data.copy(), m.indices.copy(), m.toarray())
    out = _linalg.real_if_possible(m)
    np.testing.assert_array_equal(out.toarray(), before[2])
    out.data[:] = 0
    np.testing.assert_array_equal(m.data, before[0])
    np.testing.assert_array_equal(m.indices, before[1])
    np.testing.assert_array_equal(m.toarray(), before[2])
    # complex data with zero imaginary parts come back real, equal
    z = _linalg.real_if_possible(sps.csc_matrix(before[2].astype(complex)))
    assert not np.iscomplexobj(z.data)
    np.testing.assert_array_equal(z.toarray(), before[2])
