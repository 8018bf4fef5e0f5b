"""The Gröbner method (Bondyfalat 2000, III §1.1.1, Theorems 8–9): generic ideal membership over ℚ(u)
and the Rabinowitsch refutation, on the exact engine (:mod:`symnum.polys.groebner`).

The hypotheses, conclusions and non-degeneracy conditions may be engine polynomials
(:class:`~symnum.polys.ring.PolyElement`, e.g. those of :func:`~symnum.proving.model.coordinate_model`)
or SymPy expressions; they are moved once into the ring of the test — ℚ(u)[z, x] for
:func:`generic_ideal_member`, ℚ[x, z] for :func:`rabinowitsch` — and the bases come back as a
:class:`GroebnerBasis` (a list of engine polynomials whose ``exprs`` are SymPy expressions, as
``sympy.groebner``'s, for printing certificates).

Examples
--------
>>> from symnum.proving import corpus_statement
>>> st = corpus_statement("midline")
>>> prove_groebner(st).status
'proved'
"""

import math

import sympy

from symnum._compat import renamed_keywords
from symnum.polys import triangular
from symnum.polys.groebner import groebner, normal_form
from symnum.polys.ring import PolyElement, PolyRing

from .errors import DegenerateConstruction, NotSupported
from .methods import _algebraic, _components, _confirm_disproof, _factors, _proof, _short, wu_problem
from .proof import Deadline

Z = sympy.Symbol("z_rabinowitsch")


class GroebnerBasis(list):
    """A Gröbner basis: engine polynomials of one ring; ``exprs`` gives them as SymPy expressions.

    Examples
    --------
    >>> import sympy
    >>> x, y = sympy.symbols("x y")
    >>> ok, basis = rabinowitsch([x**2 - y**2], x - y, [x + y])
    >>> ok, basis, basis.exprs
    (True, [1], [1])
    """

    @property
    def exprs(self):
        return [g.to_sympy() for g in self]


def _symbols(p):
    """The symbols a polynomial (engine or SymPy) depends on."""
    if isinstance(p, PolyElement):
        R = p.ring
        degs = list(p.raw.degrees()) + (list(p.den.degrees()) if p.den is not None else [])
        syms = R.symbols + R.param_symbols
        return {syms[i % len(syms)] for i, d in enumerate(degs) if d > 0}
    return p.free_symbols if isinstance(p, sympy.Basic) else set()


def _into(R, p):
    """`p` (engine polynomial of another ring, SymPy expression or number) as an element of `R`."""
    if isinstance(p, PolyElement):
        return p.set_ring(R)
    return R.from_sympy(p) if isinstance(p, sympy.Basic) else R(p)


def _like(inputs, polys):
    """SymPy expressions when the inputs were SymPy, else the engine polynomials themselves."""
    if any(isinstance(p, PolyElement) for p in inputs):
        return list(polys)
    return [_integral(g).to_sympy() for g in polys]


