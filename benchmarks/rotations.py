"""nD rotation decomposition: symnum (GA, batched Schur) against a per-matrix scipy.linalg.schur loop and
the `clifford` package's invariant decomposition, on the same rotations (Richard 2011 Part I).

Run: ``OPENBLAS_NUM_THREADS=1 python benchmarks/rotations.py`` (``--count N`` to change the 10^4 Haar
rotations per n, ``--repeat`` the interleaved timing rounds). Prints time per rotation (best and median of
the rounds), the speed-up over the scipy loop measured within each round (min and median), worst and
median reconstruction error ‖R − Π R_i‖_F; then the worst error per method on the adversarial set
(equal, isoclinic, right-isoclinic, close, near-π, π).
clifford's invariant_decomposition (``rotor_split``, Roelfs & De Keninck's closed-form split) works on
multivectors one at a time: it runs on fewer rotations (``--clifford-count``, default 200) and its time per
rotation is reported from those. It is in no PyPI release of clifford (1.5.1 is the latest), so when it is not
importable the benchmark runs :func:`symnum.rotations.baselines.invariant_split_rotation`, a float64
re-implementation of that code, labelled "clifford algorithm, symnum re-implementation"; it builds dense
``2^n`` tables, so it runs for ``n <= --clifford-max-n`` (default 8). Its columns: ``refused`` (clifford's
``|det| < 1e-12`` refusal of the left inverse), the worst error by clifford's own path (rotor product back to
a matrix), the worst error with each factor taken as one planar rotation (what ``decompose().error``
measures), and the same two without the refusal (``det_check=False``). There is no external baseline for the
rotor exp/log of :mod:`symnum.rotations.logexp` (timed last, against scipy.linalg.expm/logm).

Issue 20: the GA route with its data-driven grouping (``decompose(r)``, β from the data, refined, checked
and redone where the noise does not explain the error) beside today's code (``--baseline``, default
``/work/baseline``; its ``symnum/rotations`` is loaded under another name, so that both run in one process,
interleaved): its default β = 15° (wrong on most exact rotations with angles uniform in (−π, π)) and its
β = 0. Ratios are ours / baseline per round, in CPU time (``time.process_time``). ``--adaptive-only`` runs
that section alone.
"""

import argparse
import importlib.util
import os
import sys
import time
import warnings

import numpy as np
import scipy.linalg

from symnum.rotations import adversarial_rotations, decompose, random_rotations
from symnum.rotations.baselines import invariant_split_rotation
from symnum.rotations.decompose import schur_one


def scipy_loop(r):
    """The per-matrix loop a user would write: scipy.linalg.schur + blocks → planes and angles."""
    out = []
    for m in r:
        angles, planes, _ = schur_one(m)
        out.append((angles, planes))
    return out


def scipy_loop_error(r, result):
    from symnum.rotations.decompose import plane_rotation

    errs = []
    for m, (angles, planes) in zip(r, result, strict=True):
        rec = np.eye(m.shape[0])
        for a, p in zip(angles, planes, strict=True):
            rec = rec @ plane_rotation(p[0], p[1], a)
        errs.append(np.linalg.norm(m - rec))
    return np.array(errs)


def clifford_errors(r):
    """clifford's invariant decomposition (``clifford.invariant_decomposition``, clifford >= 1.4 API):
    the rotor of each matrix, ``rotor_split`` into commuting simple rotors, their product back to a matrix."""
    import clifford
    from clifford.invariant_decomposition import rotor_split

    n = r.shape[-1]
    layout, blades = clifford.Cl(n)
    e = [blades[f"e{i + 1}"] for i in range(n)]
    errs = []
    for m in r:
        rotor = _clifford_rotor(layout, e, m)
        rec_rotor = layout.scalar
        for part in rotor_split(rotor, roots=True):
            rec_rotor = rec_rotor * part
        rec = np.array(
            [[(rec_rotor * e[j] * ~rec_rotor | e[i]).value[0] for j in range(n)] for i in range(n)]
        )
        errs.append(np.linalg.norm(m - rec))
    return np.array(errs)


