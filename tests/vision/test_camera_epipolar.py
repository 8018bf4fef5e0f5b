"""Camera model and fundamental matrix (Bondyfalat 2000, Part I ch. 2 §2.2.1–2.2.2; spec §9.2 check 10)."""

import numpy as np
import pytest

from symnum.vision import camera, epipolar

X = camera.calibration_target()


def _two_views():
    P, A, _ = camera.synthetic_views(2)
    return P, A, [camera.project(p, X) for p in P]


def test_intrinsics_round_trip():
    rng = np.random.default_rng(0)
    params = np.stack(
        [
            rng.uniform(500, 2000, 20),
            rng.uniform(500, 2000, 20),
            rng.uniform(1.2, 1.9, 20),
            rng.uniform(0, 512, 20),
            rng.uniform(0, 512, 20),
        ],
        -1,
    )
    A = camera.intrinsic_matrix(*params.T)
    cam = camera.intrinsics_from_K(A @ np.swapaxes(A, -1, -2))
    assert cam.mask.all()
    assert np.allclose(np.stack(cam.as_tuple(), -1), params, rtol=1e-10)


def test_thesis_camera_decoded():
    assert np.allclose(
        camera.THESIS_INTRINSICS,
        [1345.7805107638, 1983.5580891561, 1.5702293495, 261.3578754203, 201.1541099295],
        rtol=1e-10,
    )


def test_complex_or_indefinite_K_is_reported_not_returned():
    bad = [[0, 0, 0, 0, 0], [100.0, 4e6, 5e4, 260, 200], [2e6, 4e6, 3e6, 260, 200]]
    cam = camera.intrinsics_from_K(np.array(bad))
    assert not cam.mask.any() and np.isnan(cam.alpha_u).all()
    assert set(cam.reason) == {"not positive definite"}
    assert camera.intrinsics_from_K(np.full((3, 3), np.nan)).reason == "not finite"


def test_target_and_projection():
    assert X.shape == (128, 3)
    assert np.all(X[:64, 0] == 0) and np.all(X[64:, 1] == 0)  # two orthogonal planes
    P, _, pix = _two_views()
    assert all(((x > 0) & (x < 512)).all() for x in pix)


def test_noise_statistics():
    noisy = camera.add_noise(np.zeros((20000, 2)), 0.5, 0)
    assert abs(noisy.std() - 0.5) < 0.01 and abs(noisy.mean()) < 0.01


def test_check10_noise_free_all_methods_exact():
    P, _, (x1, x2) = _two_views()
    F0 = epipolar.fundamental_from_projections(P[0], P[1])
    e, e2 = epipolar.epipoles(F0)
    assert np.abs(F0 @ e).max() < 1e-10 and np.abs(F0.T @ e2).max() < 1e-10
    for method in epipolar.METHODS:
        F = epipolar.estimate(x1, x2, method)
        assert F[2, 2] == 1
        assert np.linalg.norm(F - F0) / np.linalg.norm(F0) < 1e-8, method
        s = np.linalg.svd(F, compute_uv=False)
        assert s[2] / s[0] < 1e-12


def test_check10_noise_trends():
    P, _, clean = _two_views()
    F0 = epipolar.fundamental_from_projections(P[0], P[1])
    rng = np.random.default_rng(1)
    err = {m: [] for m in epipolar.METHODS}
    for sigma in (0.1, 1.0):
        rows = {m: [] for m in epipolar.METHODS}
        for _ in range(5):
            noisy = [camera.add_noise(x, sigma, rng) for x in clean]
            for m in epipolar.METHODS:
                rows[m].append(np.linalg.norm(epipolar.estimate(*noisy, m) - F0) / np.linalg.norm(F0))
        for m in epipolar.METHODS:
            err[m].append(np.median(rows[m]))
    svd, bez, opt = (np.array(err[m]) for m in epipolar.METHODS)
    assert np.all(svd / opt < 5) and np.all(opt / svd < 5)  # Svd ≈ Optim
    assert 3 < svd[1] / svd[0] < 30  # roughly linear in err (10× noise)
    assert np.all(bez > 1.5 * svd)  # the minimal Bézout route is worse


def test_seven_point_bezout_equals_roots():
    _, _, (x1, x2) = _two_views()
    idx = [0, 9, 30, 63, 70, 100, 127]
    a = epipolar.seven_point(x1[idx], x2[idx], solver="bezout")
    b = epipolar.seven_point(x1[idx], x2[idx], solver="roots")
    assert len(a) == len(b) and len(a) in (1, 3)
    key = lambda F: F[0, 0]  # noqa: E731
    for fa, fb in zip(sorted(a, key=key), sorted(b, key=key), strict=True):
        assert np.allclose(fa, fb, rtol=1e-6, atol=1e-12)


def test_bad_method():
    with pytest.raises(ValueError):
        epipolar.estimate(np.zeros((8, 2)), np.zeros((8, 2)), "ransac")
