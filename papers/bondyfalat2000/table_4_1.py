"""Bondyfalat 2000, Part III ch. 4 §4.1.1, Table 4.1: internal calibration (f, u_0, v_0) from the noisy images
of the 8 vertices of a rectangular parallelepiped by Algorithm 7 — linear estimate (r₁), joint refinement
(r₂), and r₃ the residual of the best box with the camera fixed at the true values.

The thesis's random box is not given: each task draws its own box (:func:`random_box`, image ≈ 110 px wide,
the thesis's "coordinates of the order of 100 pixels") with the true camera of the σ = 0 row. The σ = 0 row
is exact; every other printed row (one box, one noise draw) is held to the 95 % prediction band of our
``REPEATS`` seeded boxes (also with ``--quick``), the residuals on a log scale; r₂ ≤ r₁ and r₂ ≤ r₃ in every
trial, and the log-log slope of r₂ against σ (r₂ ≈ σ² χ²₅: 16 pixel coordinates − 11 parameters) per box
against the printed rows' slope.
"""

import numpy as np

from symnum.reproduce import Repetitions, item
from symnum.vision import camera, parallelepiped

SIGMAS = [0.0, 1e-4, 5e-4, 1e-3, 5e-3, 0.01, 0.05, 0.1, 0.5]
COLUMNS = ["f_linear", "u0_linear", "v0_linear", "r1", "f", "u0", "v0", "r2", "r3"]
REPEATS = 20
SLOPE_SIGMAS = [5e-3, 0.01, 0.05, 0.1, 0.5]  # where the printed r2 is not .0000


@item("bondyfalat2000:table-4.1", kind="statistical", title="Table 4.1: calibration from a box's 8 vertices")
def compute(ctx):
    frame = ctx.sweep(parallelepiped.box_trial, {"sigma": SIGMAS}, repeats=REPEATS)
    ok = frame["valid"].eq(True)  # a trial that raised has NaN here: not valid
    valid = frame[ok]
    med = valid.groupby("sigma").median(numeric_only=True)
    med["valid_fraction"] = ok.groupby(frame["sigma"]).mean()
    ctx.write_table(_formatted(med[COLUMNS + ["err_f_linear", "err_f", "std_f", "valid_fraction"]]))
    zero = med.loc[0.0]
    out = {
        "sigma_0_linear": [zero["f_linear"], zero["u0_linear"], zero["v0_linear"]],
        "sigma_0_nonlinear": [zero["f"], zero["u0"], zero["v0"]],
        "sigma_0_residuals": [zero["r1"], zero["r2"], zero["r3"]],
        # a relative slack of 1e-9: at σ = 0 both are rounding noise
        "r2_at_most_r1": bool((valid["r2"] <= valid["r1"] * (1 + 1e-9) + 1e-20).all()),
        "r2_at_most_r3": bool((valid["r2"] <= valid["r3"] * (1 + 1e-9) + 1e-20).all()),
        "r2_growth_slope": Repetitions(_slopes(frame)),
        "valid_up_to_0.1": bool(ok[frame["sigma"] <= 0.1].all()),
        "no_errors": bool((frame["error"].fillna("") == "").all()),
    }
    for s in SIGMAS[1:]:
        runs = valid[valid["sigma"] == s]  # a box without a real camera prints no row
        out[f"sigma_{s:g}_linear"] = Repetitions(runs[["f_linear", "u0_linear", "v0_linear"]].to_numpy(float))
        out[f"sigma_{s:g}_nonlinear"] = Repetitions(runs[["f", "u0", "v0"]].to_numpy(float))
        out[f"sigma_{s:g}_residuals"] = Repetitions(runs[["r1", "r2", "r3"]].to_numpy(float))
    figure(ctx, med)
    return out


def _slopes(frame):
    """Per repetition index, the log-log slope of r2 against σ over SLOPE_SIGMAS (each (σ, repetition) task
    draws its own box, so a slope spans several boxes where the thesis's spans one: a wider band)."""
    noisy = frame[frame["sigma"].isin(SLOPE_SIGMAS) & frame["valid"].eq(True)]
    by_rep = noisy.pivot_table(index="repeat", columns="sigma", values="r2").dropna()
    x = np.log(SLOPE_SIGMAS)
    return [
        float(np.polyfit(x, np.log(row[SLOPE_SIGMAS].to_numpy(float)), 1)[0]) for _, row in by_rep.iterrows()
    ]


def figure(ctx, med):
    """Fig. 4.2 analogue ("ajustement du cube pour différents bruits"): one box's noisy vertices and the
    fitted box at σ = 0.1 and 0.5, and the median relative focal error against σ."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8), layout="constrained")
    rng = np.random.default_rng(ctx.seed)
    box = parallelepiped.random_box(rng)
    clean = parallelepiped.project_box(
        parallelepiped.square_pixel_matrix(*parallelepiped.TRUE_INTRINSICS), *box
    )
    for ax, sigma in zip(axes[:2], (0.1, 0.5), strict=True):
        noisy = camera.add_noise(clean, sigma, rng)
        cal = parallelepiped.calibrate_box(noisy)
        _draw_box(ax, clean, "k", "true box")
        if cal.mask:
            fitted = parallelepiped.project_box(cal.matrix(), cal.R, cal.centre, cal.dims)
            _draw_box(ax, fitted, "C3", f"fitted (f = {float(cal.f):.1f})")
        ax.plot(*noisy.T, "o", ms=4, color="C0", label="noisy vertices")
        ax.set(title=f"σ = {sigma} px, r₂ = {float(cal.r2):.3g}", aspect="equal", xlabel="u", ylabel="v")
        ax.invert_yaxis()
        ax.legend(fontsize=7)
    noisy = med.loc[med.index > 0]
    axes[2].loglog(noisy.index, noisy["err_f_linear"], "s-", label="linear (r₁)")
    axes[2].loglog(noisy.index, noisy["err_f"], "o-", label="refined (r₂)")
    axes[2].set(xlabel="σ (px)", ylabel="median |f − f₀| / f₀", title="focal error")
    axes[2].legend()
    return ctx.save_figure(fig)


def _draw_box(ax, pixels, color, label):
    for i, (a, b) in enumerate(parallelepiped.EDGES.reshape(-1, 2)):
        ax.plot(*pixels[[a, b]].T, "-", color=color, lw=1, label=label if i == 0 else None)


def _formatted(med):
    """The thesis's layout: 4 decimals for f, u0, v0; 4 significant digits for residuals and errors."""
    table = med.reset_index()
    for col in table.columns[1:]:
        fmt = "{:.4f}" if col in COLUMNS and not col.startswith("r") else "{:.4g}"
        table[col] = table[col].map(fmt.format)
    return table


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "bondyfalat2000:table-4.1"]))
