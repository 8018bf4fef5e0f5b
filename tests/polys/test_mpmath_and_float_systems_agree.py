"""One algorithm, three number systems (DESIGN.md): a system with mpmath coefficients gives, for the same
seed, the Macaulay matrix of the same system in float64 (the same random f_0 included), at more digits."""

import mpmath
import numpy as np
import pytest
import sympy as sp

from symnum import polys
from symnum.polys import _linalg

X, Y = sp.symbols("x y")
FLOAT = [{(2, 0): 1.5, (0, 1): -0.25, (0, 0): -1.0}, {(0, 2): 1.0, (1, 1): 0.5, (0, 0): -4.0}]
MPMATH = [{m: mpmath.mpf(c) for m, c in f.items()} for f in FLOAT]


@pytest.mark.parametrize("seed", [0, 3, 11])
def test_the_mpmath_macaulay_matrix_is_the_float_one(seed):
    float_mac = polys.macaulay_matrix(FLOAT, [X, Y], rng=seed)
    mp_mac = polys.macaulay_matrix(MPMATH, [X, Y], rng=seed)
    assert isinstance(mp_mac.matrix, mpmath.matrix)
    assert mp_mac.basis == float_mac.basis and mp_mac.delta == float_mac.delta
    np.testing.assert_array_equal(_linalg.to_dense(mp_mac.matrix), _linalg.to_dense(float_mac.matrix))
