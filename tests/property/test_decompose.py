"""Property tests of :func:`symnum.rotations.decompose` (Richard 2011 Alg. 3 and 4) on the hard inputs.

Angles: uniform, clustered (differences from 0 to 1e-1), equal, opposite (right-isoclinic), near 0, near
π, exactly 0 and π, for every n from 2 to 15, in Haar planes or in coordinate planes; optionally noisy. The
property: every result is within its tolerance where ``mask`` is True, and says why where it is not; on
exact rotations the default GA route is within 1e-12 (issue 20).
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symnum.rotations import decompose, haar_rotations, rotations_from_angles

KINDS = ("uniform", "clustered", "equal", "opposite", "near_zero", "near_pi", "zero_pi")


@st.composite
def angle_lists(draw, k):
    """``k`` angles in (−π, π] from one of KINDS (a cluster may hold several kinds)."""
    kind = draw(st.sampled_from(KINDS))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    if kind == "uniform":
        a = rng.uniform(-np.pi, np.pi, k)
    elif kind == "clustered":
        gaps = 10.0 ** rng.uniform(-16, -1, k) * draw(st.sampled_from([0.0, 1.0]))
        a = rng.uniform(-np.pi, np.pi) + np.cumsum(gaps)
    elif kind == "equal":
        a = np.full(k, rng.uniform(-np.pi, np.pi))
        a[draw(st.integers(0, k - 1)) :] = rng.uniform(-np.pi, np.pi)
    elif kind == "opposite":
        a = rng.uniform(0, np.pi) * np.where(np.arange(k) % 2 == 0, 1.0, -1.0)
    elif kind == "near_zero":
        a = 10.0 ** rng.uniform(-15, -4, k) * rng.choice([-1, 1], k)
    elif kind == "near_pi":
        a = (np.pi - 10.0 ** rng.uniform(-15, -4, k)) * rng.choice([-1, 1], k)
    else:
        a = rng.choice([0.0, np.pi, -np.pi / 2, np.pi / 2], k)
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


@st.composite
def rotations(draw, noisy=False):
    n = draw(st.integers(2, 15))
    angles = draw(angle_lists(n // 2))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    basis = haar_rotations(n, 1, rng)[0] if draw(st.booleans()) else np.eye(n)[rng.permutation(n)]
    r = rotations_from_angles(angles, basis)
    if noisy:
        r = r + 10.0 ** -draw(st.integers(3, 12)) * rng.normal(size=r.shape)
    return r


def _true_error(d):
    return np.linalg.norm(d.matrix - d.reconstruct(), axis=(-2, -1))


def _check_convention(d):
    """mask ⇔ error ≤ tolerance, the stored error is the reconstruction's, a masked-out entry says why."""
    n = d.matrix.shape[-1]
    true = _true_error(d)
    assert np.all(np.abs(d.error - true) <= 1e-14 * n + 1e-9 * true), (d.error, true)
    assert np.array_equal(d.mask, d.error <= d.tolerance)
    assert np.all(true[d.mask] <= d.tolerance[d.mask] + 1e-14 * n)
    assert all(("reconstruction error" in str(why)) or "not finite" in str(why) for why in d.reason[~d.mask])
    assert all(str(why) == "" for why in d.reason[d.mask])
    assert np.all(np.abs(d.angles) <= np.pi)


@given(rotations())
def test_default_ga_is_exact_on_exact_rotations(r):
    d = decompose(r)
    _check_convention(d)
    assert d.mask and d.error <= 1e-12, (np.degrees(d.angles), d.error, d.reason)
    assert d.commutator_error() <= 1e-12


@given(rotations())
def test_schur_is_exact_on_exact_rotations(r):
    d = decompose(r, "schur")
    _check_convention(d)
    assert d.mask and d.error <= 1e-12


@given(rotations(), st.sampled_from([0.0, 1.0, 15.0]))
def test_explicit_beta_is_flagged_when_wrong(r, beta):
    """The thesis's algorithm as it is (no redo): wrong answers are possible, silent ones are not."""
    d = decompose(r, beta=beta)
    _check_convention(d)
    assert d.mask or "try beta=None" in str(d.reason)


@given(rotations(noisy=True), st.sampled_from(["ga", "schur"]))
def test_noisy_rotations_within_their_tolerance_or_flagged(r, method):
    d = decompose(r, method, max_distance=np.inf)
    _check_convention(d)
    if method == "ga":  # the default GA route redoes what its noise does not explain
        assert d.mask, d.reason


@pytest.mark.parametrize("n", [2, 3, 4, 7, 15])
def test_batched_result_equals_rowwise(n):
    """The same rotations one at a time and in a batch: same planes, angles and mask (the single-instance
    path of DESIGN.md's batched principle)."""
    rng = np.random.default_rng(n)
    r = rotations_from_angles(rng.uniform(-np.pi, np.pi, (20, n // 2)), haar_rotations(n, 20, rng))
    whole = decompose(r)
    for i in range(len(r)):
        one = decompose(r[i])
        assert np.allclose(one.reconstruct(), whole.reconstruct()[i], atol=1e-12)
        assert bool(one.mask) == bool(whole.mask[i])
