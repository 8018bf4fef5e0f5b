"""The conventions of `Quotient` (Bondyfalat 2000, §1.1; spec §2.1): for every root ζ the evaluation vector
v_ζ = (ζ^β)_{β∈b} satisfies M_{x_i}ᵀ v_ζ = ζ_i v_ζ and ``unit @ v_ζ = 1`` (the value of the monomial 1), on
both matrix routes; ``info["N"]`` is the size of the matrix the route built (Table 1.1's N)."""

import numpy as np
import pytest
import sympy as sp

from symnum import polys

X, Y = sp.symbols("x y")
SYSTEM = [X**2 - 1, Y**2 + X * Y - 4]  # a triangular system: x = ±1, y^2 ± y - 4 = 0
ROOTS = [(a, b) for a in (1, -1) for b in np.roots([1, a, -4])]


@pytest.mark.parametrize("route", ["schur", "nullspace"])
def test_evaluation_vectors_are_eigenvectors_normalised_on_the_monomial_one(route):
    q = (
        polys.schur_quotient(SYSTEM, [X, Y], rng=0)
        if route == "schur"
        else polys.nullspace_quotient(SYSTEM, [X, Y])
    )
    assert q.dimension == 4
    for zeta in ROOTS:
        v = np.array([zeta[0] ** b[0] * zeta[1] ** b[1] for b in q.basis])
        assert q.unit @ v == pytest.approx(1, abs=1e-10)
        for i, m in enumerate(q.mult):
            np.testing.assert_allclose(m.T @ v, zeta[i] * v, atol=1e-9)


def test_the_macaulay_route_reports_the_size_of_its_matrix():
    q = polys.schur_quotient(SYSTEM, [X, Y], rng=0)
    mac = q.info["macaulay"]
    assert q.info["N"] == mac.size == mac.matrix.shape[0] == mac.matrix.shape[1]
    assert q.info["nnz"] == mac.nnz()
