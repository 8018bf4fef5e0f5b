"""The Chou–Gao–Zhang vector (area) method (Bondyfalat 2000, III §1.2.2, Props 3–6, Example 6).

Points are vectors from the first free point O; constructed points are rules in the earlier points
(:class:`~symnum.proving.vectors.VectorBackend`); the conclusion is a rational function of the
invariants ``[P,Q] = |OP, OQ|`` (2-D determinant, a signed double area) and ``<P,Q>`` (dot product, the
Pythagoras differences). Constructed points are eliminated in reverse construction order: every
invariant of the point is replaced by the expansion of its rule (bilinearity) and the fraction is
simplified by FLINT's gcd (:class:`~symnum.polys.fraction.FracField`). What remains involves free points
only and is checked in coordinates of the free points (O at the origin, the second on the x-axis).

Quadratic constructions (a line and a circle, or two circles — by their radical axis — with no known
common point) are outside Chou–Gao–Zhang's rational constructions ([CGZ94] admit only the *second*
intersection through a known point: here ``other_intersection``, a rational rule, the reflection of the
known point in the line of centres or its second point on the line). They are handled by adjoining the
root: the point is ``X = B + t·D`` with ``a t² + b t + c = 0`` (a, b, c polynomials in the invariants
of earlier points, :meth:`~symnum.proving.vectors.VectorBackend.define_quadratic`); no root is chosen.
Once X is eliminated the numerator and denominator are pseudo-divided by the quadratic in t (Wu's
reduction, III §1.1, on one variable), so t keeps degree ≤ 1 down to the free coordinates. A remainder
that vanishes identically proves the conclusion for *both* roots of every quadratic (like Wu's
method over the unsplit chain). Otherwise the product of the conclusion over all choices of the roots
(its norm, t·t̄ = c/a, t + t̄ = −b/a) decides: not identically zero — the conclusion fails for every
choice, ``disproved``; zero — it holds for some choices only, ``unknown`` (never a disproof).

References
----------
.. [CGZ94] S.-C. Chou, X.-S. Gao, J.-Z. Zhang, *Machine Proofs in Geometry*, World Scientific, 1994
   (the thesis's [CGZ94], III §1.2.2: Props 3–6 are its rules for points on lines and intersections).

Examples
--------
>>> from symnum.proving import corpus_statement, parse_statement
>>> st = corpus_statement("medians")   # G = BB1 ∩ CC1, show collinear(A, A1, G)
>>> steps = eliminate(st)
>>> [(name, str(expr)) for name, expr in steps[:1] + steps[-2:]]
[('conclusion', '[A1,G]'), ('B1', '-[B,A1]/3 - [C,A1]/3'), ('A1', '0')]
>>> prove_area(st).status
'proved'

The apex C of an equilateral triangle is a quadratic construction (C = M + t·J(AB), M the midpoint
of AB, with 4t² − 3 = 0): its invariants are eliminated, then the remainder by the quadratic vanishes.

>>> st = parse_statement('''
... expect: true
... points A B
... C = intersection(circle(A, B), bisector(A, B))
... show equal_length(A, C, A, B)
... ''')
>>> [(name, str(expr)) for name, expr in eliminate(st)]
[('conclusion', '-<B,B> + <C,C>'), ('C', '0')]
>>> prove_area(st).certificate
['conclusion 1 reduces to 0 after eliminating 1 points for both roots of every quadratic construction']
"""

import flint

from symnum._compat import renamed_keywords
from symnum.polys.fraction import FracElement

from .errors import DegenerateConstruction, NotSupported
from .proof import Deadline, Proof
from .vectors import FieldFull, _exquo, _lcm, vector_model

#: terms up to which a step is printed as a formula in the trace (longer: its number of terms)
TEXT_TERMS = 24
TEXT_WIDTH = 110


