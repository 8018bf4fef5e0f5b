"""The linear route (every equation linear: back substitution only) honours ``dps=`` as the other routes
do: the roots come back in mpmath at the asked precision, and a non-square system refused by the
Macaulay route says why (the error names the square-system requirement)."""

import mpmath
import pytest
import sympy as sp

from symnum.polys import SolverError, quotient, solve_system

x, y = sp.symbols("x y")


def test_a_linear_system_is_solved_to_the_digits_asked():
    sol = solve_system([3 * x - 1, y - 2 * x], [x, y], dps=50)
    with mpmath.workdps(50):
        err = max(abs(sol.roots_mp[0][0] - mpmath.mpf(1) / 3), abs(sol.roots_mp[0][1] - mpmath.mpf(2) / 3))
        assert err < mpmath.mpf(10) ** -45


def test_macaulay_on_a_non_square_system_says_it_needs_a_square_one():
    with pytest.raises(SolverError, match="needs a square system"):
        quotient([x**2 - 1, y - 1, x * y - 1], [x, y], method="macaulay")
