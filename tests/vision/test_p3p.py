"""P3P (Bondyfalat 2000, Part I ch. 2 §2.1): Table 2.1, random poses, degenerate input; spec §9.2 checks
4, 5, 8.

The pose-recovery check runs on 2·10^4 random instances per method by default (plus coplanar and
right-angle subsets); the full 10^6 runs under ``--runslow``.
"""

import numpy as np
import pytest
import sympy as sp

from symnum import polys
from symnum.vision import _p3p_poses, p3p

SET1 = (150, 140, 170, *np.radians([30, 30, 45]))
SET2 = (150, 140, 170, *np.radians([40, 39, 45]))
# Table 2.1 as printed (the 4th solution of set 1 printed "227.06170", stray digit: spec §8 erratum 14).
PRINTED1 = [[238.8186, 188.4363, 279.9080], [216.4272, 227.06170, 98.6068]]
PRINTED2 = [
    [107.7856, 228.1737, 206.2351],
    [213.9235, 228.8449, 204.6649],
    [217.0030, 226.6211, 137.8183],
    [216.0646, 78.2285, 201.2470],
]
COMPLEX1 = [270.1260 - 92.8856j, 295.9671 + 53.8465j, 324.8849 - 11.4718j]


def _match(found, printed):
    """Largest distance from each printed solution to the nearest found one."""
    found, printed = np.asarray(found), np.asarray(printed)
    return max(np.abs(found - row).max(axis=1).min() for row in printed)


@pytest.mark.parametrize("method", p3p.METHODS)
def test_table_2_1(method):
    x, mask = p3p.distances(*SET1, method=method)
    assert mask.sum() == 2 and _match(x[mask], PRINTED1) < 1e-3
    x, mask = p3p.distances(*SET2, method=method)
    assert mask.sum() == 4 and _match(x[mask], PRINTED2) < 1e-3
    # the only off value: 107.7856 printed, 107.78595 computed (spec §3.2)
    assert abs(x[mask][:, 0].min() - 107.78595) < 5e-6


def test_table_2_1_complex_pair_and_symmetry():
    roots = p3p.complex_roots(*SET1)
    assert roots.shape == (8, 3)
    assert np.allclose(roots[4:], -roots[:4])  # invariant under x -> -x
    conj = np.conj(COMPLEX1)
    assert min(np.abs(roots - r).max(axis=1).min() for r in (np.array(COMPLEX1), conj)) < 1e-3
    assert (np.abs(roots.imag).max(axis=1) > 1).sum() == 4  # one complex-conjugate pair, and negatives
    roots2 = p3p.complex_roots(*SET2)
    assert np.abs(roots2.imag).max() < 1e-6


def test_macaulay_sizes_and_basis():
    M, basis, size = p3p.multiplication_matrix()
    assert size == 35 and M.shape == (8, 8)
    gens = sp.symbols("x1:4")
    names = {sp.Mul(*[g**e for g, e in zip(gens, b, strict=True)]) for b in basis}
    x1, x2, x3 = gens
    assert names == {1, x1, x2, x3, x1 * x2, x1 * x3, x2 * x3, x1 * x2 * x3}
    # the template of symnum.polys agrees on the sizes
    template = polys.compile_solver(*polys.systems.p3p(), polys.systems.P3P_PARAMS)
    assert (template.size, template.delta) == (35, 8)


def test_macaulay_matrix_matches_numeric_schur():
    """The symbolic M_{x1} equals A − B D⁻¹ C of the numeric Macaulay matrix."""
    M, basis, _ = p3p.multiplication_matrix()
    values = dict(zip(polys.systems.P3P_PARAMS, [0.3, 0.2, 0.4, 1.5, 1.4, 1.7], strict=True))
    ours = np.array(M.subs(values), dtype=float)
    system, gens = polys.systems.p3p([values[s] for s in polys.systems.P3P_PARAMS])
    mac = polys.macaulay_matrix(system, gens, f0=gens[0], format="dense")
    ref = np.asarray(polys.multiplication_matrix(mac), dtype=float)
    order = [mac.basis.index(b) for b in basis]
    assert np.allclose(ours, ref[np.ix_(order, order)], atol=1e-10)


