"""Two contracts inside the P3P solver (Bondyfalat 2000, system (2.1)) that the end results hide.

- The polish of the distances (Newton steps on (2.1)) keeps the end point wherever it lowers the residual
  of the start, measured on all three equations: from starts that satisfy two of the equations exactly
  and the third one not (the case where a residual read on the wrong equations looks already converged),
  the result is the Newton iterate, computed here independently with the 3×3 Jacobian of (2.1).
- The certificate of the fast pose path bounds the violation of pose_residuals through ‖RᵀR − I‖_max:
  "the orthogonality part counts 5ε" for ε the largest entry of RᵀR − I (which also bounds |det R − 1|
  by 4.5ε), so the bound is at least 5 ‖RᵀR − I‖_max of the rotation it returns.
"""

import numpy as np

from symnum.vision import p3p

try:  # p3p split into modules (issue 18): the solver's private steps live in _p3p_distances, _p3p_poses
    from symnum.vision import _p3p_distances as _distances_module
    from symnum.vision import _p3p_poses as _poses_module
except ImportError:  # one module p3p.py
    _distances_module = _poses_module = p3p


def _polish():
    """The polish routine of the distances (_polish, formerly _gauss_newton: same signature and contract)."""
    return getattr(_distances_module, "_polish", None) or _distances_module._gauss_newton


def _system(world, y):
    d12, d13, d23 = (world[:, i] - world[:, j] for i, j in ((0, 1), (0, 2), (1, 2)))
    a2, b2, c2 = ((v * v).sum(-1) for v in (d23, d13, d12))
    p, q, r = ((y[:, i] * y[:, j]).sum(-1) for i, j in ((0, 1), (0, 2), (1, 2)))
    return a2, b2, c2, p, q, r


def _values(lam, a2, b2, c2, p, q, r):
    l1, l2, l3 = lam
    return np.array(
        [
            l1 * l1 + l2 * l2 - 2 * p * l1 * l2 - c2,
            l1 * l1 + l3 * l3 - 2 * q * l1 * l3 - b2,
            l2 * l2 + l3 * l3 - 2 * r * l2 * l3 - a2,
        ]
    )


def _newton(lam, par, steps):
    """Plain Newton on (2.1), instance by instance, with numpy.linalg.solve."""
    a2, b2, c2, p, q, r = par
    lam = lam.copy()
    for _ in range(steps):
        l1, l2, l3 = lam
        zero = np.zeros_like(l1)
        jac = np.array(
            [
                [2 * (l1 - p * l2), 2 * (l2 - p * l1), zero],
                [2 * (l1 - q * l3), zero, 2 * (l3 - q * l1)],
                [zero, 2 * (l2 - r * l3), 2 * (l3 - r * l2)],
            ]
        ).transpose(2, 0, 1)
        lam = lam - np.linalg.solve(jac, _values(lam, *par).T[..., None])[..., 0].T
    return lam


def test_polish_keeps_the_newton_iterate_from_starts_exact_in_two_equations():
    world, y, R, t = p3p.random_instances(400, 11)
    par = _system(world, y)
    a2, b2, c2, p, q, r = par
    truth = np.linalg.norm(np.einsum("nij,nkj->nki", R, world) + t[:, None], axis=-1).T  # (3, n)
    # move PB by 5 %, then put PA on f1 = 0 and PC on f3 = 0 (the roots of each conic nearest the truth)
    l2 = truth[1] * 1.05
    candidates1 = p * l2 + np.array([1, -1])[:, None] * np.sqrt(c2 - l2 * l2 * (1 - p * p) + 0j)
    candidates3 = r * l2 + np.array([1, -1])[:, None] * np.sqrt(a2 - l2 * l2 * (1 - r * r) + 0j)
    real = (np.abs(candidates1.imag).max(0) == 0) & (np.abs(candidates3.imag).max(0) == 0)
    pick = lambda c, x: c.real[np.argmin(np.abs(c.real - x), axis=0), np.arange(len(x))]  # noqa: E731
    start = np.array([pick(candidates1, truth[0]), l2, pick(candidates3, truth[2])])
    f = _values(start, *par)
    scale = np.array([c2, b2, a2])
    ok = real & (np.abs(f[1]) > 1e-3 * b2)  # f1 = f3 = 0 to rounding, f2 clearly not
    assert ok.sum() > 100 and np.abs(f[[0, 2]][:, ok] / scale[[0, 2]][:, ok]).max() < 1e-12
    start, par = start[:, ok], [v[ok] for v in par]
    expected = _newton(start, par, 3)
    better = np.abs(_values(expected, *par)).sum(0) < np.abs(_values(start, *par)).sum(0)
    assert better.mean() > 0.9  # Newton from 5 % off converges: the end point lowers the residual
    l1, l2, l3, res = _polish()(*start, *par, steps=3)
    got = np.array([l1, l2, l3])
    assert np.allclose(got[:, better], expected[:, better], rtol=1e-9)
    assert np.array_equal(got[:, ~better], start[:, ~better])  # elsewhere the start is kept
    start_res = (np.abs(_values(start, *par)) / np.array(par[2::-1])).max(0)
    assert np.all(res <= start_res)


def _captured_candidates(n, seed, noise):
    """(dist, g) as the fast pose path hands them to its certificate, the distances moved by `noise`."""
    captured = {}
    original = _poses_module._pose_and_bound

    def spy(dist, g):
        captured["dist"], captured["g"] = dist.copy(), g.copy()
        return original(dist, g)

    world, y, _, _ = p3p.random_instances(n, seed)
    _poses_module._pose_and_bound = spy
    try:
        p3p.poses(world, y)
    finally:
        _poses_module._pose_and_bound = original
    dist = captured["dist"] * (
        1 + noise * np.random.default_rng(seed).standard_normal(captured["dist"].shape)
    )
    return dist, captured["g"]


def test_fast_certificate_counts_five_times_the_largest_orthogonality_defect():
    for noise in (1e-9, 1e-6, 1e-3):
        dist, g = _captured_candidates(2000, 4, noise)
        rot, _, bound = _poses_module._pose_and_bound(dist, g)
        R = rot.T.reshape(-1, 3, 3)
        defect = np.abs(np.einsum("nki,nkj->nij", R, R) - np.eye(3)).max(axis=(1, 2))
        finite = np.isfinite(bound)
        assert finite.mean() > 0.99
        assert np.all(bound[finite] >= 5 * defect[finite] * (1 - 1e-12))
