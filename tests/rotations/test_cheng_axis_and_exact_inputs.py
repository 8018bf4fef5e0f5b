"""Cheng's two 3D methods (Richard 2011 ch. 1 §2, spec §3.1-3.2): the swing axis they return is the unit
normal n1 × n2 / ‖n1 × n2‖ (the docstring's example has ‖n1 × n2‖ = 1, where any scaling of it passes), and
exact inputs (ints, Fractions) give the floats' results, as every rotations function does."""

from fractions import Fraction

import numpy as np

from symnum.rotations.baselines import cheng_longitude_latitude, cheng_swing_twist


def test_swing_axis_is_the_unit_normal_for_directions_at_60_degrees():
    n1 = [1.0, 0.0, 0.0]
    n2 = [0.5, np.sqrt(3) / 2, 0.0]  # ‖n1 × n2‖ = sin 60° = 0.866
    theta, axis, phi, m = cheng_swing_twist(n1, n2, [0.0, 0.0, 1.0], [0.0, 0.0, 1.0])
    np.testing.assert_allclose(axis, [0.0, 0.0, 1.0], atol=1e-15)
    assert abs(theta - np.pi / 3) < 1e-15 and abs(phi) < 1e-15
    np.testing.assert_allclose(m @ n1, n2, atol=1e-15)


def test_longitude_latitude_of_exact_unit_vectors_equals_the_floats():
    # (3/5, 4/5, 0) and (0, 3/5, 4/5): unit vectors with exact rational coordinates
    a = [Fraction(3, 5), Fraction(4, 5), 0]
    b = [0, Fraction(3, 5), Fraction(4, 5)]
    exact = cheng_longitude_latitude(a, b)
    floats = cheng_longitude_latitude([float(x) for x in a], [float(x) for x in b])
    for got, want in zip(exact, floats, strict=True):
        np.testing.assert_array_equal(got, want)
    alpha, beta, r1, _ = exact
    np.testing.assert_allclose(r1 @ np.array(a, float), np.array(b, float), atol=1e-15)