def _pose_success(method, world, y, R, t):
    Rs, ts, mask = p3p.poses(world, y, method=method)
    rot_err = np.arccos(
        np.clip((np.trace(np.swapaxes(Rs, -1, -2) @ R[:, None], axis1=-2, axis2=-1) - 1) / 2, -1, 1)
    )
    # arccos loses accuracy near 0: use the Frobenius norm (≈ √2 × angle) where it is small
    rot_err = np.where(rot_err < 1e-4, np.linalg.norm(Rs - R[:, None], axis=(-2, -1)) / np.sqrt(2), rot_err)
    t_err = np.linalg.norm(ts - t[:, None], axis=-1) / np.linalg.norm(t, axis=-1)[:, None]
    found = (mask & (rot_err < 1e-6) & (t_err < 1e-6)).any(axis=1)
    viol = p3p.pose_residuals(Rs, ts, world[:, None], y[:, None])
    return found.mean(), viol[mask].max(initial=0.0)


def _check_random(method, n, seed, rate):
    for kind, share in (("generic", 0.9), ("coplanar", 0.05), ("right-angle", 0.05)):
        world, y, R, t = p3p.random_instances(max(int(n * share), 1000), seed, kind=kind)
        found, viol = _pose_success(method, world, y, R, t)
        assert found >= (rate if kind == "generic" else min(rate, 0.999)), (kind, found)
        assert viol <= 1e-8, (kind, viol)


@pytest.mark.parametrize("method,rate", [("fast", 0.9999), ("macaulay", 0.9995)])
def test_random_poses(method, rate):
    _check_random(method, 20_000, 1, rate)


@pytest.mark.slow
@pytest.mark.parametrize("method,rate", [("fast", 0.99999), ("macaulay", 0.9999)])
def test_random_poses_million(method, rate):
    _check_random(method, 1_000_000, 2, rate)


def test_right_angle_bearings():
    """α = β = γ = 90°: p = q = r = 0, and all 8 roots share x_1² (f_0 = x_1 would give a 4-fold
    eigenvalue; the solver's f_0 is a generic odd linear form)."""
    for method in p3p.METHODS:
        x, mask = p3p.distances(
            np.sqrt(13), np.sqrt(10), np.sqrt(5), np.pi / 2, np.pi / 2, np.pi / 2, method=method
        )
        assert mask.sum() == 1 and np.allclose(x[mask][0], [1.0, 2.0, 3.0])
    x, mask = p3p.distances(
        np.sqrt(2), np.sqrt(2), np.sqrt(2), np.pi / 2, np.pi / 2, np.pi / 2, method="macaulay"
    )
    assert mask.sum() == 1 and np.allclose(x[mask][0], 1.0)


@pytest.mark.parametrize("method", p3p.METHODS)
def test_degenerate_input(method):
    world, y, _, _ = p3p.random_instances(4, 3)
    collinear = world.copy()
    collinear[0, 2] = 2 * collinear[0, 1] - collinear[0, 0]
    same = y.copy()
    same[1, 1] = same[1, 0]
    nan = y.copy()
    nan[2, 0, 0] = np.nan
    batch_w = np.stack([collinear[0], world[1], world[2], world[3]])
    batch_y = np.stack([y[0], same[1], nan[2], y[3]])
    R, t, mask = p3p.poses(batch_w, batch_y, method=method)
    assert not mask[:3].any() and mask[3].any()
    assert np.isnan(R[:3]).all() and np.isnan(t[:3]).all()
    x, m = p3p.distances(np.nan, 1, 1, 1, 1, 1, method=method)
    assert not m.any() and np.isnan(x).all()
    with pytest.raises(ValueError):
        p3p.poses(world[:, :2], y[:, :2])
    with pytest.raises(ValueError):
        p3p.distances(*SET1, method="ransac")


