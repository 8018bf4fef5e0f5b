"""Bondyfalat 2000, Part III ch. 4 §4.2.2: the Place des Arcades (Valbonne) — a constrained 3-D model.

The MAPLE-like description (``data/arcades.mpl``, as printed) is parsed by our own grammar
(:mod:`symnum.vision.scene_model`): 23 points, 8 planes, 17 lines, 114 constraint statements (108
distinct). Algorithm 5 (:mod:`symnum.proving.order`) gives the constructive order, 30 free parameters and a
triangular set of 131 polynomials whose first and last members are compared with the printed ones. The
thesis's photographs are not available: a consistent synthetic Arcades model (every constraint exact) is
photographed by three cameras with Gaussian pixel noise, a model is triangulated, and the constrained
bundle adjustment driven by the triangular set (:func:`symnum.vision.constrained.fit`, §8) fits the 30
free parameters (and the camera poses): the fitted model satisfies every constraint to rounding while its
reprojection RMS is about σ.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import sympy

from symnum.reproduce import item
from symnum.vision import constrained as C
from symnum.vision.scene_model import read_model

DATA = Path(__file__).resolve().parent / "data"


def _members(par):
    """Compare the ends of our triangular set with the printed members (spec §7.3)."""
    S = {str(s): s for n in par.objects for s in par.symbols(n)}

    def v(name):
        return S[name]

    first = [
        v("p6[3]") * v("l1[3]") - v("p6[1]") + v("l1[1]"),
        v("p6[2]") - v("l1[2]") - v("p6[3]") * v("l1[4]"),
    ]
    last = [
        sum(v(f"{p}[{k}]") * v(f"{h}[{k}]") for k in (1, 2, 3)) + 1 for p, h in (("p1", "H1"), ("p5", "H2"))
    ]
    first_ok = all(
        sympy.expand(a - b) == 0 or sympy.expand(a + b) == 0
        for a, b in zip(par.polynomials[:2], first, strict=True)
    )
    last_ok = [sympy.expand(p) for p in par.polynomials[-2:]] == [sympy.expand(p) for p in last]
    return first_ok, last_ok


def _per_object(free):
    counts = {}
    for s in free:
        name = str(s).split("[")[0]
        counts[name] = counts.get(name, 0) + 1
    return ", ".join(f"{n} {counts[n]}" for n in sorted(counts))


def _trial(par, model, truth, A, poses, sigma, seed, refine):
    X = par.point_array(truth)
    P = np.stack([A @ np.c_[R, t] for R, t in poses])
    h = np.einsum("vij,nj->vni", P, np.c_[X, np.ones(len(X))])
    rng = np.random.default_rng(seed)
    pix = h[..., :2] / h[..., 2:]
    obs = pix + sigma * rng.standard_normal(pix.shape)
    start = pix + max(sigma, 0.5) * rng.standard_normal(pix.shape)  # the triangulated first model
    triangulated = C.triangulate(P, start if sigma == 0 else obs)
    approx = C.approximate_model(
        model.objects, model.statements, dict(zip(par.points, triangulated, strict=True))
    )
    res = C.fit(par, obs, A, poses, par.free_near(approx), refine_cameras=refine)
    fitted = par.point_array(res.coordinates)
    return {
        "sigma": sigma,
        "seed": seed,
        "refine_cameras": refine,
        "rms_px": res.rms,
        "constraint_max": res.constraint_max,
        "triangulation_rms_3d": float(np.sqrt(np.mean((triangulated - X) ** 2))),
        "fitted_rms_3d": float(np.sqrt(np.mean((fitted - X) ** 2))) if not refine else np.nan,
        "nfev": res.nfev,
        "success": res.success,
    }, res


@item(
    "bondyfalat2000:arcades",
    kind="exact",
    title="Place des Arcades: description, triangular set, fitted model",
)
def compute(ctx):
    model = read_model(DATA / "arcades.mpl")
    counts = model.counts()
    par = C.Parametrisation.build(model)
    first_ok, last_ok = _members(par)
    truth = C.arcades_scene(model)
    A, poses = C.arcades_views(3)
    sigmas = [0.0, 1.0] if ctx.quick else [0.0, 0.25, 0.5, 1.0, 2.0]
    seeds = range(ctx.repeats(5, 1))
    rows, fitted = [], None
    for sigma in sigmas:
        for seed in seeds:
            for refine in (False, True):
                row, res = _trial(par, model, truth, A, poses, sigma, ctx.seed + seed, refine)
                rows.append(row)
                if sigma == 1.0 and seed == 0 and not refine:
                    fitted = res
    frame = pd.DataFrame(rows)
    ctx.write_table(frame)
    noisy = frame[frame.sigma > 0]
    ratio = noisy.rms_px / noisy.sigma
    _figure(ctx, par, fitted)
    return {
        "points": counts["points"],
        "planes": counts["planes"],
        "lines": counts["lines"],
        "objects": counts["objects"],
        "statements": counts["statements"],
        "distinct_statements": counts["distinct"],
        "order_has_every_object_once": sorted(par.order) == sorted(model.objects),
        "free_parameters": len(par.free),
        "dependent_coordinates": len(par.dependent),
        "triangular_polynomials": len(par.polynomials),
        "free_parameters_per_object": _per_object(par.free),
        "first_members_up_to_sign": bool(first_ok),
        "last_members": bool(last_ok),
        "constraint_max": float(frame.constraint_max.max()),
        "rms_over_sigma": float(ratio.max()),
        "sigma_over_rms": float((1 / ratio).max()),
        "sigma0_reprojection_rms": float(frame[frame.sigma == 0].rms_px.max()),
        # the constraints correct the triangulated model (not in every trial: LM can stop in a local
        # minimum, e.g. seed 4 at sigma = 1 ends at RMS 1.02 px where a start at the truth reaches 0.85 px)
        "median_3d_error_ratio": float(
            np.median(noisy.fitted_rms_3d.dropna() / noisy.triangulation_rms_3d[~noisy.refine_cameras])
        ),
    }


def _figure(ctx, par, fitted):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    C.draw_model(par, fitted.coordinates, ax=ax, frame=C.arcades_frame)
    ax.set_title(f"Place des Arcades, constrained fit (σ = 1 px, RMS {fitted.rms:.2f} px)")
    ctx.save_figure(fig)


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "bondyfalat2000:arcades"]))
