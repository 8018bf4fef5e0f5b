"""The matrices of Part I ch. 1 in every format say the same thing: the Macaulay matrix in dense, sparse,
SymPy and mpmath form has the same entries and the same count of nonzeros, a complex right-hand side is
solved with the transposed sparse LU like with the dense transpose, and the helpers keep shapes and types.
"""

import importlib

import numpy as np
import pytest
import scipy.sparse as sps
import sympy as sp

linalg = importlib.import_module("symnum.polys._linalg")
resultants = importlib.import_module("symnum.polys.resultants")

x, y = sp.symbols("x y")
SYSTEM = [x**2 - 1, y**2 - 4]
F0 = x + 3 * y + 1


def _dense(m):
    if hasattr(m, "toarray"):
        return m.toarray()
    if isinstance(m, sp.MatrixBase):
        return np.array(m.tolist(), dtype=float)
    if isinstance(m, np.ndarray):
        return m.astype(float)
    return np.array([[float(m[i, j]) for j in range(m.cols)] for i in range(m.rows)])  # mpmath


@pytest.mark.parametrize("fmt", ["sparse", "sympy", "mpmath"])
def test_every_format_has_the_dense_entries_and_nonzeros(fmt):
    dense = resultants.macaulay_matrix(SYSTEM, [x, y], f0=F0, format="dense")
    other = resultants.macaulay_matrix(SYSTEM, [x, y], f0=F0, format=fmt)
    assert other.rows == dense.rows and other.cols == dense.cols
    assert np.array_equal(_dense(other.matrix), _dense(dense.matrix))
    assert other.nnz() == dense.nnz() == int(np.count_nonzero(_dense(dense.matrix)))


@pytest.mark.parametrize("trans", ["N", "T"])
def test_sparse_lu_solves_complex_right_hand_sides(trans):
    a = np.array([[4.0, 1, 0], [2, 3, 0], [0, 1, 2]])
    lu = linalg.SparseLU(sps.csc_matrix(a))
    b = np.array([1 + 2j, 3 - 1j, 2j])
    expected = np.linalg.solve(a.T if trans == "T" else a, b)
    assert np.allclose(lu.solve(b, trans=trans), expected, rtol=1e-14)


def test_sub_of_sparse_matrices_is_an_array():
    a = sps.csr_matrix(np.array([[1.0, 2], [0, 3]]))
    out = linalg.sub(a, sps.identity(2, format="csr"))
    assert isinstance(out, np.ndarray) and np.array_equal(out, [[0.0, 2], [0, 2]])


def test_real_if_possible_keeps_the_shape_of_a_sparse_matrix_with_empty_rows():
    m = sps.csc_matrix((np.array([2.0 + 0j]), np.array([0]), np.array([0, 1, 1, 1])), shape=(3, 3))
    out = linalg.real_if_possible(m)
    assert out.shape == (3, 3) and not np.iscomplexobj(out.data)
    assert np.array_equal(out.toarray(), np.diag([2.0, 0, 0]))
