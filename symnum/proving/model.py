"""From a statement to algebra: one construction semantics, several backends (coordinates, floats, vectors).

Every construction is written once, in terms of vector operations (``add``, ``sub``, ``scale``, the
quarter-turn ``J``, the 2-D determinant ``det`` and the dot product ``dot``): the rules of Chou–Gao–Zhang
(Bondyfalat 2000, III Props 3–6: point on a line, intersection of two lines, foot of a perpendicular).

* :class:`CoordinateBackend` gives each constructed point two variables and two polynomials
  ``d·x − n`` in construction order — a triangular set whose initials ``d`` are the non-degeneracy
  conditions (III §1.1.2); free points give parameters u (the first at the origin, the second on the
  x-axis, as Chou does: every predicate is invariant under similarities). Coordinates are rational
  functions of the exact engine (:class:`~symnum.polys.fraction.FracField`, kept coprime by FLINT's
  gcd); the triangular set and the conclusions are polynomials of one
  :class:`~symnum.polys.ring.PolyRing` over ℤ whose variables are the dependent ones, last constructed
  first, then the parameters (lex: Wu's order ``u < x_1 < … < x_n`` read from the right).
* :class:`FloatBackend` runs the same construction on floats (one numeric instance).
* :class:`~symnum.proving.vectors.VectorBackend` keeps each constructed point as a rule in the earlier
  points (vectors from the first free point) for the area/vector method (III §1.2.2).

This module is the front door (:func:`coordinate_model`, :func:`figure_values`, :func:`model_ring`); the
parts live in :mod:`~symnum.proving.construction` (the :class:`Builder`), :mod:`~symnum.proving.backends`,
:mod:`~symnum.proving.predicates` (:func:`predicate`, :func:`quantity`), :mod:`~symnum.proving.chain`
(:class:`CoordinateModel`), :mod:`~symnum.proving.figure_branch` (the figure's branch of a quadratic
construction) and :mod:`~symnum.proving.errors`, and every name is importable from here as before.

Examples
--------
>>> from symnum.proving import corpus_statement
>>> st = corpus_statement("parallelogram-opposite-sides")   # D = translate(A, B, C): AB = CD
>>> m = coordinate_model(st)
>>> m.ring
PolyRing(y_D, x_D, y_C, x_C, x_B; ZZ; lex)
>>> [str(e.poly) for e in m.chain]
['x_D - x_C + x_B', 'y_D - y_C']
>>> m.conclusions
[-y_D**2 + 2*y_D*y_C - x_D**2 + 2*x_D*x_C - y_C**2 - x_C**2 + x_B**2]
"""

from symnum.polys.fraction import FracField
from symnum.polys.ring import PolyRing

from .backends import CoordinateBackend, FloatBackend, _FigureFloats, _Names
from .chain import AlgebraicRoot, ChainElement, CoordinateModel, QuadraticRoot
from .construction import HALF, Builder, Circle, Line
from .errors import DegenerateConstruction, NotSupported
from .predicates import QUANTITIES, RELATIONS, _predicate_args, predicate, quantity

__all__ = ["AlgebraicRoot", "Builder", "ChainElement", "Circle", "CoordinateBackend", "CoordinateModel",
           "DegenerateConstruction", "FloatBackend", "HALF", "Line", "NotSupported", "QUANTITIES",
           "QuadraticRoot", "RELATIONS", "coordinate_model", "figure_values", "model_ring", "predicate",
           "quantity"]  # fmt: skip


def model_ring(statement):
    """The ring of a statement's coordinate model: a first pass of the :class:`Builder` names its
    parameters and dependent variables; the ring is ℤ[x_n, …, x_1, u_k, …, u_1] (lex)."""
    names = _Names(statement.normalize)
    Builder(statement, names).build()
    return PolyRing(list(reversed(names.params + names.variables)), "ZZ")


def figure_values(statement):
    """Every variable of the coordinate model at the statement's figure (``statement.figure``).

    The figure gives the free coordinates, the parameters ``t_X`` of points on lines and circles and,
    for a quadratic construction, its root ``t_X`` (the nearest root is taken). With normalisation the
    free points are first moved by the similarity that takes the first to the origin and the second
    onto the x-axis (the model's frame; the parameters and roots do not change). Returns
    ``{variable name: float}``.

    Examples
    --------
    >>> from symnum.proving.statement import parse_statement
    >>> st = parse_statement("expect: true\\npoints A B\\nM = midpoint(A, B)\\nshow collinear(A, B, M)")
    >>> st.figure = {"x_A": 1.0, "y_A": 1.0, "x_B": 1.0, "y_B": 3.0}
    >>> v = figure_values(st)
    >>> round(v["x_B"], 9), round(v["x_M"], 9), round(v["y_M"], 9)
    (2.0, 1.0, 0.0)
    """
    values = {k: float(v) for k, v in statement.figure.items()}
    free = [s.name for s in statement.steps if s.call.name == "free"]
    if statement.normalize and free:
        z0 = complex(values[f"x_{free[0]}"], values[f"y_{free[0]}"])
        rot = 1.0
        if len(free) > 1:
            d = complex(values[f"x_{free[1]}"], values[f"y_{free[1]}"]) - z0
            rot = abs(d) / d if d else 1.0
        for p in free:
            z = (complex(values[f"x_{p}"], values[f"y_{p}"]) - z0) * rot
            values[f"x_{p}"], values[f"y_{p}"] = z.real, z.imag
    backend = _FigureFloats(values)
    Builder(statement, backend).build()
    out = dict(values)
    for p, (x, y) in backend.model.points.items():
        out[f"x_{p}"], out[f"y_{p}"] = float(x), float(y)
    out.update(backend.t)
    return out


def coordinate_model(statement):
    """The :class:`CoordinateModel` of a constructive statement (triangular set in construction order).

    Two passes of the :class:`Builder`: the first names the variables (:func:`model_ring`), the second
    computes the coordinates as rational functions of the engine and the triangular set. A statement
    with a figure (``statement.figure``) is modelled on the figure's component: a quadratic construction
    whose root is rational over the earlier ones there is written with that root
    (:class:`_FigureBranch`; ``model.branches`` says which).
    """
    if statement.is_algebraic:
        raise NotSupported("an algebraic statement has no construction")
    figure = figure_values(statement) if getattr(statement, "figure", None) else None
    backend = CoordinateBackend(FracField(model_ring(statement)), statement.normalize, figure)
    builder = Builder(statement, backend).build()
    m = backend.model
    for calls, target in ((statement.assumptions, m.assumptions), (statement.conclusions, m.conclusions)):
        for call in calls:
            for q in predicate(backend, call.name, _predicate_args(builder, call)):
                q = backend.constant(q)
                target.append(m.ring._new(q.num))
                if not q.den.is_constant():  # the predicate's quantities are defined where den ≠ 0
                    m.ndg.append((m.ring._new(q.den), f"the quantities of {call.name} are defined"))
    return m
