"""How `Solutions` treats the roots it is given. When Newton sends two roots of exact multiplicity to the
same point (a basin jump), both go back to their unpolished values, uncertified, whatever the size of the
root (the distance is measured relative to 1 + |ζ|); roots Newton keeps apart are polished and certified.
`Solutions.real` is the mask of the roots whose coordinates are all real, as SymPy's exact roots say."""

import numpy as np
import sympy as sp

from symnum import polys
from symnum.polys import _core
from symnum.polys.solutions import _finish

X, Y = sp.symbols("x y")


def _finish_exact(f, raw):
    """`_finish` as the routes with exact multiplicities call it (all simple), polishing in doubles."""
    t = _core.terms([f], [X])
    raw = np.array(raw, dtype=complex)
    return _finish(
        raw, np.ones(len(raw), int), t, [X], len(raw), True, None, 1e-10, "test", None, 2, exact=True
    )


def test_a_basin_jump_onto_a_large_root_is_undone():
    for root in (3, -30):
        raw = [[root * 0.97], [root * 1.03]]  # both polish to `root`
        sol = _finish_exact((X - root) * (X + 2 * root), raw)
        np.testing.assert_array_equal(sol.roots, np.array(raw, dtype=complex))
        assert np.all(np.isinf(sol.steps)) and not sol.mask.any()
        assert all("Newton did not converge" in r for r in sol.reason)


def test_roots_newton_keeps_apart_are_polished():
    sol = _finish_exact((X - 3) * (X + 6), [[3 * 0.97], [-6 * 1.03]])
    np.testing.assert_allclose(sol.roots[:, 0], [3, -6], rtol=1e-15)
    assert sol.mask.all()


def test_real_mask_agrees_with_sympy():
    system = [X**2 - 2, Y**2 - X]  # x = √2: y = ±2^(1/4) real; x = -√2: y = ±i 2^(1/4)
    sol = polys.solve_system(system, [X, Y])
    exact = sp.solve(system, [X, Y], dict=True)
    assert len(sol) == len(exact) == 4
    for root, real in zip(sol.roots, sol.real(), strict=True):
        match = min(exact, key=lambda r: abs(complex(r[X]) - root[0]) + abs(complex(r[Y]) - root[1]))
        assert real == (match[X].is_real and match[Y].is_real)
    assert int(sol.real().sum()) == 2
