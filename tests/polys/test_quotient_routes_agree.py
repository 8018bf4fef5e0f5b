"""The two quotient routes of Bondyfalat 2000 §1.2 agree: for a square system, Prop. 9's over-determined
matrix (a normal set, an invertible maximal minor Δ) and Prop. 3's Schur complement of the Macaulay
matrix are the same operator, real for a real system and f_0, complex when f_0 is."""

import numpy as np
import pytest
import sympy as sp

from symnum import polys

X, Y = sp.symbols("x y")
SYSTEM = [X**2 - 1, Y**2 - 4]  # roots (±1, ±2)


@pytest.mark.parametrize("f0", [X + 3 * Y, X - sp.Rational(1, 2) * Y + 1, X + 3j * Y])
def test_overdetermined_and_macaulay_multiplication_matrices_agree(f0):
    over = polys.overdetermined_multiplication_matrix(SYSTEM, [X, Y], f0)
    square = polys.multiplication_matrix(SYSTEM, [X, Y], f0=f0, format="dense")
    # same operator, same number system
    complex_f0 = any(complex(c).imag for c in sp.Poly(f0, X, Y).coeffs())
    assert np.iscomplexobj(over.matrix) == np.iscomplexobj(square) == complex_f0
    key = lambda z: (round(z.real, 6), round(z.imag, 6))  # noqa: E731
    expected = sorted((complex(f0.subs({X: a, Y: b})) for a in (1, -1) for b in (2, -2)), key=key)
    for m in (over.matrix, square):
        np.testing.assert_allclose(sorted(np.linalg.eigvals(m), key=key), expected, atol=1e-10)
