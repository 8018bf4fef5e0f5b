"""The coordinate methods: Wu (III §1.1.2) and the numeric check (Gröbner: :mod:`.groebner`).

Each ``prove_*`` function takes a :class:`~symnum.proving.statement.Statement` and a
:class:`~symnum.proving.proof.Deadline` and returns a :class:`~symnum.proving.proof.Proof`.

Examples
--------
>>> from symnum.proving import corpus_statement
>>> st = corpus_statement("midline")
>>> prove_wu(st).status, prove_numeric(st).status
('proved', 'unknown')
"""

import math
from dataclasses import dataclass, field

import mpmath
import numpy as np
import sympy

from symnum import kernels
from symnum._compat import renamed_keywords
from symnum.polys import triangular
from symnum.polys.ring import PolyRing
from symnum.polys.triangular import TriangularSet, coefficients_raw

from . import wu
from .errors import DegenerateConstruction, NotSupported
from .model import coordinate_model
from .proof import Deadline, Proof

NUMERIC_INSTANCES = 2000


def _proof(st, method, status, deadline, **kw):
    return Proof(st.name, method, status, seconds=deadline.elapsed(), **kw)


def _algebraic(st):
    """Order, hypotheses, declared NDG and conclusions of an algebraic statement (SymPy)."""
    order = list(st.params) + list(st.variables)
    hyps = [p for _, p in st.hypotheses]
    ndg = [p for _, p in st.nondegenerate]
    concl = [p for _, p in st.polynomial_conclusions]
    return order, hyps, ndg, concl


def algebraic_polynomials(st):
    """The ring (``PolyRing(reversed(order), "ZZ")``) and the hypotheses, declared NDG and conclusions
    of an algebraic statement as its elements, denominators cleared (a polynomial and its integer
    multiples vanish together)."""
    order, hyps, ndg, concl = _algebraic(st)
    R, polys = wu.to_ring(order, hyps + ndg + concl, "QQ")
    ring = wu.to_ring(order, (), "ZZ")[0]
    polys = [_integral(p, ring) for p in polys]
    a, b = len(hyps), len(hyps) + len(ndg)
    return order, ring, polys[:a], polys[a:b], polys[b:]


def _integral(p, ring):
    """An element of a ℚ ring as one of the ℤ ring `ring`, times the lcm of its denominators."""
    scale = math.lcm(*(int(c.q) for c in p.raw.coeffs()))
    return (p * scale).set_ring(ring)


def _plain(expr, width=90):
    text = str(expr)
    return text if len(text) <= width else text[: width - 3] + "..."


def _factored(p):
    """Text of a polynomial as the product of its irreducible factors (the engine's factorisation)."""
    unit, factors = p.factor()
    parts = [f"({f})" if len(f) > 1 else str(f) for f, _ in factors]
    parts = [t if e == 1 else f"{t}**{e}" for t, (_, e) in zip(parts, factors, strict=True)]
    unit = str(unit)
    if not parts:
        return unit
    if unit in ("1", "-1"):
        return ("-" if unit == "-1" else "") + "*".join(parts)
    return "*".join([unit if len(unit.split()) == 1 else f"({unit})"] + parts)


def _short(p, width=90):
    """A polynomial (engine element) as readable text: factored when it is short, cut at `width`."""
    text = str(p)
    if not p.is_zero() and len(text) < 400:
        text = _factored(p)
    return text if len(text) <= width else text[: width - 3] + "..."


def _factors(p):
    """Non-constant factors of an initial (the NDG conditions it stands for; engine elements)."""
    if p.raw.is_constant():
        return []
    return [f for f, _ in p.factor()[1] if not f.raw.is_constant()]


# ---------------------------------------------------------------------------------------------------
# Wu


@dataclass
class WuProblem:
    """What Wu's method works on: the order (SymPy symbols, smallest first), the ring
    (``PolyRing(reversed(order), "ZZ")``), the conclusions, the NDG text and the triangular set."""

    order: list
    ring: PolyRing
    conclusions: list
    ndg: list
    chain: list = field(default_factory=list)
    model: object = None
    components: list = None  # algebraic statements and 'assume': CharSet then splitting, once
    total: int = 1

    @property
    def splittable(self):
        return self.components is None and self.model is not None and self.model.quadratic


