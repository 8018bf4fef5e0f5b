"""The linear equations are eliminated (:func:`~symnum.polys.routes._eliminate_linear`):
an equation that the substitutions make identically zero is dropped, never read as a constant, and the
unknowns left without any equation make the solution set positive-dimensional, of exactly their number."""

import itertools

import numpy as np
import pytest
import sympy as sp

from symnum import polys

X, Y, Z = sp.symbols("x y z")
METHODS = ["auto", "macaulay", "nullspace", "groebner"]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize(
    ("system", "gens", "dimension"),
    [([X - Y], [X, Y], 1), ([X - Y, X**2 - Y**2], [X, Y], 1), ([X - 2 * Z + 1], [X, Y, Z], 2)],
)
def test_unknowns_left_free_by_the_linear_equations_are_a_positive_dimensional_set(
    method, system, gens, dimension
):
    # x = y solves x² − y² identically: the line x = y (a ValueError about an empty PolyRing input before);
    # x = 2z − 1 leaves two of the three unknowns free (the pivot is the largest coefficient: z goes)
    with pytest.raises(polys.PositiveDimensionalError, match=f"free: .* of dimension {dimension}$"):
        polys.solve_system(system, gens, method=method)


@pytest.mark.parametrize("method", METHODS)
def test_an_equation_that_the_substitution_makes_zero_is_dropped(method):
    # x = y turns x y − y² into 0: three equations in y, z remain two, with the 4 roots (±√2, ±√2, ±1)
    sol = polys.solve_system([X - Y, X * Y - Y**2, X**2 - 2, Z**2 - 1], [X, Y, Z], method=method, rng=0)
    want = sorted((sx * np.sqrt(2), sx * np.sqrt(2), sz) for sx, sz in itertools.product((-1, 1), repeat=2))
    got = sorted(tuple(r.real) for r in sol.roots)
    # (4 equations in 3 unknowns: the Krawczyk test, on square systems, certifies none; the residuals say)
    assert len(sol) == 4 and sol.dimension == 4 and (sol.residuals <= sol.tol).all()
    np.testing.assert_allclose(got, want, atol=1e-12)
    np.testing.assert_allclose(np.asarray(sol.roots).imag, 0, atol=1e-12)


@pytest.mark.parametrize("method", METHODS)
def test_a_dependent_equation_after_the_substitution_leaves_a_curve(method):
    # x = y solves x² − y² identically; z² = 1 alone: the two lines x = y, z = ±1 (dimension 1), not "no root"
    with pytest.raises(polys.PositiveDimensionalError):
        polys.solve_system([X - Y, X**2 - Y**2, Z**2 - 1], [X, Y, Z], method=method)