def test_batch_shapes():
    a = np.full((2, 3), 150.0)
    x, mask = p3p.distances(a, 140, 170, *np.radians([30, 30, 45]))
    assert x.shape == (2, 3, 4, 3) and mask.shape == (2, 3, 4)
    world, y, _, _ = p3p.random_instances(6, 0)
    R, t, mask = p3p.poses(world.reshape(2, 3, 3, 3), y.reshape(2, 3, 3, 3))
    assert R.shape == (2, 3, 4, 3, 3) and t.shape == (2, 3, 4, 3) and mask.shape == (2, 3, 4)


# ---- spec §9.2 check 4: Jacobian identities (symbolic)


def test_check4_jacobian_of_system_2_1():
    det, formula = p3p.jacobian_det_formula()
    assert sp.expand(det - formula) == 0


def test_check4_phi_jacobian():
    jac, formula, bracket, volume = p3p.phi_jacobian_det((0, 0, 0), (4, 0, 0), (1, 3, 0))
    x, y, z = sp.symbols("x y z")
    assert sp.expand(bracket + 144 * (x**2 + y**2 - 4 * x - 2 * y)) == 0
    assert sp.expand(volume - 12 * z) == 0
    rng = np.random.default_rng(0)
    for point in rng.uniform(-3, 3, (5, 3)):
        sub = dict(zip((x, y, z), point, strict=True))
        assert abs(float(jac.subs(sub).det() / formula.subs(sub)) - 1) < 1e-9


# ---- spec §9.2 check 8: régionnement (a, b, c, γ) = (150, 140, 170, 45°)

ABC = (150, 140, 170)
GAMMA = np.radians(45)


@pytest.mark.parametrize("method", p3p.METHODS)
def test_check8_counts(method):
    points = np.radians([[30, 30], [40, 39], [90, 90], [20, 80], [70, 20]])
    counts = p3p.solution_count(*ABC, points[:, 0], points[:, 1], GAMMA, method=method)
    assert counts.tolist() == [2, 4, 0, 1, 1]


def test_check8_boundaries():
    angles = p3p.zero_crossing_angles(*ABC)
    assert np.allclose(angles["alpha"], [56.892, 123.108], atol=1e-3)
    assert np.allclose(angles["beta"], [51.426, 128.574], atol=1e-3)
    # the count changes across α = 56.892° (x1 through 0) and β = 51.426°
    for lo, hi in ((56.8, 57.0),):
        c = p3p.solution_count(*ABC, np.radians([lo, hi]), np.radians(20.0), GAMMA)
        assert c[0] != c[1]
    c = p3p.solution_count(*ABC, np.radians(20.0), np.radians([51.3, 51.5]), GAMMA)
    assert c[0] != c[1]


def test_check8_island():
    vertices = p3p.island_vertices(*ABC, GAMMA)
    assert np.abs(vertices - [[35.0, 32.5], [38.5, 44.0], [46.5, 36.0]]).max() <= 1.0


def test_check8_h_changes_sign_on_island_boundary():
    # a horizontal cut through the island at β = 36°: 2 -> 4 -> 2 solutions, h changes sign with the count
    alphas = np.radians(np.arange(33.0, 50.0, 0.25))
    counts = p3p.solution_count(*ABC, alphas, np.radians(36.0), GAMMA)
    h, full = p3p.h_function(*ABC, alphas, np.radians(36.0), GAMMA)
    inside = counts == 4
    assert inside.any() and (~inside).any()
    assert np.all(np.sign(h[inside]) == np.sign(h[inside][0]))
    assert np.all(np.sign(h[~inside]) == -np.sign(h[inside][0]))
    assert np.all(full >= 0)  # Π_8 det J is a perfect square: never changes sign (erratum 13)


