"""Kruppa equations (Bondyfalat 2000, Part I ch. 2 §2.2; spec §9.2 checks 9 and 11)."""

import itertools

import numpy as np

from symnum.vision import camera, epipolar, kruppa, trials

PAIRS = ((0, 1), (0, 2), (1, 2))


def _setup(rng=None):
    P, A, _ = camera.synthetic_views(3, rng=rng)
    Fs = [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in PAIRS]
    K = A @ A.T
    K /= K[2, 2]
    return Fs, K, np.array([K[0, 0], K[1, 1], K[0, 1], K[0, 2], K[1, 2]])


def test_check9_true_K_satisfies_all_equations():
    Fs, K, truth = _setup()
    k6 = np.array([K[i, j] for i, j in kruppa.PAIRS])
    for F in Fs:
        Q, _ = kruppa.pair_quadrics(F)
        scale = np.abs(Q).max() * (k6 @ k6)
        assert np.abs(np.einsum("i,nij,j->n", k6, Q, k6)).max() <= 1e-12 * scale
    system = kruppa.three_view_system(*Fs)
    terms = system.terms()
    size = [sum(abs(c) * np.prod(np.abs(truth) ** np.array(e)) for e, c in t.items()) for t in terms]
    assert np.all(np.abs(system.values(truth)) <= 1e-12 * np.array(size))


def test_check9_eq_2_13_identity_and_J_rank():
    Fs, K, _ = _setup()
    for F in Fs:
        _, e2 = epipolar.epipoles(F)
        J = np.array(
            [[e2[0], 0, 0, e2[1], e2[2], 0], [0, e2[1], 0, e2[0], 0, e2[2]], [0, 0, e2[2], 0, e2[0], e2[1]]]
        )
        assert np.linalg.matrix_rank(J) == 3
        # F K Fᵀ is proportional to [e']×ᵀ K [e']× (eq. 2.13)
        a, b = F @ K @ F.T, epipolar.skew(e2).T @ K @ epipolar.skew(e2)
        k = np.sum(a * b) / np.sum(b * b)
        assert np.abs(a - k * b).max() < 1e-10 * np.abs(a).max()
        # M e' = 0 for any symmetric K and k (2.14)
        S = np.random.default_rng(0).standard_normal((3, 3))
        S = S + S.T
        M = F @ S @ F.T - 0.7 * epipolar.skew(e2).T @ S @ epipolar.skew(e2)
        assert np.abs(M @ e2).max() < 1e-9 * np.abs(M).max() * np.abs(e2).max()


def test_check9_macaulay_null_space_and_recovery():
    Fs, _, truth = _setup()
    sol = kruppa.solve_macaulay(kruppa.balance(kruppa.three_view_system(*Fs)))
    assert sol.size == (462, 756) and sol.null_dim == 1
    assert np.abs(sol.K / truth - 1).max() < 1e-4
    cam = camera.intrinsics_from_K(sol.K)
    assert np.allclose(
        cam.as_tuple(), [1345.7805108, 1983.5580892, 1.5702293495, 261.3578754, 201.1541099], rtol=1e-4
    )


def test_check9_any_generic_poses_give_the_same_answer():
    for seed in (1,):
        Fs, _, truth = _setup(rng=seed)
        sol = kruppa.solve_macaulay(kruppa.balance(kruppa.three_view_system(*Fs)))
        assert np.abs(sol.K / truth - 1).max() < 1e-4


def test_check9_log_coefficient_spread():
    Fs, _, _ = _setup()
    raw = kruppa.three_view_system(*Fs)
    scaled = kruppa.balance(raw)
    before = np.ptp(np.log10(np.abs(raw.coefficients())))
    after = np.ptp(np.log10(np.abs(scaled.coefficients())))
    assert before > 12 and after < 5  # spec: ≈ 17 decades → ≈ 3
    assert np.allclose(np.log10(scaled.var_scale), [7, 7, 7, 3, 3], atol=1)
    # the balanced system has the same root (an equivalent system)
    truth = _setup()[2]
    assert np.abs(scaled.values(truth / scaled.var_scale)).max() < 1e-9


def test_check11_local_optimisation_fails_matrix_method_succeeds():
    Fs, _, truth = _setup()
    raw = kruppa.three_view_system(*Fs)
    for start in ([0, 0, 0, 0, 0], [1e6, 3e6, 5e4, 260, 200], [1.8e6, 3.9e6, 5.1e4, 260, 200]):
        K, sumsq = kruppa.solve_local(raw, start, method="bfgs")
        assert np.abs(K / truth - 1).max() > 1e-3 and sumsq > 1e-10
    sol = kruppa.solve_macaulay(kruppa.balance(raw))
    assert np.abs(sol.K / truth - 1).max() < 1e-4


