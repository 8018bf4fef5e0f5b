"""Benchmark of symnum.proving: the whole corpus by every method, and the naive SymPy route.

Run ``python benchmarks/proving.py [--timeout 10] [--methods wu,groebner,...]``. Prints, per method,
proved / failed (disproved or unknown) / timed out, median and maximum time; then, on the thesis's
examples, one ``sympy.groebner`` call over the fraction field ℚ(u) with the conclusion (the route a
SymPy user would take, with a timeout) beside Wu in construction order, with the ratio.
"""

import argparse
import multiprocessing
import statistics
import time

import sympy

from symnum.proving import coordinate_model, load_corpus, prove
from symnum.proving.runner import METHODS

THESIS = ("parallelogram", "two-squares", "butterfly", "pappus", "medians")


def corpus_table(methods, timeout):
    corpus = load_corpus()
    rows = {m: [] for m in methods}
    for st in corpus:
        for m in methods:
            rows[m].append((st, prove(st, m, timeout=timeout)))
    print(
        f"{'method':10s} {'proved':>6s} {'failed':>6s} {'timeout':>7s} {'median s':>9s} {'max s':>7s}  (of {len(corpus)})"  # noqa: E501
    )
    for m, res in rows.items():
        t = [p.seconds for _, p in res]
        proved = sum(p.status == "proved" for _, p in res)
        tout = sum(p.status == "timeout" for _, p in res)
        print(
            f"{m:10s} {proved:6d} {len(res) - proved - tout:6d} {tout:7d} {statistics.median(t):9.3f} {max(t):7.2f}"  # noqa: E501
        )
    true = [s for s in corpus if s.expect]
    if "wu" in rows:
        by_wu = sum(p.status == "proved" for s, p in rows["wu"] if s.expect)
        print(f"true theorems proved by Wu alone: {by_wu}/{len(true)} = {100 * by_wu / len(true):.0f} %")
    return rows


def _naive(st, conn):
    m = coordinate_model(st)
    u = list(m.params)
    z = sympy.Symbol("z")
    # the baseline is SymPy's groebner over QQ(u): the model's engine polynomials converted at this edge
    polys = [e.poly.to_sympy() for e in m.chain] + [1 - z * m.conclusions[0].to_sympy()]
    basis = sympy.groebner(polys, z, *m.variables, order="lex", domain=sympy.QQ.frac_field(*u))
    conn.send(list(basis.exprs) == [1])


def naive_groebner(st, timeout):
    ctx = multiprocessing.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    start = time.perf_counter()
    proc = ctx.Process(target=_naive, args=(st, child), daemon=True)
    proc.start()
    done = parent.poll(timeout)
    seconds = time.perf_counter() - start
    proc.terminate()
    proc.join()
    return (parent.recv() if done else None), seconds


def thesis_table(timeout):
    corpus = {s.name: s for s in load_corpus()}
    print(f"\n{'thesis example':16s} {'naive groebner(QQ(u))':>24s} {'wu (ours)':>12s} {'ratio':>8s}")
    for name in THESIS:
        st = corpus[name]
        ok, t_naive = naive_groebner(st, timeout)
        p = prove(st, "wu", timeout=timeout)
        naive = f"{'proved' if ok else ('timeout' if ok is None else 'no')} {t_naive:6.2f}s"
        ratio = t_naive / max(p.seconds, 1e-9)
        print(
            f"{name:16s} {naive:>24s} {p.status:>6s} {p.seconds:5.2f}s {ratio:7.1f}{'+' if ok is None else ''}"  # noqa: E501
        )


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--timeout", type=float, default=10.0)
    parser.add_argument("--methods", default=",".join(METHODS))
    args = parser.parse_args()
    corpus_table(args.methods.split(","), args.timeout)
    thesis_table(args.timeout)


if __name__ == "__main__":
    main()
