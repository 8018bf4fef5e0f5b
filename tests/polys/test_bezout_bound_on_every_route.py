"""Solutions.bezout is Π d_i of the square system as given, whichever route found the roots; dim A ≤ Π d_i,
with equality when no root is at infinity (Bondyfalat 2000, Prop. 2 of the Macaulay construction: δ = Π d_i;
Bézout's theorem)."""

from math import prod

import pytest
import sympy as sp

from symnum import polys

X, Y, Z = sp.symbols("x y z")
CASES = [
    # (system, gens, routes, roots at infinity?)
    ([X**3 - Y, Y**2 - 2], [X, Y], ["auto", "macaulay", "nullspace", "groebner"], False),
    ([X * Y - 1, X * Y + X**3 - 2], [X, Y], ["auto", "nullspace", "groebner"], True),
    # a linear equation, eliminated before the quotient, still counts with its degree 1
    ([X - Y - 1, X * Y * Z - 1, Z**2 - 2], [X, Y, Z], ["auto", "nullspace", "groebner"], True),
]


@pytest.mark.parametrize(
    ("system", "gens", "method", "at_infinity"),
    [(s, g, m, inf) for s, g, ms, inf in CASES for m in ms],
)
def test_bezout_is_the_product_of_the_degrees_on_every_route(system, gens, method, at_infinity):
    sol = polys.solve_system(system, gens, method=method, rng=0)
    bezout = prod(sp.Poly(f, *gens).total_degree() for f in system)
    assert sol.bezout == bezout
    assert (sol.dimension < bezout) if at_infinity else (sol.dimension == bezout)
    assert int(sol.multiplicity.sum()) == sol.dimension
