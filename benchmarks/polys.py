"""Side-by-side timings of `symnum.polys`: the thesis's Table 1.1, SymPy, and the batched solver template.

In one run it prints

* every Table 1.1 row (Bondyfalat 2000, §1.3.3: build the matrix, then Alg. 4 to ε = 1e-4) as the median
  over ``--repeat`` instance seeds, beside the thesis's printed T (Dec Alpha 500 AU, C++, GMRES + ILU) and
  the ratio; the printed values come from the reproduction item ``papers/bondyfalat2000/table_1_1.py``
  (checked against ``expected.toml``), not retyped here;
* katsura-5 and cyclic-5 solved completely by :func:`symnum.polys.solve_system` and by the best SymPy route
  (grevlex Gröbner basis, FGLM to lex with a separating variable t = Σ c_i x_i last so that the basis is in
  shape position {x_i − g_i(t), p(t)}, ``nroots`` of p at 50 digits, back-substitution x_i = g_i(t_k)); the
  SymPy route runs in a subprocess with a deadline and is reported as "did not finish in X s" if it does not;
  both root sets are counted and their residuals checked, and the ratio is printed;
* the P3P template solver (:func:`symnum.polys.compile_solver`) per instance on a batch of ``--batch``,
  with the symbolic Schur complement (compiled M_{x_i}, the default) and with per-instance solves with D;

then says which targets are met: every Table 1.1 row under 1 s, katsura-5 complete in under 0.5 s, at least
10× faster than SymPy on every system SymPy finishes.

``--families`` (issue 16) runs instead, per system and route in its own process with a deadline
(``--timeout``, default 60 s per run), the median CPU of up to ``--repeat`` runs (one when they add up
to more than 5 s; msolve as many times; SymPy once): :func:`symnum.polys.solve_system` with
``method="auto"``, ``"groebner"`` and ``"macaulay"``, msolve itself (``-P 1``: the parametrization of
every complex root; the reference) and SymPy's ``solve_poly_system`` on katsura-4…7, cyclic-4…6, eco-5…7,
noon-3…5, reimer-3…5 and the issue's hard cases. It prints CPU seconds (ours: the process's own CPU plus
its children's, so that msolve's time counts when ``auto`` delegates to it, marked ``*``), roots found /
certified, and the ratios to msolve and SymPy, then the targets: ``auto`` within 3× of msolve on
katsura-7, cyclic-6, eco-7, noon-5, reimer-5; ``groebner`` complete within the deadline there; never
fewer roots than SymPy and ≥ 10× faster where it finishes.

BLAS runs on one thread (``OPENBLAS_NUM_THREADS=1`` unless set): the matrices here are small, and on a shared
machine extra BLAS threads only contend.

    python benchmarks/polys.py [--repeat 5] [--batch 100000] [--sympy-timeout 120]
    python benchmarks/polys.py --families [--timeout 60] [--only katsura-7,noon-5]
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy is imported
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import importlib.util  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from _timing import median_time  # noqa: E402  (benchmarks/ is on sys.path when a script runs)

PAPER = Path(__file__).resolve().parents[1] / "papers" / "bondyfalat2000"
SEPARATOR = [1, 3, -2, 5, 7, -4, 6, 11]  # coefficients of t = Σ c_i x_i (generic: separates the roots)


def table_item():
    """The Table 1.1 reproduction script, loaded by path (it holds the printed row values and `run_row`)."""
    spec = importlib.util.spec_from_file_location("_table_1_1", PAPER / "table_1_1.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def check_printed(printed):
    """The printed N, D and k of the item script agree with expected.toml (one source of printed values)."""
    from symnum.reproduce import load_expected

    checks = {c.name: c.expected for c in load_expected(PAPER / "expected.toml")["items"]["table-1.1"].checks}
    for name, (n_rows, _, dim, _, k, _) in printed.items():
        assert checks[f"D_{name}"] == dim and checks[f"k_{name}"] == k, name
        assert name == "s455" or checks[f"N_{name}"] == n_rows, name


def _timed_row(item, name, seed):
    cpu = time.process_time()
    run = item.run_row(name, seed)
    return {**run, "cpu": time.process_time() - cpu}


def bench_table(repeat):
    """Median wall T (and CPU) seconds per Table 1.1 row; returns the slowest wall and CPU medians."""
    item = table_item()
    check_printed(item.PRINTED)
    item.run_row("s44", 0)  # warm-up: imports, sympy caches
    print(
        f"Table 1.1 (Alg. 4 to 1e-4; median over {repeat} instance seeds; thesis: Dec Alpha, C++, GMRES+ILU)"
    )
    print(
        f"{'row':8} {'N':>6} {'D':>5} {'k med':>6} {'k thesis':>8} {'T ours (s)':>11} {'CPU (s)':>8} "
        f"{'T thesis (s)':>12} {'thesis/ours':>11}"
    )
    worst, worst_cpu = 0.0, 0.0
    for name, printed in item.PRINTED.items():
        runs = [_timed_row(item, name, seed) for seed in range(repeat)]
        t = statistics.median(r["T"] for r in runs)
        cpu = statistics.median(r["cpu"] for r in runs)
        k = statistics.median(r["k"] for r in runs)
        worst, worst_cpu = max(worst, t), max(worst_cpu, cpu)
        print(
            f"{name:8} {runs[0]['N']:6d} {runs[0]['D']:5d} {k:6.0f} {printed[4]:8d} {t:11.4f} {cpu:8.4f} "
            f"{printed[5]:12.3f} {printed[5] / t:10.0f}x"
        )
    return worst, worst_cpu


SYMPY_WORKER = r"""
import json, sys, time
import mpmath, numpy as np, sympy as sp
from symnum.polys import systems
from symnum.polys.evaluate import PolyEval
from symnum.polys import _core

