"""Richard 2011 ch. 3 §4, Fig. 3.3 (a)–(b): mean error of Algorithm 3 (GA) and Algorithm 4 (Schur).

For n = 2..15 and precision 10^-p, p = 1..4: 500 rotations (Haar), the digit noise model of spec §9.1,
criterion 2 on 500 positive unit vectors, GA with β = 15° and tol(p). Statistical: every printed mean is
held to the 95 % confidence band of our mean over the rotations; the generator and the noise law are
under-specified in the thesis (spec §9.5) and ours give larger errors (ERRATA.md), so the rows are known
differences, and the trends (error growing with n; Schur better from n = 6) are checked.
"""

import numpy as np

from symnum.reproduce import Repetitions, item
from symnum.rotations.experiments import ga_schur_task

DIMENSIONS = list(range(2, 16))
PRECISIONS = [4, 3, 2, 1]


def fig_3_3_frame(ctx):
    """The sweep: one task per (n, p) cell, each with its own seeded generator."""
    count = ctx.repeats(500, 60)
    return ctx.sweep(ga_schur_task, {"n": DIMENSIONS, "p": PRECISIONS, "count": [count], "vectors": [count]})


def tables(frame, values=("ga", "schur")):
    return [frame.pivot(index="p", columns="n", values=v).loc[PRECISIONS] for v in values]


@item("richard2011:fig-3.3", kind="statistical", title="mean error of Alg. 3 (GA) and Alg. 4 (Schur)")
def compute(ctx):
    frame = fig_3_3_frame(ctx)
    ga, schur = tables(frame)
    ga_std, schur_std = tables(frame, ("ga_std", "schur_std"))
    count = ctx.repeats(500, 60)
    for name, table in (("ga", ga), ("schur", schur)):
        out = table.copy()
        out.insert(0, "precision", [f"1e-{p}" for p in out.index])
        ctx.write_table(out, suffix=name)
    growth = [float(np.corrcoef(DIMENSIONS, ga.loc[p].to_numpy())[0, 1]) for p in (4, 3, 2)]
    means = {
        f"{name}_p{p}": Repetitions.from_summary(mean.loc[p].to_numpy(), std.loc[p].to_numpy(), count)
        for name, mean, std in (("ga", ga, ga_std), ("schur", schur, schur_std))
        for p in PRECISIONS
    }
    return means | {
        "ga_grows_with_n": bool(min(growth) > 0.8),
        "schur_better_from_n_6_at_p3": bool((schur.loc[3, 6:] < ga.loc[3, 6:]).all()),
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "richard2011:fig-3.3"]))