def _values(backend, name, slots):
    """The expansions (bilinearity) of the invariants `slots` of point `name` by its rule."""
    cache = backend.expansions
    out = []
    for slot in slots:
        if slot not in cache:
            kind, p, q = backend.atoms[slot]
            vp = backend.rules[name] if p == name else backend.point(p)
            vq = backend.rules[name] if q == name else backend.point(q)
            cache[slot] = backend.det(vp, vq) if kind == "det" else backend.dot(vp, vq)
        out.append(cache[slot])
    return out


def _split(f, slots):
    """``{exponents on slots: coefficient}`` of a FLINT polynomial, the coefficients free of the slots.

    Taylor coefficients by FLINT's derivatives and evaluations at 0 (no loop over the terms in Python).
    """
    if not slots:
        return {(): f}
    s, rest = slots[0], slots[1:]
    out = {}
    for k, c in enumerate(_coefficients(f, s)):
        if not c.is_zero():
            for key, part in _split(c, rest).items():
                out[(k, *key)] = part
    return out


def _coefficients(f, i):
    """The coefficients of ``x_i^0 … x_i^d`` in `f` (d its degree in x_i)."""
    d = f.degrees()[i] if not f.is_zero() else 0
    out, g, fact = [], f, 1
    for k in range(d + 1):
        if k:
            g, fact = g.derivative(i), fact * k
        c = g.subs({i: 0})
        out.append(c / fact if fact != 1 else c)
    return out


def _compose(f, slots, images, common):
    """``f(slots = images / common) · common^e`` and e (the largest total degree of f in `slots`)."""
    parts = _split(f, slots)
    if not parts:  # f = 0
        return f, 0
    e = max(sum(k) for k in parts)
    powers = [{0: f.context().constant(1)} for _ in slots]
    cpow = {0: f.context().constant(1)}

    def power(table, base, k):
        if k not in table:
            table[k] = power(table, base, k - 1) * base
        return table[k]

    out = f.context().from_dict({})
    for key, coeff in parts.items():
        term = coeff * power(cpow, common, e - sum(key))
        for i, k in enumerate(key):
            if k:
                term = term * power(powers[i], images[i], k)
        out = out + term
    return out, e


def _reduce(f, i, a, b, c):
    """``(r, k)`` with ``a^k·f ≡ r`` modulo ``a x_i² + b x_i + c`` and r of degree ≤ 1 in x_i (Wu's
    pseudo-remainder by a quadratic: ``a^(j−1) x^j ≡ α_j x + β_j``, α_(j+1) = a β_j − b α_j,
    β_(j+1) = −c α_j)."""
    coeffs = _coefficients(f, i)
    k = len(coeffs) - 2
    if k <= 0:
        return f, 0
    x = f.context().gens()[i]
    alpha, beta = f.context().constant(1), f.context().from_dict({})
    r = coeffs[0] * a**k + coeffs[1] * a**k * x
    for j in range(2, len(coeffs)):
        alpha, beta = a * beta - b * alpha, -c * alpha
        if not coeffs[j].is_zero():
            r = r + coeffs[j] * a ** (k + 1 - j) * (alpha * x + beta)
    return r, k


def _reduce_quadratic(num, den, slot, qa, qb, qc):
    """``num/den`` with num and den pseudo-divided by ``qa t² + qb t + qc`` in t = `slot`."""
    num, kn = _reduce(num, slot, qa, qb, qc)
    den, kd = _reduce(den, slot, qa, qb, qc)
    # qa^kn·num ≡ r_num and qa^kd·den ≡ r_den: num/den = r_num·qa^kd / (r_den·qa^kn)
    if kd > kn:
        num = num * qa ** (kd - kn)
    elif kn > kd:
        den = den * qa ** (kn - kd)
    return num, den


