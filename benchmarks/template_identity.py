"""The solver template's results before and after a change: roots, residuals and masks on seeded instances.

``python benchmarks/template_identity.py /tmp/template_before.npz`` saves them; ``--compare`` reruns and
prints the largest differences against the saved file (roots: relative to max(1, |root|); residuals
where both are finite; masks: how many entries differ). Instances: 10⁴ P3P systems (2.1) in the test's
range and 10⁴ in a wider one (near-degenerate triangles and angles: the eigenvectors are less accurate
there and Newton does more), through the symbolic and the numeric Schur complement.
"""

import argparse
import sys

import numpy as np

from symnum import polys
from symnum.polys import systems


def instances(count, rng, angles=(0.3, 1.2), sides=(0.8, 2.0)):
    a = rng.uniform(*angles, size=(count, 3))
    s = rng.uniform(*sides, size=(count, 3))
    return np.column_stack([np.cos(a), s])


def run(count=10**4):
    out = {}
    cases = {
        "test": instances(count, np.random.default_rng(0)),
        "wide": instances(count, np.random.default_rng(1), angles=(0.01, 3.1), sides=(0.01, 5.0)),
    }
    for symbolic in (True, False):
        template = polys.compile_solver(*systems.p3p(), systems.P3P_PARAMS, symbolic=symbolic)
        for name, values in cases.items():
            sol = template(values)
            key = f"{name}_{'symbolic' if symbolic else 'numeric'}"
            out[key + "_roots"], out[key + "_residual"], out[key + "_mask"] = (
                sol.roots,
                sol.residuals,
                sol.mask,
            )
    return out


def compare(saved, now):
    worst = 0.0
    for key in sorted(k[: -len("_roots")] for k in saved if k.endswith("_roots")):
        r0, r1 = saved[key + "_roots"], now[key + "_roots"]
        e0, e1 = saved[key + "_residual"], now[key + "_residual"]
        m0, m1 = saved[key + "_mask"], now[key + "_mask"]
        both = np.isfinite(r0).all(axis=-1) & np.isfinite(r1).all(axis=-1)
        d = np.abs(r0 - r1).max(axis=-1) / np.maximum(1.0, np.abs(r0).max(axis=-1))
        d_all = float(d[both].max(initial=0.0))
        d_mask = float(d[both & m0 & m1].max(initial=0.0))
        fin = np.isfinite(e0) & np.isfinite(e1)
        print(
            f"{key:16s} roots max rel diff {d_all:.3e} (certified both: {d_mask:.3e}), "
            f"entries > 1e-12: {int((d[both] > 1e-12).sum())} of {d.size}, "
            f"residual max diff {float(np.abs(e0 - e1)[fin].max(initial=0.0)):.3e}, "
            f"finite-ness differs {int((np.isfinite(e0) != np.isfinite(e1)).sum())}, "
            f"mask differs {int((m0 != m1).sum())} ({int(m0.sum())} -> {int(m1.sum())} certified)"
        )
        worst = max(worst, d_mask)
    return worst


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("path", help="the .npz to write (or, with --compare, to read)")
    p.add_argument("--compare", action="store_true")
    p.add_argument("--count", type=int, default=10**4)
    args = p.parse_args(argv)
    now = run(args.count)
    if not args.compare:
        np.savez(args.path, **now)
        print(f"saved {len(now)} arrays to {args.path}")
        return 0
    worst = compare(dict(np.load(args.path)), now)
    print(f"largest difference of a root certified before and after: {worst:.3e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
