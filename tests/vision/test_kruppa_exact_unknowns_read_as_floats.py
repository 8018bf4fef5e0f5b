"""KruppaSystem.to_K reads the scaled unknowns y of §6.5 (Bondyfalat 2000, §2.2.2) as their float values:
exact input (Fractions or SymPy rationals, as an exact solver or a file would give) yields the same
float64 (K11, K22, K12, K13, K23) as the floats, to the last bit, never an object array of exact or
mixed numbers (the camera model's contract, tests/vision/test_camera_batches_and_exact_input.py)."""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from symnum.vision import camera, epipolar, kruppa


@pytest.fixture(scope="module")
def balanced():
    P, _, _ = camera.synthetic_views(3)
    Fs = [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in ((0, 1), (0, 2), (1, 2))]
    system = kruppa.balance(kruppa.three_view_system(*Fs))
    assert not np.all(system.var_scale == 1)  # non-trivial scalings: the product is exercised
    return system


@pytest.mark.parametrize("exact", [Fraction, sp.Rational], ids=["Fraction", "sympy"])
def test_to_K_of_exact_unknowns_is_the_float_K(balanced, exact):
    y = [exact(3, 10), exact(-6, 5), exact(4, 5), exact(2), exact(-1, 2)]
    K = balanced.to_K(y)
    assert isinstance(K, np.ndarray) and K.dtype == np.float64
    np.testing.assert_array_equal(K, balanced.to_K([float(v) for v in y]))
    assert np.allclose(K, [float(v) for v in y] * balanced.var_scale, rtol=0)
