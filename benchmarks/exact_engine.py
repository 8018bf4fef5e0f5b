"""Benchmark: the exact engine (symnum.polys.ring / groebner on python-flint) against SymPy's Expr route.

On the same inputs, in one run:

* pseudo-remainder chains of GCLC's theorems: for each conjecture of ``gclc:GoranPredovicCollection``,
  the triangular set and conclusion of :func:`symnum.proving.model.coordinate_model`, the conclusion
  pseudo-divided successively by A_r, …, A_1 — ``sympy.prem`` on SymPy expressions against the engine's
  ``prem_raw`` on FLINT polynomials (the same chain, no factor stripped; chains whose remainders pass
  100 000 terms are left out, and counted);
* Gröbner bases (grevlex over ℚ) of katsura-5, katsura-6 and cyclic-5: ``sympy.groebner`` against
  :func:`symnum.polys.groebner.groebner` (both bases checked equal);
* gcd and factorisation of 5-variable polynomials (seeded random products ``a·c`` and ``b·c``):
  ``sympy.gcd`` / ``sympy.factor_list`` against the engine's ``gcd`` / ``factor``.

Times are medians (``_timing.median_time``); SymPy runs once per input, under a per-input cap
(``--sympy-cap`` seconds, 12× for a Gröbner basis; SIGALRM: SymPy is pure Python), the engine
``--repeat`` times. Printed: the median time of each side, the median of the per-input ratios and
their minimum, and whether the target (every engine operation ≥ 20× SymPy's Expr route) is met.

    OPENBLAS_NUM_THREADS=1 python benchmarks/exact_engine.py [--repeat 5] [--sympy-cap 10] [--limit N]
    [--cases 5]
"""

import argparse
import random
import signal
import statistics
import sys

import sympy
from _timing import median_time  # benchmarks/ is on sys.path when a script runs

from symnum.polys import systems
from symnum.polys.groebner import groebner
from symnum.polys.ring import PolyRing, prem_raw
from symnum.proving.gclc import read_collection, statements
from symnum.proving.model import DegenerateConstruction, NotSupported, coordinate_model

COLLECTION = "gclc:GoranPredovicCollection"
TARGET = 20.0
MAX_TERMS = 100_000


class _Cap(Exception):
    pass


def _alarm(signum, frame):
    raise _Cap


def sympy_time(func, cap):
    """Wall time of one call of a SymPy function, or None past `cap` seconds."""
    signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, cap)
    try:
        return median_time(func, 1)
    except _Cap:
        return None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


# ---------------------------------------------------------------------------------------------------
# inputs


def prem_chains(limit=None):
    """``(name, engine chain, SymPy chain)`` per GCLC conjecture: the conclusion then (poly, variable)."""
    out = []
    for st in statements(read_collection(COLLECTION))[:limit]:
        try:
            m = coordinate_model(st)
        except (DegenerateConstruction, NotSupported):
            continue
        R = m.ring
        engine = [(e.poly.raw, R.index(e.var)) for e in reversed(m.chain)]
        expr = [(e.poly.to_sympy(), sympy.Symbol(str(e.var))) for e in reversed(m.chain)]
        for c in m.conclusions:
            out.append((st.name, (c.raw, engine), (c.to_sympy(), expr)))
    return out


def engine_chain(c, chain, max_terms=None):
    """The successive pseudo-remainders; None once a remainder passes `max_terms` terms."""
    r = c
    for g, i in chain:
        r = prem_raw(r, g, i)
        if max_terms is not None and len(r) > max_terms:
            return None
    return r


def sympy_chain(c, chain):
    r = c
    for g, x in chain:
        r = sympy.prem(r, g, x) if sympy.degree(r, x) >= sympy.degree(g, x) else r
    return r


def random_poly(rng, gens, terms, degree, size):
    return sum(
        rng.randint(-size, size) * sympy.Mul(*[g ** rng.randint(0, degree) for g in gens])
        for _ in range(terms)
    )


def gcd_inputs(n, seed=0):
    rng = random.Random(seed)
    gens = sympy.symbols("x1:6")
    out = []
    for _ in range(n):
        a, b, c = (random_poly(rng, gens, 8, 3, 50) + 1 for _ in range(3))
        out.append((sympy.expand(a * c), sympy.expand(b * c), gens))
    return out


# ---------------------------------------------------------------------------------------------------
# timing rows


