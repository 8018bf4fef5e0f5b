"""Rotor exponential and logarithm in any dimension: the invariant decomposition of a bivector.

Richard 2011 Part I §1, Prop. 3 (spec §1: ``B = B_1 + … + B_k`` with commuting 2-blades ``B_i``,
``e^B = Π e^{B_i}``, eqs. 1.14–1.15) and ch. 2 §1 (spec §4: the rotation planes are the invariant subspaces).
One algorithm for the number types of :mod:`symnum.algebra` (DESIGN.md "three backends, one algorithm"):
exact sympy, mpmath at the current ``mp.dps``, and float batches, through the number context of the
coefficients (:mod:`symnum.numbers`, passed as ``ctx``).

- :func:`bivector_split`: the operator ``T(x) = x ⌋ B`` is skew, ``−T²`` is symmetric with eigenvalues
  ``α_i²`` (each twice). The part of ``B`` on the eigenspace of ``α_c²`` is ``½ Σ_j e_j ∧ Π_c T(e_j)``, with
  the Lagrange projector ``Π_c = Π_{d≠c} (T² + α_d²)/(α_d² − α_c²)`` (a polynomial in ``T``). An eigenvalue of
  multiplicity ``2m`` (an isoclinic part, spec §4 Def. 3) is split further: for ``u = T_c(e_j)``, the plane
  ``(u ∧ T_c u)/(u·u)`` is invariant (Lemma 1) and carries the whole ``α_c``; deflate and repeat. That choice
  is free (Prop. 4: not unique), and rational data give rational parts.
- :func:`rotor_exp`: ``Π_i (cos α_i + B_i sin(α_i)/α_i)``.
- :func:`rotor_log`: for the rotor ``R``, ``S(x) = ½(R x R̃ + R̃ x R)`` has the eigenvalues ``cos θ_i``,
  ``K(x) = ½(R x R̃ − R̃ x R)`` is ``sin θ_i`` times the unit generator on each eigenspace, so the generator of
  the rotation is ``Σ_c θ_c / sin θ_c · K Π_c``; eigenvalue ``−1`` (``θ = π``) has ``K = 0`` there and takes
  orthonormal pairs of its eigenspace. ``log R = −½ · (that bivector)`` (``R = cos(θ/2) − P sin(θ/2)``, §0),
  and if ``exp`` of it is ``−R``, the largest half-angle ``α`` moves to ``α − π`` (the double cover).

The eigenvalues are the one number-type primitive (the context's ``eig``): exact roots of the
characteristic polynomial (sympy, with multiplicities), ``mpmath.eigsy``, or batched ``numpy.linalg.eigh``.
Numeric eigenvalues closer than ``1e-8`` (float; ``10^{−dps/2}`` for mpmath) are treated as equal: the
error is then ``O(gap)``, and ``eps/gap`` otherwise, so near-equal angles are accurate to ~1e-8 in float.
Principal branch: for angles ``|θ_i| < π`` (``|α_i| < π/2`` for ``B = Σ α_i P̂_i``),
``rotor_log(rotor_exp(B)) = B``.
"""

import math

import numpy as np
import sympy

from symnum.algebra import Multivector
from symnum.numbers import FLOAT, context_of


# --- the number context -------------------------------------------------------------------------------
def _context(mv):
    """The number context of a multivector's coefficients (exact, mpmath or float)."""
    ctx = context_of(mv.values)
    # a float multivector may hold no float value (no blade left, or ints): its exact flag decides
    return ctx if ctx.exact == mv.exact else FLOAT


def _tidy(mv, ctx):
    """Exact coefficients simplified (radicals in their simplest form); numeric ones as they are."""
    return mv.map(ctx.tidy) if ctx.exact else mv


def _eigenvalues(op, n, ctx):
    """``(value, multiplicity)`` of the symmetric operator given by its columns ``op``, largest first."""
    return ctx.eig([[op[j][i] for j in range(n)] for i in range(n)])


# --- helpers on vectors ---------------------------------------------------------------------------------
def _basis(alg):
    return [alg.blade(i + alg.start) for i in range(alg.n)]


def _columns(op, alg):
    """``op(e_j)`` coefficients, column by column (lists)."""
    return [op(e).coefficients(1) for e in _basis(alg)]


def _dot(u, v):
    return u.scalar_product(v)["e"]


