"""`Solutions.real_roots` on a result that carries no Krawczyk radii (``radius=None``, the dataclass's
default for a result built by hand): a root is left out only when a certified box proves it non-real, so
without radii every root stays, and the real ones are proven real by the test centred on their real part."""

import dataclasses

import numpy as np
import sympy as sp

from symnum import polys

X, Y = sp.symbols("x y")


def _sorted(roots):
    return roots[np.lexsort(roots.real.T[::-1])]


def test_real_roots_without_radii_are_the_certified_real_roots():
    sol = polys.solve_system([X**2 - 2, Y**2 - 3], [X, Y])
    with_radii = sol.real_roots()
    without = dataclasses.replace(sol, radius=None).real_roots()
    assert len(without) == len(with_radii) == 4
    np.testing.assert_allclose(_sorted(without.roots), _sorted(with_radii.roots), atol=1e-12)
    assert without.mask.all() and without.info["real"] == {"complete": True, "left_out": 0}


def test_without_radii_no_root_is_proven_non_real():
    sol = polys.solve_system([X**2 - 2, Y**2 + 1], [X, Y])  # y = ±i: no real root
    assert len(sol.real_roots()) == 0  # the certified boxes miss the real axis
    without = dataclasses.replace(sol, radius=None).real_roots()
    assert len(without) == 4 and not without.mask.any()
    assert without.info["real"] == {"complete": False, "left_out": 0}
