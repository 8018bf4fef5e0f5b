"""Three-camera calibration from photographs + map + scene geometry (Bondyfalat 2000, Part II ch. 3–5) beside
OpenCV's ``cv2.calibrateCamera`` (Zhang's planar method) on the same synthetic "mire" and the same noise.

Same scene for both: :func:`symnum.vision.gc_calibrate.mire_scene` (two orthogonal vertical 8×8 grids, three
cameras of :func:`symnum.vision.camera.synthetic_views`), Gaussian pixel noise σ = 0.5 and 1 px, zero skew
(θ = π/2: OpenCV's model has no skew; otherwise the thesis's camera of Table 2.3).

* ours — :func:`symnum.vision.gc_calibrate.calibrate`: SVD steps on the Grassmann–Cayley constraints, then
  LM. It knows the map (X, Z of every vertical segment), the records of Table 5.1 (vertical / horizontal
  segments, orthogonality, parallelism) and the heights of two points — never the 3D target.
* OpenCV, per camera — Zhang with the *known* planar target: each camera's two faces as two views, its own
  intrinsics (the same information per camera as ours has, plus the full target).
* ours, shared — the same, refined with one intrinsic matrix for the three photographs
  (``shared_intrinsics=True``: one physical camera; skew still free, unlike OpenCV's model).
* OpenCV, shared — one intrinsic matrix for all six views (three photographs × two faces).

Errors: |estimate − truth| of α_u, α_v, u_0, v_0 in pixels, median over cameras and trials. Times: median
wall time of one calibration of the three photographs. Target: ours within 1.5× of OpenCV's errors.

    OPENBLAS_NUM_THREADS=1 python benchmarks/calibration.py --trials 20
"""

import argparse

import cv2
import numpy as np
from _timing import median_time

from symnum.vision import camera
from symnum.vision import gc_calibrate as gcc

INTRINSICS = (
    camera.THESIS_INTRINSICS[0],
    camera.THESIS_INTRINSICS[1],
    np.pi / 2,
    *camera.THESIS_INTRINSICS[3:],
)
NAMES = ("alpha_u", "alpha_v", "u0", "v0")
FLAGS = cv2.CALIB_FIX_K1 | cv2.CALIB_FIX_K2 | cv2.CALIB_FIX_K3 | cv2.CALIB_ZERO_TANGENT_DIST


def planar_views(scene, k):
    """The two faces seen by camera k as OpenCV planar views (target coordinates in each face's plane)."""
    obj, img = [], []
    for face in (0, 1):
        ids = list(range(1 + 64 * face, 65 + 64 * face))
        W = np.array([scene.points[i] for i in ids])
        # face 1 is the plane X = 0 (coordinates Z, Y), face 2 the plane Z = 0 (coordinates X, Y)
        local = np.stack([W[:, 2] if face == 0 else W[:, 0], W[:, 1], np.zeros(len(ids))], axis=1)
        obj.append(local.astype(np.float32))
        img.append(np.array([scene.images[k][i] for i in ids], dtype=np.float32))
    return obj, img


def opencv(scene, cams):
    obj, img = [], []
    for k in cams:
        o, i = planar_views(scene, k)
        obj += o
        img += i
    K = cv2.calibrateCamera(obj, img, (512, 512), None, None, flags=FLAGS)[1]
    return np.array([K[0, 0], K[1, 1], K[0, 2], K[1, 2]])


def ours(scene, shared=False):
    cam = gcc.camera_intrinsics(gcc.calibrate(scene, shared_intrinsics=shared).P)
    return np.stack([cam.alpha_u, cam.alpha_v, cam.u0, cam.v0], axis=1)


def run(sigma, trials):
    truth = np.array([INTRINSICS[i] for i in (0, 1, 3, 4)])
    err = {"ours": [], "OpenCV per camera": [], "ours shared": [], "OpenCV shared": []}
    for seed in range(trials):
        scene = gcc.mire_scene(sigma, rng=seed, intrinsics=INTRINSICS)
        err["ours"].append(np.abs(ours(scene) - truth))
        err["ours shared"].append(np.abs(ours(scene, shared=True) - truth)[:1])
        err["OpenCV per camera"].append(np.abs([opencv(scene, [k]) - truth for k in range(3)]))
        err["OpenCV shared"].append(np.abs(opencv(scene, [0, 1, 2]) - truth)[None])
    scene = gcc.mire_scene(sigma, rng=0, intrinsics=INTRINSICS)
    times = {
        "ours": median_time(lambda: ours(scene), 5),
        "OpenCV per camera": median_time(lambda: [opencv(scene, [k]) for k in range(3)], 5),
        "ours shared": median_time(lambda: ours(scene, shared=True), 5),
        "OpenCV shared": median_time(lambda: opencv(scene, [0, 1, 2]), 5),
    }
    return {m: np.median(np.concatenate(e), axis=0) for m, e in err.items()}, times


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--sigmas", type=float, nargs="+", default=[0.5, 1.0])
    args = parser.parse_args()
    ours(gcc.mire_scene(0.0))  # compile the kernels once (symbolic once), outside the timings
    for sigma in args.sigmas:
        err, times = run(sigma, args.trials)
        print(
            f"\nσ = {sigma} px, {args.trials} trials: median |error| (px), time per 3-photograph calibration"
        )
        print(f"{'method':20s}" + "".join(f"{n:>10s}" for n in NAMES) + f"{'time (ms)':>12s}")
        for m, e in err.items():
            print(f"{m:20s}" + "".join(f"{v:10.2f}" for v in e) + f"{1e3 * times[m]:12.1f}")
        for mine, ref in (("ours", "OpenCV per camera"), ("ours shared", "OpenCV shared")):
            ratio = err[mine] / err[ref]
            verdict = "within 1.5x" if np.all(ratio <= 1.5) else "NOT within 1.5x"
            print(
                f"{mine} / {ref}:".ljust(36)
                + "".join(f"{v:10.2f}" for v in ratio)
                + f"   time ratio {times[mine] / times[ref]:.1f}x   ({verdict})"
            )


if __name__ == "__main__":
    main()