@renamed_keywords(deadline="timeout")
def wu_problem(st, timeout=None):
    """The :class:`WuProblem` of a statement (the coordinate model is built once).

    Constructive statements: the triangular set in construction order. Algebraic statements and
    constructions with ``assume``: CharSet (Theorem 10) then splitting by factorisation; for algebraic
    statements the components on which a declared NDG polynomial reduces to 0 are dropped.
    """
    deadline = Deadline.of(timeout)
    if st.is_algebraic:
        order, ring, hyps, ndg, concl = algebraic_polynomials(st)
        p = WuProblem(order, ring, concl, [f"{label}: {q} ≠ 0" for label, q in st.nondegenerate])
        comps = triangular.split(triangular.characteristic_set(hyps, deadline), deadline)
        p.components = [c for c in comps if all(not triangular.remainder(s, c).is_zero() for s in ndg)]
        p.total = len(comps)
        return p
    m = coordinate_model(st)
    p = WuProblem(m.order, m.ring, list(m.conclusions), [f"{text}" for _, text in m.ndg], model=m)
    p.chain = [e.poly for e in m.chain]
    if m.assumptions:
        chain = triangular.characteristic_set(m.hypotheses, deadline)
        if triangular.pclass(chain[0]) == 0:
            raise DegenerateConstruction("the hypotheses are inconsistent (contradictory chain)")
        p.components = triangular.split(chain, deadline)
        p.total = len(p.components)
    return p


def _components(p, deadline, split):
    """Components, total count and NDG text of a problem (split: quadratic elements factored)."""
    if p.components is not None:
        return p.components, p.total, p.ndg
    if not p.splittable or not split:
        return [p.chain], 1, p.ndg
    comps, dropped = _split_constructive(p.model, deadline)
    ndg = p.ndg + [f"{d} (degenerate component dropped)" for d in dropped]
    return comps, len(comps) + len(dropped), ndg


@renamed_keywords(deadline="timeout")
def wu_components(st, timeout=None, split=True):
    """Order, non-degenerate components (triangular sets) and NDG text of a statement (III §1.1.2).

    Returns ``(order, components, ndg_text, conclusions, total)``: `order` the SymPy symbols (smallest
    first), each component a list of engine polynomials of one ring (``PolyRing(reversed(order))``), the
    conclusions elements of that ring, `total` the number of components before degenerate ones were
    dropped. Constructive statements: the triangular set in construction order; quadratic elements are
    split by factoring and by testing whether the new point can coincide with an earlier one (a
    degenerate component in the sense of Definition 21, discarded). Algebraic statements: CharSet
    (Theorem 10) then splitting by factorisation; components on which a declared NDG polynomial
    reduces to 0 are dropped.
    """
    deadline = Deadline.of(timeout)
    p = wu_problem(st, deadline)
    comps, total, ndg = _components(p, deadline, split)
    return p.order, comps, ndg, p.conclusions, total


def _split_constructive(m, deadline):
    """Split quadratic elements: factors over ℚ(u), and coincidences with earlier points (Lemma 27)."""
    comps, dropped = [[]], []
    for i, e in enumerate(m.chain):
        new = []
        for comp in comps:
            deadline.check()
            if e.degree < 2:
                new.append(comp + [e.poly])
                continue
            factors = triangular.factor_member(e.poly)
            if len(factors) > 1:
                new += [comp + [f] for f in factors]
                continue
            cof, why = _coincidence_factor(m, i, comp)
            if cof is None:
                new.append(comp + [e.poly])
            else:
                dropped.append(why)
                new.append(comp + [cof])
        comps = new
    return comps, dropped


def _at(raw, i, value, ring):
    """`raw` with variable `i` replaced by `value` (a SymPy symbol of the ring, or 0)."""
    if value == 0:
        return raw.subs({i: 0})
    ctx = ring.ctx
    images = [ctx.gen(k) for k in range(ctx.nvars())]
    images[i] = ctx.gen(ring.index(value))
    return raw.compose(*images)


def _reduces_to_zero(raw, comp, ring):
    return triangular.remainder(ring._new(raw), comp).is_zero()