def _substitute(backend, name, expr):
    """Replace every invariant involving point `name` by the expansion of its rule (bilinearity)."""
    num, den = expr.num, expr.den
    used = [max(a, b) for a, b in zip(num.degrees(), den.degrees(), strict=True)]
    slots = [s for s in backend.slots_of(name) if used[s]]
    if not slots:
        return expr
    values = _values(backend, name, slots)
    common = backend.one.num
    for v in values:
        common = _lcm(common, v.den)
    images = [v.num * _exquo(common, v.den) for v in values]
    num, e = _compose(num, slots, images, common)
    den, e2 = _compose(den, slots, images, common)
    if den.is_zero():
        raise DegenerateConstruction(f"eliminating {name}: a denominator vanishes identically")
    if e > e2:
        den = den * common ** (e - e2)
    elif e2 > e:
        num = num * common ** (e2 - e)
    if name in backend.quadratics:
        num, den = _reduce_quadratic(num, den, *backend.quadratics[name])
        if den.is_zero():
            raise DegenerateConstruction(f"eliminating {name}: a denominator vanishes on the quadratic")
    return FracElement(backend.field, num, den)


@renamed_keywords(deadline="timeout")
def eliminate(statement, timeout=None, index=0):
    """The conclusion (number `index`) after each elimination: ``[("conclusion", e0), (point, e1), ...]``.

    The expressions are SymPy expressions in symbols named ``[P,Q]``, ``<P,Q>`` (and ``t_X``) for
    reading; the elimination itself runs on the engine's fractions.
    """
    deadline = Deadline.of(timeout)
    backend, steps = _run(statement, lambda b, concl: _eliminate(b, concl[index], deadline))
    return [(name, backend.to_sympy(e)) for name, e in steps]


def _run(statement, work, capacity=None):
    """``work(backend, conclusions)`` on the statement's backend, rebuilt larger when its field is full."""
    while True:
        backend, concl = vector_model(statement, capacity)
        try:
            return backend, work(backend, concl)
        except FieldFull:
            capacity = 2 * backend.capacity


def _eliminate(backend, expr, deadline):
    steps = [("conclusion", expr)]
    for name in reversed(backend.order):
        if name not in backend.rules:
            continue
        deadline.check()
        expr = _substitute(backend, name, expr)
        steps.append((name, expr))
    return steps


def _coordinate_context(backend):
    """FLINT context of the free coordinates (O at the origin, the second free point on the x-axis), the
    parameters and the roots; and the image of every slot in it."""
    names, coords = [], {}
    for k, p in enumerate(backend.free[1:]):
        names += [f"x_{p}"] + ([f"y_{p}"] if k else [])
    extra = {slot: backend.names[slot] for slot in backend.params + backend.roots}
    ctx = flint.fmpz_mpoly_ctx.get(names + list(extra.values()) or ["_"], "lex")
    gens = dict(zip(names + list(extra.values()), ctx.gens(), strict=False))
    zero = ctx.from_dict({})
    for k, p in enumerate(backend.free[1:]):
        coords[p] = (gens[f"x_{p}"], gens[f"y_{p}"] if k else zero)
    images = [zero] * backend.capacity
    for slot, (kind, p, q) in backend.atoms.items():
        if p in coords and q in coords:
            (a, b), (c, d) = coords[p], coords[q]
            images[slot] = a * d - b * c if kind == "det" else a * c + b * d
    for slot, name in extra.items():
        images[slot] = gens[name]
    return ctx, images


def _in_coordinates(backend, expr):
    """Numerator and denominator of an expression of free points only, in coordinates (FLINT)."""
    ctx, images = _coordinate_context(backend)
    return expr.num.compose(*images, ctx=ctx), expr.den.compose(*images, ctx=ctx)


def _quadratics_in_coordinates(backend, deadline):
    """``[(root index in the coordinate context, a, b, c)]`` for the quadratic points, in coordinates."""
    ctx, _ = _coordinate_context(backend)
    out = []
    for name in backend.order:
        if name not in backend.quadratics:
            continue
        slot, *coeffs = backend.quadratics[name]
        polys = []
        for c in coeffs:
            e = _eliminate(backend, FracElement(backend.field, c, backend.one.num), deadline)[-1][1]
            polys.append(_in_coordinates(backend, e))
        # a, b, c share one denominator after elimination only up to factors: clear them together
        den = polys[0][1]
        for _, d in polys[1:]:
            den = _lcm(den, d)
        index = list(ctx.names()).index(backend.names[slot])
        out.append((index, *(n * _exquo(den, d) for n, d in polys)))
    return out


