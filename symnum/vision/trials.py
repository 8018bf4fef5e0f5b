"""Single randomised trials of the vision experiments, importable so that
:func:`symnum.experiments.sweep` can hand them to a process pool or a Dask cluster (Tables 2.2, 2.4).

Each takes ``rng`` (a numpy Generator) and keyword parameters and returns a flat dict (one table row).
"""

import numpy as np

from . import camera, epipolar, kruppa

PAIRS = ((0, 1), (0, 2), (1, 2))


def _views(n_views, seed=None):
    P, A, _ = camera.synthetic_views(n_views, rng=seed)
    return P, A, camera.calibration_target()


def fundamental_trial(rng, err, method):
    """One Table 2.2 cell: F from two noisy synthetic photographs (512×512, the two-grid target).

    Returns the 9 entries (F33 = 1), the relative Frobenius error, the RMS symmetric epipolar distance of
    the noise-free matches under the estimate, and σ3/σ1.

    Examples
    --------
    >>> row = fundamental_trial(np.random.default_rng(0), 0.0, "Svd")
    >>> row["F33"], row["rel_error"] < 1e-8
    (1.0, True)
    """
    P, _, X = _views(2)
    F0 = epipolar.fundamental_from_projections(P[0], P[1])
    clean = [camera.project(p, X) for p in P]
    noisy = [camera.add_noise(x, err, rng) for x in clean]
    F = epipolar.estimate(*noisy, method=method)
    s = np.linalg.svd(F, compute_uv=False)
    row = {f"F{i + 1}{j + 1}": float(F[i, j]) for i in range(3) for j in range(3)}
    row["rel_error"] = float(np.linalg.norm(F - F0) / np.linalg.norm(F0))
    row["epipolar_rms"] = float(np.sqrt(np.mean(epipolar.epipolar_distances(F, *clean) ** 2)))
    row["rank_ratio"] = float(s[2] / s[0])
    return row


def standard_views(rng, n_points=100, baseline=30.0, distance=2.0, intrinsics=camera.THESIS_INTRINSICS):
    """A textbook three-view set-up: `n_points` points uniform in a unit cube, three cameras at `distance`
    from its centre looking at it, the second and third rotated away from the first by `baseline` degrees
    (±20 %) about random axes, with a random roll; same intrinsics (the thesis camera by default).

    Unlike :func:`symnum.vision.camera.synthetic_views` (an 80-unit target seen from 600: nearly affine
    cameras, where Kruppa's equations break down under noise), perspective effects are strong.

    Returns
    -------
    P : ndarray (3, 3, 4), X : ndarray (n_points, 3)

    Examples
    --------
    >>> P, X = standard_views(np.random.default_rng(0))
    >>> P.shape, X.shape
    ((3, 3, 4), (100, 3))
    >>> bool(np.all(np.abs(camera.project(P[0], X) - 256) < 1000))  # the cube spans most of the view
    True
    """
    from scipy.spatial.transform import Rotation

    A = camera.intrinsic_matrix(*intrinsics)
    X = rng.uniform(-0.5, 0.5, (n_points, 3))
    first = np.array([0.0, 0.0, -1.0])
    dirs = [first]
    for _ in range(2):
        axis = rng.standard_normal(3)
        axis -= (axis @ first) * first
        axis /= np.linalg.norm(axis)
        angle = np.radians(baseline) * rng.uniform(0.8, 1.2)
        dirs.append(Rotation.from_rotvec(axis * angle).as_matrix() @ first)
    P = []
    for d in dirs:
        roll = rng.uniform(-0.6, 0.6)
        up = np.array([np.sin(roll), np.cos(roll), 0.3 * rng.standard_normal()])
        R, t = camera.look_at(distance * d, rng.uniform(-0.1, 0.1, 3), up)
        P.append(camera.projection_matrix(A, R, t))
    return np.array(P), X