def _coincidence_factor(m, i, comp):
    """If t = t0 (the new point equal to an earlier point) is a root over the tower, the cofactor."""
    R, e = m.ring, m.chain[i]
    it = R.index(e.var)
    name = e.why.split(" of ", 1)[1].split(" ")[0]
    x_el, y_el = m.chain[i + 1].poly.raw, m.chain[i + 2].poly.raw  # define() adds the x then the y element
    ix, iy = R.index(f"x_{name}"), R.index(f"y_{name}")
    for other, (px, py) in m.points.items():
        if other == name:
            break  # only points built before
        c = coefficients_raw(_at(x_el, ix, px, R), it)
        if len(c) != 2:  # x(t) = px has no single root t0
            continue
        num, den = -c[0], c[1]
        g = num.gcd(den)
        if not g.is_one() and not g.is_zero():
            num, den = num / g, den / g
        cy = coefficients_raw(_at(y_el, iy, py, R), it) + [R.ctx.from_dict({})]
        same_y = cy[1] * num + cy[0] * den  # numerator of y(t0) − py
        q, r = triangular.pdiv_raw(e.poly.raw, den * R.ctx.gen(it) - num, it)
        if _reduces_to_zero(r, comp, R) and _reduces_to_zero(same_y, comp, R) and q.degrees()[it] > 0:
            return R._new(q), f"{name} ≠ {other}"
    return None, ""


@dataclass
class WuRemainders:
    """The final remainders of Wu's method: ``remainders[k][j]`` = prem(conclusion j, component k)."""

    problem: WuProblem
    components: list
    sets: list
    remainders: list
    total: int
    ndg: list


def _remainders(ring, concl, comps, deadline):
    sets = [TriangularSet(comp, ring) for comp in comps]
    return sets, [[s.remainder(c, True, deadline) for c in concl] for s in sets]


@renamed_keywords(deadline="timeout")
def wu_remainders(st, timeout=None):
    """Wu's final remainders of a statement (III §1.1.2): the conclusions by the whole triangular set,
    then — if some remainder is not 0 and a quadratic element can split — by each component.

    Each remainder has the initials' factors stripped (:meth:`TriangularSet.remainder`): exactly 0 on
    every component for a theorem Wu proves. Returns a :class:`WuRemainders`.
    """
    deadline = Deadline.of(timeout)
    p = wu_problem(st, deadline)
    # the whole triangular set first: prem = 0 there holds on every component, no splitting needed
    comps, total, ndg = _components(p, deadline, split=False)
    sets, rems = _remainders(p.ring, p.conclusions, comps, deadline)
    if p.splittable and any(r for rs in rems for r in rs):
        comps, total, ndg = _components(p, deadline, split=True)
        sets, rems = _remainders(p.ring, p.conclusions, comps, deadline)
    return WuRemainders(p, comps, sets, rems, total, ndg)


@renamed_keywords(deadline="timeout")
def prove_wu(st, timeout=None):
    """Wu's method: prem of the conclusion by each component; zero everywhere ⇒ proved."""
    deadline = Deadline.of(timeout)
    try:
        w = wu_remainders(st, deadline)
    except (DegenerateConstruction, NotSupported) as exc:
        return _proof(st, "wu", "unknown", deadline, reason=str(exc))
    p, comps, sets, rems, total, ndg = w.problem, w.components, w.sets, w.remainders, w.total, w.ndg
    if not comps:
        return _proof(st, "wu", "unknown", deadline, reason="every component is degenerate")
    trace, cert, failing = [], [], []
    for k, (comp, rs) in enumerate(zip(comps, rems, strict=True)):
        trace.append(
            f"component {k + 1}/{len(comps)}: {len(comp)} polynomials, prem = {[_short(r) for r in rs]}"
        )
        cert.append(f"component {k + 1}: prem(conclusion, chain) = {[_short(r, 200) for r in rs]}")
        if any(rs):
            failing.append(k + 1)
    # the factors of the initials are the NDG conditions; printed as they are (factoring them again is slow)
    inits = sorted({_plain(f) for s in sets for f in s.initial_factors()})
    ndg = ndg + [f"initial {i} ≠ 0" for i in inits]
    if not failing:
        return _proof(
            st,
            "wu",
            "proved",
            deadline,
            ndg=ndg,
            certificate=cert,
            trace=trace,
            reason=f"prem = 0 on {len(comps)} of {total} components",
        )
    linear = all(triangular.rank(a)[1] == 1 for comp in comps for a in comp)
    status = "disproved" if linear or len(failing) == len(comps) else "unknown"
    reason = f"prem ≠ 0 on component(s) {failing} of {len(comps)}"
    reason += " (irreducible: linear chain)" if linear else ""
    if status == "disproved" and not linear:
        status, reason = _confirm_disproof(st, reason, deadline, p.model)
    return _proof(st, "wu", status, deadline, ndg=ndg, certificate=cert, trace=trace, reason=reason)