def _best(vectors, ctx):
    """The vector of largest norm (numeric batches: per element)."""
    norms = [_dot(v, v) for v in vectors]
    if ctx.name != "float":
        return vectors[max(range(len(vectors)), key=lambda i: ctx.size(norms[i]))]
    alg = vectors[0].algebra
    stack = np.stack(np.broadcast_arrays(*[np.asarray(n, float) for n in norms]))
    pick = np.argmax(stack, axis=0)
    coeffs = np.stack([v.coefficients(1) for v in vectors])  # (count, batch…, n)
    chosen = np.take_along_axis(coeffs, pick[None, ..., None], 0)[0]
    return alg.vector(chosen)


def _operator_bivector(op, alg):
    """The bivector ``½ Σ_j e_j ∧ op(e_j)`` of a skew operator (``x ⌋ B = op(x)`` for it)."""
    total = alg.scalar(0)
    for e in _basis(alg):
        total = total + (e ^ op(e))
    return total.grade(2) * sympy.Rational(1, 2) if total.exact else total.grade(2) * 0.5


def _half(v):
    return v * sympy.Rational(1, 2) if isinstance(v, Multivector) and v.exact else v * 0.5


def _check_bivector(b, what):
    if not isinstance(b, Multivector):
        raise TypeError(f"{what}: expected a bivector Multivector, got {type(b).__name__}")
    alg = b.algebra
    if not alg.tables.diagonal or any(alg.metric[i][i] != 1 for i in range(alg.n)):
        raise ValueError(f"{what}: needs a Euclidean algebra, got {alg!r}")
    if any(g != 2 for g in b._nonzero().grades):
        raise ValueError(f"{what}: expected a bivector (grade 2), got grades {b.grades}")


# --- the invariant decomposition ------------------------------------------------------------------------
def bivector_split(bivector):
    """The invariant decomposition ``B = B_1 + … + B_k`` into commuting orthogonal 2-blades (Prop. 3, §1).

    Parameters
    ----------
    bivector : Multivector
        A bivector of a Euclidean ``Algebra(n)``: exact (sympy), mpmath or a float batch.

    Returns
    -------
    list of Multivector
        ``k = ⌊n/2⌋`` bivectors, by decreasing norm ``α_i = sqrt(−B_i²)``, padded with zeros; each is simple,
        they commute pairwise and sum to ``B``. In an isoclinic part (equal ``α``) the planes are one valid
        choice (Prop. 4).

    Examples
    --------
    >>> from symnum.algebra import Algebra
    >>> alg = Algebra(4)
    >>> b1, b2 = bivector_split(2 * alg.e12 + alg.e14 + 2 * alg.e23 + alg.e34)
    >>> b1, b2
    (Multivector(Algebra(4): 2*e12 + 2*e23), Multivector(Algebra(4): e14 + e34))
    >>> b1 * b2 == b2 * b1, (b1 * b1).grades
    (True, (0,))
    """
    _check_bivector(bivector, "bivector_split")
    ctx = _context(bivector)
    alg = bivector.algebra

    def square(b):
        return _columns(lambda x: -x.left_contraction(b).left_contraction(b), alg)

    if ctx.name != "float":
        return _split(bivector, _eigenvalues(square(bivector), alg.n, ctx), ctx)
    zero_flag = lambda v: (bool(v[-1] <= FLOAT.tol),)  # noqa: E731 - a zero α must be zero in the whole group
    return _batched(bivector, lambda b: np.stack(square(b), -1), zero_flag, lambda b, c: _split(b, c, ctx))


