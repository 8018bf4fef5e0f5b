"""JGEX-AG-231 (AlphaGeometry's JGEX problems, issue 15): every problem, every method, 60 s each.

The 231 problems of AlphaGeometry's ``jgex_ag_231.txt`` (shipped with symnum, ``ag:jgex``) are read by our
own reader of the AlphaGeometry language (:mod:`symnum.proving.alphageometry`), drawn from the
definitions' numeric sketches (the goal checked on each figure), translated into symnum statements fitted
to their figures and given to every method with 60 s of CPU (a worker killed at the budget); a false
variant of each (two goal points swapped, false on the figure) checks that no method proves a false
statement. One row per problem, a summary per method, the reason for each problem no algebraic method
proves. AlphaGeometry's published count (Trinh et al., Nature 2024: 228 of 231) is the baseline in
``expected.toml``; it is theirs, never shown as ours.

Quick mode (``--quick``, used by the test suite): a systematic sample — every 21st problem, 11 problems —
with Wu, Gröbner and the area method at 10 s. A sample cannot show that we prove at least AlphaGeometry's
228: in quick mode the count is the upper end of the 95 % Clopper–Pearson interval of the 231-problem
count given the sample (the check then says only that the published count is not above what the sample
allows, and fails when the sample proves too few). Full mode: every problem, every method, the counts
themselves (about 30 minutes of CPU on 2 cores).
"""

import json
import os

import pandas as pd

from symnum._io import atomic_write
from symnum.proving.alphageometry.corpus import load, prepare_all, run_ag
from symnum.proving.runner import METHODS
from symnum.reproduce import item, sample_count_bound

QUICK_STEP = 21
QUICK_METHODS = ("wu", "groebner", "area")
TIMEOUT, QUICK_TIMEOUT = 60.0, 10.0


def tables(rep, methods):
    """The problem table, the per-method summary and the unproved list as DataFrames."""
    rows = []
    for r in rep["statements"]:
        row = {"problem": r["problem"], "goal": r["text"].split(" ? ")[-1]}
        for m in methods:
            row[m] = f"{r['methods'][m]['status']} {r['methods'][m]['seconds']:.2f}s"
        row["proved by"] = " ".join(r["proved_by"]) or "-"
        row["branch"] = r.get("branch", {}).get("kind", "") or "not translated"
        rows.append(row)
    s = rep["summary"]
    keys = ("proved", "disproved", "unknown", "timeout", "error", "median_seconds", "median_proof_seconds",
            "max_seconds")  # fmt: skip
    summary = pd.DataFrame([{"method": m, **{k: round(s[m][k], 3) for k in keys}} for m in methods])
    unproved = pd.DataFrame(rep["unproved"], columns=["problem", "reason"])
    return pd.DataFrame(rows), summary, unproved


@item("ag:jgex", kind="statistical", title="JGEX-AG-231: proved per method vs AlphaGeometry's 228")
def compute(ctx):
    problems, defs = load("ag:jgex")
    chosen = problems[::QUICK_STEP] if ctx.quick else problems
    methods = QUICK_METHODS if ctx.quick else METHODS
    prepared = prepare_all(chosen, defs, rng=ctx.seed)
    every = prepared if not ctx.quick else prepare_all(problems, defs, rng=ctx.seed, branches=False)
    # Full mode: ~30 CPU minutes, one task per problem and method, so a pool of one worker per core
    # (run_ag gives the same report whatever the executor); a Dask scheduler takes precedence.
    workers = None if ctx.scheduler or ctx.quick else (os.cpu_count() or 1)
    rep = run_ag(prepared, methods, QUICK_TIMEOUT if ctx.quick else TIMEOUT, variants=True,
                 workers=workers, address=ctx.scheduler)  # fmt: skip
    problem_table, summary, unproved = tables(rep, methods)
    ctx.write_table(problem_table)
    ctx.write_table(summary, "summary")
    ctx.write_table(unproved, "unproved")
    ctx.outputs.append(
        str(atomic_write(ctx.out_dir / "jgex.json", json.dumps(rep, indent=1, ensure_ascii=False)))
    )
    proved_any = rep["summary"]["any"]["proved"]
    return {
        "problems_read": len(problems),
        "unsupported_constructions": sum(len(p.unsupported) for p in every),
        "goal_holds_on_figure": sum(p.translation is not None and p.goal_residual <= 1e-9 for p in every),
        "proved_by_some_method": sample_count_bound(proved_any, len(chosen), len(problems)),
        "false_variants_proved": sum(rep["variants"]["proved"].values()),
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "ag:jgex"]))
