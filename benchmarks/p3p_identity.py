"""P3P before/after identity check: 10^4 seeded instances through every public solver of
``symnum.vision.p3p``, saved to an .npz outside the repository, or compared with a saved run.

The instances: generic, coplanar and right-angle (Lambda Twist's protocol, :func:`p3p.random_instances`)
plus degenerate ones (collinear points, parallel bearings, NaN, points far from their origin). For each
method of :func:`p3p.poses` and :func:`p3p.distances` it stores R, t, mask, residual and the per-instance
code; for the régionnement helpers it stores :func:`p3p.complex_roots` and :func:`p3p.h_function`. With
``--compare`` it also calls :func:`p3p.poses` on each instance alone (the single-instance path) and
compares those with the saved batched ``fast`` results.

Solutions are compared as sets per instance (the order of the slots of ``poses`` is free): each valid
solution of one run is matched to the nearest valid one of the other, and the largest such distance is
printed, relative to the scale of the instance; masks and codes must agree exactly.

    python benchmarks/p3p_identity.py                 # writes /tmp/p3p_before.npz
    python benchmarks/p3p_identity.py --compare       # reruns and compares with it
"""

import argparse

import numpy as np

from symnum.vision import p3p


def instances(n, seed):
    """n instances: 80 % generic, 8 % coplanar, 8 % right-angle, 4 % degenerate."""
    rng = np.random.default_rng(seed)
    parts = []
    for kind, share in (("generic", 0.80), ("coplanar", 0.08), ("right-angle", 0.08)):
        world, y, _, _ = p3p.random_instances(int(n * share), rng, kind=kind)
        parts.append((world, y))
    world, y, _, _ = p3p.random_instances(n - sum(len(w) for w, _ in parts), rng)
    k = len(world) // 5
    world[:k, 2] = 2 * world[:k, 1] - world[:k, 0]  # collinear
    y[k : 2 * k, 1] = y[k : 2 * k, 0]  # parallel bearings
    y[2 * k : 3 * k, 0, 0] = np.nan  # not finite
    world[3 * k : 4 * k] += 1e9  # far from the origin: unverifiable
    world[4 * k :] *= rng.uniform(1e-3, 1e3, (len(world) - 4 * k, 1, 1))  # units (bearings kept)
    parts.append((world, y))
    return np.concatenate([w for w, _ in parts]), np.concatenate([v for _, v in parts])


def run(n, seed, single=False):
    world, y = instances(n, seed)
    out = {"world": world, "y": y}
    if single:  # one call per instance, stacked as a batch would be
        calls = [p3p.poses(world[k], y[k]) for k in range(len(world))]
        for i, name in enumerate(("R", "t", "mask")):
            out[f"single_{name}"] = np.stack([c[i] for c in calls])
        out["single_code"] = np.array([c.code for c in calls])
    for method in p3p.METHODS:
        res = p3p.poses(world, y, method=method)
        out[f"poses_{method}_R"], out[f"poses_{method}_t"], out[f"poses_{method}_mask"] = res
        out[f"poses_{method}_residual"], out[f"poses_{method}_code"] = res.residual, res.code
    # distances on the same instances' parameters (sides and angles from the bearings)
    a = np.linalg.norm(world[:, 1] - world[:, 2], axis=-1)
    b = np.linalg.norm(world[:, 0] - world[:, 2], axis=-1)
    c = np.linalg.norm(world[:, 0] - world[:, 1], axis=-1)
    u = y / np.linalg.norm(y, axis=-1, keepdims=True)
    angles = [np.arccos(np.clip((u[:, i] * u[:, j]).sum(-1), -1, 1)) for i, j in ((1, 2), (0, 2), (0, 1))]
    for method in p3p.METHODS:
        res = p3p.distances(a, b, c, *angles, method=method)
        out[f"distances_{method}_x"], out[f"distances_{method}_mask"] = res
        out[f"distances_{method}_residual"], out[f"distances_{method}_code"] = res.residual, res.code
    m = min(n, 2000)  # the régionnement helpers (Macaulay route + polish, all roots)
    out["complex_roots"] = p3p.complex_roots(a[:m], b[:m], c[:m], *(v[:m] for v in angles))
    out["h"], out["h_full"] = p3p.h_function(a[:m], b[:m], c[:m], *(v[:m] for v in angles))
    return out