def _split(b, clusters, ctx):
    """:func:`bivector_split` for known eigenvalues ``(α², multiplicity)`` of ``−T²`` (largest first)."""
    alg = b.algebra
    parts = []
    for c, (y, mult) in enumerate(clusters):
        zero = ctx.is_zero(y)
        if zero and ctx.exact:
            continue
        others = [yd for d, (yd, _) in enumerate(clusters) if d != c]

        def project(x, y=y, others=others, b=b):
            for yd in others:  # Lagrange projector onto the eigenspace of α_c² (a polynomial in T)
                x = _tidy((x.left_contraction(b).left_contraction(b) + x * yd) * (1 / (yd - y)), ctx)
            return x

        part = _tidy(_operator_bivector(lambda x, b=b: project(x.left_contraction(b)), alg), ctx)
        # numeric α ≈ 0 (a tiny part, kept: dropping it would cost |α|) is not deflated
        for _ in range(0 if zero else mult // 2 - 1):  # isoclinic: one invariant plane at a time (Lemma 1)
            u = _best([e.left_contraction(part) for e in _basis(alg)], ctx)
            plane = _tidy((u ^ u.left_contraction(part)) * (1 / _dot(u, u)), ctx)
            parts.append(plane)
            part = _tidy(part - plane, ctx)
        parts.append(part)
    size = math.comb(alg.n, 2)
    zero = alg.multivector(np.zeros(b.batch_shape + (size,)) if ctx.name == "float" else [0] * size, grade=2)
    return (parts + [zero] * (alg.n // 2))[: alg.n // 2]


def _batched(mv, matrix_of, flags, core):
    """Run ``core(sub-batch, clusters)`` on the float batch grouped by eigenvalue pattern; gather the outputs.

    ``matrix_of(mv)`` is the symmetric matrix (``batch + (n, n)``) whose clustered eigenvalues ``core`` needs;
    the elements of one group share the gaps between their eigenvalues and ``flags(values)`` (special values).
    """
    alg = mv.algebra
    batch = mv.batch_shape
    size = int(np.prod(batch))
    flat_coeffs = np.zeros((size, 1 << alg.n))
    for mask, value in zip(mv.masks, mv.values, strict=True):
        flat_coeffs[:, alg.order_key(mask)] = np.broadcast_to(value, batch).reshape(-1)
    flat = alg.multivector(flat_coeffs)._nonzero()
    values = np.linalg.eigvalsh(np.asarray(matrix_of(flat), float).reshape(-1, alg.n, alg.n))[:, ::-1]
    gaps = np.abs(np.diff(values, axis=-1)) > FLOAT.tol
    groups = {}
    for i, row in enumerate(gaps):
        groups.setdefault((tuple(row), flags(values[i])), []).append(i)
    results = None
    for (row, _), idx in groups.items():
        idx = np.asarray(idx)
        cuts = [0, *(np.flatnonzero(row) + 1), alg.n]
        clusters = [(values[idx, a:z].mean(axis=-1), z - a) for a, z in zip(cuts[:-1], cuts[1:], strict=True)]
        sub = flat.map(lambda v, idx=idx: np.asarray(v)[idx] if np.ndim(v) else np.full(len(idx), v))
        out = core(sub, clusters)
        single = isinstance(out, Multivector)
        out = [out] if single else out
        if results is None:
            results = [np.zeros((len(flat_coeffs), 1 << alg.n)) for _ in out]
        for store, part in zip(results, out, strict=True):
            for mask, value in zip(part.masks, part.values, strict=True):
                store[idx, alg.order_key(mask)] = value
    parts = [_gather(alg, store, batch) for store in results]
    return parts[0] if single else parts


def _gather(alg, store, batch):
    grades = {bin(m).count("1") for m, col in zip(alg.blade_masks, store.T, strict=True) if np.any(col != 0)}
    full = store.reshape(batch + (store.shape[-1],)) if batch else store[0]
    if grades <= {2}:
        return alg.multivector(full[..., [bin(m).count("1") == 2 for m in alg.blade_masks]], grade=2)
    return alg.multivector(full)._nonzero()


# --- exponential ----------------------------------------------------------------------------------------
def rotor_exp(bivector):
    """``exp(B)`` of any bivector, ``Π_i exp(B_i)`` over :func:`bivector_split` (Richard 2011 eqs. 1.14–1.15).

    Each factor is ``cos α_i + B_i sin(α_i)/α_i`` with ``α_i² = −B_i²``. The rotor of the active rotation by
    ``θ`` in the unit plane ``P`` is ``rotor_exp(−θ P / 2)`` (spec §0).

    Examples
    --------
    >>> import sympy
    >>> from symnum.algebra import Algebra
    >>> alg = Algebra(4)
    >>> rotor_exp(sympy.pi / 4 * (alg.e12 + alg.e34))
    Multivector(Algebra(4): 1/2 + 1/2*e12 + 1/2*e34 + 1/2*e1234)
    """
    _check_bivector(bivector, "rotor_exp")
    ctx = _context(bivector)
    out = bivector.algebra.scalar(1)
    for part in bivector_split(bivector):
        out = out * _exp_simple(part, ctx)
    return _tidy(out.expand() if out.exact else out, ctx)


def _exp_simple(b, ctx):
    alpha2 = -(b * b)["e"]
    if ctx.name == "float":
        a = np.sqrt(np.maximum(alpha2, 0.0))
        return np.cos(a) + b * np.where(a == 0, 1.0, np.sin(a) / np.where(a == 0, 1.0, a))
    if ctx.is_zero(alpha2):
        return 1 + b
    a = ctx.sqrt(alpha2)
    return ctx.cos(a) + b * (ctx.sin(a) / a)


# --- logarithm ------------------------------------------------------------------------------------------
def rotor_log(rotor):
    """The bivector ``B`` with ``exp(B) = R`` for a rotor ``R`` of a Euclidean ``Algebra(n)``, any ``n``.

    The invariant planes and angles come from ``S = ½(R x R̃ + R̃ x R)`` and ``K = ½(R x R̃ − R̃ x R)`` (the
    symmetric and skew parts of the rotation, spec §4), each plane's rotor is then fixed by the double cover
    (module doc). Principal branch: every rotation angle in ``[−π, π]`` except, when ``R`` needs it, the
    largest, which moves by ``2π``. ``rotor_log(−1) = π e12``; a ``θ = π`` plane, and the planes of an
    isoclinic part, are one valid choice.

    Parameters
    ----------
    rotor : Multivector
        An even unit multivector (``R R̃ = 1``): exact, mpmath or a float batch.

    Returns
    -------
    Multivector
        A bivector (for a float batch, its coefficients on every ``e_ij``).

    Examples
    --------
    >>> import sympy
    >>> from symnum.algebra import Algebra, rotor
    >>> alg = Algebra(4)
    >>> R = rotor(alg.e12, sympy.pi / 3) * rotor(alg.e34, sympy.pi / 2)
    >>> rotor_log(R)
    Multivector(Algebra(4): -pi/6*e12 - pi/4*e34)
    >>> rotor_exp(rotor_log(R)) == R
    True
    """
    if not isinstance(rotor, Multivector):
        raise TypeError(f"rotor_log: expected a rotor Multivector, got {type(rotor).__name__}")
    alg = rotor.algebra
    if any(g % 2 for g in rotor._nonzero().grades):
        raise ValueError(f"rotor_log: a rotor is even, got grades {rotor.grades}")
    ctx = _context(rotor)
    rev = rotor.reverse()

    def symmetric(x, r=rotor, rv=rev):
        return _half((r >> x) + (rv >> x))

    if ctx.name != "float":
        clusters = _eigenvalues(_columns(symmetric, alg), alg.n, ctx)
        return _fix_sign(rotor, _log(rotor, clusters, ctx), ctx)
    core = lambda r, c: _fix_sign(r, _log(r, c, ctx), ctx)  # noqa: E731
    ends = lambda v: (bool(v[0] >= 1 - FLOAT.tol), bool(v[-1] <= -1 + FLOAT.tol))  # noqa: E731
    matrix = lambda r: np.stack(_columns(lambda x: symmetric(x, r, r.reverse()), alg), -1)  # noqa: E731
    return _batched(rotor, matrix, ends, core)


def _log(r, clusters, ctx):
    """``log R`` for known eigenvalues ``(cos θ, multiplicity)`` of ``S`` (largest first)."""
    alg, rev = r.algebra, r.reverse()
    # S and K are linear: apply them through the images of the basis, computed (and simplified) once, so
    # exact expressions stay in the field of the entries
    basis = _basis(alg)
    images = [(_tidy(r >> e, ctx), _tidy(rev >> e, ctx)) for e in basis]
    sym_e = [_tidy(_half(a + b), ctx) for a, b in images]
    skew_e = [_tidy(_half(a - b), ctx) for a, b in images]

    def linear(columns, x):
        coeffs = [x[m] for m in (e.masks[0] for e in basis)]
        return sum((col * c for col, c in zip(columns, coeffs, strict=True)), alg.scalar(0)).grade(1)

    def sym(x):
        return linear(sym_e, x)

    def skew(x):
        return linear(skew_e, x)

    generator = alg.scalar(0)
    for c, (lam, mult) in enumerate(clusters):
        if ctx.is_zero(lam - 1) and ctx.exact:
            continue  # numeric θ ≈ 0 is kept (θ/sin θ → 1; K vanishes on the fixed space)
        others = [ld for d, (ld, _) in enumerate(clusters) if d != c]

        def project(x, lam=lam, others=others):
            for ld in others:
                x = _tidy((sym(x) - x * ld) * (1 / (lam - ld)), ctx)
            return x

        if ctx.is_zero(lam + 1):  # θ = π: K vanishes on the eigenspace, take orthonormal pairs of it
            generator = generator + _pi_planes([project(e) for e in _basis(alg)], mult // 2, sym, skew, ctx)
            continue
        factor = _theta_over_sin(lam, ctx)
        generator = generator + _operator_bivector(lambda x, project=project: project(skew(x)), alg) * factor
    log = generator.grade(2) * (sympy.Rational(-1, 2) if generator.exact else -0.5)
    return _tidy(log, ctx)


def _pi_planes(vectors, count, sym, skew, ctx):
    """``Σ θ u∧v`` over ``count`` orthonormal pairs spanned by ``vectors`` (θ = π; numeric: atan2)."""
    alg = vectors[0].algebra
    chosen, total = [], alg.scalar(0)
    for _ in range(count):
        u = _unit(_best(_rejected(vectors, chosen), ctx), ctx)
        # near π (numeric) K u still gives the plane of u; at π exactly any orthonormal partner will do
        w = _rejected([skew(u)], chosen + [u])[0]
        other = _unit(_best(_rejected(vectors, chosen + [u]), ctx), ctx)
        nw = _dot(w, w)
        if ctx.name == "float":
            strong = np.asarray(nw) > 1e-20
            v = _unit(w * np.where(strong, 1.0, 0.0) + other * np.where(strong, 0.0, 1.0), ctx)
        else:
            v = other if ctx.is_zero(nw) else _unit(w, ctx)
        chosen += [u, v]
    for u, v in zip(chosen[0::2], chosen[1::2], strict=True):
        if ctx.exact:
            angle = ctx.pi
        else:  # near π in float/mpmath: the angle of this (invariant) plane from the data
            mu, mv = sym(u) + skew(u), sym(v) + skew(v)
            angle = ctx.atan2(_dot(v, mu) - _dot(u, mv), _dot(u, mu) + _dot(v, mv))
        total = total + (u ^ v) * angle
    return total


def _theta_over_sin(lam, ctx):
    """``θ / sin θ`` for ``cos θ = λ``; numeric ``λ ≈ 1`` takes the series ``1 + θ²/6``."""
    if ctx.exact:
        return ctx.acos(lam) / ctx.sqrt(1 - lam * lam)
    if ctx.name == "mpmath":
        return ctx.acos(lam) / ctx.sqrt(1 - lam * lam) if 1 - lam > ctx.tol else 1 + (1 - lam) / 3
    lam = np.minimum(lam, 1.0)
    small = 1 - lam < 1e-8
    safe = np.where(small, 0.5, lam)
    return np.where(small, 1 + (1 - lam) / 3, np.arccos(safe) / np.sqrt(1 - safe * safe))


def _rejected(vectors, basis):
    """Each vector minus its projection on the orthonormal ``basis``."""
    alg = vectors[0].algebra
    return [v - sum((w * _dot(v, w) for w in basis), alg.scalar(0)) for v in vectors]


def _unit(u, ctx):
    n2 = _dot(u, u)
    if ctx.name == "float":
        return u * (1 / np.sqrt(np.where(np.asarray(n2) > 0, n2, 1.0)))
    return u * (1 / ctx.sqrt(n2))


def _fix_sign(r, log, ctx):
    """``log`` or, when ``exp(log) = −R``, the same with the largest half-angle ``α`` moved to ``α − π``."""
    alg = r.algebra
    if ctx.name != "float" and not ctx.is_zero(r["e"]):
        # every |θ| ≤ π, so exp(log) has a scalar part Π cos(θ_i/2) ≥ 0, > 0 here: the sign is that of ⟨R⟩_0
        if not ctx.negative(r["e"]):
            return log
    else:
        s = (r * rotor_exp(log).reverse())["e"]  # ±1
        if ctx.name != "float" and not ctx.negative(s):
            return log
    largest = bivector_split(log)[0]
    alpha2 = -(largest * largest)["e"]
    if ctx.name == "float":
        alpha = np.sqrt(np.maximum(alpha2, 0.0))
        unit = largest * (1 / np.where(alpha > 0, alpha, 1.0))
        flip = np.asarray(s) < 0
        e12 = alg.multivector({"e12": np.where(alpha > 0, 0.0, 1.0)})
        return log + (unit * -np.pi + e12 * np.pi) * np.where(flip, 1.0, 0.0)
    if ctx.is_zero(alpha2):
        return log + alg.e12 * ctx.pi
    return _tidy(log - largest * (ctx.pi / ctx.sqrt(alpha2)), ctx)


__all__ = ["bivector_split", "rotor_exp", "rotor_log"]
