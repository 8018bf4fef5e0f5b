"""The errors of :func:`symnum.polys.solve_system`'s routes name what failed: the argument that is wrong
(``polys``, ``linear_form``), or the budget that ran out under the modular verdict that replaces it."""

import pytest
import sympy as sp

from symnum import polys
from symnum.polys import systems

X, Y = sp.symbols("x y")


@pytest.mark.parametrize("bad", ["x**2 - 1", X**2 - 1, {(2, 0): 1, (0, 0): -1}])
def test_polys_that_is_not_a_sequence_of_equations_is_named(bad):
    with pytest.raises(polys.InputError, match=r"^polys must be a sequence of equations \(a list of sympy"):
        polys.solve_system(bad, [X, Y])


@pytest.mark.parametrize(
    ("system", "form"),
    [
        ([X**2 - 1, Y**2 - 1], [1, 2]),  # 2 numbers for 2 unknowns: u_0 is missing
        ([X**2 - 1, Y**2 - 1], [0, 1, float("nan")]),
        ([X**2 - 1, Y**2 - 1], [0, 1, sp.Symbol("u")]),
        ([X**2 - 1, Y - 1], ["a", "b", "c"]),  # y = 1 is eliminated first: the form was silently dropped
    ],
)
def test_a_linear_form_that_is_not_n_plus_1_finite_numbers_is_named(system, form):
    with pytest.raises(polys.InputError, match=r"^linear_form: expected 3 finite numbers"):
        polys.solve_system(system, [X, Y], linear_form=form, method="nullspace")


def test_exact_numbers_are_a_linear_form():
    sol = polys.solve_system([X**2 - 1, Y**2 - 4], [X, Y], linear_form=[0, 1, sp.Rational(1, 3)])
    assert sorted((round(r[0].real), round(r[1].real)) for r in sol.roots) == [
        (-1, -2),
        (-1, 2),
        (1, -2),
        (1, 2),
    ]


@pytest.mark.parametrize(
    ("name", "n", "error"),
    [("cyclic", 4, polys.PositiveDimensionalError), ("katsura", 3, polys.SolverBudgetError)],
)
def test_the_modular_verdict_keeps_the_budget_that_ran_out(name, n, error):
    # the verdict replaces the SolverBudgetError of the basis over Q; it still says which budget ran out
    system, gens = getattr(systems, name)(n)
    with pytest.raises(error, match=r"the Gröbner basis did not finish within the budget of 0\.0 s"):
        polys.solve_system(system, gens, method="groebner", timeout=0.0)
