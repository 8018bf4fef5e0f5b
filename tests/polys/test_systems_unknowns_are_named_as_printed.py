"""The benchmark families are written in the unknowns their definitions print (x_1..x_n; Katsura's
x_0..x_n), and each polynomial is in exactly those unknowns."""

import pytest
import sympy as sp

from symnum.polys import systems

FAMILIES = {
    "katsura": lambda: systems.katsura(3),
    "cyclic": lambda: systems.cyclic(4),
    "eco": lambda: systems.eco(4),
    "noon": lambda: systems.noon(3),
    "reimer": lambda: systems.reimer(3),
    "p3p": lambda: systems.p3p(),
    "sparse": lambda: systems.sparse_system((2, 3, 2), rng=0),
    "quadrics": lambda: systems.quadrics(3, rng=0),
}


@pytest.mark.parametrize("name", list(FAMILIES))
def test_unknowns_are_x_i_and_carry_the_polynomials(name):
    eqs, gens = FAMILIES[name]()
    first = 0 if name == "katsura" else 1
    assert [str(g) for g in gens] == [f"x{i}" for i in range(first, first + len(gens))]
    assert all(isinstance(g, sp.Symbol) for g in gens)
    used = set().union(*(f.free_symbols for f in eqs))
    if name == "p3p":  # its parameters are symbols too
        assert set(gens) <= used
    else:
        assert used == set(gens)
