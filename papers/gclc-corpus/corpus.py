"""GCLC's prover collection (issue 10): every theorem of the GoranPredovicCollection, every method, 10 s each.

The 104 files of GCLC's ``samples_prover/GoranPredovicCollection`` (shipped with symnum,
:mod:`symnum.proving.corpora`) are read by our own reader
(:mod:`symnum.proving.gclc`) and each conjecture is given to every method with a 10 s budget (a worker
process killed at the deadline). One row per theorem (a file is proved by a method when all its
conjectures are), a summary per method, and the reason for each theorem no method proves. GCLC's own
counts (issue 10) are the baseline in ``expected.toml``.

Quick mode (``--quick``, used by the test suite): a systematic sample — every 13th file, 8 files — with
Wu, Gröbner and the area method. A sample cannot show that we prove at least as many as GCLC: in quick mode
each count is the upper end of the 95 % Clopper–Pearson interval of the 104-file count given the sample
(the check then says only that GCLC's count is not above what the sample allows, and fails when the sample
proves too few). Full mode: every file, every method, the counts themselves (about 15 minutes on one core).
"""

import json
from pathlib import Path

import pandas as pd

from symnum._io import atomic_write
from symnum.proving.gclc import read_collection
from symnum.proving.gclc_report import run_gclc
from symnum.proving.runner import METHODS
from symnum.reproduce import item, sample_count_bound

COLLECTION = "gclc:GoranPredovicCollection"
QUICK_STEP = 13
QUICK_METHODS = ("wu", "groebner", "area")
TIMEOUT = 10.0


def tables(report, methods):
    """The theorem table, the per-method summary and the unproved list as DataFrames."""
    rows = []
    for t in report["theorems"]:
        row = {"file": Path(t["path"]).stem, "theorem": t["name"]}
        for m in methods:
            row[m] = f"{t['methods'][m]['status']} {t['methods'][m]['seconds']:.2f}s"
        row["proved by"] = " ".join(t["proved_by"]) or "-"
        rows.append(row)
    s = report["summary"]
    keys = ("proved", "disproved", "unknown", "timeout", "error", "median_seconds", "median_proof_seconds",
            "max_seconds")  # fmt: skip
    summary = pd.DataFrame([{"method": m, **{k: round(s[m][k], 3) for k in keys}} for m in methods])
    unproved = pd.DataFrame(
        [{"file": Path(u["path"]).stem, "reason": u["reason"]} for u in report["unproved"]],
        columns=["file", "reason"],
    )
    return pd.DataFrame(rows), summary, unproved


@item("gclc:corpus", kind="statistical", title="GCLC's 104-theorem collection: proved per method vs GCLC")
def compute(ctx):
    theorems = read_collection(COLLECTION)
    chosen = theorems[::QUICK_STEP] if ctx.quick else theorems
    methods = QUICK_METHODS if ctx.quick else METHODS
    report = run_gclc(chosen, methods, TIMEOUT)
    theorem_table, summary, unproved = tables(report, methods)
    ctx.write_table(theorem_table)
    ctx.write_table(summary, "summary")
    ctx.write_table(unproved, "unproved")
    ctx.outputs.append(
        str(atomic_write(ctx.out_dir / "corpus.json", json.dumps(report, indent=1, ensure_ascii=False)))
    )
    s = report["summary"]

    def count(key):
        return sample_count_bound(s[key]["proved"], len(chosen), len(theorems))

    return {
        "files_read": len(theorems),
        "unsupported_constructs": sum(len(t.unsupported) for t in theorems),
        "proved_by_some_method": count("any"),
        "wu_proved": count("wu"),
        "groebner_proved": count("groebner"),
        "area_proved": count("area"),
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "gclc:corpus"]))
