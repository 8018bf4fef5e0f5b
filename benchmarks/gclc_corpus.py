"""Benchmark: GCLC's 104-theorem prover collection, every method with 10 s each, against GCLC's own counts.

Run ``OPENBLAS_NUM_THREADS=1 python benchmarks/gclc_corpus.py [--timeout 10] [--methods wu,area]
[--json out.json] [--limit N]``. Prints, per method, the theorems proved, not proved, timed out, the
median and maximum time per theorem and the median time of a proof, beside GCLC's figures measured on a
machine like ours (issue 10: Release build, 10 s per method; GCLC is not installed here, so its printed
counts are the baseline) and the issue's targets; then the theorems no method proves, with the reason.
"""

import argparse
import json
import sys
from pathlib import Path

from symnum._io import atomic_write
from symnum.proving.gclc import read_collection
from symnum.proving.gclc_report import format_row, header, run_gclc
from symnum.proving.runner import METHODS

COLLECTION = "gclc:GoranPredovicCollection"
#: GCLC on this collection (issue 10): theorems proved per method, median proof time
GCLC = {"any": 86, "wu": 84, "groebner": 43, "area": 32, "median_proof_seconds": 0.01}
TARGETS = {"any": 98, "wu": 84, "groebner": 60, "area": 40, "median_proof_seconds": 0.5}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timeout", type=float, default=10.0)
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--json", help="write the full report (rows per conjecture and per theorem)")
    ap.add_argument("--limit", type=int, help="only the first N files (a smoke run)")
    ap.add_argument("--dir", default=COLLECTION, help="a folder or a corpus name (default %(default)s)")
    args = ap.parse_args(argv)
    methods = tuple(args.methods.split(","))
    theorems = read_collection(args.dir)[: args.limit]
    print(header(methods))
    report = run_gclc(
        theorems, methods, args.timeout, progress=lambda r: print(format_row(r, methods), flush=True)
    )
    s = report["summary"]
    n = len(theorems)
    print(f"\n{n} theorems, {len(report['statements'])} conjectures, {args.timeout:g} s per method")
    print(f"{'method':10s} {'proved':>6s} {'GCLC':>5s} {'target':>6s} {'not proved':>10s} {'timeout':>7s} "
          f"{'median s':>9s} {'median proof s':>14s} {'max s':>7s}")  # fmt: skip
    for m in methods:
        r = s[m]
        base = (
            f"{m:10s} {r['proved']:6d} {GCLC.get(m, '-'):>5} {TARGETS.get(m, '-'):>6} {r['not_proved']:10d}"
        )
        times = f"{r['median_seconds']:9.3f} {r['median_proof_seconds']:14.3f} {r['max_seconds']:7.2f}"
        print(f"{base} {r['timeout']:7d} {times}")
    print(f"{'any':10s} {s['any']['proved']:6d} {GCLC['any']:>5} {TARGETS['any']:>6}")
    fastest = min(
        (m for m in methods if s[m]["proved"]), key=lambda m: s[m]["median_proof_seconds"], default=None
    )
    if fastest:
        ours, theirs = s[fastest]["median_proof_seconds"], GCLC["median_proof_seconds"]
        print(f"fastest method: {fastest}, median proof {ours:.3f} s (GCLC {theirs} s: "
              f"ratio {ours / theirs:.0f}x; target ≤ {TARGETS['median_proof_seconds']} s)")  # fmt: skip
    for u in report["unproved"]:
        print(f"  not proved: {Path(u['path']).stem}: {u['reason']}")
    if args.json:
        atomic_write(args.json, json.dumps(report, indent=1, ensure_ascii=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
