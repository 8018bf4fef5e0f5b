"""The null-space route needs no degree beyond Macaulay's bound. For a zero-dimensional complete
intersection f_1..f_n without roots at infinity the Hilbert function reaches δ = Π d_i at the regularity
ρ = Σ (d_i − 1), so the ranks r_ρ = r_{ρ+1} = δ of the null space show the gap at k = ρ as soon as they are
read below the top degree (which roots at infinity could disturb): at degree ρ + 2."""

import pytest
import sympy as sp

from symnum import polys
from symnum.polys import systems

X, Y = sp.symbols("x y")
CASES = {
    "diagonal": ([X**2 - 1, Y**2 - 4], [X, Y]),
    "triangular": ([X**2 - 1, Y**2 + X * Y - 4], [X, Y]),
    "mixed-degrees": ([X**3 - 2 * X + Y, Y**2 - X - 1], [X, Y]),
    "katsura-3": systems.katsura(3),
}


@pytest.mark.parametrize("exact", [True, False], ids=["exact-ranks", "svd-ranks"])
@pytest.mark.parametrize("name", list(CASES))
def test_the_gap_shows_at_the_regularity_by_degree_regularity_plus_two(name, exact):
    eqs, gens = CASES[name]
    degrees = [sp.Poly(f, *gens).total_degree() for f in eqs]
    rho = sum(d - 1 for d in degrees)
    q = polys.nullspace_quotient(eqs, gens, exact=exact, max_degree=rho + 2)
    assert q.dimension == sp.prod(degrees)  # Bézout: no root at infinity
    assert q.info["gap"] == rho and q.degree <= rho + 2
