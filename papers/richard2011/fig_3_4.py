"""Richard 2011 ch. 3 §4, Fig. 3.4: the Fig. 3.3 errors against n, one panel per precision, with fitted
lines for both algorithms. The figure prints no number (its points are Fig. 3.3's, compared there):
the fitted slopes are positive (the error grows with n, linearly for p = 2..4)."""

import numpy as np

from symnum.reproduce import item
from symnum.rotations.experiments import ga_schur_task

DIMENSIONS = list(range(2, 16))
PRECISIONS = [1, 2, 3, 4]


@item("richard2011:fig-3.4", kind="statistical", title="error against dimension, fitted lines (GA, Schur)")
def compute(ctx):
    count = ctx.repeats(500, 60)
    frame = ctx.sweep(ga_schur_task, {"n": DIMENSIONS, "p": PRECISIONS, "count": [count], "vectors": [count]})
    slopes = {}
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 4, figsize=(16, 3.6))
    for ax, p in zip(axes, PRECISIONS, strict=True):
        rows = frame[frame.p == p].sort_values("n")
        for method, color in (("ga", "C0"), ("schur", "C3")):
            y = rows[method].to_numpy()
            slope, icpt = np.polyfit(rows.n, y, 1)
            slopes[f"{method}_p{p}"] = float(slope)
            ax.plot(rows.n, y, "o", color=color, label=method)
            ax.plot(rows.n, slope * rows.n + icpt, "-", color=color, lw=0.8)
        ax.set(title=f"precision 1e-{p}", xlabel="n", ylabel="mean error")
        ax.legend()
    ctx.save_figure(fig)
    positive = all(slopes[f"{m}_p{p}"] > 0 for m in ("ga", "schur") for p in (2, 3, 4))
    return {"slopes_positive_p2_to_p4": positive}


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "richard2011:fig-3.4"]))