def _confirm_disproof(st, reason, deadline, model=None):
    """``disproved`` only if no choice of roots satisfies the conclusion (see :func:`holds_on_some_branch`).

    A component the factorisation over Q did not separate (a factor over the extension tower) can carry
    the theorem while the others do not: then "prem != 0 on every component" is no disproof.
    """
    if st.is_algebraic or st.assumptions:
        return "unknown", reason + "; not confirmed (no construction to sample)"
    deadline.check()
    try:
        branch = holds_on_some_branch(model if model is not None else coordinate_model(st))
    except NotSupported as exc:
        return "unknown", reason + f"; not confirmed ({exc})"
    if branch is None:
        return "disproved", reason + "; confirmed: false for every choice of roots at random instances"
    return (
        "unknown",
        reason + f"; but the conclusion holds for the roots {branch} (a component not separated)",
    )


# ---------------------------------------------------------------------------------------------------
# numeric check


def instance_kernels(m):
    """Kernels (params → variables) and (coordinates → conclusions, scales, initials) of a model."""
    values = {}
    for v in m.variables:
        values[v] = m.explicit_sympy(v).xreplace(values)
    construct = kernels.compile([values[v] for v in m.variables], m.params) if m.variables else None
    coords = list(m.params) + list(m.variables)
    concl = m.sympy_conclusions
    scales = [sympy.Add(*[sympy.Abs(t) for t in sympy.Add.make_args(c)]) for c in concl]
    inits = [e.initial.to_sympy() for e in m.chain]
    check = kernels.compile(list(concl) + scales + inits, coords)
    return construct, check


@renamed_keywords(seed="rng")
def holds_on_some_branch(m, n=3, rng=1, tol=1e-7, max_branches=1024):
    """A choice of roots of the quadratic elements for which the conclusions vanish, or None.

    Every chain element is solved numerically in construction order at `n` random complex instances of
    the parameters, both roots of each quadratic element being followed (``2^k`` branches); a branch
    "holds" at an instance when every conclusion is below ``tol`` times the size of its terms there.
    Returns a branch that holds at the first instance as ``{variable: "+" or "-"}`` (the sign of the
    square root) when every instance has one, or None (then no component carries the conclusion).
    ``rng`` (a seed or a numpy Generator; ``seed=`` is its deprecated alias) draws the instances.

    Examples
    --------
    >>> from symnum.proving.statement import parse_statement
    >>> st = parse_statement('''
    ... expect: true
    ... points O A P
    ... X = intersection(line(O, P), circle(O, A))
    ... show equal_length(O, X, O, A)
    ... ''')
    >>> holds_on_some_branch(coordinate_model(st))
    {'t_X': '+'}
    """
    if any(e.degree > 2 for e in m.chain):
        raise NotSupported("a chain element of degree > 2: its branches are not followed numerically")
    symbols = list(m.params) + list(m.variables)
    quad = [e.var for e in m.chain if e.degree == 2]
    if 2 ** len(quad) > max_branches:
        return None
    rng = np.random.default_rng(rng)
    branches = np.array([[(b >> i) & 1 for i in range(len(quad))] for b in range(2 ** len(quad))])
    rows = np.repeat(branches.reshape(len(branches), -1), n, axis=0)
    size = len(rows)
    values = {
        s: np.tile(rng.standard_normal(n) + 1j * rng.standard_normal(n), len(branches)) for s in m.params
    }
    with np.errstate(all="ignore"):
        for e in m.chain:
            used = set(e.poly.variables())
            args = [s for s in symbols if str(s) in used and s != e.var]
            coeffs = [c.to_sympy() for c in e.coefficients()]
            out = kernels.compile(coeffs, args)(*[values[s] for s in args])
            c = [
                np.broadcast_to(np.asarray(v, dtype=complex), (size,))
                for v in np.moveaxis(np.asarray(out), -1, 0)
            ]
            if e.degree == 1:
                values[e.var] = -c[0] / c[1]
            else:
                root = np.sqrt(c[1] ** 2 - 4 * c[2] * c[0])
                sign = np.where(rows[:, quad.index(e.var)] == 0, 1.0, -1.0)
                values[e.var] = (-c[1] + sign * root) / (2 * c[2])
        concl = m.sympy_conclusions
        scales = [sympy.Add(*[sympy.Abs(t) for t in sympy.Add.make_args(c)]) for c in concl]
        args = [s for s in symbols if any(s in c.free_symbols for c in concl)]
        out = kernels.compile(list(concl) + scales, args)(*[values[s] for s in args])
        out = np.broadcast_to(np.asarray(out, dtype=complex), (size, 2 * len(m.conclusions)))
        k = len(m.conclusions)
        ok = np.all(np.abs(out[:, :k]) <= tol * np.abs(out[:, k:]), axis=1).reshape(len(branches), n)
    # per instance: the principal square root of a complex instance does not follow one component from
    # one instance to the next (√(3x²) is ±√3·x with the sign of Re x), so a branch may differ between
    # instances; the conclusion fails on every component only if some instance has no branch at all
    if not ok.any(axis=0).all():
        return None
    first = int(np.flatnonzero(ok[:, 0])[0])
    return {str(v): "+-"[int(branches[first][i])] for i, v in enumerate(quad)}


