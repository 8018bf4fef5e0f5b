"""``plane_rotation`` and the accuracy a decomposition is held to (``tolerance``, ``Decomposition.distance``)
take numbers of any type, give float arrays, and report every row (found by a mutation sample: the
conversions to float were unchecked, and a batch with one failed row reported NaN for the others)."""

from fractions import Fraction

import numpy as np
import sympy

from symnum.rotations import decompose, plane_rotation, random_rotations
from symnum.rotations._validate import orthogonality_distance
from symnum.rotations.planar import NOISE_FACTOR, ROUNDING, tolerance


def test_plane_rotation_takes_an_exact_angle():
    """SymPy's π/3 and a Fraction are turned into floats once: the same matrix as the float angle, and the
    closed form ``cos θ``, ``sin θ`` on the plane (Richard 2011 §0, active)."""
    e = np.eye(4)
    want = plane_rotation(e[0], e[2], np.pi / 3)
    assert want[0, 0] == np.cos(np.pi / 3) and want[2, 0] == np.sin(np.pi / 3) and want[0, 2] == -want[2, 0]
    np.testing.assert_allclose(plane_rotation(e[0], e[2], sympy.pi / 3), want, rtol=0, atol=1e-15)
    np.testing.assert_allclose(
        plane_rotation(e[0], e[2], [sympy.pi / 3, Fraction(1, 2)])[0], want, atol=1e-15
    )
    np.testing.assert_array_equal(plane_rotation(e[0], e[2], Fraction(1, 2)), plane_rotation(e[0], e[2], 0.5))


def test_tolerance_of_an_exact_distance_is_the_float_formula():
    """A NumPy float (scalar or array) whatever the distance's number type, so that ``err <= tolerance``
    and ``np.isfinite`` work on it as on a computed distance."""
    for d in (Fraction(1, 1000), sympy.Rational(1, 1000), [0, 1], [Fraction(1, 2), sympy.Rational(1, 3)]):
        t = tolerance(d, 4)
        assert getattr(t, "dtype", None) == np.float64, type(t)
        np.testing.assert_array_equal(t, NOISE_FACTOR * np.asarray(d, float) + ROUNDING * 4)


def test_every_row_reports_its_distance_and_tolerance_when_another_row_fails():
    """The batched Schur check measures the distance from O(n) only for rows above the rounding floor;
    with one row failing (a reflection), the others still report theirs."""
    m = random_rotations(4, 3, np.random.default_rng(0))
    m[1] = m[1] @ np.diag([1.0, 1, 1, -1])
    m[2] = m[2] + 1e-4
    d = decompose(m, "schur", max_distance=np.inf)
    assert d.mask.tolist() == [True, False, True]
    np.testing.assert_allclose(d.distance, orthogonality_distance(m), rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(d.tolerance, tolerance(orthogonality_distance(m), 4), rtol=1e-12)
