"""Issue 20: the cost of the validity convention (residual and reason on every result) and of the fixes,
ours against today's code (``--baseline``, default ``/work/baseline``) in one process, interleaved.

- P3P poses (``method="fast"``, Lambda Twist): today's module ``symnum/vision/p3p.py`` is loaded from the
  baseline under another name (it uses today's kernels of this checkout).
- ``solve_system`` on the benchmark systems (balancing, the row-scaled condition number, the cond(D) check):
  the baseline's ``symnum/polys/solve.py`` is loaded the same way.

Run: ``OPENBLAS_NUM_THREADS=1 python benchmarks/validity.py``. Prints CPU time (``time.process_time``) per
call, median over interleaved rounds, and the ratio ours / today's (median of the per-round ratios).
"""

import argparse
import importlib.util
import os
import sys
import time

import numpy as np

from symnum import polys
from symnum.vision import p3p


def load(root, relative, name):
    """The module at ``root/relative`` imported as ``name`` (a package-relative import resolves in
    symnum.polys, where solve.py lives)."""
    path = os.path.join(root, relative)
    if not os.path.exists(path):
        return None
    package = "symnum.polys" if relative.endswith("polys/solve.py") else None
    spec = importlib.util.spec_from_file_location(f"{package}.{name}" if package else name, path)
    module = importlib.util.module_from_spec(spec)
    if package:
        module.__package__ = package
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def rounds(funcs, repeat):
    times = {k: [] for k in funcs}
    for _ in range(repeat):
        for k, f in funcs.items():
            start = time.process_time()
            f()
            times[k].append(time.process_time() - start)
    return {k: np.array(v) for k, v in times.items()}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--baseline", default="/work/baseline")
    parser.add_argument("--n", type=int, default=100_000, help="P3P instances")
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    old_p3p = load(args.baseline, "symnum/vision/p3p.py", "baseline_p3p")
    old_solve = load(args.baseline, "symnum/polys/solve.py", "baseline_solve")
    if old_p3p is None or old_solve is None:
        print(f"baseline not found at {args.baseline}")
        return
    world, y, _, _ = p3p.random_instances(args.n, 0)
    funcs = {"ours": lambda: p3p.poses(world, y), "today": lambda: old_p3p.poses(world, y)}
    for f in funcs.values():
        f()
    t = rounds(funcs, args.repeat)
    print(f"P3P poses (fast), {args.n} instances, {args.repeat} rounds: CPU us per instance (median)")
    print(
        f"  ours {1e6 * np.median(t['ours']) / args.n:.3f}  today {1e6 * np.median(t['today']) / args.n:.3f}"
        f"  ratio {np.median(t['ours'] / t['today']):.3f}"
    )
    print(f"solve_system, {args.repeat} rounds: CPU ms per call (median)")
    for name, arg in (("katsura", 3), ("katsura", 4), ("eco", 5)):
        system, gens = getattr(polys.systems, name)(arg)
        funcs = {
            "ours": lambda s=system, g=gens: polys.solve_system(s, g, rng=0),
            "today": lambda s=system, g=gens: old_solve.solve_system(s, g, rng=0),
        }
        for f in funcs.values():
            f()
        t = rounds(funcs, args.repeat)
        print(
            f"  {name}({arg}): ours {1e3 * np.median(t['ours']):.1f}  today {1e3 * np.median(t['today']):.1f}"
            f"  ratio {np.median(t['ours'] / t['today']):.3f}"
        )


if __name__ == "__main__":
    main()
