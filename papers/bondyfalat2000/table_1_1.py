"""Bondyfalat 2000, Part I ch. 1 §1.3.3, Table 1.1: inverse power iteration (Alg. 4) on Macaulay matrices.

The thesis does not give its systems' coefficients, only their families (spec §2.7): sXYZ… are few-monomial
systems of degrees X, Y, Z…, sq4..sq6 intersections of quadrics; we draw look-alike instances
(:func:`symnum.polys.systems.table_system`), one per seed, 12 seeds (also with ``--quick``: the bands must
not change with the mode). N and D follow from the degrees and are exact. The nonzeros of S and the
iteration count k depend on the unknown instance: the printed value (one instance) is held to the 95 %
prediction band of our 12 instances (k on a log scale). The roots Alg. 4 returns are checked on the float
path: their median relative backward error in the original polynomials stays below the printed ε = 10⁻⁴.
Times are
printed beside the thesis's (Dec Alpha, C++) only, never compared; ``benchmarks/polys.py`` times them.
The printed N = 364 of s455 contradicts D = 100 (spec §8 erratum 10, ERRATA.md): ours is 455.
"""

import time

import numpy as np
import pandas as pd
import sympy as sp

from symnum import polys
from symnum.polys import systems
from symnum.reproduce import Repetitions, item

PRINTED = {  # N, nonzeros, D, n, k, T (s): Table 1.1 as printed
    "s44": (36, 138, 16, 2, 7, 0.050),
    "s442": (165, 821, 32, 3, 6, 0.151),
    "s4422": (715, 3704, 64, 4, 8, 1.179),
    "s455": (364, 1664, 100, 3, 6, 2.331),
    "s2445": (1820, 8795, 160, 4, 8, 4.323),
    "s22445": (8568, 41942, 320, 5, 8, 28.213),
    "sq4": (126, 585, 16, 4, 5, 0.313),
    "sq5": (462, 2175, 32, 5, 44, 2.135),
    "sq6": (1716, 7973, 64, 6, 52, 49.397),
    "sing": (210, 4998, 21, 2, 14, 0.438),
}


#: Alg. 4's error shrinks like |λ_1/λ_2|^k (Remark 6): for a random f_0 that ratio is sometimes close to 1 (a
#: near-tie in modulus of the two smallest |f_0(ζ)|: sq4 and sq5 with seed 0 have 0.991 and 0.988, hence
#: ~10³ iterations), so k is a median over several instances and the cap is far above the printed k.
MAXITER = 5000
SEEDS = 12


def build_row(name, seed=0):
    """The matrix of one Table 1.1 instance: the Macaulay matrix of (f_0, f_1..f_n) for a random complex
    linear f_0, or the Prop. 9 matrix of `sing` with f_0 = x − 4 (scaled coordinates)."""
    system, gens = systems.table_system(name, rng=seed)
    if name == "sing":
        # f_0 = x − 4 after the scaling x = 4X, y = 4Y (spec §2.7 [C]); the Prop. 9 matrix at ν = 19.
        x, y = gens
        scaled = [sp.expand(f.subs({x: 4 * x, y: 4 * y}, simultaneous=True)) for f in system]
        scaled = [sp.expand(f / max(abs(c) for c in sp.Poly(f, x, y).coeffs())) for f in scaled]
        return polys.overdetermined_multiplication_matrix(scaled, gens, f0=x - 1, nu=19)
    # A complex random f_0: a real one ties conjugate roots in modulus and the iteration cannot converge.
    rng = np.random.default_rng(seed)
    u = rng.standard_normal(len(gens) + 1) + 1j * rng.standard_normal(len(gens) + 1)
    f0 = {tuple(int(k_ == i) for k_ in range(len(gens))): complex(u[i + 1]) for i in range(len(gens))}
    f0[tuple([0] * len(gens))] = complex(u[0])
    return polys.macaulay_matrix(system, gens, f0=f0, format="sparse")


def backward_error(system, gens, root):
    """max_i |f_i(ζ)| / Σ_α |c_{i,α}| ρ^{|α|}, ρ = max(1, ‖ζ‖_∞): the relative backward error of
    :class:`symnum.polys.Solutions`, evaluated here on the original polynomials (not the matrix)."""
    root = np.asarray(root, dtype=complex)
    rho = max(1.0, float(np.abs(root).max()))
    worst = 0.0
    for f in system:
        terms = sp.Poly(f, *gens).terms()
        value = sum(complex(c) * np.prod(root ** np.array(e)) for e, c in terms)
        scale = sum(abs(complex(c)) * rho ** sum(e) for e, c in terms)
        worst = max(worst, abs(value) / scale)
    return worst


def run_row(name, seed=0):
    """Build the matrix of one instance and run Alg. 4 to ε = 1e-4; returns the row's figures (T: both)."""
    start = time.perf_counter()
    mat = build_row(name, seed)
    if name == "sing":
        size, nnz, dim, n = mat.square.shape[0], int(np.count_nonzero(mat.square)), mat.delta, 2
    else:
        size, nnz, dim, n = mat.size, mat.nnz(), mat.delta, len(mat.gens)
    res = polys.inverse_power(mat, rng=seed, tol=1e-4, maxiter=MAXITER, solver="block")
    seconds = time.perf_counter() - start
    return {
        # sing's matrix is built in the coordinates x = 4X (spec §2.7 [C])
        "backward_error": backward_error(
            *systems.table_system(name, rng=seed), res.root * (4 if name == "sing" else 1)
        ),
        "N": size,
        "nonzeros": nnz,
        "D": dim,
        "n": n,
        "k": res.iterations,
        "T": seconds,
        "converged": res.converged,
    }


@item(
    "bondyfalat2000:table-1.1",
    kind="statistical",
    title="Table 1.1: inverse power method on Macaulay matrices",
)
def compute(ctx):
    rows, out = [], {}
    seeds = [ctx.seed + j for j in range(SEEDS)]
    errors, converged = [], True
    for name, printed in PRINTED.items():
        runs = [run_row(name, s) for s in seeds]
        ours, ks = runs[0], [r["k"] for r in runs]
        rows.append(
            {
                "ex.": name,
                "N": ours["N"],
                "N thesis": printed[0],
                "S nonzeros": ours["nonzeros"],
                "S thesis": printed[1],
                "D": ours["D"],
                "D thesis": printed[2],
                "n": ours["n"],
                "k (median)": float(np.median(ks)),
                "k range": f"{min(ks)}-{max(ks)}",
                "k thesis": printed[4],
                "converged": f"{sum(r['converged'] for r in runs)}/{len(runs)}",
                "max backward error": f"{max(r['backward_error'] for r in runs):.2e}",
                "T (s, median)": round(float(np.median([r["T"] for r in runs])), 3),
                "T thesis (s)": printed[5],
                "note": "printed N = 364 contradicts D = 100 (ERRATA.md)" if name == "s455" else "",
            }
        )
        for key in ("N", "D"):
            out[f"{key}_{name}"] = ours[key]
        out[f"nonzeros_{name}"] = Repetitions([r["nonzeros"] for r in runs])
        out[f"k_{name}"] = Repetitions(ks)
        errors += [r["backward_error"] for r in runs]
        converged &= all(r["converged"] for r in runs)
    # the typical root: the slowest instances (|λ_1/λ_2| ≈ 0.99) stop with an error above their last step
    out["root_backward_error"] = float(np.median(errors))
    out["converged"] = bool(converged)
    ctx.write_table(pd.DataFrame(rows))
    return out


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "bondyfalat2000:table-1.1"]))
