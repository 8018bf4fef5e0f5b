"""The solver template's parameter values are real: complex ones are refused with the argument named (a
cast to float used to drop the imaginary part and return another system's roots, certified)."""

import numpy as np
import pytest
import sympy as sp

from symnum.errors import InputError
from symnum.polys import compile_solver

X, Y, A = sp.symbols("x y a")


@pytest.fixture(scope="module")
def solver():
    return compile_solver([X**2 + Y - A, Y - 2 * A], [X, Y], [A])


def test_complex_values_are_refused(solver):
    with pytest.raises(InputError, match="values: .*real"):
        solver(np.array([[1 + 2j]]))
    with pytest.raises(InputError, match="values: "):
        solver([["a"]])


def test_real_values_given_as_complex_with_zero_imaginary_part_are_the_real_ones(solver):
    a, b = solver(np.array([[3 + 0j]])), solver(np.array([[3.0]]))
    assert np.array_equal(a.roots, b.roots) and a.mask.all()
    # x² = −a at y = 2a: x = ±i√3 for a = 3
    xs = np.sort_complex(b.roots[0, :, 0])
    assert np.allclose(xs, [-1j * np.sqrt(3), 1j * np.sqrt(3)])