def test_check8_D_singular_exactly_on_diamond():
    template = polys.compile_solver(*polys.systems.p3p(), polys.systems.P3P_PARAMS)

    def cond_d(alpha, beta):
        p, q, r = np.cos(GAMMA), np.cos(np.radians(beta)), np.cos(np.radians(alpha))
        s = template.matrices(np.array([[p, q, r, *(np.array(ABC) / 100)]]))[
            0
        ]  # scaled: cond measures singularity
        return np.linalg.cond(s[8:, 8:])

    for alpha, beta in ((60, 15), (15, 60), (20, 25), (200, 115)):  # |α−β| = 45, α+β = 45, α+β = 315
        assert cond_d(alpha, beta) > 1e12
        assert abs(p3p.coplanar_rays(*np.radians([alpha, beta, 45]))) < 1e-12
    rng = np.random.default_rng(0)
    for alpha, beta in rng.uniform(5, 175, (20, 2)):
        if min(abs(abs(alpha - beta) - 45), abs(alpha + beta - 45), abs(alpha + beta - 315)) > 2:
            assert cond_d(alpha, beta) < 1e8


def _fast_candidates(n, seed, noise):
    """Lambda Twist candidates of the fast pose path, gathered as in _p3p_poses._poses_fast, with relative
    noise on the distances (so that most violate the constraints)."""
    world, y, _, _ = p3p.random_instances(n, seed)
    captured = {}
    original = _p3p_poses._pose_and_bound

    def spy(dist, g):
        captured["dist"], captured["g"] = dist.copy(), g.copy()
        return original(dist, g)

    _p3p_poses._pose_and_bound = spy
    try:
        p3p.poses(world, y)
    finally:
        _p3p_poses._pose_and_bound = original
    dist, g = captured["dist"], captured["g"]
    dist *= 1 + noise * np.random.default_rng(seed).standard_normal(dist.shape)
    return dist, g


def test_fast_bound_is_an_upper_bound_of_the_violation():
    """The cheap check of the fast path never underestimates pose_residuals (so nothing it accepts
    violates the constraints by more than the tolerance)."""
    for noise in (0.0, 1e-9, 1e-6, 1e-3):
        dist, g = _fast_candidates(2000, 4, noise)
        rot, t, bound = _p3p_poses._pose_and_bound(dist, g)
        m = dist.shape[1]
        d, x1, yk = g[_p3p_poses._D].reshape(2, 3, m), g[_p3p_poses._X1], g[_p3p_poses._Y].reshape(3, 3, m)
        world = np.stack([x1, x1 - d[0], x1 - d[1]]).transpose(2, 0, 1)  # (M, 3 points, 3)
        viol = p3p.pose_residuals(rot.T.reshape(m, 3, 3), t.T, world, yk.transpose(2, 0, 1))
        small = bound < 0.5  # where the bound claims the pose is (nearly) valid
        assert small.mean() > 0.9
        # up to the rounding of R X_i + t, of order ε (|X_i| + |t|) / λ_i (large for points near P)
        size = np.abs(world).max(axis=(1, 2)) + np.abs(t).max(axis=0)
        rounding = 1e-14 * (1 + size / dist.min(axis=0))
        assert np.all(viol[small] <= bound[small] * (1 + 1e-9) + rounding[small])


def test_fast_retry_path_keeps_the_guarantees(monkeypatch):
    """Without the Newton step most candidates fail the cheap check and take the full polish: the true
    pose is still found and no returned pose violates the constraints."""
    monkeypatch.setattr(_p3p_poses, "_newton_step", lambda dist, par: None)
    world, y, R, t = p3p.random_instances(5000, 6)
    found, viol = _pose_success("fast", world, y, R, t)
    assert found >= 0.999 and viol <= 1e-8