name, n, coeffs = sys.argv[1], int(sys.argv[2]), json.loads(sys.argv[3])
system, gens = getattr(systems, name)(n)
t = sp.Dummy("t")
start, cpu = time.perf_counter(), time.process_time()
basis = sp.groebner([*system, t - sum(c * g for c, g in zip(coeffs, gens))], *gens, t, order="grevlex")
lex = basis.fglm("lex").exprs
# Shape position: one univariate p(t), and c_i x_i - h_i(t) for every i.
univariate = [f for f in lex if f.free_symbols <= {t}]
g_of = {}
for f in lex:
    others = f.free_symbols - {t}
    if len(others) == 1 and not (c := sp.diff(f, (x := others.pop()))).free_symbols:
        g_of[x] = sp.expand(x - f / c)  # integer bases are not monic
if len(univariate) != 1 or set(g_of) != set(gens) or any(not g_of[x].free_symbols <= {t} for x in gens):
    print(json.dumps({"error": "lex basis not in shape position"}))
    raise SystemExit
ts = sp.Poly(univariate[0], t).nroots(n=50, maxsteps=500)
g_funcs = [sp.lambdify(t, g_of[x], "mpmath") for x in gens]
with mpmath.workdps(50):  # g_i has degree up to δ − 1: evaluate with digits to spare
    roots = [[complex(gf(mpmath.mpmathify(tk))) for gf in g_funcs] for tk in ts]
seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
roots = np.array(roots, dtype=complex)
ev = PolyEval(_core.terms(system, gens), len(gens))
residual = float(ev.backward_error(roots).max())
print(json.dumps({"seconds": seconds, "cpu": cpu, "roots": len(roots), "residual": residual}))
"""


def sympy_route(name, n, timeout):
    """Seconds, root count and max residual of the SymPy route, or None when it missed the deadline."""
    cmd = [sys.executable, "-c", SYMPY_WORKER, name, str(n), json.dumps(SEPARATOR[: _nvars(name, n)])]
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    if done.returncode != 0:
        return {"error": done.stderr.strip().splitlines()[-1]}
    return json.loads(done.stdout.strip().splitlines()[-1])


def _nvars(name, n):
    return n + 1 if name == "katsura" else n


def ours(name, n, repeat):
    """Median wall and CPU seconds of solve_system over `repeat` seeds, and the last Solutions."""
    from symnum import polys

    system, gens = getattr(polys.systems, name)(n)
    times, cpus, sol = [], [], None
    for seed in range(repeat):
        start, cpu = time.perf_counter(), time.process_time()
        sol = polys.solve_system(system, gens, rng=seed)
        times.append(time.perf_counter() - start)
        cpus.append(time.process_time() - cpu)
    return statistics.median(times), statistics.median(cpus), sol


def bench_complete(repeat, timeout):
    """Wall and CPU seconds of ours and of the SymPy route. Both are single-threaded, so the CPU-time ratio
    is what an idle machine would show; the wall-time ratio moves with the load of a shared machine
    (memory-bound dense linear algebra suffers more from it than SymPy's pointer-chasing)."""
    print(
        "\nComplete solving (ours: median of repeats; SymPy: grevlex + FGLM lex + nroots, "
        f"deadline {timeout:g} s); wall / CPU seconds"
    )
    print(
        f"{'system':10} {'ours wall':>9} {'cpu':>6} {'roots':>5} {'max res':>8} {'SymPy wall':>10} "
        f"{'cpu':>7} {'roots':>5} {'max res':>8} {'ratio wall':>10} {'cpu':>5}"
    )
    results = {}
    for name, n in (("katsura", 5), ("cyclic", 5)):
        t_ours, c_ours, sol = ours(name, n, repeat)
        sy = sympy_route(name, n, timeout)
        label = f"{name}-{n}"
        ours_txt = f"{t_ours:9.3f} {c_ours:6.3f} {len(sol):5d} {sol.residuals.max():8.1e}"
        if sy is None:
            print(f"{label:10} {ours_txt} {'did not finish in ' + str(timeout) + ' s':>37}")
        elif "error" in sy:
            print(f"{label:10} {ours_txt}   SymPy route failed: {sy['error']}")
        else:
            print(
                f"{label:10} {ours_txt} {sy['seconds']:10.2f} {sy['cpu']:7.2f} {sy['roots']:5d} "
                f"{sy['residual']:8.1e} {sy['seconds'] / t_ours:9.1f}x {sy['cpu'] / c_ours:4.1f}x"
            )
        results[label] = (t_ours, c_ours, sy)
    return results


def bench_template(batch, repeat):
    """P3P through the template, per instance: the symbolic Schur complement (compiled M_{x_i}) against
    the per-instance batched 27×27 solves with D (``symbolic=False``, the previous route)."""
    from symnum import polys

    system, gens = polys.systems.p3p()
    rng = np.random.default_rng(0)
    values = np.column_stack([np.cos(rng.uniform(0.3, 1.2, (batch, 3))), rng.uniform(0.8, 2.0, (batch, 3))])
    per_instance = {}
    for symbolic in (False, True):
        start = time.perf_counter()
        template = polys.compile_solver(system, gens, polys.systems.P3P_PARAMS, symbolic=symbolic)
        compile_s = time.perf_counter() - start
        template(values[:1000])  # warm-up
        out = None

        def run(template=template):
            nonlocal out
            out = template(values)

        t = median_time(run, repeat)
        m = median_time(lambda template=template: template.multiplication_matrices(values[:10000]), repeat)
        per_instance[symbolic] = (t / batch * 1e6, m / 10000 * 1e6)
        print(
            f"\nP3P template ({template}): compiled in {compile_s:.2f} s; batch {batch}: {t:.2f} s "
            f"(median of {repeat}) = {t / batch * 1e6:.1f} µs per instance, of which M_(x_i): "
            f"{m / 10000 * 1e6:.1f} µs; {out.mask.mean():.4%} of the roots certified (residual ≤ 1e-10)"
        )
    (before, mb), (after, ma) = per_instance[False], per_instance[True]
    print(
        f"  symbolic Schur complement vs batched D solves: {before / after:.1f}x per instance, "
        f"{mb / ma:.1f}x on the multiplication matrices"
    )


FAMILIES = [
    *[("katsura", n) for n in (4, 5, 6, 7)],
    *[("cyclic", n) for n in (4, 5, 6)],
    *[("eco", n) for n in (5, 6, 7)],
    *[("noon", n) for n in (3, 4, 5)],
    *[("reimer", n) for n in (3, 4, 5)],
    ("hard", "scales"),
    ("hard", "triple"),
    ("hard", "big-coefficients"),
    ("hard", "line-and-points"),
    ("hard", "inconsistent"),
]
TARGETS = {"katsura-7", "cyclic-6", "eco-7", "noon-5", "reimer-5"}

FAMILY_SYSTEM = r"""
import sympy as sp
from symnum.polys import systems


def system(name, n):
    if name != "hard":
        return getattr(systems, name)(int(n))
    x, y, z = sp.symbols("x y z")
    return {
        "scales": ([x**2 - 10**12, y**2 - sp.Rational(1, 10**6) * x], [x, y]),
        "triple": ([(x - 1) ** 3 * (x + 2), y - x**2], [x, y]),
        "big-coefficients": ([x**2 + 10**12 * y - 3 * 10**12, 10**12 * y**2 - 10**12], [x, y]),
        "line-and-points": ([x * (x - 1), (x - 1) * y * (y - 2), x * z, (x - 1) * z], [x, y, z]),
        "inconsistent": ([x**2 + y**2 - 1, x**2 + y**2 - 2], [x, y]),
    }[n]
"""

FAMILY_WORKER = (
    FAMILY_SYSTEM
    + r"""
import json, resource, sys, time, numpy as np
from symnum import polys
from symnum.polys.evaluate import PolyEval
from symnum.polys import _core

name, n, method, repeat = sys.argv[1:5]
eqs, gens = system(name, n)


def once():
    out = {}
    if method == "sympy":
        sols = sp.solve_poly_system(eqs, *gens)
        roots = np.array([[complex(sp.N(v, 30)) for v in s] for s in (sols or [])], dtype=complex)
        out["roots"] = len(roots)
        if len(roots):
            out["residual"] = float(PolyEval(_core.terms(eqs, gens), len(gens)).backward_error(roots).max())
    else:
        sol = polys.solve_system(eqs, gens, method=method, rng=0)
        out.update(roots=len(sol), certified=int(sol.mask.sum()), dimension=sol.dimension,
                   multiplicity=int(sol.multiplicity.sum()), residual=float(sol.residuals.max()),
                   route=sol.method, delegated=sol.info.get("delegated"))
    return out


def cpu_now():  # this process's CPU and its children's (msolve when auto delegates to it)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


cpus, walls, out = [], [], {}
try:
    for _ in range(int(repeat)):  # the first run included: a user's first call pays what it pays
        start, cpu = time.perf_counter(), cpu_now()
        out = once()
        cpus.append(cpu_now() - cpu)
        walls.append(time.perf_counter() - start)
        if sum(walls) > 5:  # long runs vary less; one is enough
            break
except Exception as exc:
    out["error"] = f"{type(exc).__name__}: {' '.join(str(exc).split())[:90]}"
if cpus:
    out["cpu"], out["wall"], out["runs"] = float(np.median(cpus)), float(np.median(walls)), len(cpus)
else:
    out["cpu"] = None
print(json.dumps(out))
"""
)

MSOLVE_WRITER = (
    FAMILY_SYSTEM
    + r"""
import sys
from symnum.polys import _core, msolve
eqs, gens = system(sys.argv[1], sys.argv[2])
sys.stdout.write(msolve.write_input(_core.terms(eqs, gens), len(gens)))
"""
)


def _family_run(name, n, method, timeout, repeat):
    cmd = [sys.executable, "-c", FAMILY_WORKER, name, str(n), method, str(repeat)]
    try:  # runs after the first one only while they add up to less than 5 s
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout + 5)
    except subprocess.TimeoutExpired:
        return {"error": f"did not finish in {timeout:g} s", "cpu": None}
    lines = done.stdout.strip().splitlines()
    if done.returncode != 0 or not lines:
        return {"error": (done.stderr.strip().splitlines() or ["crashed"])[-1][:90], "cpu": None}
    return json.loads(lines[-1])


