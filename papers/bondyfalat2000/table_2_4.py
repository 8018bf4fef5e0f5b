"""Bondyfalat 2000, Part I ch. 2 §2.2.2, Table 2.4: intrinsic parameters from the (balanced) three-view Kruppa
system by a matrix method, under noise.

The thesis used the Mourrain–Trébuchet normal-form solver; the over-determined Macaulay null vector (§1.4,
ν = 6, 462 × 756) stands in for it. The noise model per row is ambiguous (spec §6.6, §8 erratum 17): rows
1e-5 … 1e-1 are read as relative Gaussian noise on the equation coefficients, the row 0.05 as 0.05-pixel
noise on the image points. The noise-0 row is exact (the §6.3 camera); every column of every other row is
held to the 95 % prediction band of our seeded repetitions (the thesis prints one realisation per row;
``REPEATS`` draws, also with ``--quick``, so the verdicts do not depend on the mode), r on a log scale.
"""

import numpy as np
import pandas as pd

from symnum.reproduce import Repetitions, item
from symnum.vision import trials

COEFFICIENT = [0.0, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1]
PIXEL = [0.05]
COLUMNS = ["alpha_u", "alpha_v", "theta", "u0", "v0", "r"]
REPEATS = 6
LABELS = {1e-5: "1e-5", 1e-4: "1e-4", 1e-3: "1e-3", 1e-2: "1e-2", 1e-1: "1e-1"}  # the printed "bruit"


@item("bondyfalat2000:table-2.4", kind="statistical", title="Table 2.4: intrinsics from Kruppa under noise")
def compute(ctx):
    coef = ctx.sweep(trials.kruppa_trial, {"noise": COEFFICIENT, "model": ["coefficient"]}, repeats=REPEATS)
    pix = ctx.sweep(trials.kruppa_trial, {"noise": PIXEL, "model": ["pixel"]}, repeats=REPEATS)
    frame = pd.concat([coef, pix], ignore_index=True)
    med = frame.groupby(["model", "noise"], sort=False).median(numeric_only=True).reset_index()
    ctx.write_table(med[["model", "noise", *COLUMNS, "valid", "err_alpha_u"]])
    row = {m: med[med.model == m].set_index("noise") for m in ("coefficient", "pixel")}
    c = row["coefficient"]
    zero = frame[(frame.model == "coefficient") & (frame.noise == 0.0)].iloc[0]
    out = {f"noise_0_{k}": float(zero[k]) for k in COLUMNS}
    for model, noise in [("coefficient", n) for n in COEFFICIENT[1:]] + [("pixel", n) for n in PIXEL]:
        runs = frame[(frame.model == model) & (frame.noise == noise)]
        label = LABELS.get(noise, f"{noise:g}")
        cameras = runs[runs["valid"].eq(True)]  # a complex K is no camera: it has no row of intrinsics
        out[f"noise_{label}"] = (
            Repetitions(cameras[COLUMNS[:5]].to_numpy(dtype=float)) if len(cameras) >= 2 else [np.nan] * 5
        )
        out[f"noise_{label}_r"] = Repetitions(runs["r"].to_numpy(dtype=float))
    return out | {
        "error_grows_with_noise": bool(
            c.loc[1e-5, "err_alpha_u"] < min(c.loc[1e-3, "err_alpha_u"], c.loc[1e-1, "err_alpha_u"])
        ),
        # a complex K (no camera) or α_u off by more than 5 %: the printed 1452.6 is 7.9 % off
        "breaks_down_at_1e-1": bool(c.loc[1e-1, "err_alpha_u"] > 0.05),
        "no_errors": bool((frame["error"].fillna("") == "").all()),
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "bondyfalat2000:table-2.4"]))