def evaluate(p, values, dps=50):
    """``(value, size)`` of an engine polynomial at ``values`` (``{name: mpmath number}``) with `dps`
    digits: its value and the sum of the absolute values of its terms (what a "zero" is measured
    against)."""
    names = p.ring.names + p.ring.param_names
    with mpmath.workdps(dps):
        value = size = mpmath.mpf(0)
        for mono, c in p.raw.terms():
            t = mpmath.mpf(int(c.p)) / int(c.q) if hasattr(c, "q") else mpmath.mpf(int(c))
            for name, e in zip(names, mono, strict=True):
                if e:
                    t *= values[name] ** int(e)
            value += t
            size += abs(t)
    return value, size


def chain_values(m, params, roots=None, dps=50, near=None):
    """Every variable of a model at an instance of its parameters: the chain solved in construction
    order with `dps` digits (mpmath; complex when a square root is).

    `params` maps the parameter names to numbers; `roots` ``{t_X: 0 or 1}`` picks the root of each
    quadratic element (0: the ``+`` square root of the explicit formulas, the default; 1: the other
    one); `near` ``{t_X: number}`` picks the root nearest a value instead (a float instance's).
    Returns ``{name: value}`` for the parameters and the variables.

    Examples
    --------
    >>> from symnum.proving.statement import parse_statement
    >>> st = parse_statement("expect: true\\npoints A B\\nM = midpoint(A, B)\\nshow collinear(A, B, M)")
    >>> m = coordinate_model(st)
    >>> v = chain_values(m, {"x_B": 3})
    >>> float(v["x_M"]), float(v["y_M"])
    (1.5, 0.0)
    """
    roots = roots or {}
    with mpmath.workdps(dps):
        values = {str(k): mpmath.mpmathify(v) for k, v in params.items()}
        for e in m.chain:
            c = [evaluate(q, values, dps)[0] for q in e.coefficients()]
            if len(c) == 2:
                values[str(e.var)] = -c[0] / c[1]
                continue
            root = mpmath.sqrt(c[1] ** 2 - 4 * c[2] * c[0])
            both = [(-c[1] + r) / (2 * c[2]) for r in (root, -root)]
            t = str(e.var)
            if near is not None and t in near:
                values[t] = min(both, key=lambda r: abs(r - near[t]))
            else:
                values[t] = both[roots.get(t, 0)]
    return values


