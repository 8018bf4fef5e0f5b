"""`polish=False` (Bondyfalat 2000, §1.1: the roots as the eigenvectors give them): the same roots to the
eigensolver's accuracy, but none certified, since a certified root is one on which Newton converged
(Solutions.mask), and each says why."""

import numpy as np
import pytest
import sympy as sp

from symnum import polys

X, Y = sp.symbols("x y")
SYSTEM = [X**2 - 2, Y**2 + X * Y - 3]


def _sorted(roots):
    return roots[np.lexsort(np.round(roots, 6).real.T[::-1])]


@pytest.mark.parametrize("method", ["macaulay", "nullspace", "groebner"])
def test_unpolished_roots_agree_and_are_not_certified(method):
    raw = polys.solve_system(SYSTEM, [X, Y], polish=False, method=method)
    polished = polys.solve_system(SYSTEM, [X, Y], method=method)
    assert len(raw) == len(polished) == 4 and polished.mask.all()
    np.testing.assert_allclose(_sorted(raw.roots), _sorted(polished.roots), atol=1e-6)
    assert not raw.mask.any()
    assert np.all(np.isinf(raw.steps))
    assert all("Newton did not converge" in r for r in raw.reason)
