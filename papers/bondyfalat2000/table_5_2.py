"""Bondyfalat 2000, Part II ch. 5 §5.1.2, Table 5.2: the first camera of the "mire" calibrated by the
multi-camera Grassmann–Cayley method (MAPLE: every step an SVD), for Gaussian pixel noise σ = 0 … 2.

The thesis prints camera 1 ("th", P[3,4] = 1) and the image points 1–5 and 126–128 of each photograph
(§5.1.1); the rest of the scene is reconstructed [REC] from them: face 1 has the map's columns (X = 10,
45, …, 240, minus 10: point 1 is the origin of "th"), face 2's placement (its X, the offset of its Z, the
height of row 7, rows equally spaced) is fitted to points 126–128 through "th", and cameras 2 and 3 are
poses with the intrinsics of "th" fitted to their eight printed points. The synthetic photographs are
then exact projections plus noise, so σ = 0 must return "th" (to 1e-10), and the noisy rows are compared
with the printed ones in order of magnitude (one realisation per σ, as printed; ours reflected Z → −Z
like the printed rows, spec §3.2 (b)). The LM-refined estimate (our addition; the thesis's C++
refinement prints no numbers) is reported beside it with its error slope in σ.
"""

from pathlib import Path

import numpy as np
import pandas as pd
from scipy.linalg import rq
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from symnum.reproduce import item, load_expected
from symnum.vision import gc_calibrate as gcc

SIGMAS = [0.0, 1e-4, 5e-4, 1e-3, 5e-3, 0.01, 0.05, 0.1, 0.5, 1.0, 1.5, 2.0]
SHOWN = [1, 2, 3, 4, 5, 126, 127, 128]  # the printed (non-elided) points of mire.*.data
FACE1_X = np.array([10, 45, 75, 110, 140, 175, 205, 240], dtype=float)  # spec §3.1 [REC], map X of face 1
FACE2_Z = np.array([54.5, 89.5, 119.5, 154.5, 184.5, 219.5, 249.5, 284.5])  # map Z of face 2
REFLECT = np.diag([1.0, 1.0, -1.0, 1.0])  # Z -> -Z: the printed noisy rows' frame (spec §3.2 (b))


def printed():
    values = load_expected(Path(__file__).with_name("expected.toml"))["items"]["table-5.2"]
    return {
        c.name: np.array(c.expected, dtype=float)
        for c in values.checks
        if not isinstance(c.expected, (str, bool))
    }


def scene_points(x2, y7, z0):
    """The 128 points (thesis frame, origin at point 1): face 1 in Z = 0, face 2 in X = x2."""
    rows = y7 * np.arange(8) / 7
    face1 = [(FACE1_X[c] - 10, rows[r], 0.0) for r in range(8) for c in range(8)]
    face2 = [(x2, rows[r], -(FACE2_Z[c] - z0)) for r in range(8) for c in range(8)]
    return np.array(face1 + face2)


def project(P, X):
    h = np.concatenate([X, np.ones((len(X), 1))], axis=1) @ P.T
    return h[:, :2] / h[:, 2:3]


def fit_face2(th, pix):
    def residual(p):
        return (project(th, scene_points(*p)[[125, 126, 127]]) - pix[5:]).ravel()

    return least_squares(residual, [275.0, 230.0, 10.0], method="lm").x


def fit_pose(A, X, pix):
    """Camera A [R | t] through the 8 printed points (multi-start LM)."""

    def camera(p):
        return A @ np.hstack([Rotation.from_rotvec(p[:3]).as_matrix(), p[3:, None]])

    def residual(p):
        return (project(camera(p), X) - pix).ravel()

    rng = np.random.default_rng(0)
    starts = [
        np.concatenate([rng.normal(size=3) * 2, rng.normal(size=3) * 1000 + [0, 0, 2000]]) for _ in range(8)
    ]
    best = min((least_squares(residual, s, method="lm") for s in starts), key=lambda f: f.cost)
    return camera(best.x)


def thesis_scene(values):
    th = values["P_th"]
    x2, y7, z0 = fit_face2(th, values["camera1_points"])
    X = scene_points(x2, y7, z0)
    A, _ = rq(th[:, :3])
    A = A @ np.diag(np.sign(np.diag(A)))
    A = A / A[2, 2]
    idx = [i - 1 for i in SHOWN]
    cams = [th] + [fit_pose(A, X[idx], values[f"camera{k}_points"]) for k in (2, 3)]
    return X, gcc.normalize_camera(np.array(cams))


def mismatched(ours, printed_row, rtol=1e-3):
    bad = np.abs(ours - printed_row) > rtol * np.abs(printed_row)
    return " ".join(f"P[{i + 1},{j + 1}]" for i, j in zip(*np.nonzero(bad), strict=True))


@item("bondyfalat2000:table-5.2", kind="statistical", title="Table 5.2: multi-camera calibration under noise")
def compute(ctx):
    values = printed()
    X, cams = thesis_scene(values)
    rows, ours, rel = [], {}, {}
    for sigma in SIGMAS:
        scene = gcc.mire_scene(sigma, rng=ctx.seed, points=X, cameras=cams)
        fit = gcc.calibrate(scene, refine=sigma >= 0.01 if ctx.quick else sigma > 0)
        if sigma == 0:
            exact = gcc.relative_error(fit.P_linear, scene.cameras)
            zero = fit.P_linear
        ours[sigma] = fit.P_linear[0] @ REFLECT
        rel[sigma] = (gcc.relative_error(fit.P_linear, cams)[0], gcc.relative_error(fit.P, cams)[0])
        for label, P in (("printed", values[f"P_sigma_{sigma:g}"]), ("ours (SVD)", ours[sigma])):
            rows.append({"sigma": sigma, "source": label, **_entries(P)})
        rows.append({"sigma": sigma, "source": "ours (LM)", **_entries(fit.P[0] @ REFLECT)})
    table = pd.DataFrame(rows)
    table["rel_error_svd"] = [
        rel[s][0] if src != "printed" else np.nan for s, src in zip(table.sigma, table.source, strict=True)
    ]
    table["rel_error_lm"] = [
        rel[s][1] if src != "printed" else np.nan for s, src in zip(table.sigma, table.source, strict=True)
    ]
    ctx.write_table(table.map(lambda v: f"{v:.4e}" if isinstance(v, float) else v))
    noisy = [s for s in SIGMAS if s >= 0.01]
    slope = np.polyfit(np.log(noisy), np.log([rel[s][1] for s in noisy]), 1)[0]
    seen = [i - 1 for i in SHOWN]
    result = {
        "P_th": zero[0].tolist(),
        "camera1_points": project(zero[0], X[seen]).tolist(),
        "camera2_points": project(zero[1], X[seen]).tolist(),
        "camera3_points": project(zero[2], X[seen]).tolist(),
        "exact_at_zero": bool(exact.max() < 1e-10),
        "sigma0_mismatched_entries": mismatched(zero[0] @ REFLECT, values["P_sigma_0"]),
        "refined_growth_slope": float(slope),
    }
    result.update({f"P_sigma_{s:g}": ours[s].tolist() for s in SIGMAS})
    return result


def _entries(P):
    return {f"P{i + 1}{j + 1}": float(P[i, j]) for i in range(3) for j in range(4)}


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "bondyfalat2000:table-5.2"]))
