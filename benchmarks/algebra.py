"""Side-by-side timings of `symnum.algebra` against clifford, kingdon and galgebra on the same inputs.

* 3D conformal R(4,1): the versor sandwich ``R X R~`` of a unit rotor and a vector, one call and a batch
  of ``--n`` (default 10^5) in one call (kingdon: ``R >> X``, clifford: ``R * X * ~R``);
* 3D PGA, signature (3,0,1): the geometric product of two dense multivectors, one call;
* Cl(4) symbolic: the geometric product of two general multivectors with sympy symbols (galgebra's
  ``ga.mv('a', 'mv')``).

Every timing is the median of ``--repeat`` runs in CPU time (:func:`time.process_time`, steadier than
wall time on a shared machine), BLAS on one thread; values are cross-checked between libraries first, and
the ratios symnum/kingdon and symnum/clifford are printed. The targets (issue 18, item 6): single sandwich
within 2x of kingdon's compiled path, >= 10^6 batched sandwiches per second, symbolic products >= 10x
faster than galgebra.

    python benchmarks/algebra.py [--repeat 7] [--n 100000] [--only sandwich,pga,symbolic]
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy is imported

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
import timeit  # noqa: E402

import numpy as np  # noqa: E402
import sympy  # noqa: E402

from symnum.algebra import Algebra, Multivector  # noqa: E402


def median_seconds(func, number, repeat):
    """Median CPU seconds per call of ``func`` over ``repeat`` runs of ``number`` calls."""
    runs = timeit.repeat(func, number=number, repeat=repeat, timer=time.process_time)
    return statistics.median(t / number for t in runs)


def _cold_median(func, setup, repeat):
    return statistics.median(
        timeit.repeat(func, setup=setup, number=1, repeat=repeat, timer=time.process_time)
    )


def unit_rotor(alg, rng, batch=()):
    """A unit rotor ``a b / |a||b|`` of two spacelike vectors of R(4,1), as {mask: coefficient}."""
    a, b = rng.normal(size=batch + (5,)), rng.normal(size=batch + (5,))
    a[..., 4], b[..., 4] = 0.5 * a[..., 0], 0.5 * b[..., 0]  # spacelike: a² = Σ a_i² − a_5² > 0
    r = alg.vector(a) * alg.vector(b)
    scale = 1 / np.sqrt(r.norm2())
    return {m: v * scale for m, v in zip(r.masks, r.values, strict=True)}


def fmt(seconds):
    return f"{seconds * 1e6:10.2f} us" if seconds < 1e-3 else f"{seconds * 1e3:10.2f} ms"


def report(rows):
    width = max(len(r[0]) for r in rows)
    for name, seconds, note in rows:
        print(f"  {name:<{width}}  {fmt(seconds)}  {note}")


def bench_sandwich(repeat, n):
    import clifford
    import kingdon

    print("3D conformal R(4,1): sandwich R X ~R (unit rotor, vector)")
    rng = np.random.default_rng(0)
    ours = Algebra(signature=(4, 1))
    r_coefs = unit_rotor(ours, rng)
    x_coefs = rng.normal(size=5)
    masks = sorted(r_coefs, key=ours.order_key)
    r, x = Multivector(ours, r_coefs), ours.vector(x_coefs)

    ka = kingdon.Algebra(4, 1)
    kr = ka.multivector(values=np.array([r_coefs[m] for m in masks]), keys=tuple(masks))
    kx = ka.vector(x_coefs)
    layout, _ = clifford.Cl(4, 1)
    full = np.zeros(32)
    for m in masks:
        full[ours.blade_masks.index(m)] = r_coefs[m]
    cr = layout.MultiVector(value=full)
    cx_value = np.zeros(32)
    cx_value[1:6] = x_coefs
    cx = layout.MultiVector(value=cx_value)

    mine = (r >> x).grade(1).coefficients()
    assert np.allclose(mine, (kr >> kx).values()), "kingdon disagrees"
    assert np.allclose(mine, (cr * cx * ~cr).value[1:6]), "clifford disagrees"

    single = {
        "symnum  r >> x": median_seconds(lambda: r >> x, 2000, repeat),
        "kingdon r >> x": median_seconds(lambda: kr >> kx, 2000, repeat),
        "clifford r * x * ~r": median_seconds(lambda: cr * cx * ~cr, 2000, repeat),
    }
    report([(k, v, "per call") for k, v in single.items()])
    ratio_single = single["symnum  r >> x"] / single["kingdon r >> x"]
    ratio_clifford = single["symnum  r >> x"] / single["clifford r * x * ~r"]
    print(f"  single sandwich: symnum/kingdon = {ratio_single:.2f}, symnum/clifford = {ratio_clifford:.2f}")

    rb_coefs = unit_rotor(ours, rng, (n,))
    xb = rng.normal(size=(n, 5))
    rb, xbv = Multivector(ours, rb_coefs), ours.vector(xb)
    krb = ka.multivector(values=np.array([rb_coefs[m] for m in masks]), keys=tuple(masks))
    kxb = ka.vector(np.ascontiguousarray(xb.T))
    mine = (rb >> xbv).grade(1).coefficients()
    assert np.allclose(mine, np.asarray((krb >> kxb).values()).T), "kingdon batch disagrees"
    batch = {
        "symnum  batch": median_seconds(lambda: rb >> xbv, 1, repeat),
        "kingdon batch": median_seconds(lambda: krb >> kxb, 1, repeat),
    }
    report([(k, v, f"for {n} sandwiches = {n / v:.3g} per second") for k, v in batch.items()])
    rate = n / batch["symnum  batch"]
    return ratio_single, rate


def bench_pga(repeat):
    import clifford
    import kingdon

    print("3D PGA (3,0,1): geometric product of two dense multivectors")
    rng = np.random.default_rng(1)
    ours = Algebra(metric=[0, 1, 1, 1], start=0)  # e0 null first, as kingdon and clifford order it
    va, vb = rng.normal(size=16), rng.normal(size=16)
    a, b = ours.multivector(va), ours.multivector(vb)
    ka = kingdon.Algebra(3, 0, 1)
    keys = tuple(ours.blade_masks)
    kab, kbb = ka.multivector(values=va, keys=keys), ka.multivector(values=vb, keys=keys)
    layout, _ = clifford.Cl(3, 0, 1)
    ca, cb = layout.MultiVector(value=va.copy()), layout.MultiVector(value=vb.copy())
    mine = (a * b).coefficients()
    kvals = dict(zip((kab * kbb).keys(), (kab * kbb).values(), strict=True))
    assert np.allclose(mine, [kvals.get(m, 0) for m in keys]), "kingdon disagrees"
    assert np.allclose(mine, (ca * cb).value), "clifford disagrees"
    times = {
        "symnum  a * b": median_seconds(lambda: a * b, 2000, repeat),
        "kingdon a * b": median_seconds(lambda: kab * kbb, 2000, repeat),
        "clifford a * b": median_seconds(lambda: ca * cb, 2000, repeat),
    }
    report([(k, v, "per call") for k, v in times.items()])
    return times["symnum  a * b"] / times["kingdon a * b"]


def bench_symbolic(repeat):
    from galgebra.ga import Ga

    print("Cl(4) symbolic: geometric product of two general multivectors (sympy coefficients)")
    ours = Algebra(4)
    names = ours.blade_names()
    a = ours.multivector([sympy.Symbol("a" + n[1:]) for n in names])
    b = ours.multivector([sympy.Symbol("b" + n[1:]) for n in names])
    ga, *_ = Ga.build("e1 e2 e3 e4", g=[1, 1, 1, 1])
    ga_a, ga_b = ga.mv("a", "mv"), ga.mv("b", "mv")
    start = time.perf_counter()
    mine = a * b
    cold = time.perf_counter() - start
    theirs = ga_a * ga_b
    scalar = theirs.scalar()  # galgebra's symbols are a, a__1, …, with assumptions: rename by name
    scalar = scalar.xreplace({s: sympy.Symbol(s.name.replace("__", "")) for s in scalar.free_symbols})
    assert sympy.expand(scalar - mine["e"]) == 0, "galgebra disagrees"
    # sympy caches every Add/Mul it builds: clear that cache before each product, or a repeat only looks up.
    cold_sympy = "from sympy.core.cache import clear_cache; clear_cache()"
    times = {
        "symnum   a * b": _cold_median(lambda: a * b, cold_sympy, repeat),
        "galgebra a * b": _cold_median(lambda: ga_a * ga_b, cold_sympy, max(3, repeat // 2)),
    }
    report([(k, v, "per product (sympy cache cleared before each)") for k, v in times.items()])
    print(f"  (symnum first call, with code generation: {fmt(cold)})")
    return times["galgebra a * b"] / times["symnum   a * b"]


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--n", type=int, default=10**5, help="batch size of the batched sandwich")
    parser.add_argument("--repeat", type=int, default=7, help="runs per timing (the median is printed)")
    parser.add_argument("--only", default="sandwich,pga,symbolic", help="comma-separated parts to run")
    args = parser.parse_args(argv)
    parts = set(args.only.split(","))

    checks = []
    if "sandwich" in parts:
        ratio_single, rate = bench_sandwich(args.repeat, args.n)
        checks.append(
            (f"single sandwich within 2x of kingdon (symnum/kingdon = {ratio_single:.2f})", ratio_single <= 2)
        )
        checks.append((f">= 1e6 batched sandwiches per second ({rate:.3g}/s)", rate >= 1e6))
    ratio_pga = bench_pga(args.repeat) if "pga" in parts else None
    if "symbolic" in parts:
        speedup = bench_symbolic(args.repeat)
        checks.append((f"symbolic Cl(4) product >= 10x faster than galgebra ({speedup:.1f}x)", speedup >= 10))

    print("Targets")
    for text, ok in checks:
        print(f"  [{'met' if ok else 'NOT met'}] {text}")
    if ratio_pga is not None:
        print(f"  (PGA product, no target: symnum/kingdon = {ratio_pga:.2f})")
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    raise SystemExit(main())
