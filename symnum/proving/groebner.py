"""The Gröbner method (Bondyfalat 2000, III §1.1.1, Theorems 8–9): generic ideal membership over ℚ(u)
and the Rabinowitsch refutation.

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
>>> prove_groebner(st).status
'proved'
"""

import sympy

from . import wu
from .methods import _algebraic, _confirm_disproof, _factors, _proof, _short, wu_components
from .model import DegenerateConstruction, NotSupported, coordinate_model
from .proof import Deadline

Z = sympy.Symbol("z_rabinowitsch")


def rabinowitsch(hypotheses, conclusion, nondegenerate=(), gens=None, order="grevlex"):
    """Theorem 8: is ``s·c`` in the radical of the hypotheses, i.e. ``1 ∈ ⟨H, 1 − z s c⟩``?

    Returns ``(bool, reduced Gröbner basis)``.

    Examples
    --------
    >>> import sympy
    >>> x, y = sympy.symbols("x y")
    >>> rabinowitsch([x**2], x)[0], rabinowitsch([x * y], x)[0], rabinowitsch([x * y], x, [y])[0]
    (True, False, True)
    """
    s = sympy.Mul(*nondegenerate)
    polys = [sympy.expand(h) for h in hypotheses] + [sympy.expand(1 - Z * s * conclusion)]
    if gens is None:
        gens = sorted(set().union(*(p.free_symbols for p in polys)), key=str)
    gens = [g for g in gens if g != Z] + [Z]
    basis = sympy.groebner(polys, *gens, order=order)
    return list(basis.exprs) == [1], basis


def elimination_ideal(polys, eliminate, keep):
    """Theorem 9: generators of ⟨polys⟩ ∩ 𝕂[keep] (lex order, `eliminate` > `keep`).

    Examples
    --------
    >>> import sympy
    >>> x, y, t = sympy.symbols("x y t")
    >>> elimination_ideal([x - t**2, y - t], [t], [x, y])
    [x - y**2]
    """
    basis = sympy.groebner([sympy.expand(p) for p in polys], *eliminate, *keep, order="lex")
    banned = set(eliminate)
    return [g for g in basis.exprs if not (g.free_symbols & banned)]


def generic_ideal_member(chain, conclusion, params, variables, saturate=()):
    """Theorem 9 over 𝕂 = ℚ(u): is `conclusion` in ⟨chain, 1 − z·s⟩ ∩ ℚ(u)[x], s = Π `saturate`?

    The free parameters u are the field's transcendentals (generic position: a polynomial in u alone
    is a unit, i.e. a non-degeneracy condition), the dependent variables x are ordered lex with the last
    constructed largest (the triangular set is then nearly a Gröbner basis already), and the
    saturation by s — the initials that involve x — removes the degenerate components. Returns
    ``(bool, basis)``.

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
    polys = [sympy.expand(p) for p in chain]
    gens = list(reversed(variables))
    s = sympy.Mul(*saturate)
    if saturate:
        polys.append(sympy.expand(1 - Z * s))
        gens.append(Z)
    domain = sympy.QQ.frac_field(*params) if params else sympy.QQ
    basis = sympy.groebner(polys, *gens, order="lex", domain=domain)
    return basis.reduce(sympy.expand(conclusion))[1] == 0, basis


def prove_groebner(st, deadline=None):
    """Gröbner method: generic ideal membership over ℚ(u) (Thm 9), Rabinowitsch (Thm 8) for polynomials.

    Constructive statements: on each component of the triangular set, the conclusion must lie in the
    saturation of the hypothesis ideal by the initials that involve dependent variables, computed over
    ℚ(u) (:func:`generic_ideal_member`); polynomial conditions in u alone are the non-degeneracy
    conditions. Algebraic statements (and ``assume`` hypotheses): the Rabinowitsch test
    ``1 ∈ ⟨H, 1 − z·s·c⟩`` with the declared NDG polynomials s (:func:`rabinowitsch`).
    """
    deadline = deadline or Deadline(None)
    try:
        if st.is_algebraic:
            return _groebner_rabinowitsch(st, deadline)
        m = coordinate_model(st)
        if m.assumptions:
            return _groebner_rabinowitsch(st, deadline)
        order, comps, ndg_text, concl, _ = wu_components(st, deadline)
    except (DegenerateConstruction, NotSupported) as exc:
        return _proof(st, "groebner", "unknown", deadline, reason=str(exc))
    xs = set(m.variables)
    cert, trace, units = [], [], set()
    for k, comp in enumerate(comps):
        factors = {f for a in comp for f in _factors(wu.initial(a, order), order)}
        sat = sorted((f for f in factors if f.free_symbols & xs), key=str)
        units |= {f for f in factors if not f.free_symbols & xs}
        for c in concl:
            deadline.check()
            ok, basis = generic_ideal_member(comp, c, m.params, m.variables, sat)
            trace.append(
                f"component {k + 1}: c ∈ ⟨H, 1 − z·s⟩ over ℚ(u) is {ok} ({len(basis.exprs)} basis elements)"
            )
            if not ok:
                reason = (
                    "c ∉ (⟨H⟩ : s^∞) over ℚ(u): the conclusion is not a consequence on this component (Thm 9)"
                )
                linear = all(sympy.degree(a, wu.lead_var(a, order)) == 1 for a in comp)
                status = "disproved"
                if not linear:
                    status, reason = _confirm_disproof(st, reason, deadline)
                return _proof(st, "groebner", status, deadline, ndg=ndg_text, trace=trace, reason=reason)
            cert.append(f"component {k + 1}: the normal form of c by the Gröbner basis of ⟨H, 1 − z·s⟩ is 0")
    ndg = ndg_text + [f"{_short(f)} ≠ 0" for f in sorted(units, key=str)]
    return _proof(st, "groebner", "proved", deadline, ndg=ndg, certificate=cert, trace=trace)


def _groebner_rabinowitsch(st, deadline):
    """Theorem 8 on the polynomials of an algebraic statement (or constructions with ``assume``)."""
    if st.is_algebraic:
        order, hyps, ndg, concl = _algebraic(st)
        comps, ndg_text = [hyps], [f"{label}: {p} ≠ 0" for label, p in st.nondegenerate]
    else:
        order, comps, ndg_text, concl, _ = wu_components(st, deadline)
        m = coordinate_model(st)
        comps = [m.hypotheses]
        ndg = sorted(
            {f for comp in comps for a in comp for f in _factors(wu.initial(a, order), order)}, key=str
        )
        ndg = ndg + [p for p, _ in m.ndg]
    cert, trace = [], []
    for k, comp in enumerate(comps):
        for c in concl:
            deadline.check()
            ok, basis = rabinowitsch(comp, c, ndg, gens=order)
            trace.append(f"component {k + 1}: 1 ∈ ⟨H, 1 − z·s·c⟩ is {ok} ({len(basis.exprs)} basis elements)")
            if not ok:
                reason = "s·c ∉ √⟨H⟩: the conclusion fails on the non-degenerate part (Theorem 8)"
                return _proof(st, "groebner", "disproved", deadline, ndg=ndg_text, trace=trace, reason=reason)
            cert.append(f"component {k + 1}: reduced Gröbner basis of ⟨H, 1 − z·s·c⟩ = [1]")
    ndg_text = ndg_text + [f"{_short(s)} ≠ 0" for s in ndg]
    return _proof(st, "groebner", "proved", deadline, ndg=ndg_text, certificate=cert, trace=trace)


__all__ = ["elimination_ideal", "generic_ideal_member", "prove_groebner", "rabinowitsch"]
