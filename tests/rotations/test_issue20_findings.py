"""Regression tests of issue 20 (no silent wrong answers): each is named after what it found.

The property tests of ``tests/property/test_decompose.py`` found the planes and crashes below; the first
two tests are the issue's own report.
"""

import numpy as np
import pytest

from symnum.rotations import decompose, haar_rotations, rotations_from_angles


def _uniform(n, count, seed):
    rng = np.random.default_rng(seed)
    return rotations_from_angles(rng.uniform(-np.pi, np.pi, (count, n // 2)), haar_rotations(n, count, rng))


@pytest.mark.parametrize("n", [8, 12, 15])
def test_default_beta_no_longer_groups_unequal_angles_of_exact_rotations(n):
    """The report: β = 15° by default failed 67.5 % of exact 8-D rotations (median error 7.8e-2) with
    nothing telling the user. Now the default grouping follows the data: exact to 1e-12, and masked."""
    r = _uniform(n, 200, n)
    d = decompose(r, "ga")
    assert d.error.max() <= 1e-12 and d.mask.all()
    assert d.beta.max() < 1e-5  # degrees: exact input leaves no angle uncertain beyond rounding


@pytest.mark.parametrize("n", [8, 12])
def test_thesis_beta_is_flagged_where_it_is_wrong(n):
    """With the thesis's β = 15° passed explicitly the numbers are the thesis's algorithm's, but every
    wrong one now says so."""
    d = decompose(_uniform(n, 200, 100 + n), "ga", beta=15.0)
    wrong = d.error > 1e-8
    assert wrong.mean() > 0.5  # the issue's 67.5 % at n = 8
    assert not d.mask[wrong].any()
    assert all("beta = 15 deg grouped unequal angles" in why for why in d.reason[wrong])


@pytest.mark.parametrize("n", [2, 3, 4, 7])
def test_identity_with_beta_0_does_not_crash(n):
    """Found: the refined route (β = 0) raised IndexError on a matrix with no rotation plane (r = 0): the
    identity, or a noisy matrix whose rank is odd and rounds down to 0; the merge of close components
    indexed an empty list."""
    d = decompose(np.eye(n), "ga", beta=0)
    assert d.mask and d.error == 0 and d.count == 0
    odd_rank = np.diag([0.9] + [1.0] * (n - 1))  # s = (0.1, 0, …): rank 1, no plane
    d = decompose(odd_rank, "ga", beta=0)
    assert d.count == 0 and abs(d.error - 0.1) <= 1e-15
    assert d.mask  # 0.1 is the matrix's own distance from SO(n): nothing better exists


# noisy near-π pair (n = 4) from hypothesis: the second refined plane was 1.5e-9 off the first
NEAR_PI_NOISY = np.array(
    [
        [-0.9999669562923816, -0.0001303055705304657, 9.053558666731178e-05, 4.463745723640113e-05],
        [-5.3705476165998925e-05, -0.9999418881895804, 3.6457239618607576e-05, 2.94132496655526e-05],
        [2.842224131579679e-06, 5.4671298661244694e-05, -1.0000736454087003, -1.6290993871036365e-05],
        [-4.8211931267997826e-05, 5.988462126346276e-05, 3.972209819896986e-06, -1.0000292456750965],
    ]
)


def test_refined_planes_stay_orthonormal_near_pi_with_noise():
    """Found: near θ = π the refined Alg. 2 built the partner ȳ − (ȳ·x̄) x̄ of a tiny norm with one
    Gram–Schmidt pass, so the planes were not orthogonal (1.5e-9) and the factors did not commute."""
    for kw in ({}, {"beta": 0.0}):
        d = decompose(NEAR_PI_NOISY, "ga", max_distance=np.inf, **kw)
        w = d.planes.reshape(4, 4)
        assert np.abs(w @ w.T - np.eye(4)).max() <= 1e-14
        assert d.commutator_error() <= 1e-13
        assert abs(d.error - np.linalg.norm(NEAR_PI_NOISY - d.reconstruct())) <= 1e-14


# --- the issue's check: default GA exact on exact rotations, uniform and clustered angles -------------

QUICK, FULL = 300, 10_000


def _issue_cases(n, count, seed):
    """Angles uniform in (−π, π), and clustered: a random start plus gaps log-uniform in [1e-3, 1e-1]."""
    rng = np.random.default_rng(seed)
    k = n // 2
    q = haar_rotations(n, count, rng)
    uniform = rng.uniform(-np.pi, np.pi, (count, k))
    gaps = 10.0 ** rng.uniform(-3, -1, (count, k))
    clustered = rng.uniform(-np.pi, np.pi, (count, 1)) + np.cumsum(gaps, 1) * rng.choice([-1, 1], (count, 1))
    clustered = (clustered + np.pi) % (2 * np.pi) - np.pi
    return {"uniform": rotations_from_angles(uniform, q), "clustered": rotations_from_angles(clustered, q)}


def _check_issue(n, count, seed):
    for kind, r in _issue_cases(n, count, seed).items():
        d = decompose(r, "ga")
        true = np.linalg.norm(r - d.reconstruct(), axis=(-2, -1))
        # ≤ 1e-12, or masked with its reason (none is, in practice: the worst measured is 1.5e-13)
        assert np.all((true <= 1e-12) | (~d.mask & (d.reason != ""))), (kind, true.max())
        assert np.all(true[d.mask] <= d.tolerance[d.mask] + 1e-14 * n), kind
        assert d.mask.mean() >= 0.999, (kind, d.mask.mean())


@pytest.mark.parametrize("n", range(3, 16))
def test_default_ga_exact_on_uniform_and_clustered_angles(n):
    _check_issue(n, QUICK, 1000 + n)


@pytest.mark.slow
@pytest.mark.parametrize("n", range(3, 16))
def test_default_ga_exact_on_uniform_and_clustered_angles_full(n):
    _check_issue(n, FULL, 2000 + n)
