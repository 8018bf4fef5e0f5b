"""Bondyfalat 2000, Part III ch. 4 §4.1.1, Table 4.1: internal calibration (f, u_0, v_0) from the noisy images
of the 8 vertices of a rectangular parallelepiped by Algorithm 7 — linear estimate (r₁), joint refinement
(r₂), and r₃ the residual of the best box with the camera fixed at the true values.

The thesis's random box is not given: each task draws its own box (:func:`random_box`, image ≈ 110 px wide,
the thesis's "coordinates of the order of 100 pixels") with the true camera of the σ = 0 row, so the
comparison is statistical (medians over seeded repetitions): exact at σ = 0, r₂ ≤ r₁ and r₂ ≤ r₃ in every
trial, r₂ growing as σ² (16 pixel coordinates − 11 parameters: r₂ ≈ σ² χ²₅), the residuals and the relative
focal error of the same order as the printed ones at σ ≥ 0.01. Below σ = 0.01 the thesis's single box is
about ten times more sensitive in f than our median box (see the table); that is not checked.
"""

import numpy as np

from symnum.reproduce import item
from symnum.vision import camera, parallelepiped

SIGMAS = [0.0, 1e-4, 5e-4, 1e-3, 5e-3, 0.01, 0.05, 0.1, 0.5]
COLUMNS = ["f_linear", "u0_linear", "v0_linear", "r1", "f", "u0", "v0", "r2", "r3"]


@item("bondyfalat2000:table-4.1", kind="statistical", title="Table 4.1: calibration from a box's 8 vertices")
def compute(ctx):
    frame = ctx.sweep(parallelepiped.box_trial, {"sigma": SIGMAS}, repeats=ctx.repeats(20, 6))
    ok = frame["valid"].eq(True)  # a trial that raised has NaN here: not valid
    valid = frame[ok]
    med = valid.groupby("sigma").median(numeric_only=True)
    med["valid_fraction"] = ok.groupby(frame["sigma"]).mean()
    ctx.write_table(_formatted(med[COLUMNS + ["err_f_linear", "err_f", "std_f", "valid_fraction"]]))
    noisy = med.loc[[s for s in SIGMAS if s >= 5e-3]]
    slope = np.polyfit(np.log(noisy.index), np.log(noisy["r2"]), 1)[0]
    zero = med.loc[0.0]
    out = {
        "sigma_0_linear": [zero["f_linear"], zero["u0_linear"], zero["v0_linear"]],
        "sigma_0_nonlinear": [zero["f"], zero["u0"], zero["v0"]],
        "sigma_0_residuals": [zero["r1"], zero["r2"], zero["r3"]],
        # a relative slack of 1e-9: at σ = 0 both are rounding noise
        "r2_at_most_r1": bool((valid["r2"] <= valid["r1"] * (1 + 1e-9) + 1e-20).all()),
        "r2_at_most_r3": bool((valid["r2"] <= valid["r3"] * (1 + 1e-9) + 1e-20).all()),
        "r2_growth_slope": float(slope),
        "valid_up_to_0.1": bool(ok[frame["sigma"] <= 0.1].all()),
        "no_errors": bool((frame["error"].fillna("") == "").all()),
    }
    for s in (0.05, 0.1, 0.5):
        out[f"r2_{s:g}"], out[f"r3_{s:g}"] = float(med.loc[s, "r2"]), float(med.loc[s, "r3"])
    for s in (0.05, 0.1):
        out[f"r1_{s:g}"] = float(med.loc[s, "r1"])
    for s in (0.01, 0.05, 0.1, 0.5):
        out[f"err_f_{s:g}"] = float(med.loc[s, "err_f"])
    figure(ctx, med)
    return out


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
        if cal.valid:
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
