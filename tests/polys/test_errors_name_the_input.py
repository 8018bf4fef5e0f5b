"""Bad input and failed solves raise errors that say what is wrong: the argument, the equation, the monomial,
the block that is singular, the solver that broke down."""

import importlib
import warnings

import numpy as np
import pytest
import scipy.sparse as sps
import sympy as sp

from symnum import polys
from symnum.polys import _core

# symnum.polys re-exports the function multiplication_matrix under the module's name
quotient = importlib.import_module("symnum.polys.quotient")
iterative = importlib.import_module("symnum.polys.iterative")
solve_module = importlib.import_module("symnum.polys.quotient")

X, Y, A = sp.symbols("x y a")


def test_params_that_are_not_symbols_are_refused_by_name():
    with pytest.raises(TypeError, match="params must be sympy Symbols"):
        _core.terms([A * X**2 - 1], [X, Y], params=["a"])


def test_text_is_refused_in_a_parametric_family_too():
    # the message names what is accepted instead
    accepted = "polynomials must be sympy expressions, Polys or dicts, not text"
    with pytest.raises(TypeError, match=accepted):
        _core.terms(["a*x**2 - 1"], [X, Y], params=[A])
    with pytest.raises(TypeError, match=accepted):
        _core.terms(["x**2 - 1"], [X, Y])


def test_a_term_dict_coefficient_that_is_no_number_names_its_equation_and_monomial():
    with pytest.raises(polys.InputError, match=r"equation 1: coefficient a of the monomial \(1,\)"):
        polys.solve_system([X**2 - 1, {(1,): A, (0,): 1}], [X])


def test_a_numerically_singular_d_block_says_roots_at_infinity():
    # 1e-310 x^2 + x + 1: D = [1e-310] is not exactly singular but D^-1 C overflows (a root near -1e310)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the overflow itself (SciPy warns)
        with pytest.raises(polys.SingularBlockError, match="numerically singular"):
            quotient.multiplication_matrix([1e-310 * X**2 + X + 1], [X], f0=X)


def test_a_gmres_breakdown_names_gmres(monkeypatch):
    a = sps.csc_matrix(np.array([[4.0, 1.0], [1.0, 3.0]]))
    solver = iterative._Solver(a, "gmres")
    monkeypatch.setattr(iterative.spla, "gmres", lambda *args, **kwargs: (np.zeros(2), -1))
    with pytest.raises(np.linalg.LinAlgError, match="GMRES breakdown"):
        solver(np.ones(2))


@pytest.mark.parametrize("cap", [5, 6])
def test_the_null_space_route_names_the_last_degree_it_tried(cap):
    # x y = 1 twice over: a curve, so no rank gap ever shows; the route stops at the cap and says so
    with pytest.raises(polys.SolverBudgetError) as info:
        polys.nullspace_quotient([X * Y - 1, X**2 * Y**2 - 1], [X, Y], max_degree=cap)
    message = str(info.value)
    assert f"no rank gap appeared up to degree {cap} " in message and f"max_degree={cap}" in message
    profile = message.split("rank profile [")[1].split("]")[0].split(", ")
    assert len(profile) == cap + 1  # r_0..r_cap: the profile of that last degree


def test_a_d_block_singular_in_random_coordinates_too_says_so(monkeypatch):
    # no root at infinity detected, yet D singular in the given and in every random coordinate system tried
    def singular(*args, **kwargs):
        raise quotient.SingularBlockError("D is singular")

    monkeypatch.setattr(solve_module, "_schur_quotient", singular)
    monkeypatch.setattr(solve_module, "_infinite_roots", lambda t, gens: False)
    message = "D is singular in random coordinates too: the system has roots at infinity"
    with pytest.raises(polys.SingularBlockError, match=message):
        polys.schur_quotient([X**2 - 1, Y**2 - 4], [X, Y], rng=0, retries=2)


def test_equations_given_as_python_numbers():
    # a non-finite number is bad input, named; a nonzero finite one is an equation with no root; 0 is no
    # equation at all
    with pytest.raises(polys.InputError, match="equation 1 is the non-finite number inf"):
        polys.solve_system([X - 1, float("inf")], [X])
    with pytest.raises(polys.InconsistentSystemError, match="equation 1 is the nonzero constant 3"):
        polys.solve_system([X**2 - 1, 3], [X])
    sol = polys.solve_system([X**2 - 4, 0, 0.0], [X])
    assert sorted(sol.roots[:, 0].real.round(12).tolist()) == [-2.0, 2.0]
