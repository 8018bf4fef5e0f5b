"""The Schur-complement route when D is singular although the system has no root at infinity (spec §2.3
step 9 [R]): it retries in random orthogonal coordinates x = Q y, records Q in
``info["change_of_variables"]``, and its operators M_{x_i} = Σ_j Q_ij M_{y_j} act on the evaluation vectors
of the basis monomials in y = Qᵀ x (the conventions of §2.1). Without a retry the error says that D is
singular and why, from the dense LU and from SuperLU alike."""

import importlib
import re

import numpy as np
import pytest
import sympy as sp

from symnum import polys
from symnum.polys import _core

# symnum.polys re-exports functions under the names of some of its modules
quotient = importlib.import_module("symnum.polys.quotient")

X, Y = sp.symbols("x y")
# x y lacks x² and y²: the square Macaulay matrix's D is singular in these coordinates, while the leading
# forms x y and x² + y² share no zero but 0 (no root at infinity)
SYSTEM = [X * Y - 2, X**2 + Y**2 - 5]
ROOTS = [(2, 1), (1, 2), (-1, -2), (-2, -1)]  # (x + y)² = 9, (x − y)² = 1


def test_the_system_has_no_root_at_infinity():
    gens = _core.as_gens([X, Y])
    assert not quotient._infinite_roots(_core.terms(SYSTEM, gens), gens)
    assert sorted((int(r[X]), int(r[Y])) for r in sp.solve(SYSTEM, [X, Y], dict=True)) == sorted(ROOTS)


def test_the_retry_records_its_orthogonal_change_of_variables():
    q = polys.schur_quotient(SYSTEM, [X, Y], rng=0)
    assert q.dimension == 4
    big_q = q.info["change_of_variables"]
    np.testing.assert_allclose(big_q.T @ big_q, np.eye(2), atol=1e-12)
    for zeta in np.array(ROOTS, dtype=float):
        y = big_q.T @ zeta  # the basis monomials are in y
        v = np.array([y[0] ** b[0] * y[1] ** b[1] for b in q.basis])
        assert q.unit @ v == pytest.approx(1, abs=1e-10)
        for i, m in enumerate(q.mult):
            np.testing.assert_allclose(m.T @ v, zeta[i] * v, atol=1e-9)


@pytest.mark.parametrize("sparse", [False, True])
def test_without_a_retry_the_error_says_d_is_singular_and_why(sparse):
    with pytest.raises(polys.SingularBlockError) as info:
        polys.schur_quotient(SYSTEM, [X, Y], retries=0, sparse=sparse)
    found = re.fullmatch(r"D is singular \((.*)\): the system has roots at infinity\?", str(info.value))
    assert found is not None
    # the cause, from the factorisation: a zero pivot of the dense LU, SuperLU's "exactly singular"
    assert "singular" in found.group(1)
