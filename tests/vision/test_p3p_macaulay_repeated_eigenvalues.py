"""The thesis's P3P route (Bondyfalat 2000, §2.1, Alg. 2 with f_0 = x_1) where its eigenproblem is
degenerate: two roots of (2.1) sharing PA = x_1 give a repeated eigenvalue x_1² of (M_{x1}ᵀ)² on the even
monomials, whose eigenvectors mix; ``_p3p_macaulay._macaulay`` must see the repetition whatever the order
LAPACK returns the eigenpairs in (NumPy leaves it unspecified) and at any unit of length, and solve those
instances with the generic form f_0 = FORM·x instead. Coplanar rays (the denominator of M_{x1} is 0) are
masked without a floating-point warning."""

import itertools
import warnings

import numpy as np
import pytest

from symnum.vision import p3p


def _shared_pa(n, seed):
    """n instances (a, b, c, α, β, γ) of (2.1) with two positive roots (x1, x2, x3), (x1, x2', x3') that
    share x1, built from the roots: x2, x2' are the roots of f1 in x2 and x3, x3' those of f2 in x3 (Vieta
    gives p, c², q, b²), and r, a² make f3 vanish at both."""
    rng = np.random.default_rng(seed)
    rows, roots = [], []
    while len(rows) < n:
        x1 = rng.uniform(1, 2)
        x2, x2b = rng.uniform(0.3, 2, 2)
        x3, x3b = rng.uniform(0.3, 2, 2)
        p, c2 = (x2 + x2b) / (2 * x1), x1 * x1 - x2 * x2b
        q, b2 = (x3 + x3b) / (2 * x1), x1 * x1 - x3 * x3b
        if abs(x2 * x3 - x2b * x3b) < 1e-2:
            continue
        r = (x2 * x2 + x3 * x3 - x2b * x2b - x3b * x3b) / (2 * (x2 * x3 - x2b * x3b))
        a2 = x2 * x2 + x3 * x3 - 2 * r * x2 * x3
        if not (max(abs(p), abs(q), abs(r)) < 0.999 and min(a2, b2, c2) > 1e-2):
            continue
        if not 1 - p * p - q * q - r * r + 2 * p * q * r > 1e-3:  # three rays that exist in space
            continue
        rows.append((np.sqrt(a2), np.sqrt(b2), np.sqrt(c2), np.arccos(r), np.arccos(q), np.arccos(p)))
        roots.append(((x1, x2, x3), (x1, x2b, x3b)))
    return np.array(rows).T, np.array(roots)


def _assert_both_found(out, roots, scale=1.0):
    x, mask = out
    assert out.residual[mask].max() <= 1e-10
    for k in range(2):
        err = np.abs(x - scale * roots[:, k, None, :]).max(axis=-1) / scale
        assert (mask & (err < 1e-8)).any(axis=-1).all(), k


def test_the_family_has_a_repeated_eigenvalue():
    """The construction is what the tests below need: the two roots solve (2.1) and are distinct."""
    (a, b, c, alpha, beta, gamma), roots = _shared_pa(20, 0)
    for k in range(2):
        res = p3p.residuals(roots[:, k, None], a, b, c, alpha, beta, gamma)
        assert np.abs(res).max() <= 1e-14
    assert np.abs(roots[:, 0, 1:] - roots[:, 1, 1:]).min() > 1e-3
    # Lambda Twist (no eigenproblem) finds both too: the family is solvable
    _assert_both_found(p3p.distances(a, b, c, alpha, beta, gamma), roots)


def test_roots_sharing_pa_are_both_found_in_any_eigenvalue_order(monkeypatch):
    """np.linalg.eig's order is LAPACK's (here a repeated eigenvalue always has a copy last): every one
    of the 24 orders of the four eigenpairs gives both roots."""
    (a, b, c, alpha, beta, gamma), roots = _shared_pa(12, 1)
    eig = np.linalg.eig
    for perm in itertools.permutations(range(4)):
        order = list(perm)

        def permuted(t, order=order):
            w, v = eig(t)
            return w[..., order], v[..., order]

        monkeypatch.setattr(np.linalg, "eig", permuted)
        out = p3p.distances(a, b, c, alpha, beta, gamma, method="macaulay")
        monkeypatch.setattr(np.linalg, "eig", eig)
        try:
            _assert_both_found(out, roots)
        except AssertionError as exc:
            raise AssertionError(f"eigenpairs in the order {perm}") from exc


@pytest.mark.parametrize("scale", [1e-4, 1.0, 1e4])
def test_roots_sharing_pa_are_both_found_at_any_unit_of_length(scale):
    """The repetition test is relative (|w_i − w_j| ≤ 1e-7 (|w_i| + |w_j|)): in millimetres or in
    kilometres (x_1² scaled by 1e±8) the same instances give both roots."""
    (a, b, c, alpha, beta, gamma), roots = _shared_pa(40, 2)
    out = p3p.distances(scale * a, scale * b, scale * c, alpha, beta, gamma, method="macaulay")
    _assert_both_found(out, roots, scale)


def test_coplanar_rays_are_masked_without_a_warning():
    """Bearings in one plane (p, q, r = 0, 0.6, 0.8 exactly: 1 − p² − q² − r² + 2pqr = 0, the denominator
    of M_{x1}): the kernel divides by 0, the eigen route masks the instance and no RuntimeWarning escapes
    (a caller running with warnings as errors still gets its answer)."""
    y = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.6, 0.8, 0.0]])
    world = y * np.array([[2.0], [3.0], [5.0]]) + np.array([0.0, 0.0, 1.0])  # camera in the points' plane
    generic_world, generic_y, _, _ = p3p.random_instances(1, 0)
    world = np.stack([world, generic_world[0]])
    y = np.stack([y, generic_y[0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = p3p.poses(world, y, method="macaulay")
    Rs, ts, mask = out
    assert not mask[0].any() and np.isnan(Rs[0]).all() and np.isnan(ts[0]).all()
    assert set(out.reason[0].tolist()) == {p3p.REASONS[p3p.NO_MORE]}
    # the generic instance beside it is solved: a valid pose reproduces its bearings
    assert mask[1].any()
    assert p3p.pose_residuals(Rs[1][mask[1]], ts[1][mask[1]], world[1], y[1]).max() <= 1e-9
