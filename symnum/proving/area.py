"""The Chou–Gao–Zhang vector (area) method (Bondyfalat 2000, III §1.2.2, Props 3–6, Example 6).

Points are vectors from the first free point O; constructed points are rules in the earlier points
(:class:`~symnum.proving.vectors.VectorBackend`); the conclusion is an expression in the invariants
``[P,Q] = |OP, OQ|`` (2-D determinant, a signed double area) and ``<P,Q>`` (dot product, the
Pythagoras differences). Constructed points are eliminated in reverse construction order; what remains
involves free points only and is checked in coordinates of the free points.

Examples
--------
>>> from symnum.proving.statement import parse_statement
>>> st = parse_statement('''
... expect: true
... points A B C
... A1 = midpoint(B, C)
... B1 = midpoint(A, C)
... C1 = midpoint(A, B)
... G = intersection(line(B, B1), line(C, C1))
... show collinear(A, G, A1)
... ''')
>>> steps = eliminate(st)
>>> [(name, str(expr)) for name, expr in steps[:1] + steps[-2:]]
[('conclusion', '-[A1,G]'), ('B1', '[B,A1]/3 + [C,A1]/3'), ('A1', '0')]
>>> prove_area(st).status
'proved'
"""

import sympy

from .model import DegenerateConstruction, NotSupported
from .proof import Deadline, Proof
from .vectors import vector_model


def _substitute(backend, name, expr):
    """Replace every invariant involving point `name` by the expansion of its rule (bilinearity)."""
    rule = backend.rules[name]
    subs = {}
    for sym, (kind, p, q) in list(backend.atoms.items()):
        if name not in (p, q) or sym not in expr.free_symbols:
            continue
        vp = rule if p == name else backend.point(p)
        vq = rule if q == name else backend.point(q)
        subs[sym] = backend.det(vp, vq) if kind == "det" else backend.dot(vp, vq)
    return sympy.cancel(sympy.together(expr.xreplace(subs))) if subs else expr


def eliminate(statement, deadline=None, index=0):
    """The conclusion (number `index`) after each elimination: ``[("conclusion", e0), (point, e1), ...]``."""
    deadline = deadline or Deadline(None)
    backend, concl = vector_model(statement)
    return _eliminate(backend, concl[index], deadline)


def _eliminate(backend, expr, deadline):
    steps = [("conclusion", sympy.cancel(expr))]
    expr = steps[0][1]
    for name in reversed(backend.order):
        if name not in backend.rules:
            continue
        deadline.check()
        expr = _substitute(backend, name, expr)
        steps.append((name, expr))
    return steps


def _free_coordinates(backend, expr):
    """The remaining invariants of free points in coordinates (O at the origin, the second on an axis)."""
    coords = {}
    for k, name in enumerate(backend.free):
        if k == 0:
            continue
        coords[name] = (sympy.Symbol(f"x_{name}"), sympy.Integer(0) if k == 1 else sympy.Symbol(f"y_{name}"))
    subs = {}
    for sym, (kind, p, q) in backend.atoms.items():
        if sym in expr.free_symbols:
            (a, b), (c, d) = coords[p], coords[q]
            subs[sym] = a * d - b * c if kind == "det" else a * c + b * d
    return sympy.cancel(sympy.together(expr.xreplace(subs)))


def _text(expr, width=110):
    s = str(expr)
    return s if len(s) <= width else f"<{len(sympy.Add.make_args(sympy.numer(expr)))}-term expression>"


def prove_area(st, deadline=None):
    """Area/vector method: eliminate constructed points in reverse order, readable steps."""
    deadline = deadline or Deadline(None)
    start = deadline  # its clock: CPU seconds in a worker (runner.prove)
    try:
        backend, concl = vector_model(st)
    except (DegenerateConstruction, NotSupported) as exc:
        return Proof(st.name, "area", "unknown", seconds=start.elapsed(), reason=str(exc))
    if backend.order[0] not in backend.free:
        return Proof(
            st.name, "area", "unknown", seconds=start.elapsed(), reason="the first point must be free"
        )
    trace, cert = [], []
    for k, c in enumerate(concl):
        steps = _eliminate(backend, c, deadline)
        trace += [f"conclusion {k + 1}: {_text(steps[0][1])}"]
        trace += [f"  eliminate {name}: {_text(e)}" for name, e in steps[1:]]
        final = steps[-1][1]
        if final != 0:
            final = _free_coordinates(backend, final)
            trace.append(f"  in coordinates of the free points: {_text(final)}")
        if final != 0:
            reason = "the conclusion does not vanish on free points in general position"
            return Proof(st.name, "area", "disproved", trace=trace, seconds=start.elapsed(), reason=reason)
        cert.append(f"conclusion {k + 1} reduces to 0 after eliminating {len(steps) - 1} points")
    ndg = [text for _, text in backend.ndg]
    return Proof(st.name, "area", "proved", ndg=ndg, certificate=cert, trace=trace, seconds=start.elapsed())
