"""SparseLU keeps a triangular order for a complex matrix too (the D block of a Macaulay matrix with
complex coefficients): the solve in that order is complex and equals the dense solve."""

import numpy as np
import scipy.sparse as sps

from symnum.polys._linalg import SparseLU


def test_a_complex_triangular_matrix_is_solved_in_its_order():
    rng = np.random.default_rng(3)
    n = 6
    a = np.tril(rng.normal(size=(n, n)) + 1j * rng.normal(size=(n, n))) + 4 * np.eye(n)
    perm = rng.permutation(n)
    scrambled = sps.csc_matrix(a[np.argsort(perm)][:, np.argsort(perm)])  # a in another order
    lu = SparseLU(scrambled, order=(perm, perm))
    assert lu.ordered
    b = rng.normal(size=n) + 1j * rng.normal(size=n)
    for trans, m in (("N", scrambled.toarray()), ("T", scrambled.toarray().T)):
        x = lu.solve(b, trans=trans)
        assert np.iscomplexobj(x)
        np.testing.assert_allclose(x, np.linalg.solve(m, b), rtol=1e-12, atol=1e-12)
