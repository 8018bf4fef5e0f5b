"""The thesis's Schur angle rule (Richard 2011 Alg. 4, spec §6) in both Schur engines.

The thesis reads ``sign(T(j+1,j)) · arccos(round(T(j,j), 3))`` on LAPACK's real Schur form, whose 2×2 blocks
are standardised (``T_aa = T_bb``). The batched engine's basis of a plane is not standardised, and on a
matrix that is not exactly orthogonal ``T_aa`` depends on that basis: read literally, the rule gave the two
engines angles up to 1.1e-2 rad apart on the printed B6 (Y3: 4.7e-3, Y4: 6.2e-3) while atan2 agreed to
5e-4. ``schur_angle`` reads the half-trace ``(T_aa + T_bb)/2`` instead, the same number on a standardised
block and independent of the basis. What is left between the engines is what the input allows: their planes
differ by ``O(ε/gap)`` (``ε = ‖MᵀM − I‖_F``; the batched planes are eigenplanes of ``(M + Mᵀ)/2``, LAPACK's
are invariant under ``M``), the half-trace is stationary at the eigenplanes (Rayleigh–Ritz), so the
half-traces differ by ``O(ε²/gap)``, and the rounding to 3 decimals turns that into 0 or one step of 1e-3.

The tests also check that the error the batched engine reports with this rule is the error of its result
(a mutation sample found the branch unchecked: every other test ran the batched engine with atan2).
"""

import numpy as np
import pytest
import scipy.linalg

from symnum.rotations import decompose, random_rotations, rotations_from_angles, schur_angle
from symnum.rotations import examples as ex
from symnum.rotations.planar import plane_error

PRINTED = ["Y3", "Y4", "Y4_ISO", "B6", "Y4_P1", "FROB_M", "CLOUD_M"]
STEP = 1e-3  # the thesis rounds T(j,j) to 3 decimals


def half_traces(m, d):
    """``(uᵀMu + vᵀMv)/2`` of every returned plane ``(u, v)``, shape ``(b, k)``."""
    u, v = d.planes[..., 0, :], d.planes[..., 1, :]
    mu, mv = np.einsum("bij,bkj->bki", m, u), np.einsum("bij,bkj->bki", m, v)
    return (np.sum(u * mu, -1) + np.sum(v * mv, -1)) / 2


def both_engines(m, rule):
    kw = {"angle_rule": rule, "max_distance": np.inf}
    return decompose(m, "schur", **kw), decompose(m, "schur", engine="scipy", **kw)


def epsilon(m):
    return np.linalg.norm(np.swapaxes(m, -1, -2) @ m - np.eye(m.shape[-1]), axis=(-2, -1))


def cosine_gap(h, n):
    """Distance of each half-trace to the nearest other one (and to 1, the fixed axis, for odd n)."""
    c = np.concatenate([h, np.ones(h.shape[:-1] + (n % 2,))], -1)
    apart = np.abs(c[:, :, None] - c[:, None, :]) + 9 * np.eye(c.shape[-1])
    return apart.min(-1)[:, : h.shape[-1]]


def crossed_boundary(a, b):
    """Whether a rounding boundary ``(j + ½)·10⁻³`` lies between ``a`` and ``b``."""
    return np.floor(a / STEP + 0.5) != np.floor(b / STEP + 0.5)


def samples():
    """The printed matrices, and 40 seeded Haar rotations plus Gaussian noise per (n, σ)."""
    rng = np.random.default_rng(17)
    out = {name: getattr(ex, name)[None] for name in PRINTED}
    for n in (3, 4, 5, 6, 8):
        for sigma in (1e-3, 1e-2):
            r = random_rotations(n, 40, rng)
            out[f"haar{n}_sigma{sigma:g}"] = r + sigma * rng.standard_normal(r.shape)
    return out


SAMPLES, IDS = list(samples().values()), list(samples())