@renamed_keywords(seed="rng")
def random_instances(m, n=NUMERIC_INSTANCES, rng=0, noise=0.0, real_only=False):
    """Coordinates of `n` random instances (rows: params then variables) and the check values.

    With ``real_only=True`` an instance whose construction is not real (a line missing a circle: a
    complex square root) gets NaN coordinates instead of the real parts of complex points. ``rng`` (a seed
    or a numpy Generator; ``seed=`` is its deprecated alias) draws the parameters and the noise.
    """
    construct, check = instance_kernels(m)
    rng = np.random.default_rng(rng)
    params = rng.standard_normal((n, len(m.params)))
    with np.errstate(all="ignore"):
        xs = construct(*params.T) if construct is not None else np.zeros((n, 0))
        if np.iscomplexobj(xs):
            xs = np.asarray(xs, dtype=complex).reshape(n, -1)
            unreal = np.any(np.abs(xs.imag) > 1e-9 * np.maximum(1.0, np.abs(xs.real)), axis=1)
            xs = np.where(unreal[:, None] & real_only, np.nan, xs.real)
        if noise:
            xs = xs + noise * rng.standard_normal(xs.shape)
        coords = np.concatenate([params, np.asarray(xs, dtype=float).reshape(n, -1)], axis=1)
        out = np.asarray(check(*coords.T), dtype=float).reshape(n, -1)
    k = len(m.conclusions)
    return coords, out[:, :k], out[:, k : 2 * k], out[:, 2 * k :]


@renamed_keywords(seed="rng", deadline="timeout")
def prove_numeric(st, timeout=None, n=NUMERIC_INSTANCES, rng=0, tol=1e-7):
    """Numeric check: the conclusion on `n` random instances through a compiled kernel.

    A counterexample (relative value above ``1e3·tol`` on most valid instances) gives ``disproved``;
    otherwise ``unknown`` (numerical evidence is not a proof) with the largest relative residual. ``rng``
    (a seed or a numpy Generator; ``seed=`` is its deprecated alias) draws the instances.
    """
    deadline = Deadline.of(timeout)
    try:
        m = coordinate_model(st)
        if m.assumptions:
            raise NotSupported("non-constructive hypotheses ('assume'): no random instances to draw")
        coords, concl, scale, inits = random_instances(m, n, rng, real_only=True)
    except (DegenerateConstruction, NotSupported) as exc:
        return _proof(st, "numeric", "unknown", deadline, reason=str(exc))
    with np.errstate(all="ignore"):
        rel = np.abs(concl) / np.maximum(scale, 1e-300)
        ok = np.all(np.isfinite(coords), axis=1) & np.all(np.isfinite(rel), axis=1)
        ok &= np.all(np.abs(inits) > 1e-9, axis=1)
    valid = int(ok.sum())
    if valid < 10:
        return _proof(
            st, "numeric", "unknown", deadline, reason=f"degenerate: {valid} valid instances of {n}"
        )
    worst = rel[ok].max(axis=1)
    bad = worst > 1e3 * tol
    if bad.mean() > 0.5:
        # the explicit formulas take the + root of each quadratic: the chain itself, solved on every
        # branch, must agree before a counterexample is claimed
        branch = holds_on_some_branch(m)
        if branch is not None:
            reason = (f"≠ 0 on {int(bad.sum())} of {valid} instances of the explicit formulas, but it "
                      f"holds on the chain for the roots {branch}: not a counterexample")  # fmt: skip
            return _proof(st, "numeric", "unknown", deadline, reason=reason)
        row = coords[ok][int(np.argmax(worst))]
        names = [str(s) for s in list(m.params) + list(m.variables)]
        example = ", ".join(
            f"{a}={b:.4g}" for a, b in zip(names, row, strict=True) if a in map(str, m.params)
        )
        return _proof(
            st,
            "numeric",
            "disproved",
            deadline,
            certificate=[f"counterexample: {example}"],
            reason=f"conclusion ≠ 0 on {int(bad.sum())} of {valid} random instances "
            f"(median relative value {np.median(worst):.2e})",
        )
    if bad.any():
        reason = f"mixed: ≠ 0 on {int(bad.sum())} of {valid} instances (several components?)"
        return _proof(st, "numeric", "unknown", deadline, reason=reason)
    reason = (
        f"holds on {valid} random instances (max relative residual {worst.max():.1e}); evidence, not a proof"
    )
    return _proof(st, "numeric", "unknown", deadline, reason=reason, certificate=[reason])