def _msolve_run(name, n, timeout, repeat):
    """Median CPU seconds of the msolve program alone (``-P 1``, one thread) over up to `repeat` runs (as
    many as :func:`_family_run` makes of ours), and its root count; None without msolve."""
    import resource

    from symnum.polys import msolve

    exe = msolve.executable()
    if exe is None:
        return None
    text = subprocess.run(
        [sys.executable, "-c", MSOLVE_WRITER, name, str(n)], capture_output=True, text=True, check=True
    ).stdout
    cpus, walls = [], []
    with __import__("tempfile").TemporaryDirectory() as tmp:
        src, dst = Path(tmp) / "in.ms", Path(tmp) / "out.ms"
        src.write_text(text)
        for _ in range(repeat):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            start = time.perf_counter()
            try:
                subprocess.run([exe, "-f", src, "-o", dst, "-P", "1", "-t", "1"], timeout=timeout, check=True)
            except subprocess.TimeoutExpired:
                return {"error": f"did not finish in {timeout:g} s", "cpu": None}
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpus.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
            walls.append(time.perf_counter() - start)
            if sum(walls) > 5:
                break
        out = msolve.parse_output(dst.read_text())
    info = {"cpu": statistics.median(cpus), "wall": statistics.median(walls), "runs": len(cpus)}
    try:
        degree, w, _, _ = msolve.parametrization(out, len(text.splitlines()[0].split(",")))
        info["roots"], info["degree"] = w.degree(), degree
    except Exception as exc:  # noqa: BLE001 - the benchmark reports msolve's verdict, whatever it is
        info["error"] = type(exc).__name__
    return info