def _set_distance(x, mx, y, my, scale):
    """Largest relative distance from a valid solution of one run to the nearest valid one of the other
    (both directions), per instance; inf where the counts differ."""
    worst = np.zeros(len(x))
    for k in np.flatnonzero(mx.any(axis=1) | my.any(axis=1)):
        a, b = x[k][mx[k]].reshape(mx[k].sum(), -1), y[k][my[k]].reshape(my[k].sum(), -1)
        if len(a) != len(b):
            worst[k] = np.inf
            continue
        d = np.abs(a[:, None] - b[None]).max(axis=-1) / scale[k]
        worst[k] = max(d.min(axis=1).max(), d.min(axis=0).max())
    return worst


def compare(before, after):
    world = before["world"]
    scale = 1 + np.abs(world).max(axis=(1, 2))
    ok = True
    for method in p3p.METHODS:
        key = f"poses_{method}"
        masks_equal = np.array_equal(before[key + "_mask"].sum(1), after[key + "_mask"].sum(1))
        codes_equal = np.array_equal(before[key + "_code"], after[key + "_code"])
        sol = [
            np.concatenate([d[key + "_R"].reshape(-1, 4, 9), d[key + "_t"]], axis=-1) for d in (before, after)
        ]
        dist = _set_distance(sol[0], before[key + "_mask"], sol[1], after[key + "_mask"], scale)
        print(
            f"poses {method:9s} valid {int(before[key + '_mask'].sum()):6d} -> "
            f"{int(after[key + '_mask'].sum()):6d}"
            f"  counts equal {masks_equal}  codes equal {codes_equal}  max rel. diff (R, t) {dist.max():.3e}"
        )
        ok &= masks_equal and codes_equal and dist.max() <= 1e-12
        key = f"distances_{method}"
        same_mask = np.array_equal(before[key + "_mask"], after[key + "_mask"])
        codes_equal = np.array_equal(before[key + "_code"], after[key + "_code"])
        x0, x1 = before[key + "_x"], after[key + "_x"]
        both = before[key + "_mask"] & after[key + "_mask"]
        rel = np.abs(x0 - x1).max(axis=-1) / np.abs(x0).max(axis=-1)
        diff = rel[both].max(initial=0.0)
        print(
            f"distances {method:5s} valid {int(before[key + '_mask'].sum()):6d} -> "
            f"{int(after[key + '_mask'].sum()):6d}  masks equal {same_mask}  codes equal {codes_equal}"
            f"  max rel. diff (slot by slot) {diff:.3e}"
        )
        ok &= same_mask and codes_equal and diff <= 1e-12
    if "single_R" in after:
        key = "poses_fast"
        same_mask = np.array_equal(before[key + "_mask"], after["single_mask"])
        codes_equal = np.array_equal(before[key + "_code"], after["single_code"])
        sol = [
            np.concatenate([R.reshape(-1, 4, 9), t], axis=-1)
            for R, t in ((before[key + "_R"], before[key + "_t"]), (after["single_R"], after["single_t"]))
        ]
        dist = _set_distance(sol[0], before[key + "_mask"], sol[1], after["single_mask"], scale)
        print(
            f"poses one call per instance vs batched fast before: masks equal {same_mask}  codes equal"
            f" {codes_equal}  max rel. diff (R, t) {dist.max():.3e}"
        )
        ok &= same_mask and codes_equal and dist.max() <= 1e-12
    r0, r1 = before["complex_roots"], after["complex_roots"]
    rel = np.nanmax(np.abs(r0 - r1) / np.abs(r0).max(axis=(-2, -1), keepdims=True))
    h0, h1 = before["h"], after["h"]
    hrel = np.nanmax(np.abs(h0 - h1) / np.abs(h0))
    same_sign = np.array_equal(np.sign(h0), np.sign(h1))
    print(
        f"complex_roots max rel. diff {rel:.3e}; h_function max rel. diff {hrel:.3e}, signs equal {same_sign}"
    )
    ok &= rel <= 1e-12 and same_sign
    print("IDENTICAL to 1e-12" if ok else "DIFFERENT")
    return ok


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10_000)
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--file", default="/tmp/p3p_before.npz")
    parser.add_argument("--compare", action="store_true", help="rerun and compare with --file")
    args = parser.parse_args(argv)
    out = run(args.n, args.seed, single=args.compare)
    if args.compare:
        with np.load(args.file) as saved:
            return 0 if compare(dict(saved), out) else 1
    np.savez_compressed(args.file, **out)
    print(f"saved {len(out)} arrays for {len(out['world'])} instances to {args.file}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
