"""symnum.polys._linalg dispatches one operation over four matrix types (sympy, mpmath, numpy, scipy
sparse): the same matrix gives the same numbers through each."""

import mpmath
import numpy as np
import scipy.sparse as sps
import sympy as sp

from symnum.polys import _linalg

ROWS = [[sp.Rational(1, 3), 2, 0], [0, sp.Rational(-5, 7), 1], [4, 0, sp.Rational(9, 2)]]


def _all_types(rows):
    exact = sp.Matrix(rows)
    dense = np.array([[float(v) for v in r] for r in rows])
    return (
        exact,
        mpmath.matrix([[mpmath.mpf(sp.Rational(v).p) / sp.Rational(v).q for v in r] for r in rows]),
        (dense),
        sps.csr_matrix(dense),
    )


def test_to_dense_agrees_over_the_matrix_types():
    exact, mp, dense, sparse = _all_types(ROWS)
    for m in (exact, mp, sparse, dense):
        out = _linalg.to_dense(m)
        assert out.shape == (3, 3)
        np.testing.assert_allclose(out, dense, rtol=1e-15, atol=0)


def test_to_dense_keeps_imaginary_parts():
    m = sp.Matrix([[1, sp.I], [sp.Rational(1, 2) - 3 * sp.I, 0]])
    expected = np.array([[1, 1j], [0.5 - 3j, 0]])
    np.testing.assert_array_equal(_linalg.to_dense(m), expected)
    mp = mpmath.matrix([[1, 1j], [0.5 - 3j, 0]])
    np.testing.assert_array_equal(_linalg.to_dense(mp), expected)


def test_solve_and_matmul_agree_over_the_matrix_types():
    exact, mp, dense, sparse = _all_types(ROWS)
    b_rows = [[1, 0], [2, -1], [0, 3]]
    x_exact = _linalg.solve(exact, sp.Matrix(b_rows))
    assert _linalg.matmul(exact, x_exact) == sp.Matrix(b_rows)  # exactly
    expected = _linalg.to_dense(x_exact)
    for a, b in (
        (mp, mpmath.matrix(b_rows)),
        (dense, np.array(b_rows, float)),
        (sparse, np.array(b_rows, float)),
    ):
        x = _linalg.solve(a, b)
        np.testing.assert_allclose(_linalg.to_dense(x), expected, rtol=1e-13)
        np.testing.assert_allclose(
            _linalg.to_dense(_linalg.matmul(a, x)), np.array(b_rows, float), atol=1e-13
        )


def test_sparse_lu_in_a_given_order_solves_with_the_matrix_and_its_transpose():
    # a permuted lower-triangular matrix: in the order (rows, cols) SuperLU keeps it without pivoting
    rng = np.random.default_rng(5)
    n = 7
    lower = np.tril(rng.standard_normal((n, n))) + 3 * np.eye(n)
    rows, cols = rng.permutation(n), rng.permutation(n)
    a = np.zeros((n, n))
    a[np.ix_(rows, cols)] = lower
    lu = _linalg.SparseLU(sps.csc_matrix(a), order=(rows, cols))
    assert lu.ordered
    b = rng.standard_normal(n)
    np.testing.assert_allclose(a @ lu.solve(b), b, atol=1e-12)
    np.testing.assert_allclose(a.T @ lu.solve(b, trans="T"), b, atol=1e-12)
    block = rng.standard_normal((n, 3))
    np.testing.assert_allclose(a @ lu.solve(block), block, atol=1e-12)
