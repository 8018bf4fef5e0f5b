"""Kruppa self-calibration under pixel noise: median relative focal-length error over synthetic three-view
trials at σ = 0.5 and 1.0 px, for ``symnum.vision.kruppa.calibrate`` (balanced three-view system, Macaulay
null vector, then a multi-start least-squares refinement over positive definite K of the scale-free Kruppa
residuals) beside the Bougnoux two-view focal formula as a baseline.

Bougnoux (1998) needs more prior knowledge: the principal point, zero skew and square pixels; it is given
the true principal point and aspect ratio (image rescaled to square pixels) and returns α_u per pair (the
median of the three pairs is kept). Target: ≤ 1 % median error at 0.5 px.

Two synthetic set-ups, reported separately (``--setup``):

``thesis``
    :func:`symnum.vision.camera.synthetic_views` and the two-grid target (128 points, ≈ 80 units seen from
    600: a narrow field of view, nearly affine cameras), as in Table 2.4.
``standard``
    ``--points`` points uniform in a unit cube, three cameras at ``--distance`` from its centre looking at
    it, the second and third rotated away from the first by ``--baseline`` degrees (±20 %) about random
    axes, with a random roll; same intrinsics. Different random scene and motion per trial. Defaults:
    1000 points (a few hundred to a few thousand matches is what a feature detector gives per image pair)
    and 60° baselines; the Kruppa floor grows as the fundamental matrices get noisier: with 100 points and
    30° baselines it is ≈ 2.4 % at 0.5 px (``--points 100 --baseline 30``).

Columns: ``calibrate`` (median error, share of valid cameras), the Macaulay null vector alone, and two
floors for the Kruppa formulation itself: Levenberg–Marquardt started AT the true K on the thesis's
(balanced) quadrics ("LM from truth, quadrics") and on the scale-free residuals that ``calibrate``
minimises ("LM from truth, scale-free"). The local minimum next to the truth is the best any solver of
those residuals (null vector, LM, multi-start) can return: when the floor is above the target, the target
is out of reach of Kruppa's equations on that set-up. Restated target: the median error of ``calibrate``
within 1.1 × that floor at 0.5 px. ``calibrate`` is given the 512×512 image size (its starts sit at the
image centre); ``trials.standard_views`` builds the standard set-up.

    OPENBLAS_NUM_THREADS=1 python benchmarks/kruppa.py --trials 1000 --setup both
"""

import argparse

import numpy as np

from symnum.vision import camera, epipolar, kruppa, trials

PAIRS = ((0, 1), (0, 2), (1, 2))
IMAGE = (512, 512)  # both set-ups: the thesis's image size (calibrate starts at its centre)


def bougnoux(F, p1, p2):
    """Focal length from F and the principal points (square pixels, zero skew): Bougnoux's formula."""
    _, e2 = epipolar.epipoles(F)
    I = np.diag([1.0, 1.0, 0.0])  # noqa: E741
    num = p2 @ epipolar.skew(e2) @ I @ F @ np.outer(p1, p1) @ F.T @ p2
    den = p2 @ epipolar.skew(e2) @ I @ F @ I @ F.T @ p2
    f2 = -num / den
    return np.sqrt(f2) if f2 > 0 else np.nan


def _views(rng, args):
    if args.setup_now == "thesis":
        P, _, _ = camera.synthetic_views(3)
        return P, camera.calibration_target()
    return trials.standard_views(rng, args.points, args.baseline, args.distance)


def trial(rng, sigma, args):
    P, X = _views(rng, args)
    au, av, _, u0, v0 = camera.THESIS_INTRINSICS
    pix = [camera.add_noise(camera.project(p, X), sigma, rng) for p in P]
    Fs = [epipolar.estimate(pix[i], pix[j], args.f_method) for i, j in PAIRS]
    cam, sol = kruppa.calibrate(*Fs, image_size=IMAGE)
    K0 = camera.K_from_vector(camera.THESIS_K)
    K0 = K0 / K0[2, 2]
    truth = [K0[0, 0], K0[1, 1], K0[0, 1], K0[0, 2], K0[1, 2]]
    system = kruppa.balance(kruppa.three_view_system(*Fs))
    ours, macaulay = _err(cam, au), _err(camera.intrinsics_from_K(sol.K), au)
    floor = _err(camera.intrinsics_from_K(kruppa.solve_local(system, truth)[0]), au)
    floor_free = _err(camera.intrinsics_from_K(kruppa.refine(*Fs, [truth])[0]), au)
    S = np.diag([1.0, au / av, 1.0])  # to square pixels
    p = S @ np.array([u0, v0, 1.0])
    Sinv = np.linalg.inv(S)
    fb = [bougnoux(Sinv.T @ F @ Sinv, p, p) for F in Fs]
    base = abs(np.nanmedian(fb) / au - 1) if np.isfinite(fb).any() else np.inf
    return ours, base, bool(cam.mask), floor, floor_free, macaulay


def _err(cam, au):
    """Relative focal error; a K that is not a camera counts as infinite."""
    return float(abs(cam.alpha_u / au - 1)) if cam.mask else np.inf


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--f-method", default="Svd", choices=epipolar.METHODS)
    parser.add_argument("--setup", default="both", choices=("thesis", "standard", "both"))
    parser.add_argument("--points", type=int, default=1000, help="standard set-up: points in the cube")
    parser.add_argument("--baseline", type=float, default=60.0, help="standard set-up: degrees")
    parser.add_argument("--distance", type=float, default=2.0, help="standard set-up: cube sides")
    args = parser.parse_args(argv)
    setups = ("thesis", "standard") if args.setup == "both" else (args.setup,)
    met = {}
    for setup in setups:
        args.setup_now = setup
        rng = np.random.default_rng(args.seed)
        if setup == "thesis":
            what = "thesis set-up (synthetic_views, two-grid target, 128 points)"
        else:
            what = (
                f"standard set-up ({args.points} points in a unit cube, distance {args.distance:g}, "
                f"~{args.baseline:g} deg baselines, general rotations)"
            )
        print(f"[{setup}] {args.trials} three-view trials per sigma, F by {args.f_method}, {what}")
        print(
            f"{'sigma px':>8s} {'calibrate err':>14s} {'valid K':>8s} {'null vector':>12s}"
            f" {'LM truth, quadrics':>19s} {'LM truth, scale-free':>21s} {'bougnoux err':>13s}"
        )
        for sigma in (0.5, 1.0):
            rows = np.array([trial(rng, sigma, args) for _ in range(args.trials)], dtype=float)
            ours, base, valid = np.median(rows[:, 0]), np.median(rows[:, 1]), rows[:, 2].mean()
            floor, free, mac = np.median(rows[:, 3]), np.median(rows[:, 4]), np.median(rows[:, 5])
            print(
                f"{sigma:8.2f} {ours:14.4%} {valid:8.1%} {mac:12.4%} {floor:19.4%} {free:21.4%} {base:13.4%}"
            )
            if sigma == 0.5:
                met[setup] = (ours <= 0.01, ours <= 1.1 * free, ours, free)
    for setup, (ok, near, ours, free) in met.items():
        print(f"[{setup}] target median error <= 1 % at 0.5 px: {'met' if ok else 'NOT met'}")
        # the floor is what any solver of Kruppa's equations can reach: the restated target
        print(
            f"[{setup}] restated target, median error <= 1.1 x the scale-free floor at 0.5 px:"
            f" {'met' if near else 'NOT met'} ({ours:.2%} vs {free:.2%})"
        )


if __name__ == "__main__":
    main()
