"""What `Solutions` says about its roots: `reason` names a cluster only when uncertified roots lie within
1e-2 (1 + |ζ|) of each other (the spread of an m-fold root's eigenvalues), and `real_roots` keeps the
system's figures (the quotient's dimension, the Bézout number, the method, the unknowns)."""

import dataclasses

import numpy as np
import sympy as sp

from symnum import polys

X, Y = sp.symbols("x y")


def _uncertified(sol):
    return dataclasses.replace(sol, mask=np.zeros(len(sol), dtype=bool))


def test_isolated_uncertified_roots_are_not_called_a_cluster():
    sol = _uncertified(polys.solve_system([X**2 - sp.Rational(1, 4)], [X]))  # ±1/2, 1 apart
    assert len(sol) == 2
    assert not any("within 1e-2" in r for r in sol.reason)
    assert all(sol._cluster_size(i) == 1 for i in range(2))


def test_uncertified_roots_closer_than_the_spread_are_a_cluster():
    # 1 and 1.001: 1e-3 apart, below 1e-2 (1 + |ζ|)
    sol = _uncertified(polys.solve_system([(X - 1) * (X - sp.Rational(1001, 1000))], [X]))
    assert len(sol) == 2
    assert all("2 uncertified roots within 1e-2 of each other" in r for r in sol.reason)


def test_real_roots_keep_the_systems_figures():
    sol = polys.solve_system([X**2 - 2, Y**2 + X * Y - 3], [X, Y])
    real = sol.real_roots()
    assert 0 < len(real) <= len(sol)
    for name in ("dimension", "bezout", "method", "gens", "tol"):
        assert getattr(real, name) == getattr(sol, name), name
    assert real.dimension == 4 == int(sol.multiplicity.sum())
