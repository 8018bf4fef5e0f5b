"""Richard 2011 ch. 3 §4, Fig. 3.2: for n = 4, 6, 8 and p = 2, 3 (and n = 4, p = 4), the smallest β
minimising the GA error, the minimiser of the degree-2 fit and the associated error. Statistical: each
associated error (a mean over the rotations) is held to the 95 % confidence band of our mean, the β values
to our β grid's resolution, and the trend (the optimum decreasing with the precision) is checked; the
generator and noise model are under-specified (spec §9.1, §9.5), our optima differ (ERRATA.md)."""

import numpy as np
import pandas as pd

from symnum.reproduce import Repetitions, item
from symnum.rotations.experiments import beta_cell_task, beta_optimum

ROWS = [(4, 2), (4, 3), (4, 4), (6, 2), (6, 3), (8, 2), (8, 3)]
BETAS = [0, 2, 4, 6, 8, 10, 12, 15, 20, 25, 30, 36, 44, 52]


@item("richard2011:fig-3.2", kind="statistical", title="optimal beta per dimension and precision")
def compute(ctx):
    count = ctx.repeats(500, 60)
    grid = {"cell": ROWS, "betas": [tuple(BETAS)], "count": [count], "vectors": [count]}
    frame = ctx.sweep(beta_cell_task, grid)
    table = []
    for r in frame.itertuples():
        n, p = r.cell
        curve = np.array([getattr(r, f"beta_{b:g}") for b in BETAS])
        best, fitted, err = beta_optimum(BETAS, curve)
        std = getattr(r, f"beta_{best:g}_std")
        table.append(
            {"n": n, "precision": 10.0**-p, "beta_best": best, "beta_fit": fitted, "error": err, "std": std}
        )
    table = pd.DataFrame(table)
    ctx.write_table(table)
    by = {(int(t.n), round(-np.log10(t.precision))): t for t in table.itertuples()}
    return {
        "errors": Repetitions.from_summary([by[k].error for k in ROWS], [by[k].std for k in ROWS], count),
        "beta_best": [float(by[k].beta_best) for k in ROWS],
        "beta_fit": [float(by[k].beta_fit) for k in ROWS],
        "beta_best_decreases_with_precision": bool(
            all(by[(n, 2)].beta_best >= by[(n, 3)].beta_best for n in (4, 6, 8))
            and by[(4, 3)].beta_best >= by[(4, 4)].beta_best
        ),
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "richard2011:fig-3.2"]))