@pytest.mark.parametrize("m", SAMPLES, ids=IDS)
def test_each_engine_reads_the_half_trace_of_its_own_planes(m):
    for d in both_engines(m, "thesis"):
        expected = np.clip(np.round(half_traces(m, d), 3), -1, 1)
        np.testing.assert_allclose(np.cos(d.angles), expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize("m", SAMPLES, ids=IDS)
def test_the_engines_half_traces_agree_to_second_order(m):
    n = m.shape[-1]
    db, ds = both_engines(m, "atan2")
    full = (db.count == n // 2) & (ds.count == n // 2)  # a plane of angle ~0 may be padding in one engine
    hb, hs = np.sort(half_traces(m, db), -1)[full], np.sort(half_traces(m, ds), -1)[full]
    eps = epsilon(m)[full][:, None]
    # constant 0.25: the largest ratio measured on 2400 seeded noisy Haar rotations (n = 3, 4, 6, 8) is 0.06
    assert np.all(np.abs(hb - hs) <= 0.25 * eps**2 / cosine_gap(hs, n) + 1e-13)


@pytest.mark.parametrize("m", SAMPLES, ids=IDS)
def test_the_engines_thesis_angles_differ_by_the_rounding_of_second_order_apart_half_traces(m):
    """Equal where no rounding boundary lies between the engines' half-traces; else their cosines differ
    by whole steps of 10⁻³, at most one more than the half-traces' second-order distance allows."""
    n = m.shape[-1]
    db, ds = both_engines(m, "thesis")
    hb, hs = np.sort(half_traces(m, db), -1), np.sort(half_traces(m, ds), -1)
    cb, cs = np.sort(np.cos(db.angles), -1), np.sort(np.cos(ds.angles), -1)
    split = crossed_boundary(hb, hs)
    assert np.all(np.abs(cb - cs)[~split] <= 1e-12)
    steps = np.abs(cb - cs)[split] / STEP
    assert np.all(np.abs(steps - np.round(steps)) <= 1e-9)
    bound = 0.25 * epsilon(m)[:, None] ** 2 / cosine_gap(hs, n) + STEP
    assert np.all(np.abs(cb - cs) <= bound + 1e-12)


PRINTED_SPLIT = {"B6": 1, "Y4_P1": 2}  # planes one rounding step apart; the other printed matrices: none


@pytest.mark.parametrize("name", PRINTED)
def test_the_engines_thesis_angles_on_the_printed_matrices(name):
    """Y3, Y4, Y4_ISO, FROB_M, CLOUD_M: the same angles from both engines. B6: its nearly isoclinic 33° and
    34° planes (gap 0.0075 in cos) have half-traces 0.83178 (batched) and 0.83150 (LAPACK) about the
    boundary 0.8315: 0.832, the printed 33.695°, against 0.831. Y4_P1 (p = 1, ε = 0.18): both planes'
    half-traces, 5.7e-4 apart, straddle a boundary."""
    m = getattr(ex, name)[None]
    db, ds = both_engines(m, "thesis")
    apart = np.abs(np.sort(np.cos(db.angles), -1) - np.sort(np.cos(ds.angles), -1))
    assert int(np.sum(apart > 1e-12)) == PRINTED_SPLIT.get(name, 0)
    assert np.all((apart <= 1e-12) | (np.abs(apart - STEP) <= 1e-9))
    if name == "B6":
        assert np.degrees(np.sort(np.abs(db.angles))[0, 1]) == pytest.approx(33.695, abs=5e-4)


@pytest.mark.parametrize("m", SAMPLES, ids=IDS)
def test_thesis_and_atan2_angles_within_the_rounding_plus_the_distance_from_orthogonal(m):
    """``|cos θ_thesis − cos θ_atan2| ≤ 5·10⁻⁴ + ε`` in each engine (rounding, then the block's
    ``|λ| ≠ 1``: to first order ``ε/2``), and ``|Δθ| ≤ Δcos / √(1 − c²)`` with ``c`` the larger cosine."""
    eps = epsilon(m)[:, None]
    for t, a in zip(both_engines(m, "thesis"), both_engines(m, "atan2"), strict=True):
        ct, ca = np.sort(np.cos(t.angles), -1), np.sort(np.cos(a.angles), -1)
        bound = np.broadcast_to(STEP / 2 + eps, ct.shape)
        assert np.all(np.abs(ct - ca) <= bound)
        worst = np.maximum(np.abs(ct), np.abs(ca))
        inside = worst < 1  # arccos' slope is unbounded at ±1: the cosine bound is all there is
        dt = np.abs(np.arccos(ct) - np.arccos(ca))[inside]
        assert np.all(dt <= bound[inside] / np.sqrt(1 - worst[inside] ** 2) + 1e-12)


@pytest.mark.parametrize("m", SAMPLES, ids=IDS)
def test_atan2_angles_of_the_two_engines_within_the_distance_from_orthogonal(m):
    db, ds = both_engines(m, "atan2")
    cb, cs = np.sort(np.cos(db.angles), -1), np.sort(np.cos(ds.angles), -1)
    assert np.all(np.abs(cb - cs) <= epsilon(m)[:, None])


def test_schur_angle_thesis_rule_does_not_depend_on_the_basis_of_the_plane():
    rng = np.random.default_rng(5)
    theta = rng.uniform(-3, 3, 200)
    c, s = np.cos(theta), np.sin(theta)
    t = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2) + 0.02 * rng.standard_normal((200, 2, 2))
    phi = rng.uniform(0, 2 * np.pi, 200)
    g = np.stack([np.stack([np.cos(phi), -np.sin(phi)], -1), np.stack([np.sin(phi), np.cos(phi)], -1)], -2)
    turned = np.swapaxes(g, 1, 2) @ t @ g
    half = np.trace(t, axis1=1, axis2=2) / 2
    clear = ~crossed_boundary(
        half - 1e-12, half + 1e-12
    )  # rounding in the two bases may differ at a boundary
    a, b = schur_angle(t, 0, 1, "thesis"), schur_angle(turned, 0, 1, "thesis")
    np.testing.assert_array_equal(a[clear], b[clear])
    # and T_aa itself does move: the literal reading would not be invariant
    assert np.max(np.abs(t[:, 0, 0] - turned[:, 0, 0])) > 0.01


def test_on_lapack_blocks_the_rule_is_the_thesis_formula_read_literally():
    """LAPACK standardises its 2×2 blocks (``T_aa = T_bb``, ``T_ab T_ba < 0``): there the half-trace rule is
    ``sign(T(j+1,j)) · arccos(round(T(j,j), 3))`` bit for bit, so every printed value is unchanged."""
    rng = np.random.default_rng(8)
    blocks = 0
    for m in [getattr(ex, name) for name in PRINTED] + list(random_rotations(7, 30, rng) + 0.01):
        t, _ = scipy.linalg.schur(m, output="real")
        for j in np.flatnonzero(np.diag(t, -1)):
            literal = np.where(t[j + 1, j] < 0, -1.0, 1.0) * np.arccos(np.clip(np.round(t[j, j], 3), -1, 1))
            assert schur_angle(t, j, j + 1, "thesis") == literal
            blocks += 1
    assert blocks > 90


@pytest.mark.parametrize("name", ["Y3", "Y4", "B6"])
def test_thesis_rule_error_on_the_printed_matrices_is_the_error_of_its_result(name):
    m = getattr(ex, name)
    d = decompose(m, "schur", angle_rule="thesis")
    own = plane_error(m[None], d.angles[None], d.planes[None])[0]
    assert d.error == pytest.approx(own, rel=1e-9, abs=1e-15)


def test_thesis_rule_error_is_the_error_of_its_planes_and_angles():
    rng = np.random.default_rng(3)
    m = random_rotations(6, 20, rng)
    d = decompose(m, "schur", angle_rule="thesis")
    np.testing.assert_allclose(d.error, plane_error(m, d.angles, d.planes), rtol=1e-9, atol=1e-15)
    # rounding cos θ to 3 decimals moves θ by up to ~1e-3 rad: an error of that order, not 0 and not O(1)
    assert np.all(d.error > 1e-9) and np.all(d.error < 0.1)


@pytest.mark.parametrize("engine", ["batched", "scipy"])
def test_thesis_rule_is_atan2_on_exact_rotations_with_three_decimal_cosines(engine):
    """Where ``cos θ`` has 3 decimals and the input is exact, the rounding loses nothing: the thesis's rule
    gives the atan2 angle, sign included, also for a π plane read from two real eigenvalues −1 with no
    coupling (``T_ba − T_ab = 0``: atan2(+0, −2) = +π)."""
    flips = [np.diag([-1.0, -1, 1]), np.diag([-1.0, -1, -1, -1, 1]), np.diag([1.0, -1, 1, -1])]
    mixed = rotations_from_angles(np.arccos([0.5, -0.25]), np.eye(5))
    for m in flips + [mixed]:
        t = decompose(m, "schur", engine=engine, angle_rule="thesis")
        a = decompose(m, "schur", engine=engine)
        np.testing.assert_allclose(t.angles, a.angles, rtol=0, atol=1e-12)
        assert t.error <= 1e-12
