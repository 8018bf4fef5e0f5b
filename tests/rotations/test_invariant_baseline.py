"""The invariant decomposition baseline (clifford's rotor_split re-implemented) against Schur and GA.

``invariant_split_rotation`` follows ``clifford.invariant_decomposition.rotor_split`` (Roelfs & De Keninck's
closed-form split), which is in no PyPI release of clifford. Two modes: ``det_check=True`` is clifford's code
(the left inverse is refused when ``|det| < 1e-12``), ``det_check=False`` the same formulas without that test.
The asserted facts are what was measured (issue 8: "errors ≤ 1e-12 where clifford exceeds 1e-8").
"""

import numpy as np
import pytest

from symnum.rotations import adversarial_rotations, decompose, random_rotations, rotations_from_angles
from symnum.rotations.baselines import _dense, invariant_split_rotation

# The kinds where two λ_i = tan²(θ_i/2) coincide or are 1e-12 apart: D in t_i = N D^{-1} is singular.
DEGENERATE = ("equal", "isoclinic", "right_isoclinic", "close")
COUNT = 20


def _bad(split):
    """Per rotation: refused, or a planes reconstruction error above 1e-8."""
    return ~split.mask | ~(split.error <= 1e-8)


def test_single_rotations_give_their_planes_and_angles():
    rng = np.random.default_rng(3)
    for n, angles, det_check in ((4, [0.3, 2.5], True), (6, [0.3, 1.1, 2.5], False)):
        basis = random_rotations(n, 5, rng)
        s = invariant_split_rotation(rotations_from_angles(angles, basis), det_check=det_check)
        assert s.mask.all()
        assert np.allclose(np.sort(np.abs(s.angles), -1), angles, atol=1e-10)
        assert s.error.max() < 1e-12 and s.rotor_error.max() < 1e-12


def test_left_inverse_determinant_on_the_even_subalgebra_is_cliffords():
    """det of the full 2^n left- (and right-) multiplication matrix of an even x equals det(L_even)²."""
    rng = np.random.default_rng(0)
    for n in (4, 6):
        alg = _dense(n)
        x = np.zeros(alg.size)
        x[alg.even] = rng.normal(size=len(alg.even))
        full = alg.left_sign * x[alg.xor]
        assert np.isclose(np.linalg.det(full), np.linalg.det(alg.left(x[alg.even])) ** 2, rtol=1e-9)
        right = alg.sign[np.arange(alg.size)[None, :], alg.xor] * x[alg.xor]  # y ↦ y x
        assert np.isclose(np.linalg.det(right), np.linalg.det(full), rtol=1e-9)


@pytest.mark.parametrize("n", range(4, 9))
def test_generic_rotations_reconstruct(n):
    r = random_rotations(n, COUNT, np.random.default_rng(100 + n))
    plain = invariant_split_rotation(r, det_check=False)
    assert plain.mask.all()
    assert plain.error.max() <= 1e-10 and plain.rotor_error.max() <= 1e-10, n
    assert plain.rotor_input_error.max() <= 1e-12
    faithful = invariant_split_rotation(r)
    ok = faithful.mask
    assert np.array_equal(faithful.error[ok], plain.error[ok])
    if n <= 5:
        assert ok.all()
    if n == 8:  # measured: clifford's absolute 1e-12 threshold on det(L_D) (2^8 × 2^8) refuses them all
        assert not faithful.mask.any()


@pytest.mark.parametrize("n", [4, 5, 6])
def test_adversarial_kinds_ours_against_the_closed_form_split(n):
    adv = adversarial_rotations(n, COUNT, np.random.default_rng(n))
    for kind, r in adv.items():
        for method in ("schur", "ga"):
            assert decompose(r, method, beta=0).error.max() <= 1e-12, (kind, method)
        faithful = invariant_split_rotation(r)
        plain = invariant_split_rotation(r, det_check=False)
        if kind in DEGENERATE:
            assert not faithful.mask.any(), kind  # D is singular to 1e-12: clifford refuses every one
            assert _bad(plain).all(), kind  # without the refusal the split is wrong by O(1)
            assert np.nanmin(plain.error) > 1e-2, kind
        if kind == "near_pi":  # ⟨R⟩_0 ≈ 1e-12: λ_i ≈ −1e24, every D refused
            assert not faithful.mask.any()
        if kind == "pi":
            # the last factor is R P^{-1}, so the rotor product is R to rounding even where a factor is
            # not simple (planes errors up to O(1) are then seen only by .error; see the benchmark)
            assert plain.rotor_error.max() <= 1e-12
    # the generic kind that works: a near-π plane and distinct other angles in 4D (no equal pair)
    if n == 4:
        mixed = invariant_split_rotation(adv["mixed"], det_check=False)
        assert mixed.mask.all() and mixed.error.max() <= 1e-12


@pytest.mark.slow
@pytest.mark.parametrize("n", [7, 8])
def test_adversarial_kinds_high_dimensions(n):
    adv = adversarial_rotations(n, COUNT, np.random.default_rng(n))
    for kind, r in adv.items():
        for method in ("schur", "ga"):
            assert decompose(r, method, beta=0).error.max() <= 1e-12, (kind, method)
        if kind in DEGENERATE:
            assert not invariant_split_rotation(r).mask.any(), kind
            assert _bad(invariant_split_rotation(r, det_check=False)).all(), kind
