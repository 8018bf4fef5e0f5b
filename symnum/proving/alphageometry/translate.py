"""AlphaGeometry problems as constructive statements of symnum (:class:`~symnum.proving.statement.Statement`).

Each of the 68 constructions of ``defs.txt`` becomes constructions of our statement language, written in
terms of lines, circles and points of :class:`~symnum.proving.model.Builder` (so every method — Wu,
Gröbner, area, binomial, numeric — reads the same statement). A construction gives, for each point it
outputs, either the point (``foot``, ``midpoint``, ``circle`` …) or a locus through it (``on_line``,
``on_circle``, ``angle_bisector`` …); a point with one locus is a point on it (a free parameter), a
point with two is their intersection.

The figure decides the branch (Trinh et al. 2024: a statement is about the figure its construction
draws). The numeric figure (:mod:`~symnum.proving.alphageometry.sketch`) is drawn first, then the
statement is built step by step on floats (:class:`~symnum.proving.model.FloatBackend`) and fitted to it:
every parameter (a position on a line or a circle) takes the figure's value, every two-valued
construction the root the figure drew, and every point is compared with the figure (the largest
relative distance is kept as ``mismatch``: within :data:`FIT_TOL` on the shipped corpus). Where the
figure's point is a point the figure already has — a line through a known point of a circle, two
circles through a known point — the construction is the *other* intersection, rational, with one
branch; a hidden point equal to a known point is that point. The root each remaining quadratic takes
is recorded (``roots``) with the reason (the side of a ray, the internal bisector, the figure's draw).

Rational forms used (no square root): ``on_aline`` is the line through A towards the point of the
directly similar triangle (:meth:`~symnum.proving.model.Builder._similar`); ``on_aline2``/``eqangle3``
the circle through A, B and the point where the parallels through A and B to the two arms meet (it
sees AB under the angle); ``eqangle2`` through a point E of BC and the concyclic point of BA;
``angle_mirror`` through the mirror image of A in BC; ``e5128`` and ``intersection_lc``/``_cc`` as
other intersections. Square roots that remain: the internal bisector (the point of ray BC at distance
BA), an ``s_angle`` whose tangent is quadratic (tan 30° = 1/√3: its minimal polynomial), equilateral and
tangent points, intersections of a line and a circle without a known common point.

Examples
--------
>>> from symnum.proving.alphageometry import parse_problem
>>> p = parse_problem("demo", "a b c = triangle a b c; m = midpoint m a b; o = circle o a b c ? perp o m a b")
>>> t = translate(p)
>>> [f"{s.name} = {s.call}" for s in t.statement.steps][3:], [str(c) for c in t.statement.conclusions]
(['m = midpoint(a, b)', 'o = circumcentre(a, b, c)'], ['perpendicular(o, m, a, b)'])
>>> t.mismatch < 1e-9
True
"""

from dataclasses import dataclass, field

from symnum._compat import renamed_keywords

from ..statement import Call, Statement, _check
from . import sketch as S
from .constructions import EMITTERS, _clause
from .emitter import Untranslatable, _Emitter
from .reader import read_defs
from .trisection import _angle_frame

#: words our statement language reserves at the start of a line (a point may not take them)
RESERVED = {
    "points",
    "param",
    "var",
    "hyp",
    "ndg",
    "concl",
    "assume",
    "show",
    "theorem",
    "expect",
    "source",
    "note",
    "normalize",
    "figure",
}
#: relative tolerance of "the statement's point is the figure's point"
FIT_TOL = 1e-9


@dataclass
class Translation:
    """An AlphaGeometry problem as a symnum statement with its figure.

    Attributes
    ----------
    problem : Problem
    statement : Statement
        Constructive statement (``expect: true``); hidden points start with ``_``.
    figure : Figure
        The numeric figure the statement was fitted to.
    values : dict
        Free coordinates (``x_A``, ``y_A``) in the model's frame (first free point at the origin, the
        second on the x-axis) and parameters (``t_X``) of the figure.
    roots : dict
        ``t_X -> 0 or 1``: the root each quadratic construction takes on the figure (0: the ``+``
        square root of :class:`~symnum.proving.model.FloatBackend`).
    choices : list of str
        How each two-valued construction was decided, for the report.
    mismatch : float
        Largest distance between a point of the statement (on floats) and the figure's, relative to the
        figure's size.
    names : dict
        AlphaGeometry point name → our point name (the same unless it is a reserved word).
    """

    problem: object
    statement: Statement
    figure: object
    values: dict = field(default_factory=dict)
    roots: dict = field(default_factory=dict)
    choices: list = field(default_factory=list)
    mismatch: float = 0.0
    names: dict = field(default_factory=dict)