def _cell(r, ref=None):
    if r is None:
        return f"{'(no msolve)':>22}"
    if r.get("cpu") is None or "error" in r and r.get("roots") is None:
        return f"{r.get('error', '?')[:22]:>22}"
    star = "*" if r.get("delegated") else " "
    roots = f"{r.get('roots', 0)}" + (f"/{r['certified']}" if "certified" in r else "")
    ratio = f" {r['cpu'] / ref:5.1f}x" if ref else "       "
    return f"{r['cpu']:7.2f}{star}{roots:>8}{ratio}"


def bench_families(timeout, only=None, repeat=5):
    """Per system and route, the median of up to `repeat` runs in one process (one when runs add up to more
    than 5 s); returns {label: {route: result}}."""
    print(
        f"Families (median CPU of up to {repeat} runs, each route in its own process, deadline {timeout:g} s "
        "per run). Cells: CPU s, roots[/certified], ratio to msolve's CPU; * = auto delegated to msolve"
    )
    routes = ["auto", "groebner", "macaulay", "sympy"]
    print(f"{'system':22} {'msolve -P 1':>15}" + "".join(f"{r:>23}" for r in routes))
    table = {}
    for name, n in FAMILIES:
        label = f"{name}-{n}" if name != "hard" else n
        if only and label not in only:
            continue
        ms = _msolve_run(name, n, timeout, repeat)
        row = {"msolve": ms}
        for route in routes:
            row[route] = _family_run(name, n, route, timeout, 1 if route == "sympy" else repeat)
        ref = ms["cpu"] if ms and ms.get("cpu") and "error" not in ms else None
        ms_txt = (
            "(no msolve)"
            if ms is None
            else (f"{ms['cpu']:6.2f}{ms.get('roots', ''):>8}" if "error" not in ms else ms["error"][:15])
        )
        print(f"{label:22} {ms_txt:>15}" + "".join(f"{_cell(row[r], ref):>23}" for r in routes), flush=True)
        table[label] = row
    _family_targets(table, timeout)
    return table


