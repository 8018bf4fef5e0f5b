"""The linear form ℓ whose eigenvectors give the roots (Bondyfalat 2000, §1.1): a given `linear_form` is
used as it is when it separates the roots (the result then does not depend on the seed), and replaced by a
random one when two roots share a value of it (spec §2.1 [R])."""

import numpy as np
import pytest
import sympy as sp

from symnum import polys

X, Y = sp.symbols("x y")
SYSTEM = [X**2 + Y**2 - 5, X * Y - 2]  # roots (2, 1), (1, 2), (-2, -1), (-1, -2)
ROOTS = {(2, 1), (1, 2), (-2, -1), (-1, -2)}


def _as_set(sol):
    return {(round(r[0].real, 8), round(r[1].real, 8)) for r in sol.roots}


def test_a_separating_form_given_makes_the_result_independent_of_the_seed():
    # the null-space route builds its quotient without random choices: only f_0 could depend on the seed
    # (the Macaulay route also draws the Macaulay matrix's f_0, which moves the eigenvalues by rounding)
    runs = [
        polys.solve_system(SYSTEM, [X, Y], rng=r, linear_form=[0, 1, 0.3], method="nullspace")
        for r in range(4)
    ]
    assert _as_set(runs[0]) == ROOTS
    for sol in runs[1:]:
        np.testing.assert_allclose(sol.roots, runs[0].roots, atol=1e-10)  # the same roots, in the same order
    # while a random form orders them by the seed
    orders = {
        tuple(map(tuple, np.round(polys.solve_system(SYSTEM, [X, Y], rng=r, method="nullspace").roots.real)))
        for r in range(4)
    }
    assert len(orders) > 1


@pytest.mark.parametrize("method", ["macaulay", "nullspace"])
def test_a_form_that_collides_at_two_roots_is_replaced(method):
    # y - x is 1 at (1, 2) and at (-2, -1): its eigenvectors there are not unique
    sol = polys.solve_system(SYSTEM, [X, Y], rng=0, linear_form=[0, -1, 1], method=method)
    assert _as_set(sol) == ROOTS and sol.mask.all()
