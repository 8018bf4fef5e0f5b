"""The coordinate methods: Wu (III §1.1.2) and the numeric check (Gröbner: :mod:`.groebner`).

Each ``prove_*`` function takes a :class:`~symnum.proving.statement.Statement` and a
:class:`~symnum.proving.proof.Deadline` and returns a :class:`~symnum.proving.proof.Proof`.

Examples
--------
>>> from symnum.proving.statement import parse_statement
>>> st = parse_statement('''
... theorem: midline
... expect: true
... points A B C
... M = midpoint(A, B)
... N = midpoint(A, C)
... show parallel(M, N, B, C)
... ''')
>>> prove_wu(st).status, prove_numeric(st).status
('proved', 'unknown')
"""

import numpy as np
import sympy

from symnum import kernels

from . import wu
from .model import DegenerateConstruction, NotSupported, coordinate_model
from .proof import Deadline, Proof

NUMERIC_INSTANCES = 2000


def _proof(st, method, status, deadline, **kw):
    return Proof(st.name, method, status, seconds=deadline.elapsed(), **kw)


def _algebraic(st):
    """Order, hypotheses, declared NDG and conclusions of an algebraic statement."""
    order = list(st.params) + list(st.variables)
    hyps = [p for _, p in st.hypotheses]
    ndg = [p for _, p in st.nondegenerate]
    concl = [p for _, p in st.polynomial_conclusions]
    return order, hyps, ndg, concl


def _plain(expr, width=90):
    text = str(expr)
    return text if len(text) <= width else text[: width - 3] + "..."


def _short(expr, width=90):
    text = str(sympy.factor(expr)) if len(str(expr)) < 400 else str(expr)
    return text if len(text) <= width else text[: width - 3] + "..."


# ---------------------------------------------------------------------------------------------------
# Wu


def wu_components(st, deadline=None, split=True):
    """Order, non-degenerate components (triangular sets) and NDG text of a statement (III §1.1.2).

    Constructive statements: the triangular set in construction order; quadratic elements are split by
    factoring and by testing whether the new point can coincide with an earlier one (a degenerate
    component in the sense of Definition 21, discarded). Algebraic statements: CharSet (Theorem 10) then
    splitting by factorisation; components on which a declared NDG polynomial reduces to 0 are dropped.
    """
    deadline = deadline or Deadline(None)
    if st.is_algebraic:
        order, hyps, ndg, concl = _algebraic(st)
        chain = wu.characteristic_set(hyps, order, deadline)
        comps = wu.split(chain, order, deadline)
        keep = [c for c in comps if all(wu.remainder(s, c, order) != 0 for s in ndg)]
        return order, keep, [f"{label}: {p} ≠ 0" for label, p in st.nondegenerate], concl, len(comps)
    m = coordinate_model(st)
    order = list(m.params) + list(m.variables)
    ndg_text = [f"{text}" for _, text in m.ndg]
    if m.assumptions:
        chain = wu.characteristic_set(m.hypotheses, order, deadline)
        if wu.pclass(chain[0], order) == 0:
            raise DegenerateConstruction("the hypotheses are inconsistent (contradictory chain)")
        comps = wu.split(chain, order, deadline)
        return order, comps, ndg_text, m.conclusions, len(comps)
    chain = [e.poly for e in m.chain]
    if not m.quadratic or not split:
        return order, [chain], ndg_text, m.conclusions, 1
    comps, dropped = _split_constructive(m, order, deadline)
    ndg_text += [f"{d} (degenerate component dropped)" for d in dropped]
    return order, comps, ndg_text, m.conclusions, len(comps) + len(dropped)


def _split_constructive(m, order, deadline):
    """Split quadratic elements: factors over ℚ, and coincidences with earlier points (Lemma 27)."""
    comps, dropped = [[]], []
    for i, e in enumerate(m.chain):
        new = []
        for comp in comps:
            deadline.check()
            if e.degree < 2:
                new.append(comp + [e.poly])
                continue
            factors = [f for f, _ in sympy.factor_list(e.poly)[1] if e.var in f.free_symbols]
            if len(factors) > 1:
                new += [comp + [sympy.expand(f)] for f in factors]
                continue
            cof, why = _coincidence_factor(m, i, comp, order)
            if cof is None:
                new.append(comp + [e.poly])
            else:
                dropped.append(why)
                new.append(comp + [cof])
        comps = new
    return comps, dropped