def _family_targets(table, timeout):
    print("\nTargets")
    for label in sorted(TARGETS & set(table)):
        row = table[label]
        ms, auto, grob = row["msolve"], row["auto"], row["groebner"]
        if ms and auto.get("cpu") and "error" not in auto and ms.get("cpu"):
            ratio = auto["cpu"] / ms["cpu"]
            how = "delegated to msolve" if auto.get("delegated") else f"route {auto.get('route')}"
            verdict = "met" if ratio <= 3 else "NOT met"
            print(f"  {label}: auto within 3x of msolve: {verdict} ({ratio:.1f}x, {how})")
        else:
            print(f"  {label}: auto within 3x of msolve: no ratio ({auto.get('error', 'no msolve')})")
        done = (
            "error" not in grob
            and grob.get("certified") == grob.get("dimension")
            and (grob.get("cpu") or 0) <= timeout
        )
        print(
            f"  {label}: groebner complete within {timeout:g} s: {'met' if done else 'NOT met'} "
            f"({grob.get('roots', grob.get('error'))} roots, {grob.get('cpu') or 0:.1f} s)"
        )
    for label, row in table.items():
        sy, auto = row["sympy"], row["auto"]
        if sy.get("cpu") is None or "error" in sy or "error" in auto:
            continue
        ratio = sy["cpu"] / auto["cpu"]
        fewer = auto["roots"] < sy["roots"]
        print(
            f"  {label}: vs SymPy: {'FEWER roots' if fewer else 'no fewer roots'} ({auto['roots']} vs "
            f"{sy['roots']}), {'met' if ratio >= 10 else 'NOT met'} >= 10x ({ratio:.1f}x)"
        )


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="repeats (instance seeds for Table 1.1)")
    parser.add_argument("--batch", type=int, default=10**5, help="template batch size")
    parser.add_argument("--sympy-timeout", type=float, default=120.0, help="deadline of the SymPy route (s)")
    parser.add_argument("--families", action="store_true", help="the issue-16 families table only")
    parser.add_argument("--timeout", type=float, default=60.0, help="deadline per run in --families (s)")
    parser.add_argument("--only", default="", help="comma-separated labels for --families (katsura-7,...)")
    args = parser.parse_args(argv)
    if args.families:
        only = {s for s in args.only.split(",") if s}
        bench_families(args.timeout, only or None, args.repeat)
        return
    print(
        f"BLAS threads: OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}; "
        f"python {sys.version.split()[0]}"
    )
    worst, worst_cpu = bench_table(args.repeat)
    complete = bench_complete(args.repeat, args.sympy_timeout)
    bench_template(args.batch, max(1, min(args.repeat, 3)))
    print("\nTargets")
    print(
        f"  every Table 1.1 row under 1 s: {'met' if worst < 1 else 'NOT met'} (slowest {worst:.3f} s wall; "
        f"{worst_cpu:.3f} s CPU)"
    )
    k5 = complete["katsura-5"][0]
    print(f"  katsura-5 complete under 0.5 s: {'met' if k5 < 0.5 else 'NOT met'} ({k5:.3f} s)")
    for label, (t_ours, c_ours, sy) in complete.items():
        if sy is None or "error" in sy:
            print(f"  {label}: >= 10x faster than SymPy: SymPy did not finish, no ratio")
        else:
            wall, cpu = sy["seconds"] / t_ours, sy["cpu"] / c_ours
            verdict = lambda r: "met" if r >= 10 else "NOT met"  # noqa: E731
            print(
                f"  {label}: >= 10x faster than SymPy: wall {verdict(wall)} ({wall:.1f}x), "
                f"CPU {verdict(cpu)} ({cpu:.1f}x)"
            )


if __name__ == "__main__":
    main()
