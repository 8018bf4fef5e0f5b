"""Benchmark: the area and binomial methods of this tree against an older checkout, in one run.

Run ``OPENBLAS_NUM_THREADS=1 python benchmarks/area_binomial.py --baseline DIR [--timeout 10]
[--corpus gclc|shipped|both]``, DIR a checkout of symnum before the exact engine (issue 14). Each tree
runs in its own subprocess (``PYTHONPATH`` set to it) over GCLC's 104-theorem collection and/or the
shipped corpus, every statement in-process with a CPU-time budget (``ITIMER_PROF``); prints per method
and corpus the statements proved, disproved and timed out in both trees, the median CPU seconds, the
median of the per-statement ratios (baseline / ours, over the statements both trees prove or
disprove) and every status that changed. A statement faster than ``MIN_SECONDS`` is repeated and its
mean time taken (the CPU clock is coarse).
"""

import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import time
from pathlib import Path

#: a statement faster than this is repeated (up to MAX_RUNS times) and its mean time reported
MIN_SECONDS, MAX_RUNS = 0.05, 50


class _Budget(Exception):
    pass


def _alarm(signum, frame):
    raise _Budget()


def _statements(corpus):
    from symnum.proving.gclc import read_collection
    from symnum.proving.runner import load_corpus

    out = []
    if corpus in ("gclc", "both"):
        for th in read_collection("gclc:GoranPredovicCollection"):
            out += [(f"gclc/{Path(th.path).stem}#{k}", st) for k, st in enumerate(th.statements)]
    if corpus in ("shipped", "both"):
        out += [(f"shipped/{st.name}", st) for st in load_corpus()]
    return out


def worker(methods, corpus, timeout):
    """One JSON line per statement and method: key, status, CPU seconds."""
    from symnum.proving.area import prove_area
    from symnum.proving.binomial import prove_binomial
    from symnum.proving.proof import Deadline

    functions = {"area": prove_area, "binomial": prove_binomial}
    signal.signal(signal.SIGPROF, _alarm)
    for key, st in _statements(corpus):
        for m in methods:
            runs, start = 0, time.process_time()
            while True:  # a fast statement is repeated: the CPU clock is coarse here
                status = _once(functions[m], st, timeout, Deadline)
                runs += 1
                spent = time.process_time() - start
                if status == "timeout" or spent >= MIN_SECONDS or runs >= MAX_RUNS:
                    break
            row = {"key": key, "method": m, "status": status, "seconds": spent / runs}
            print(json.dumps(row), flush=True)


def _once(function, st, timeout, deadline):
    signal.setitimer(signal.ITIMER_PROF, timeout + 0.5)
    try:
        return function(st, deadline(timeout, time.process_time)).status
    except _Budget:
        return "timeout"
    except Exception as exc:  # noqa: BLE001 - a failure is a row of the table, not the end of the run
        return "timeout" if type(exc).__name__ == "Timeout" else f"error {type(exc).__name__}"
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)


def _run(tree, args):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    if tree:
        env["PYTHONPATH"] = str(Path(tree).resolve())
    cmd = [
        sys.executable,
        str(Path(__file__).resolve()),
        "--worker",
        "--methods",
        args.methods,
        "--corpus",
        args.corpus,
    ]
    cmd += ["--timeout", str(args.timeout)]
    out = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True).stdout
    rows = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    return {(r["key"], r["method"]): r for r in rows}


def report(ours, base, methods):
    print(f"{'method':9s} {'corpus':8s} {'proved':>13s} {'disproved':>13s} {'timeout':>11s} "
          f"{'median s':>17s} {'median ratio':>12s}")  # fmt: skip
    changes = []
    for m in methods:
        for corpus in ("gclc", "shipped"):
            keys = [k for k in ours if k[1] == m and k[0].startswith(corpus) and k in base]
            if not keys:
                continue

            def count(rows, status, keys=keys):
                return sum(rows[k]["status"] == status for k in keys)

            verdicts = ("proved", "disproved")
            finished = [k for k in keys if ours[k]["status"] in verdicts and base[k]["status"] in verdicts]
            ratios = [base[k]["seconds"] / max(ours[k]["seconds"], 1e-4) for k in finished]
            med = [statistics.median(r[k]["seconds"] for k in keys) for r in (base, ours)]
            cols = [f"{count(base, s):5d} → {count(ours, s):<5d}" for s in ("proved", "disproved", "timeout")]
            ratio = f"{statistics.median(ratios):11.1f}x" if ratios else f"{'-':>12s}"
            print(f"{m:9s} {corpus:8s} {cols[0]:>13s} {cols[1]:>13s} {cols[2]:>11s} "
                  f"{med[0]:7.4f} → {med[1]:7.4f} {ratio}")  # fmt: skip
            changes += [
                (k, base[k]["status"], ours[k]["status"])
                for k in keys
                if base[k]["status"] != ours[k]["status"]
            ]
    for (key, m), was, now in changes:
        print(f"  {m}: {key}: {was} → {now}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", help="a checkout of symnum to compare with (its root folder)")
    ap.add_argument("--timeout", type=float, default=10.0)
    ap.add_argument("--methods", default="area,binomial")
    ap.add_argument("--corpus", choices=("gclc", "shipped", "both"), default="both")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    methods = args.methods.split(",")
    if args.worker:
        worker(methods, args.corpus, args.timeout)
        return 0
    if not args.baseline:
        ap.error("--baseline DIR is required (a checkout of symnum before the exact engine)")
    ours = _run(None, args)
    base = _run(args.baseline, args)
    print(f"baseline {args.baseline} → this tree, CPU seconds in-process, {args.timeout:g} s per statement")
    report(ours, base, methods)
    return 0


if __name__ == "__main__":
    sys.exit(main())
