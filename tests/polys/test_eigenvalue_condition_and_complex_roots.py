"""`Quotient.roots` (Bondyfalat 2000, Algs. 1 and 2): its third output is the condition number of each
eigenvalue g(ζ) of M_gᵀ, Wilkinson's 1 / |yᴴ x| for unit left and right eigenvectors y and x; and the roots
are complex numbers (``Solutions.roots`` is documented complex) also when the system, its roots and the
linear form are all real."""

import importlib

import numpy as np
import scipy.linalg as sla
import sympy as sp

from symnum import polys

# symnum.polys re-exports functions under the names of some of its modules
quotient = importlib.import_module("symnum.polys.quotient")

X, Y = sp.symbols("x y")
SYSTEM = [X**2 - 1, Y**2 + X * Y - 4]  # x = ±1, y² ± y − 4 = 0: four simple real roots


def test_the_condition_numbers_are_wilkinsons_of_the_eigenvalues():
    q = polys.schur_quotient(SYSTEM, [X, Y], rng=0)
    coeffs = np.array([0.3, 1.0, 0.7 + 0.2j])
    roots, vals, cond = q.roots(coeffs=coeffs)
    # the eigenvalues are the values of g = c_0 + c_1 x + c_2 y at the roots
    np.testing.assert_allclose(vals, coeffs[0] + roots @ coeffs[1:], atol=1e-9)
    w, left, right = sla.eig(q.operator(coeffs).T, left=True, right=True)  # unit columns
    for val, c in zip(vals, cond, strict=True):
        k = np.argmin(np.abs(w - val))
        assert abs(w[k] - val) < 1e-9
        np.testing.assert_allclose(c, 1 / abs(left[:, k].conj() @ right[:, k]), rtol=1e-8)
    assert np.all(cond >= 1 - 1e-12)  # |yᴴ x| ≤ 1 for unit vectors


def test_a_real_linear_form_on_a_real_quotient_gives_complex_roots():
    q = polys.schur_quotient(SYSTEM, [X, Y], rng=0)
    roots, vals, _ = q.roots(coeffs=np.array([0.0, 1.0, 0.5]))
    assert roots.dtype == vals.dtype == np.complex128
    # the Gröbner route passes its (real) separating form t = Σ c_i x_i without Newton's polish
    sol = polys.solve_system(SYSTEM, [X, Y], method="groebner", polish=False, rng=0)
    assert sol.roots.dtype == np.complex128
    exact = sorted((float(r[X]), float(r[Y])) for r in sp.solve(SYSTEM, [X, Y], dict=True))
    np.testing.assert_allclose(sorted(map(tuple, sol.roots.real.round(8))), exact, atol=1e-8)
    np.testing.assert_allclose(sol.roots.imag, 0, atol=1e-9)