def _coincidence_factor(m, i, comp, order):
    """If t = t0 (the new point equal to an earlier point) is a root over the tower, the cofactor."""
    e = m.chain[i]
    t = e.var
    name = e.why.split(" of ", 1)[1].split(" ")[0]
    x_el, y_el = m.chain[i + 1].poly, m.chain[i + 2].poly  # define() adds the x then the y element
    xv, yv = sympy.Symbol(f"x_{name}"), sympy.Symbol(f"y_{name}")
    for other, (px, py) in m.points.items():
        if other == name:
            break  # only points built before
        sol = sympy.solve(x_el.subs(xv, px), t)
        if len(sol) != 1:
            continue
        num, den = sympy.fraction(sympy.together(sol[0]))
        same_y = sympy.numer(sympy.together(y_el.subs({yv: py, t: sol[0]})))
        q, r = sympy.pdiv(e.poly, den * t - num, t)
        if wu.remainder(r, comp, order) == 0 and wu.remainder(same_y, comp, order) == 0 and q.has(t):
            return sympy.expand(q), f"{name} ≠ {other}"
    return None, ""


def prove_wu(st, deadline=None):
    """Wu's method: prem of the conclusion by each component; zero everywhere ⇒ proved."""
    deadline = deadline or Deadline(None)
    try:
        # the whole triangular set first: prem = 0 there holds on every component, no splitting needed
        order, comps, ndg, concl, total = wu_components(st, deadline, split=False)
        if any(r != 0 for r in wu.prove_chain(concl, comps[0], order, deadline)):
            order, comps, ndg, concl, total = wu_components(st, deadline)
    except (DegenerateConstruction, NotSupported) as exc:
        return _proof(st, "wu", "unknown", deadline, reason=str(exc))
    if not comps:
        return _proof(st, "wu", "unknown", deadline, reason="every component is degenerate")
    trace, cert, failing = [], [], []
    for k, comp in enumerate(comps):
        rems = wu.prove_chain(concl, comp, order, deadline)
        trace.append(
            f"component {k + 1}/{len(comps)}: {len(comp)} polynomials, prem = {[_short(r) for r in rems]}"
        )
        cert.append(f"component {k + 1}: prem(conclusion, chain) = {[_short(r, 200) for r in rems]}")
        if any(r != 0 for r in rems):
            failing.append(k + 1)
    # the factors of the initials are the NDG conditions; printed as they are (factoring them again is slow)
    inits = sorted({_plain(f) for comp in comps for a in comp for f in _factors(wu.initial(a, order), order)})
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
    linear = all(sympy.degree(a, wu.lead_var(a, order)) == 1 for comp in comps for a in comp)
    status = "disproved" if linear or len(failing) == len(comps) else "unknown"
    reason = f"prem ≠ 0 on component(s) {failing} of {len(comps)}"
    reason += " (irreducible: linear chain)" if linear else ""
    if status == "disproved" and not linear:
        status, reason = _confirm_disproof(st, reason, deadline)
    return _proof(st, "wu", status, deadline, ndg=ndg, certificate=cert, trace=trace, reason=reason)


def _confirm_disproof(st, reason, deadline):
    """``disproved`` only if no choice of roots satisfies the conclusion (see :func:`holds_on_some_branch`).

    A component the factorisation over Q did not separate (a factor over the extension tower) can carry
    the theorem while the others do not: then "prem != 0 on every component" is no disproof.
    """
    if st.is_algebraic or st.assumptions:
        return "unknown", reason + "; not confirmed (no construction to sample)"
    deadline.check()
    branch = holds_on_some_branch(coordinate_model(st))
    if branch is None:
        return "disproved", reason + "; confirmed: false for every choice of roots at random instances"
    return (
        "unknown",
        reason + f"; but the conclusion holds for the roots {branch} (a component not separated)",
    )