# ---------------------------------------------------------------------------------------------------
# goals


def goal_calls(goal, names=None):
    """Our conclusions (:class:`Call`) for an AlphaGeometry goal."""
    names = names or {}
    g = [names.get(a, a) for a in goal.args]
    n = goal.name
    if n == "coll":
        return [Call("collinear", (g[0], g[1], q)) for q in g[2:]]
    if n == "cyclic":
        return [Call("cocyclic", (g[0], g[1], g[2], q)) for q in g[3:]]
    simple = {
        "para": "parallel",
        "perp": "perpendicular",
        "cong": "equal_length",
        "eqangle": "equal_angle",
        "midp": "midpoint",
        "eqratio": "equal_ratio",
        "simtri": "similar_triangles",
        "contri": "congruent_triangles",
    }
    if n in simple:
        return [Call(simple[n], tuple(g))]
    raise Untranslatable(f"goal {n!r}")


# ---------------------------------------------------------------------------------------------------


def point_names(problem):
    """AlphaGeometry point names → ours (a reserved word or a leading ``_`` gets a suffix)."""
    out = {}
    taken = set(problem.points)
    for p in problem.points:
        name = p
        while name in RESERVED or name.startswith("_") or (name != p and name in taken):
            name = (name.lstrip("_") or "p") + "_"
        out[p] = name
        taken.add(name)
    return out


def _normalise(t):
    """Free coordinates in the model's frame: the first free point at the origin, the second on the x-axis."""
    free = [s.name for s in t.statement.steps if s.call.name == "free"]
    if not free:
        return
    z0 = complex(t.values[f"x_{free[0]}"], t.values[f"y_{free[0]}"])
    rot = 1.0
    if len(free) > 1:
        d = complex(t.values[f"x_{free[1]}"], t.values[f"y_{free[1]}"]) - z0
        rot = abs(d) / d
    for name in free:
        z = (complex(t.values[f"x_{name}"], t.values[f"y_{name}"]) - z0) * rot
        t.values[f"x_{name}"], t.values[f"y_{name}"] = z.real, z.imag
    if len(free) > 1:
        t.values[f"y_{free[1]}"] = 0.0


@renamed_keywords(seed="rng")
def translate(problem, defs=None, figure=None, rng=0):
    """The :class:`Translation` of `problem` (its figure drawn from `rng`, a seed or a numpy Generator,
    unless given; ``seed=`` is its deprecated alias), its constructions read with `defs` (default: the
    shipped ``ag:defs``, :func:`~.reader.read_defs`).

    Raises
    ------
    Untranslatable
        For a construction or goal with no translation (the message names it).
    SketchError
        When the statement cannot be fitted to the figure.
    """
    defs = read_defs() if defs is None else defs
    figure = figure if figure is not None else S.draw(problem, defs, rng=rng)
    names = point_names(problem)
    e = _Emitter(figure, names)
    at, e.frame = _angle_frame(problem)
    for k, clause in enumerate(problem.clauses):
        if k == at:
            e.frame.emit(e)
        else:
            _clause(e, clause, defs)
    st = Statement(
        name=problem.name,
        expect=True,
        source=f"AlphaGeometry: {problem.text}",
        path=problem.path,
        steps=e.steps,
    )
    st.conclusions = goal_calls(problem.goal, names)
    _check(st)
    t = Translation(problem, st, figure, e.values, e.roots, e.choices, e.mismatch, names)
    _normalise(t)
    st.figure = {**t.values, **e.backend.t}  # free coordinates, parameters and the root of each quadratic
    return t


__all__ = ["EMITTERS", "FIT_TOL", "RESERVED", "Translation", "Untranslatable", "goal_calls", "point_names",
           "translate"]  # fmt: skip
