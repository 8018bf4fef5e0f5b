"""Benchmark: JGEX-AG-231 (AlphaGeometry's JGEX problems), every method at 60 s of CPU per problem.

Run ``OPENBLAS_NUM_THREADS=1 python benchmarks/alphageometry.py [--timeout 60] [--workers 2]
[--methods wu,groebner,area,binomial,numeric] [--variants] [--limit N] [--only NAME ...] [--json out.json]``.

Prints one row per problem, then per method the problems proved, not proved, timed out, the median and
maximum CPU time per problem and the median time of a proof, beside AlphaGeometry's published count
(Trinh et al., Nature 2024: 228 of 231, with its language model and deductive engine) and the issue's
targets (issue 15: ≥ 225 by some algebraic method, Wu ≥ 200, median Wu proof ≤ 0.5 s, the whole run
≤ 30 min on 2 cores). The run's wall time and its CPU time (the sum of the methods' CPU seconds, over 2
for "2 cores") are both printed: on a shared machine the wall time says little, the CPU time is the
figure to compare. Every problem no algebraic method proves is listed with its reason; with
``--variants`` the false variants (two goal points swapped, false on the figure) are run too and the
number a method proved is printed (it must be 0).
"""

import argparse
import json
import sys
import time

from symnum._io import atomic_write
from symnum.proving.alphageometry.corpus import format_row, header, load, prepare_all, run_ag
from symnum.proving.runner import METHODS

#: published (Trinh et al., Nature 2024, JGEX-AG-231): problems AlphaGeometry proves
PUBLISHED = {"any": 228}
#: issue 15's targets
TARGETS = {"any": 225, "wu": 200, "median_wu_proof_seconds": 0.5, "run_minutes_2_cores": 30}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timeout", type=float, default=60.0, help="CPU seconds per problem and method")
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--workers", type=int, default=2, help="worker processes (default 2; 0: one at a time)")
    ap.add_argument("--variants", action="store_true", help="also run the false variants")
    ap.add_argument("--limit", type=int, help="only the first N problems (a smoke run)")
    ap.add_argument("--only", nargs="+", metavar="NAME", help="only these problems")
    ap.add_argument("--file", default="ag:jgex", help="a problem file or a corpus name (default %(default)s)")
    ap.add_argument("--json", help="write the full report")
    args = ap.parse_args(argv)
    methods = tuple(args.methods.split(","))
    problems, defs = load(args.file, only=args.only)
    problems = problems[: args.limit]
    start = time.perf_counter()
    prepared = prepare_all(problems, defs)
    print(header(methods))
    rep = run_ag(prepared, methods, args.timeout, variants=args.variants, workers=args.workers or None,
                 progress=lambda r: print(format_row(r, methods), flush=True))  # fmt: skip
    wall = time.perf_counter() - start
    cpu = sum(c["seconds"] for r in rep["statements"] for c in r["methods"].values())
    cpu += sum(
        c["seconds"] for r in rep.get("variants", {}).get("statements", []) for c in r["methods"].values()
    )
    s, p = rep["summary"], rep["problems"]
    print(f"\n{len(problems)} problems, {args.timeout:g} s of CPU per problem and method")
    print(f"read {p['read']}, translated {p['translated']}, goal holds on the figure "
          f"{p['goal_holds_on_figure']}, modelled on the figure's component {p['figure_component']}, "
          f"answers against the figure {p['figure_conflicts']}")  # fmt: skip
    unsupported = ", ".join(f"{k} ({v})" for k, v in sorted(rep["unsupported"].items())) or "none"
    print(f"unsupported constructions and goals: {unsupported}")
    print(f"{'method':10s} {'proved':>6s} {'target':>6s} {'not proved':>10s} {'timeout':>7s} "
          f"{'median s':>9s} {'median proof s':>14s} {'max s':>7s}")  # fmt: skip
    for m in methods:
        r = s[m]
        times = f"{r['median_seconds']:9.3f} {r['median_proof_seconds']:14.3f} {r['max_seconds']:7.2f}"
        counts = f"{r['proved']:6d} {TARGETS.get(m, '-'):>6} {r['not_proved']:10d} {r['timeout']:7d}"
        print(f"{m:10s} {counts} {times}")
    print(f"{'any':10s} {s['any']['proved']:6d} {TARGETS['any']:>6}   (AlphaGeometry, published: "
          f"{PUBLISHED['any']} of 231)")  # fmt: skip
    if "wu" in methods:
        median = s["wu"]["median_proof_seconds"]
        print(f"median Wu proof {median:.3f} s (target ≤ {TARGETS['median_wu_proof_seconds']} s)")
    print(f"whole run: {wall / 60:.1f} min wall with {args.workers or 1} worker(s); CPU {cpu / 60:.1f} min, "
          f"{cpu / 120:.1f} min on 2 cores (target ≤ {TARGETS['run_minutes_2_cores']} min)")  # fmt: skip
    if args.variants:
        v = rep["variants"]
        print(
            f"false variants: {v['count']}; proved: " + ", ".join(f"{m} {n}" for m, n in v["proved"].items())
        )
    for u in rep["unproved"]:
        print(f"  not proved: {u['problem']}: {u['reason'][:400]}")
    if args.json:
        atomic_write(args.json, json.dumps(rep, indent=1, ensure_ascii=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