def _factors(p, order):
    """Non-constant factors of an initial (the NDG conditions it stands for)."""
    if p.is_number:
        return []
    return [f for f, _ in sympy.factor_list(p)[1] if not f.is_number]


# ---------------------------------------------------------------------------------------------------
# numeric check


def instance_kernels(m):
    """Kernels (params → variables) and (coordinates → conclusions, scales, initials) of a model."""
    values = {}
    for v in m.variables:
        values[v] = m.explicit[v].xreplace(values)
    construct = kernels.compile([values[v] for v in m.variables], m.params) if m.variables else None
    coords = list(m.params) + list(m.variables)
    scales = [sympy.Add(*[sympy.Abs(t) for t in sympy.Add.make_args(c)]) for c in m.conclusions]
    inits = [e.initial for e in m.chain]
    check = kernels.compile(list(m.conclusions) + scales + inits, coords)
    return construct, check


def holds_on_some_branch(m, n=3, seed=1, tol=1e-7, max_branches=1024):
    """A choice of roots of the quadratic elements for which the conclusions vanish, or None.

    Every chain element is solved numerically in construction order at `n` random complex instances of
    the parameters, both roots of each quadratic element being followed (``2^k`` branches); a branch
    "holds" when every conclusion is below ``tol`` times the size of its terms at every instance.
    Returns the branch as ``{variable: "+" or "-"}`` (the sign of the square root), or None.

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
    symbols = list(m.params) + list(m.variables)
    quad = [e.var for e in m.chain if e.degree == 2]
    if 2 ** len(quad) > max_branches:
        return None
    rng = np.random.default_rng(seed)
    branches = np.array([[(b >> i) & 1 for i in range(len(quad))] for b in range(2 ** len(quad))])
    rows = np.repeat(branches.reshape(len(branches), -1), n, axis=0)
    size = len(rows)
    values = {
        s: np.tile(rng.standard_normal(n) + 1j * rng.standard_normal(n), len(branches)) for s in m.params
    }
    with np.errstate(all="ignore"):
        for e in m.chain:
            args = [s for s in symbols if s in e.poly.free_symbols and s != e.var]
            coeffs = [e.poly.coeff(e.var, k) for k in range(e.degree + 1)]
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
        scales = [sympy.Add(*[sympy.Abs(t) for t in sympy.Add.make_args(c)]) for c in m.conclusions]
        args = [s for s in symbols if any(s in c.free_symbols for c in m.conclusions)]
        out = kernels.compile(list(m.conclusions) + scales, args)(*[values[s] for s in args])
        out = np.broadcast_to(np.asarray(out, dtype=complex), (size, 2 * len(m.conclusions)))
        k = len(m.conclusions)
        ok = np.all(np.abs(out[:, :k]) <= tol * np.abs(out[:, k:]), axis=1).reshape(len(branches), n)
    good = np.flatnonzero(ok.all(axis=1))
    if not len(good):
        return None
    return {str(v): "+-"[int(branches[good[0]][i])] for i, v in enumerate(quad)}


def random_instances(m, n=NUMERIC_INSTANCES, seed=0, noise=0.0, real_only=False):
    """Coordinates of `n` random instances (rows: params then variables) and the check values.

    With ``real_only=True`` an instance whose construction is not real (a line missing a circle: a
    complex square root) gets NaN coordinates instead of the real parts of complex points.
    """
    construct, check = instance_kernels(m)
    rng = np.random.default_rng(seed)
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


def prove_numeric(st, deadline=None, n=NUMERIC_INSTANCES, seed=0, tol=1e-7):
    """Numeric check: the conclusion on `n` random instances through a compiled kernel.

    A counterexample (relative value above ``1e3·tol`` on most valid instances) gives ``disproved``;
    otherwise ``unknown`` (numerical evidence is not a proof) with the largest relative residual.
    """
    deadline = deadline or Deadline(None)
    try:
        m = coordinate_model(st)
        if m.assumptions:
            raise NotSupported("non-constructive hypotheses ('assume'): no random instances to draw")
        coords, concl, scale, inits = random_instances(m, n, seed, real_only=True)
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