def test_pair_quadrics_kept_coefficients():
    Fs, _, _ = _setup()
    for F in Fs:
        _, kept = kruppa.pair_quadrics(F)
        assert len(kept) == 3 and set(kept) < set(range(6))
        assert kept in list(itertools.combinations(range(6), 3))


def test_calibrate_noise_free_and_reports_invalid():
    Fs, _, _ = _setup()
    cam, sol = kruppa.calibrate(*Fs)
    assert cam.mask and abs(cam.alpha_u / camera.THESIS_INTRINSICS[0] - 1) < 1e-6
    # wildly wrong F's: the answer, if not a camera, is flagged instead of returned
    rng = np.random.default_rng(0)
    junk = [epipolar.normalize_f(rng.standard_normal((3, 3))) for _ in range(3)]
    cam, _ = kruppa.calibrate(*junk, refine=False)
    assert bool(cam.mask) or (np.isnan(cam.alpha_u) and cam.reason != "")


def _noisy_fs(P, X, sigma, rng):
    pix = [camera.add_noise(camera.project(p, X), sigma, rng) for p in P]
    return [epipolar.estimate(pix[i], pix[j], "Svd") for i, j in PAIRS]


def _focal_error(K):
    cam = camera.intrinsics_from_K(K)
    return abs(cam.alpha_u / camera.THESIS_INTRINSICS[0] - 1) if cam.mask else np.inf


def test_scale_free_residuals_vanish_at_truth_and_jacobian():
    Fs, _, truth = _setup()
    maps = [kruppa._pair_maps(F) for F in Fs]
    x = kruppa._a_from_k(truth)
    r, J = kruppa._scale_free_residuals(maps, x)
    assert np.abs(r).max() < 1e-10 and J.shape == (18, 5)
    # K = A Aᵀ round trip, and the analytic Jacobian against central differences
    assert np.allclose(kruppa._k6_from_a(x)[0][kruppa._AFFINE], truth, rtol=1e-12)
    x2 = x * (1 + 0.01 * np.arange(1, 6))
    h = np.full(5, 1e-2)  # pixels: x is of order 1e-1..1e3, and finer steps drown in rounding
    fd = np.stack(
        [
            (
                kruppa._scale_free_residuals(maps, x2 + h[i] * np.eye(5)[i])[0]
                - kruppa._scale_free_residuals(maps, x2 - h[i] * np.eye(5)[i])[0]
            )
            / (2 * h[i])
            for i in range(5)
        ],
        axis=1,
    )
    J2 = kruppa._scale_free_residuals(maps, x2)[1]
    assert (np.abs(J2 - fd).max(axis=0) < 1e-6 * np.abs(J2).max(axis=0)).all()  # per unknown (scales differ)


def test_refine_noise_free_from_image_centre_is_exact():
    Fs, _, truth = _setup()
    K, sumsq = kruppa.refine(*Fs, kruppa.starts(truth, (512, 512))[1:])  # not from the root itself
    assert np.abs(K / truth - 1).max() < 1e-7 and sumsq < 1e-20


def test_calibrate_reaches_the_kruppa_floor_standard_setup():
    """At σ = 0.5 px on the standard set-up, calibrate's multi-start ends at a residual no larger than the
    local minimum next to the true K (least squares started at the truth: the best any solver of the
    scale-free Kruppa residuals can aim for), and that floor is itself above 1 % (median of 5 trials)."""
    rng = np.random.default_rng(0)
    truth = _setup()[2]
    floor = []
    for _ in range(5):
        P, X = trials.standard_views(rng)
        Fs = _noisy_fs(P, X, 0.5, rng)
        cam, sol = kruppa.calibrate(*Fs, image_size=(512, 512))
        K, sumsq = kruppa.refine(*Fs, kruppa.starts(sol.K, (512, 512)))
        assert np.allclose(camera.intrinsics_from_K(K).as_tuple(), cam.as_tuple())  # what calibrate does
        K_truth, sumsq_truth = kruppa.refine(*Fs, [truth])
        assert sumsq <= sumsq_truth * (1 + 1e-6)
        floor.append(_focal_error(K_truth))
    assert np.median(floor) > 0.01  # the ≤ 1 % target is out of reach of Kruppa's equations here


def test_thesis_setup_floor_under_noise():
    """The thesis set-up (80-unit target seen from 600: nearly affine cameras): exact without noise, but at
    σ = 0.5 px even least squares started at the true K ends ≥ 10 % away (or not a camera), on both the
    thesis quadrics and the scale-free residuals."""
    P, _, _ = camera.synthetic_views(3)
    X = camera.calibration_target()
    truth = _setup()[2]
    rng = np.random.default_rng(0)
    for _ in range(3):
        Fs = _noisy_fs(P, X, 0.5, rng)
        system = kruppa.balance(kruppa.three_view_system(*Fs))
        assert _focal_error(kruppa.solve_local(system, truth)[0]) > 0.1
        assert _focal_error(kruppa.refine(*Fs, [truth])[0]) > 0.1
