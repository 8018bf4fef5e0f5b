"""Bondyfalat 2000, Part II ch. 5 §5.1.2, Table 5.2: the first camera of the "mire" calibrated by the
multi-camera Grassmann–Cayley method (MAPLE: every step an SVD), for Gaussian pixel noise σ = 0 … 2.

The thesis's scene is only partly printed. It is reconstructed [REC] here from printed data that Table 5.2
does not contain, so that no compared value feeds the reconstruction: the map file (§5.1.1: the columns of
face 1 in Z = 10, of face 2 in X = 285; the elided columns as in the spec's [REC]), the eight printed image
points of each photograph (mire.*.data, points 1–5 and 126–128) and the intrinsics of the "mire" camera
printed in Table 2.3 (the theoretical K, decoded by :func:`symnum.vision.camera.intrinsics_from_K`). The
three camera poses and the height of the rows (equally spaced, point 1 at height 0) are fitted to the 24
printed points by Levenberg–Marquardt. The fit leaves a misfit of about 0.02 px RMS, 40 times the points'
rounding: the [REC] scene is close to the thesis's but not equal (the rows between 0 and 7 are not printed).

Compared: (1) our camera 1 with the printed "th" row, in a band of refits to the printed points perturbed
by the misfit; (2) each noisy row as the change from the printed σ = 0 row (the harness subtracts the two
printed rows), against the band of the same change over seeded noise realisations on our scene (the thesis
prints one realisation per σ; its rows are in the frame Z → −Z, and their origin differs from th's, spec
§3.2 (b): taking the change from σ = 0 removes both). The σ = 2 row shows the printed breakdown (P[3,2]
changes sign, P[1,2] grows 13×).
"""

from pathlib import Path

import numpy as np
import pandas as pd
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from symnum.reproduce import Repetitions, item
from symnum.vision import camera
from symnum.vision import gc_calibrate as gcc
from symnum.vision import scene_files as sf

DATA = Path(__file__).resolve().parent / "data"
SIGMAS = [0.0, 1e-4, 5e-4, 1e-3, 5e-3, 0.01, 0.05, 0.1, 0.5, 1.0, 1.5, 2.0]
FACE1_X = np.array([10, 45, 75, 110, 140, 175, 205, 240], dtype=float)  # map X of face 1 (spec §3.1 [REC])
FACE2_Z = np.array([54.5, 89.5, 119.5, 154.5, 184.5, 219.5, 249.5, 284.5])  # map Z of face 2
FACE1_Z, FACE2_X = 10.0, 285.0  # the map's face 1 (points 9, 200-202) and face 2 (122, 213-215)
REFLECT = np.diag([1.0, 1.0, -1.0, 1.0])  # Z -> -Z: the printed noisy rows' frame (spec §3.2 (b))
REPEATS = 12  # noise realisations and refits per band (same in --quick: the verdicts must not change)


def printed_points():
    """The printed image points of the three photographs: ids 1–5, 126–128, and their pixels (3, 8, 2)."""
    photos = [sf.read_points(DATA / f"mire.{k}.data") for k in (1, 2, 3)]
    return photos[0].ids, np.stack([p.xy for p in photos])


def scene_points(height):
    """The 128 points in the thesis frame (origin at point 1, Y vertical): face 1 in Z = 0, face 2 X = 275."""
    rows = height * np.arange(8)
    face1 = [(FACE1_X[c] - FACE1_Z, rows[r], 0.0) for r in range(8) for c in range(8)]
    face2 = [(FACE2_X - FACE1_X[0], rows[r], -(FACE2_Z[c] - FACE1_Z)) for r in range(8) for c in range(8)]
    return np.array(face1 + face2)


def mire_intrinsics():
    """A of the "mire" camera from Table 2.3's printed K (spec §6.3: the camera of every experiment)."""
    return camera.intrinsics_from_K(camera.K_from_vector(camera.THESIS_K)).matrix()


def _cameras(A, p):
    poses = p[1:].reshape(3, 6)
    return gcc.normalize_camera(
        np.array([A @ np.hstack([Rotation.from_rotvec(q[:3]).as_matrix(), q[3:, None]]) for q in poses])
    )


def _residuals(p, A, ids, pixels):
    X = scene_points(p[0])[ids - 1]
    return np.concatenate([camera.project(P, X) - pix for P, pix in zip(_cameras(A, p), pixels, strict=True)])


def reconstruct(A, ids, pixels, starts=6):
    """Row height and the three poses fitted to the printed points (multi-start LM, fixed seed)."""
    rng = np.random.default_rng(0)
    best = None
    for _ in range(starts):
        pose = [np.r_[rng.normal(size=3) * 2, rng.normal(size=3) * 300 + [0, 0, 1500]] for _ in range(3)]
        start = np.concatenate([[rng.uniform(0, 60)], *pose])
        fit = least_squares(lambda p: _residuals(p, A, ids, pixels).ravel(), start, method="lm")
        best = fit if best is None or fit.cost < best.cost else best
    return best


def refits(A, ids, pixels, fit, rms, rng):
    """Camera 1 refitted to the printed points perturbed by the misfit (our uncertainty about the scene)."""
    out = []
    for _ in range(REPEATS):
        noisy = pixels + rms * rng.standard_normal(pixels.shape)
        again = least_squares(lambda p, x=noisy: _residuals(p, A, ids, x).ravel(), fit.x, method="lm")
        out.append(_cameras(A, again.x)[0])
    return np.array(out)


def camera1(points, cameras, sigma, rng):
    """The MAPLE/SVD estimate of camera 1 from synthetic photographs with noise `sigma`, frame Z -> -Z."""
    scene = gcc.mire_scene(sigma, rng=rng, points=points, cameras=cameras)
    return gcc.calibrate(scene, refine=False).P_linear[0] @ REFLECT


@item("bondyfalat2000:table-5.2", kind="statistical", title="Table 5.2: multi-camera calibration under noise")
def compute(ctx):
    A = mire_intrinsics()
    ids, pixels = printed_points()
    fit = reconstruct(A, ids, pixels)
    rms = float(np.sqrt(2 * fit.cost / (fit.fun.size - fit.x.size)))
    X, cams = scene_points(fit.x[0]), _cameras(A, fit.x)
    rng = np.random.default_rng(ctx.seed)
    th = refits(A, ids, pixels, fit, rms, rng)
    zero = gcc.calibrate(gcc.mire_scene(0.0, points=X, cameras=cams), refine=False).P_linear
    runs = {s: np.array([camera1(X, cams, s, rng) for _ in range(REPEATS)]) for s in SIGMAS[1:]}
    base = zero[0] @ REFLECT
    result = {
        "P_th": Repetitions(th),
        "exact_at_zero": bool(gcc.relative_error(zero, cams).max() < 1e-10),
        "P_sigma_0": base,
    }
    result |= {f"P_sigma_{s:g}": Repetitions(runs[s] - base) for s in SIGMAS[1:]}
    rows = [{"sigma": 0.0, **_entries(base)}] + [
        {"sigma": s, **_entries(np.median(runs[s], 0))} for s in runs
    ]
    table = pd.DataFrame(rows)
    table["misfit_rms_px"] = rms
    table["row_height"] = fit.x[0]
    ctx.write_table(table.map(lambda v: f"{v:.4e}" if isinstance(v, float) else v))
    return result


def _entries(P):
    return {f"P{i + 1}{j + 1}": float(P[i, j]) for i in range(3) for j in range(4)}


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "bondyfalat2000:table-5.2"]))
