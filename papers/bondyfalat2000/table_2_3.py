"""Bondyfalat 2000, Part I ch. 2 §2.2.2, Table 2.3: least-squares solutions of the noise-free Kruppa system
by a general-purpose optimiser from three starting points, against the matrix method.

The MATLAB routine and the thesis's F's are unknown: three noise-free synthetic views of the calibration
target with the §6.3 camera stand in, and ``scipy.optimize.minimize`` (BFGS, default tolerances) on the raw
(unbalanced) system stands in for MATLAB. As in the thesis it stops far from the true K from every start
(qualitative: spec §9.2 check 11), while the Macaulay null vector recovers it. Levenberg–Marquardt with tight
tolerances is listed too: it reaches K from the two printed starts near the solution.
"""

import numpy as np
import pandas as pd

from symnum.reproduce import item
from symnum.vision import camera, epipolar, kruppa

STARTS = [[0, 0, 0, 0, 0], [1e6, 3e6, 5e4, 260, 200], [1.8e6, 3.9e6, 5.1e4, 260, 200]]


def noise_free_system():
    P, _, _ = camera.synthetic_views(3)
    Fs = [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in ((0, 1), (0, 2), (1, 2))]
    return kruppa.three_view_system(*Fs)


def _row(label, method, K, sumsq):
    cam = camera.intrinsics_from_K(K)
    values = ["*" if not cam.mask else f"{float(v):.4g}" for v in cam.as_tuple()]
    return [label, method, f"{sumsq:.3g}", *values]


@item(
    "bondyfalat2000:table-2.3",
    kind="qualitative",
    title="Table 2.3: local least squares on the Kruppa system",
)
def compute(ctx):
    raw = noise_free_system()
    truth = np.array(camera.THESIS_K)
    true_sumsq = float(np.sum(raw.values(truth) ** 2))
    rows, fails, lm_reach = [], [], []
    for start in STARTS:
        K, sumsq = kruppa.solve_local(raw, start, method="bfgs")
        fails.append(bool(sumsq > 1e3 * max(true_sumsq, 1e-30) and np.abs(K / truth - 1).max() > 1e-3))
        rows.append(_row(str(start), "BFGS (MATLAB stand-in)", K, sumsq))
        K, sumsq = kruppa.solve_local(raw, start, method="lm")
        lm_reach.append(bool(np.abs(K / truth - 1).max() < 1e-6))
        rows.append(_row(str(start), "Levenberg-Marquardt", K, sumsq))
    sol = kruppa.solve_macaulay(kruppa.balance(raw))
    rows.append(
        _row("-", "Macaulay null vector (matrix method)", sol.K, float(np.sum(raw.values(sol.K) ** 2)))
    )
    rows.append(_row("solution theorique", "-", truth, true_sumsq))
    ctx.write_table(
        pd.DataFrame(rows, columns=["start", "method", "SumSqr", "alpha_u", "alpha_v", "theta", "u0", "v0"])
    )
    cam = camera.intrinsics_from_K(sol.K)
    # Table 2.3's footnote prints K (camera.THESIS_K); decoded here, by symnum, into the printed row
    printed_K = camera.intrinsics_from_K(camera.K_from_vector(camera.THESIS_K))
    return {
        "theoretical": np.array(printed_K.as_tuple(), dtype=float),
        "optimiser_fails_from_every_start": bool(all(fails)),
        "matrix_method_recovers_K": bool(np.abs(sol.K / truth - 1).max() < 1e-4),
        "matrix_method_intrinsics": np.array(cam.as_tuple(), dtype=float),
        "true_K_residual_small": bool(true_sumsq < 1e-12),
        "lm_reaches_K_from_printed_starts": bool(all(lm_reach[1:])),
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "bondyfalat2000:table-2.3"]))