def _integral(g):
    """A ℚ element as its primitive integer multiple (positive leading coefficient): SymPy's display."""
    if g.ring.kind != "QQ" or g.is_zero():
        return g
    coeffs = g.raw.coeffs()
    scale = math.lcm(*(int(c.q) for c in coeffs))
    content = math.gcd(*(int(c.p) * (scale // int(c.q)) for c in coeffs))
    return g * sympy.Rational(scale, content)


def _product(R, polys):
    s = R.one
    for p in polys:
        s = s * _into(R, p)
    return s


@renamed_keywords(deadline="timeout")
def rabinowitsch(hypotheses, conclusion, nondegenerate=(), gens=None, order="grevlex", timeout=None):
    """Theorem 8: is ``s·c`` in the radical of the hypotheses, i.e. ``1 ∈ ⟨H, 1 − z s c⟩``?

    `gens` are the variables (SymPy symbols or names; default: every symbol, sorted by name), the
    Rabinowitsch variable z comes last, the coefficients are ℚ. Returns ``(bool, reduced Gröbner
    basis)``.

    Examples
    --------
    >>> import sympy
    >>> x, y = sympy.symbols("x y")
    >>> rabinowitsch([x**2], x)[0], rabinowitsch([x * y], x)[0], rabinowitsch([x * y], x, [y])[0]
    (True, False, True)
    """
    deadline = None if timeout is None else Deadline.of(timeout)
    inputs = [*hypotheses, conclusion, *nondegenerate]
    if gens is None:
        gens = sorted(set().union(*(_symbols(p) for p in inputs)), key=str)
    gens = [sympy.Symbol(g) if isinstance(g, str) else g for g in gens]
    R = PolyRing([g for g in gens if g != Z] + [Z], "QQ", order)
    z = R.gens[-1]
    s = _product(R, nondegenerate)
    polys = [_into(R, h) for h in hypotheses] + [R.one - z * s * _into(R, conclusion)]
    basis = GroebnerBasis(groebner(polys, timeout=deadline))
    return basis == [R.one], basis


@renamed_keywords(deadline="timeout")
def elimination_ideal(polys, eliminate, keep, timeout=None):
    """Theorem 9: generators of ⟨polys⟩ ∩ 𝕂[keep] (lex order, `eliminate` > `keep`).

    SymPy inputs give SymPy expressions (primitive integer polynomials, as ``sympy.groebner``), engine
    polynomials give elements of the lex ring ℚ[eliminate, keep].

    Examples
    --------
    >>> import sympy
    >>> x, y, t = sympy.symbols("x y t")
    >>> elimination_ideal([x - t**2, y - t], [t], [x, y])
    [x - y**2]
    """
    deadline = None if timeout is None else Deadline.of(timeout)
    R = PolyRing([*eliminate, *keep], "QQ", "lex")
    basis = groebner([_into(R, p) for p in polys], timeout=deadline)
    banned = [R.index(v) for v in eliminate]
    kept = [g for g in basis if not any(g.degrees()[i] for i in banned)]
    return _like(polys, kept)


def _parametric_ring(params, variables, saturate):
    """ℚ(u)[z, x_n, …, x_1]: the last constructed variable largest (the triangular set is then nearly a
    Gröbner basis already) and z before them all (1 − z·s is eliminated first: measured on GCLC's
    collection, z last turns its hard theorems into timeouts)."""
    names = ([Z] if saturate else []) + list(reversed(list(variables)))
    return PolyRing(names, params=list(params))


def _saturated_basis(chain, params, variables, saturate, deadline=None):
    """Ring and reduced Gröbner basis of ``⟨chain, 1 − z·Π saturate⟩`` over ℚ(u)."""
    R = _parametric_ring(params, variables, saturate)
    polys = [_into(R, p) for p in chain]
    if saturate:
        polys.append(R.one - R.gens[0] * _product(R, saturate))
    return R, GroebnerBasis(groebner(polys, timeout=deadline))


@renamed_keywords(deadline="timeout")
def generic_ideal_member(chain, conclusion, params, variables, saturate=(), timeout=None):
    """Theorem 9 over 𝕂 = ℚ(u): is `conclusion` in ⟨chain, 1 − z·s⟩ ∩ ℚ(u)[x], s = Π `saturate`?

    The free parameters u are the field's transcendentals (generic position: a polynomial in u alone
    is a unit, i.e. a non-degeneracy condition), the dependent variables x are ordered lex with the last
    constructed largest (the triangular set is then nearly a Gröbner basis already), and the
    saturation by s — the initials that involve x — removes the degenerate components. Returns
    ``(bool, basis)``: the reduced basis of ⟨chain, 1 − z·s⟩ over ℚ(u).

    Examples
    --------
    >>> import sympy
    >>> u, x, y = sympy.symbols("u x y")
    >>> generic_ideal_member([u * x - 1, x * y - u], y - u**2, [u], [x, y])[0]
    True
    >>> H = [x * y]
    >>> generic_ideal_member(H, y, [u], [x, y])[0], generic_ideal_member(H, y, [u], [x, y], [x])[0]
    (False, True)
    """
    deadline = None if timeout is None else Deadline.of(timeout)
    R, basis = _saturated_basis(chain, params, variables, saturate, deadline)
    return normal_form(_into(R, conclusion), basis, deadline).is_zero(), basis


def _leading_terms(basis, width=120):
    """The leading x-monomials of a basis as text (what makes it a Gröbner basis, readably)."""
    R = basis[0].ring
    names = R.names
    terms = []
    for g in basis:
        mono = g.raw.monomial(0)[: R.nvars]
        text = "*".join(n if e == 1 else f"{n}**{e}" for n, e in zip(names, mono, strict=False) if e)
        terms.append(text or "1")
    text = ", ".join(terms)
    return text if len(text) <= width else text[: width - 3] + "..."


def _basis_text(basis, width=400):
    """The basis itself, when it is short enough to read (``; basis: [g1, g2, …]``), else nothing."""
    text = ", ".join(str(g) for g in basis)
    return f"; basis: [{text}]" if len(text) <= width else ""


@renamed_keywords(deadline="timeout")
def prove_groebner(st, timeout=None):
    """Gröbner method: generic ideal membership over ℚ(u) (Thm 9), Rabinowitsch (Thm 8) for polynomials.

    Constructive statements: on each component of the triangular set, the conclusion must lie in the
    saturation of the hypothesis ideal by the initials that involve dependent variables, computed over
    ℚ(u) (:func:`generic_ideal_member`); polynomial conditions in u alone are the non-degeneracy
    conditions. Algebraic statements (and ``assume`` hypotheses): the Rabinowitsch test
    ``1 ∈ ⟨H, 1 − z·s·c⟩`` with the declared NDG polynomials s (:func:`rabinowitsch`).
    """
    deadline = Deadline.of(timeout)
    try:
        if st.is_algebraic:
            return _groebner_rabinowitsch(st, deadline)
        p = wu_problem(st, deadline)
        m = p.model
        if m.assumptions:
            return _groebner_rabinowitsch(st, deadline, p)
        comps, _, ndg_text = _components(p, deadline, split=True)
    except (DegenerateConstruction, NotSupported) as exc:
        return _proof(st, "groebner", "unknown", deadline, reason=str(exc))
    xs = [m.ring.index(v) for v in m.variables]
    cert, trace, units = [], [], set()
    for k, comp in enumerate(comps):
        factors = {f for a in comp for f in _factors(triangular.initial(a))}
        sat = sorted((f for f in factors if any(f.degrees()[i] for i in xs)), key=str)
        units |= {f for f in factors if not any(f.degrees()[i] for i in xs)}
        deadline.check()
        R, basis = _saturated_basis(comp, m.params, m.variables, sat, deadline)
        for c in m.conclusions:
            deadline.check()
            ok = normal_form(_into(R, c), basis, deadline).is_zero()
            trace.append(
                f"component {k + 1}: c ∈ ⟨H, 1 − z·s⟩ over ℚ(u) is {ok} ({len(basis)} basis elements)"
            )
            if not ok:
                reason = (
                    "c ∉ (⟨H⟩ : s^∞) over ℚ(u): the conclusion is not a consequence on this component (Thm 9)"
                )
                linear = all(triangular.rank(a)[1] == 1 for a in comp)
                status = "disproved"
                if not linear:
                    status, reason = _confirm_disproof(st, reason, deadline, m)
                return _proof(st, "groebner", status, deadline, ndg=ndg_text, trace=trace, reason=reason)
        s = " · ".join(f"({_short(f, 60)})" for f in sat) or "1"
        cert.append(
            f"component {k + 1}: the normal form of every conclusion by the reduced Gröbner basis of "
            f"⟨H, 1 − z·s⟩ over ℚ(u) is 0; s = {s}; leading terms of the basis: {_leading_terms(basis)}"
            + _basis_text(basis)
        )
    ndg = ndg_text + [f"{_short(f)} ≠ 0" for f in sorted(units, key=str)]
    return _proof(st, "groebner", "proved", deadline, ndg=ndg, certificate=cert, trace=trace)


def _groebner_rabinowitsch(st, deadline, problem=None):
    """Theorem 8 on the polynomials of an algebraic statement (or constructions with ``assume``)."""
    if st.is_algebraic:
        order, hyps, ndg, concl = _algebraic(st)
        ndg_text = [f"{label}: {p} ≠ 0" for label, p in st.nondegenerate]
    else:
        m = problem.model
        order, hyps, concl, ndg_text = m.order, m.hypotheses, m.conclusions, problem.ndg
        ndg = sorted({f for a in hyps for f in _factors(triangular.initial(a))}, key=str)
        ndg = ndg + [p for p, _ in m.ndg]
    cert, trace = [], []
    for c in concl:
        deadline.check()
        ok, basis = rabinowitsch(hyps, c, ndg, gens=order, timeout=deadline)
        trace.append(f"component 1: 1 ∈ ⟨H, 1 − z·s·c⟩ is {ok} ({len(basis)} basis elements)")
        if not ok:
            reason = "s·c ∉ √⟨H⟩: the conclusion fails on the non-degenerate part (Theorem 8)"
            return _proof(st, "groebner", "disproved", deadline, ndg=ndg_text, trace=trace, reason=reason)
        cert.append("component 1: reduced Gröbner basis of ⟨H, 1 − z·s·c⟩ = [1]")
    ndg_text = ndg_text + [f"{_ndg_text(s)} ≠ 0" for s in ndg]
    return _proof(st, "groebner", "proved", deadline, ndg=ndg_text, certificate=cert, trace=trace)


def _ndg_text(p):
    """An NDG polynomial (engine or SymPy) as readable text."""
    if isinstance(p, PolyElement):
        return _short(p)
    text = str(sympy.factor(p)) if len(str(p)) < 400 else str(p)
    return text if len(text) <= 90 else text[:87] + "..."


__all__ = ["GroebnerBasis", "elimination_ideal", "generic_ideal_member", "prove_groebner", "rabinowitsch"]