def _norm(f, quadratics, deadline):
    """The product of `f` over every choice of the roots (times powers of the leading coefficients)."""
    for index, a, b, c in reversed(quadratics):
        deadline.check()
        f, _ = _reduce(f, index, a, b, c)
        g, h = (_coefficients(f, index) + [f.context().from_dict({})])[:2]
        # (g + h t)(g + h t̄) · a = a g² − b g h + c h²   (t + t̄ = −b/a, t t̄ = c/a)
        f = a * g * g - b * g * h + c * h * h
    return f


def _text(backend, expr, width=TEXT_WIDTH):
    if len(expr.num) + len(expr.den) <= TEXT_TERMS:
        s = backend.text(expr)
        if len(s) <= width:
            return s
    return f"<{len(expr.num)}-term expression>"


def _coordinate_text(num, den, width=TEXT_WIDTH):
    if len(num) + len(den) <= TEXT_TERMS:
        s = str(num) if den.is_one() else f"({num})/({den})"
        if len(s) <= width:
            return s.replace("^", "**")
    return f"<{len(num)}-term expression>"


@renamed_keywords(deadline="timeout")
def prove_area(st, timeout=None):
    """Area/vector method: eliminate constructed points in reverse order, readable steps."""
    deadline = Deadline.of(timeout)
    start = deadline  # its clock: CPU seconds in a worker (runner.prove)
    try:
        return _run(st, lambda backend, concl: _prove(st, backend, concl, deadline, start))[1]
    except (DegenerateConstruction, NotSupported) as exc:
        return Proof(st.name, "area", "unknown", seconds=start.elapsed(), reason=str(exc))


def _prove(st, backend, concl, deadline, start):
    if backend.order[0] not in backend.free:
        return Proof(
            st.name, "area", "unknown", seconds=start.elapsed(), reason="the first point must be free"
        )
    trace, cert = [], []
    for k, c in enumerate(concl):
        steps = _eliminate(backend, c, deadline)
        trace += [f"conclusion {k + 1}: {_text(backend, steps[0][1])}"]
        trace += [f"  eliminate {name}: {_text(backend, e)}" for name, e in steps[1:]]
        final = steps[-1][1]
        if final:
            num, den = _in_coordinates(backend, final)
            trace.append(f"  in coordinates of the free points: {_coordinate_text(num, den)}")
            if den.is_zero():
                reason = "a denominator vanishes identically in coordinates (degenerate construction)"
                return Proof(st.name, "area", "unknown", trace=trace, seconds=start.elapsed(), reason=reason)
            if not num.is_zero():
                status, reason = _refute(backend, num, deadline)
                return Proof(st.name, "area", status, trace=trace, seconds=start.elapsed(), reason=reason)
        roots = " for both roots of every quadratic construction" if backend.quadratics else ""
        cert.append(f"conclusion {k + 1} reduces to 0 after eliminating {len(steps) - 1} points{roots}")
    ndg = [text for _, text in backend.ndg]
    return Proof(st.name, "area", "proved", ndg=ndg, certificate=cert, trace=trace, seconds=start.elapsed())


def _refute(backend, num, deadline):
    """Status of a conclusion whose numerator in coordinates `num` is not zero."""
    general = "the conclusion does not vanish on free points in general position"
    ctx = num.context()
    names = list(ctx.names())
    roots = [names.index(backend.names[s]) for s in backend.roots]
    if not any(num.degrees()[i] for i in roots):
        return "disproved", general
    if _norm(num, _quadratics_in_coordinates(backend, deadline), deadline).is_zero():
        return "unknown", (
            "the conclusion holds for some choices of the roots of the quadratic constructions only "
            "(not separated: not a disproof)"
        )
    return "disproved", general + ", for every choice of the roots of the quadratic constructions"