def _clifford_rotor(layout, e, m):
    """A rotor of a matrix by symnum (exact construction) converted to clifford's layout."""
    from symnum.algebra import Algebra, matrix_to_rotor

    n = m.shape[0]
    ours = matrix_to_rotor(m, Algebra(n))
    out = 0 * layout.scalar
    for mask, value in zip(ours.masks, ours.values, strict=True):
        blade = layout.scalar
        for i in range(n):
            if mask >> i & 1:
                blade = blade * e[i]
        out = out + float(value) * blade
    return out


REIMPLEMENTATION = "clifford algorithm, symnum re-implementation"


def clifford_available():
    try:
        from clifford.invariant_decomposition import rotor_split  # noqa: F401
    except ImportError:
        return False
    return True


def _worst(err):
    """Worst finite error and the count of non-finite ones (refused, NaN or overflow)."""
    bad = ~np.isfinite(err)
    return (np.max(err[~bad]) if (~bad).any() else np.nan), int(bad.sum())


def reimplementation_cells(r, faithful=None):
    """Worst errors of the re-implementation: clifford's code, then without its determinant refusal.

    Returns the text cells and whether the baseline exceeds 1e-8 on ``r`` (a refusal counts as exceeding).
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # overflow in the degenerate splits is part of what is measured
        faithful = invariant_split_rotation(r) if faithful is None else faithful
        plain = invariant_split_rotation(r, det_check=False)
    rotor, _ = _worst(faithful.rotor_error)
    planes, _ = _worst(faithful.error)
    rotor_p, bad_rp = _worst(plain.rotor_error)
    planes_p, bad_pp = _worst(plain.error)
    exceeds = bool(
        not faithful.mask.all() or not np.nanmax(np.r_[faithful.error, faithful.rotor_error]) <= 1e-8
    )
    cells = (
        f"refused {int((~faithful.mask).sum()):>3}/{len(r)} rotor {rotor:7.1e} planes {planes:7.1e}"
        f" | no det test: rotor {rotor_p:7.1e} planes {planes_p:7.1e} (non-finite {max(bad_rp, bad_pp)})"
    )
    return cells, exceeds


def timed(func, *args):
    start = time.perf_counter()
    out = func(*args)
    return out, time.perf_counter() - start


def interleaved(funcs, repeat):
    """Times of ``repeat`` rounds, each calling every function once in turn, as ``{name: array}``.

    Interleaving exposes every method to the same load of the shared machine; the per-round ratios
    (baseline / ours in the same round) are what the speed-up claims quote.
    """
    times = {name: [] for name in funcs}
    for _ in range(repeat):
        for name, func in funcs.items():
            times[name].append(timed(func)[1])
    return {name: np.array(t) for name, t in times.items()}


def load_baseline(root):
    """``symnum.rotations.decompose`` of the checkout at ``root``, imported as ``baseline_rotations``."""
    package = os.path.join(root, "symnum", "rotations")
    if not os.path.isdir(package):
        return None
    name = "baseline_rotations"
    spec = importlib.util.spec_from_file_location(
        name, os.path.join(package, "__init__.py"), submodule_search_locations=[package]
    )
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def cpu_interleaved(funcs, repeat):
    """CPU seconds of ``repeat`` rounds, every function once per round, as ``{name: array}``."""
    times = {name: [] for name in funcs}
    for _ in range(repeat):
        for name, func in funcs.items():
            start = time.process_time()
            func()
            times[name].append(time.process_time() - start)
    return {name: np.array(t) for name, t in times.items()}


def adaptive_vs_baseline(dims, count, repeat, root):
    """The GA route with the data-driven grouping against today's GA (β = 15° default, and β = 0)."""
    base = load_baseline(root)
    print(
        f"\nGA with the data-driven beta (issue 20) vs today's code at {root}; {count} rotations per n"
        " and kind,"
    )
    print(
        f"{repeat} interleaved rounds, CPU us per rotation (median); ratio = ours / today's, median over"
        " rounds"
    )
    if base is None:
        print(f"  baseline not found at {root}: pass --baseline DIR")
        return
    rng = np.random.default_rng(20)
    print(
        f"{'n':>3} {'kind':<8} {'ours us':>8} {'today b=15':>10} {'ratio':>6} {'today b=0':>10} {'ratio':>6}"
        f" {'ours worst err':>14} {'masked':>6} {'b=15 worst':>10} {'b=15 >1e-8':>10}"
    )
    for n in dims:
        cases = {
            "haar": random_rotations(n, count, rng),
            "uniform": random_rotations(n, count, rng, angles=rng.uniform(-np.pi, np.pi, (count, n // 2))),
        }
        for kind, r in cases.items():
            funcs = {
                "ours": lambda r=r: decompose(r, "ga"),
                "b15": lambda r=r: base.decompose(r, "ga"),
                "b0": lambda r=r: base.decompose(r, "ga", beta=0),
            }
            for f in funcs.values():
                f()  # warm up (imports, caches)
            t = cpu_interleaved(funcs, repeat)
            ours = decompose(r, "ga")
            old = base.decompose(r, "ga").error
            us = {k: 1e6 * np.median(v) / count for k, v in t.items()}
            print(
                f"{n:>3} {kind:<8} {us['ours']:8.2f} {us['b15']:10.2f} {np.median(t['ours'] / t['b15']):6.2f}"
                f" {us['b0']:10.2f} {np.median(t['ours'] / t['b0']):6.2f} {ours.error.max():14.1e}"
                f" {int((~ours.mask).sum()):>6} {old.max():10.1e} {(old > 1e-8).mean():10.1%}"
            )


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--count", type=int, default=10_000)
    parser.add_argument("--clifford-count", type=int, default=200)
    parser.add_argument("--clifford-max-n", type=int, default=8, help="largest n for the re-implementation")
    parser.add_argument("--adversarial-count", type=int, default=200, help="rotations per kind and n")
    parser.add_argument(
        "--baseline-adversarial-count", type=int, default=50, help="of those, for the baseline"
    )
    parser.add_argument("--dims", type=int, nargs="+", default=[4, 8, 12])
    parser.add_argument("--repeat", type=int, default=7, help="interleaved timing rounds per n")
    parser.add_argument("--baseline", default="/work/baseline", help="checkout of today's code (issue 20)")
    parser.add_argument("--adaptive-only", action="store_true", help="only the issue-20 section")
    args = parser.parse_args()
    if args.adaptive_only:
        adaptive_vs_baseline(args.dims, args.count, args.repeat, args.baseline)
        return
    rng = np.random.default_rng(0)
    print(
        f"{args.count} Haar rotations per n, {args.repeat} interleaved rounds; us per rotation"
        " (best, median); speed-up = scipy loop time / ours in the same round (min, median over the rounds)"
        " and best loop time / best time (the timeit convention: the least disturbed rounds)"
    )
    print(
        f"{'n':>3} {'method':<30} {'best us':>8} {'median us':>9} {'worst err':>10} {'median err':>10}"
        f" {'speed-up min':>12} {'median':>7} {'best/best':>9}"
    )
    for n in args.dims:
        r = random_rotations(n, args.count, rng)
        err_loop = scipy_loop_error(r, scipy_loop(r))
        errs = {"scipy.linalg.schur loop": err_loop}
        funcs = {"scipy.linalg.schur loop": lambda r=r: scipy_loop(r)}
        for method in ("schur", "ga"):
            name = f"symnum {method}" + (" (batched)" if method == "schur" else " (beta=0)")
            errs[name] = decompose(r, method, beta=0).error
            funcs[name] = lambda r=r, m=method: decompose(r, m, beta=0)
        funcs["(schur only, no planes)"] = lambda r=r: [scipy.linalg.schur(m, output="real") for m in r]
        times = interleaved(funcs, args.repeat)
        sub = r[: args.clifford_count]
        baseline_line = None
        if clifford_available():
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    err_c, t_c = timed(clifford_errors, sub)
                name = f"clifford invariant_decomp ({len(sub)})"
                errs[name], times[name] = err_c, np.array([t_c * len(r) / len(sub)])
            except Exception as exc:  # noqa: BLE001 - report, do not stop the benchmark
                print(f"{n:>3} clifford failed: {type(exc).__name__}: {exc}")
        elif n <= args.clifford_max_n:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                split, t_c = timed(invariant_split_rotation, sub)
            cells, _ = reimplementation_cells(sub, split)
            baseline_line = f"{n:>3} {REIMPLEMENTATION} ({len(sub)}): {1e6 * t_c / len(sub):.0f} us; {cells}"
        else:
            baseline_line = f"{n:>3} {REIMPLEMENTATION}: not run (n > --clifford-max-n, dense 2^n tables)"
        loop = times["scipy.linalg.schur loop"]
        for name, t in times.items():
            us = 1e6 * t / len(r)
            err = errs.get(name)
            cells = f"{np.max(err):10.1e} {np.median(err):10.1e}" if err is not None else " " * 21
            ratio = loop / t if len(t) == len(loop) else loop.min() / t
            print(
                f"{n:>3} {name:<30} {us.min():8.2f} {np.median(us):9.2f} {cells}"
                f" {ratio.min():11.1f}x {np.median(ratio):6.1f}x {loop.min() / t.min():8.1f}x"
            )
        if baseline_line:
            print(baseline_line)
    baseline = "clifford invariant_decomposition" if clifford_available() else REIMPLEMENTATION
    print(
        f"\nadversarial set ({args.adversarial_count} of each kind per n, the first"
        f" {args.baseline_adversarial_count} for the baseline: {baseline}): worst reconstruction error;"
        " target: ours <= 1e-12 where the baseline exceeds 1e-8 (a refusal counts as exceeding)"
    )
    for n in args.dims:
        adv = adversarial_rotations(n, args.adversarial_count, np.random.default_rng(n))
        for kind, r in adv.items():
            schur, ga = decompose(r, "schur").error.max(), decompose(r, "ga", beta=0).error.max()
            ours = max(schur, ga)
            cells = [f"{kind:<16}", f"schur {schur:.1e}", f"ga {ga:.1e}"]
            sub, exceeds = r[: args.baseline_adversarial_count], None
            if clifford_available():
                try:
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        worst = clifford_errors(sub).max()
                    cells.append(f"clifford {worst:.1e}")
                    exceeds = not worst <= 1e-8
                except Exception as exc:  # noqa: BLE001
                    cells.append(f"clifford failed ({type(exc).__name__})")
                    exceeds = True
            elif n <= args.clifford_max_n:
                text, exceeds = reimplementation_cells(sub)
                cells.append(text)
            else:
                cells.append("baseline not run (n > --clifford-max-n)")
            if exceeds:
                cells.append("target " + ("met" if ours <= 1e-12 else "NOT met"))
            print(f"{n:>3} " + "  ".join(cells))
    logexp_timings(args.dims, min(args.count, 1000))
    adaptive_vs_baseline(args.dims, args.count, args.repeat, args.baseline)


def logexp_timings(dims, count):
    """Rotor exp/log of random bivectors (float batches) against scipy's expm/logm of the matrices."""
    from symnum.algebra import Algebra, rotor_to_matrix
    from symnum.rotations import bivector_split, rotor_exp, rotor_log

    print(
        f"\nrotor exp/log ({count} random bivectors, rotation angles < pi); no external GA baseline exists:"
    )
    print(
        "clifford.invariant_decomposition is not in the PyPI release (1.5.1); its exp/log are not"
        " re-implemented here"
    )
    rng = np.random.default_rng(1)
    for n in [d for d in dims if d <= 8]:
        alg = Algebra(n)
        c = rng.normal(size=(count, n * (n - 1) // 2))
        parts = bivector_split(alg.multivector(c, grade=2))
        top = np.max(np.stack([np.sqrt(-(p * p)["e"]) for p in parts], -1), -1, keepdims=True)
        c *= rng.uniform(0.05, 1.5, size=(count, 1)) / top
        b = alg.multivector(c, grade=2)
        r, t_exp = timed(rotor_exp, b)
        log, t_log = timed(rotor_log, r)
        i, j = np.triu_indices(n, 1)
        a = np.zeros((count, n, n))
        a[:, j, i], a[:, i, j] = c, -c
        m, t_expm = timed(lambda x: np.stack([scipy.linalg.expm(-2 * y) for y in x]), a)
        _, t_logm = timed(lambda x: np.stack([scipy.linalg.logm(y) for y in x]), m)
        err_exp = np.abs(rotor_to_matrix(r) - m).max()
        err_log = np.abs(log.coefficients(2) - c).max()
        print(
            f"{n:>3} rotor_exp {1e6 * t_exp / count:8.1f} us (max |M - expm| {err_exp:.1e})  "
            f"rotor_log {1e6 * t_log / count:8.1f} us (max |log - B| {err_log:.1e})  "
            f"scipy expm {1e6 * t_expm / count:6.1f} us  logm {1e6 * t_logm / count:6.1f} us"
        )


if __name__ == "__main__":
    main()
