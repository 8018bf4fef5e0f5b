"""An exact matrix in floats (``_linalg.to_dense``) holds the nearest float of each entry, as the float
context converts a Rational (``FLOAT.convert``, the float Macaulay matrices): exact division by Python's
correctly rounded int / int is the reference, real and imaginary parts alike."""

import random

import numpy as np
import sympy as sp

from symnum.numbers import FLOAT
from symnum.polys import _linalg

# rationals whose 17-digit decimal is a tie-breaker away from the nearest float (evalf(17) then float() was
# 1 ulp off on them), and a seeded batch of others
HARD = [(764590, 78780), (836180, 5482), (502468, 110971), (604656, 650786), (274460, 496222)]


def _rationals():
    rng = random.Random(1)
    return HARD + [(rng.randint(1, 10**6), rng.randint(1, 10**6)) for _ in range(300)]


def test_rational_entries_are_the_nearest_floats():
    pairs = _rationals()
    m = sp.Matrix([[sp.Rational(p, q) for p, q in pairs]])
    out = _linalg.to_dense(m)
    assert out.dtype == np.float64
    np.testing.assert_array_equal(out[0], [p / q for p, q in pairs])
    np.testing.assert_array_equal(out[0], [FLOAT.convert(sp.Rational(p, q)) for p, q in pairs])


def test_complex_entries_are_the_nearest_floats_part_by_part():
    pairs = _rationals()
    m = sp.Matrix([[sp.Rational(p, q) - 2 * sp.I * sp.Rational(q, p) for p, q in pairs]])
    out = _linalg.to_dense(m)
    assert out.dtype == np.complex128
    np.testing.assert_array_equal(out[0].real, [p / q for p, q in pairs])
    np.testing.assert_array_equal(out[0].imag, [-2 * q / p for p, q in pairs])


def test_irrational_entries_agree_with_their_floats():
    m = sp.Matrix([[sp.sqrt(2), sp.pi], [sp.sqrt(3) * sp.I, sp.Rational(1, 3) + sp.sqrt(5) * sp.I]])
    out = _linalg.to_dense(m)
    expected = np.array([[np.sqrt(2), np.pi], [1j * np.sqrt(3), 1 / 3 + 1j * np.sqrt(5)]])
    np.testing.assert_array_equal(out, expected)