def kruppa_trial(rng, noise, model="pixel", method="macaulay", refine=False, f_method="Svd"):
    """One Table 2.4 row draw: three views, Kruppa system, solved; noise on the image points (`pixel`,
    std in pixels) or relative noise on the equation coefficients (`coefficient`).

    Returns the decoded intrinsics (NaN when K is complex / not positive definite, with `valid` False),
    the sum of squares r of the equations at the solution and the relative focal-length errors.

    Examples
    --------
    >>> row = kruppa_trial(np.random.default_rng(0), 0.0, model="coefficient")
    >>> row["valid"], round(row["alpha_u"], 4)
    (True, 1345.7805)
    """
    P, A, X = _views(3)
    if model == "pixel":
        pix = [camera.add_noise(camera.project(p, X), noise, rng) for p in P]
        Fs = [epipolar.estimate(pix[i], pix[j], method=f_method) for i, j in PAIRS]
    else:
        Fs = [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in PAIRS]
    system = kruppa.balance(kruppa.three_view_system(*Fs))
    if model == "coefficient" and noise:
        system = kruppa.KruppaSystem(
            system.Q * (1 + noise * rng.standard_normal(system.Q.shape)), system.eq_scale, system.var_scale
        )
        system.Q = (system.Q + np.swapaxes(system.Q, -1, -2)) / 2
    sol = kruppa.solve_macaulay(system)
    K = sol.K
    if refine and np.all(np.isfinite(K)):
        K, _ = kruppa.solve_local(system, K)
    cam = camera.intrinsics_from_K(K)
    r = float(np.sum(system.values(K / system.var_scale) ** 2))
    truth = camera.THESIS_INTRINSICS
    return {
        "alpha_u": float(cam.alpha_u),
        "alpha_v": float(cam.alpha_v),
        "theta": float(cam.theta),
        "u0": float(cam.u0),
        "v0": float(cam.v0),
        "r": r,
        "valid": bool(cam.mask),
        "reason": str(cam.reason),
        # a complex / non-positive-definite K is no camera: its error counts as infinite
        "err_alpha_u": float(abs(cam.alpha_u / truth[0] - 1)) if cam.mask else np.inf,
        "err_alpha_v": float(abs(cam.alpha_v / truth[1] - 1)) if cam.mask else np.inf,
    }


def self_calibration_trial(rng, sigma, setup="standard", f_method="Svd"):
    """One three-view self-calibration at pixel noise `sigma`: :func:`symnum.vision.kruppa.calibrate`
    (given the 512×512 image size), the Macaulay null vector alone, and the floor of Kruppa's equations
    (least squares on the scale-free residuals started at the true K).

    `setup` is "standard" (:func:`standard_views`) or "thesis" (the two-grid target of Table 2.4).
    Errors are relative focal-length errors |α_u / α_u* − 1|, infinite when K is not a camera.

    Examples
    --------
    >>> row = self_calibration_trial(np.random.default_rng(0), 0.0)
    >>> row["valid"], row["err_calibrate"] < 1e-6, row["err_floor"] < 1e-6
    (True, True, True)
    """
    if setup == "standard":
        P, X = standard_views(rng)
    else:
        P, _, X = _views(3)
    pix = [camera.add_noise(camera.project(p, X), sigma, rng) for p in P]
    Fs = [epipolar.estimate(pix[i], pix[j], method=f_method) for i, j in PAIRS]
    cam, sol = kruppa.calibrate(*Fs, image_size=(512, 512))
    au = camera.THESIS_INTRINSICS[0]

    def err(c):
        return float(abs(c.alpha_u / au - 1)) if c.mask else np.inf

    return {
        "valid": bool(cam.mask),
        "err_calibrate": err(cam),
        "err_null_vector": err(camera.intrinsics_from_K(sol.K)),
        "err_floor": err(camera.intrinsics_from_K(kruppa.refine(*Fs, [camera.THESIS_K])[0])),
    }
