"""`quotient._null_by_lu`: the left null space of M from its exact pivots, Λ[free] = I and
Λ[pivots] = −Mᵀ[R, P]⁻¹ Mᵀ[R, free] (spec §2.8, the null-space route): Mᵀ Λ = 0, checked against the
formula evaluated densely."""

import numpy as np
import scipy.sparse as sps

from symnum.polys.quotient import _null_by_lu


def test_the_null_space_is_the_formula_and_annihilates_m():
    rng = np.random.default_rng(2)
    n_monomials, n_multiples = 9, 4
    m = rng.standard_normal((n_monomials, n_multiples))  # rank 4: pivots on 4 monomials
    pivots = np.array([1, 4, 5, 7])
    free = np.setdiff1d(np.arange(n_monomials), pivots)
    piv_rows = np.arange(n_multiples)
    null = _null_by_lu(sps.csc_matrix(m), piv_rows, pivots, free)
    assert null.shape == (n_monomials, len(free))
    np.testing.assert_array_equal(null[free], np.eye(len(free)))
    mt = m.T
    np.testing.assert_allclose(null[pivots], -np.linalg.solve(mt[:, pivots], mt[:, free]), atol=1e-12)
    np.testing.assert_allclose(mt @ null, 0, atol=1e-12)


def test_a_small_exact_case():
    # M = (1, 2, 3)ᵀ: one multiple, pivot on the first monomial; Λ = [[-2, -3], [1, 0], [0, 1]]
    null = _null_by_lu(sps.csc_matrix(np.array([[1.0], [2.0], [3.0]])), [0], [0], np.array([1, 2]))
    np.testing.assert_array_equal(null, [[-2.0, -3.0], [1.0, 0.0], [0.0, 1.0]])