def row(name, pairs):
    """Print one row: median engine and SymPy times, median and minimum ratio (SymPy / engine)."""
    done = [(o, s) for o, s in pairs if s is not None]
    capped = len(pairs) - len(done)
    ratios = [s / o for o, s in done if o > 0]
    ours = statistics.median(o for o, _ in pairs)
    theirs = statistics.median(s for _, s in done) if done else float("nan")
    med = statistics.median(ratios) if ratios else float("nan")
    low = min(ratios) if ratios else float("nan")
    note = f" ({capped} past the SymPy cap, not in the ratios)" if capped else ""
    print(f"{name:34s} {len(pairs):4d} {ours:11.5f} {theirs:11.4f} {med:9.0f}x {low:9.0f}x{note}", flush=True)
    return med, low


def header():
    print(f"{'operation':34s} {'n':>4s} {'engine s':>11s} {'SymPy s':>11s} {'median':>10s} {'minimum':>10s}")


def bench_prem(args):
    pairs, swollen = [], 0
    for _, (c, chain), (ce, chain_e) in prem_chains(args.limit):
        # without Wu's stripping of the initials' factors a few chains swell to millions of terms
        # (gigabytes): those are left out of both sides
        if engine_chain(c, chain, MAX_TERMS) is None:
            swollen += 1
            continue
        ours = median_time(lambda c=c, chain=chain: engine_chain(c, chain), args.repeat)
        theirs = sympy_time(lambda ce=ce, chain_e=chain_e: sympy_chain(ce, chain_e), args.sympy_cap)
        pairs.append((ours, theirs))
    if swollen:
        print(f"  ({swollen} chains left out: a remainder passes {MAX_TERMS} terms)")
    return row("prem chain (GCLC conclusions)", pairs)


def bench_groebner(args):
    results = []
    for name, (polys, gens) in (
        ("katsura-5", systems.katsura(5)),
        ("cyclic-5", systems.cyclic(5)),
        ("katsura-6", systems.katsura(6)),
    ):
        R = PolyRing(gens, "QQ", "grevlex")
        F = R.from_sympy_list(polys)
        basis = groebner(F)
        ours = median_time(lambda F=F: groebner(F), args.repeat)
        box = {}

        def run(polys=polys, gens=gens, box=box):
            box["basis"] = sympy.groebner(polys, *gens, order="grevlex", domain="QQ")

        theirs = sympy_time(run, args.sympy_cap * 12)
        if "basis" in box:
            assert [g.to_sympy() for g in basis] == list(box["basis"].exprs), name
        results.append(row(f"groebner {name} (QQ, grevlex)", [(ours, theirs)]))
    return results


def bench_gcd_factor(args):
    inputs = gcd_inputs(args.cases)
    gens = inputs[0][2]
    R = PolyRing(gens, "ZZ")
    gcd_pairs, factor_pairs = [], []
    for f, g, _ in inputs:
        F, G = R.from_sympy(f), R.from_sympy(g)
        assert (
            sympy.expand(F.gcd(G).to_sympy() - sympy.gcd(f, g)) == 0
            or sympy.expand(F.gcd(G).to_sympy() + sympy.gcd(f, g)) == 0
        )
        gcd_pairs.append(
            (
                median_time(lambda F=F, G=G: F.gcd(G), args.repeat),
                sympy_time(lambda f=f, g=g: sympy.gcd(f, g), args.sympy_cap),
            )
        )
        factor_pairs.append(
            (
                median_time(lambda F=F: F.factor(), args.repeat),
                sympy_time(lambda f=f: sympy.factor_list(f), args.sympy_cap),
            )
        )
    return [row("gcd, 5 variables (ZZ)", gcd_pairs), row("factor, 5 variables (ZZ)", factor_pairs)]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5, help="engine repetitions per input (median)")
    ap.add_argument("--sympy-cap", type=float, default=10.0, help="seconds per SymPy call (×12 for Gröbner)")
    ap.add_argument("--limit", type=int, help="only the first N GCLC conjectures")
    ap.add_argument("--cases", type=int, default=5, help="random gcd/factor inputs")
    args = ap.parse_args(argv)
    header()
    rows = [bench_prem(args), *bench_groebner(args), *bench_gcd_factor(args)]
    worst = min(low for _, low in rows)
    medians = [med for med, _ in rows]
    print(
        f"\ntarget: every engine operation ≥ {TARGET:g}× SymPy's Expr route — median ratios "
        f"{min(medians):.0f}×…{max(medians):.0f}×, worst single input {worst:.0f}×: "
        + ("met" if min(medians) >= TARGET else "not met")
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
