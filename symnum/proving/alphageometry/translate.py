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
construction the root the figure drew, and every point is checked against the figure (1e-9). Where the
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
>>> from symnum.proving.alphageometry.reader import parse_problem, read_defs
>>> defs = read_defs()
>>> text = "a b c = triangle a b c;"
>>> text += " m = midpoint m a b; o = circle o a b c ? perp o m a b"
>>> p = parse_problem("demo", text, defs)
>>> t = translate(p, defs)
>>> [f"{s.name} = {s.call}" for s in t.statement.steps][3:], [str(c) for c in t.statement.conclusions]
(['m = midpoint(a, b)', 'o = circumcentre(a, b, c)'], ['perpendicular(o, m, a, b)'])
>>> t.mismatch < 1e-9
True
"""

import cmath
import functools
import math
from dataclasses import dataclass, field

import sympy

from symnum.errors import SymnumError

from ..model import Builder, DegenerateConstruction, FloatBackend, Line
from ..statement import Call, Statement, Step, _check
from . import sketch as S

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


class Untranslatable(SymnumError, ValueError):
    """A construction or goal of the problem that has no translation (the message names it)."""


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


@dataclass
class _Point:
    call: Call


@dataclass
class _Locus:
    call: Call
    ray: tuple = None  # (tail, direction) as complex numbers: the figure's point is on this side


def _line(a, b):
    return Call("line", (a, b))


# ---------------------------------------------------------------------------------------------------
# the emitter: steps of the statement, built and fitted on floats as they are added


class _Emitter:
    def __init__(self, figure, names):
        self.fig, self.names = figure, names
        self.steps, self.values, self.roots, self.choices = [], {}, {}, []
        self.backend = FloatBackend(self.values, self.roots)
        self.backend.roots = self.roots  # (FloatBackend takes `roots or {}`: an empty dict would be replaced)
        self.builder = Builder(Statement(), self.backend)
        self.alias = {}
        self.hidden = 0
        self.frame = None  # the angle frame of a triangle whose angles are trisected (_AngleFrame)
        self.mismatch = 0.0
        self.size = figure.size

    # numbers of the figure
    def target(self, ag_name):
        return self.fig.points[ag_name]

    def at(self, name):
        x, y = self.builder.objects[self.ref(name)]
        return complex(x, y)

    def ref(self, name):
        name = self.names.get(name, name)
        return self.alias.get(name, name)

    def obj(self, call):
        return self.builder.value(self._refs(call))

    def _refs(self, call):
        if isinstance(call, str):
            return self.ref(call)
        if isinstance(call, Call):
            return Call(call.name, tuple(self._refs(a) for a in call.args))
        return call

    # steps
    def _add(self, name, call):
        call = self._refs(call)
        self.steps.append(Step(name, call))
        self.builder.objects[name] = self.builder.construct(name, call)
        return name

    def free(self, ag_name):
        name = self.ref(ag_name)
        z = self.target(ag_name)
        self.values[f"x_{name}"], self.values[f"y_{name}"] = z.real, z.imag
        self._add(name, Call("free", ()))
        self._fit(ag_name)

    def _fit(self, ag_name):
        err = abs(self.at(ag_name) - self.target(ag_name)) / self.size
        self.mismatch = max(self.mismatch, err)
        return err

    def new_hidden(self, tag="h"):
        self.hidden += 1
        return f"_{tag}{self.hidden}"

    def known_point(self, z, exclude=()):
        """A point of the statement at `z` (relative 1e-9), or None."""
        tol = S.SAME * max(self.size, 1.0) * 10
        for name, value in self.builder.objects.items():
            if name in exclude or not (isinstance(value, tuple) and len(value) == 2):
                continue
            if isinstance(value[0], float) and abs(complex(*value) - z) < tol:
                return name
        return None

    def point(self, name, call, target=None, pick=None, why=""):
        """Step `name` = `call`; a two-valued call takes the root nearest `target` (or chosen by `pick`)."""
        call = self._refs(call)
        if call.name == "quadratic_point" or (call.name == "intersection" and not self._lines(call)):
            return self._two_valued(name, call, target, pick, why)
        self._add(name, call)
        return name

    def _lines(self, call):
        return all(isinstance(self.obj(a), Line) for a in call.args)

    def _candidates(self, name, call, count=2):
        out = []
        for root in range(count):
            self.roots[f"t_{name}"] = root
            try:
                x, y = self.builder.construct(name, call)
            except DegenerateConstruction as exc:
                raise S.SketchError(f"{name}: {exc}") from None
            out.append(complex(x, y))
        del self.roots[f"t_{name}"]
        return out

    def _two_valued(self, name, call, target, pick, why):
        cands = self._candidates(name, call)
        if target is not None:
            k = min((0, 1), key=lambda i: abs(cands[i] - target))
        else:
            k = pick(cands)
        known = [self.known_point(z, exclude=(name,)) for z in cands]
        if known[k] is not None and name.startswith("_"):  # a hidden point the figure already has
            self.alias[name] = known[k]
            return known[k]
        if known[1 - k] is not None:  # the other root is a known point: one rational branch
            self._add(name, Call("other_intersection", (*call.args, known[1 - k])))
            return name
        self.roots[f"t_{name}"] = k
        self._add(name, call)
        self.choices.append(f"{name}: {why or 'the root of the figure'}")
        return name

    def locus_point(self, ag_name, loci):
        """The clause's point `ag_name` from one or two loci (their intersection)."""
        name = self.ref(ag_name)
        z = self.target(ag_name)
        if len(loci) == 1:
            locus = loci[0].call
            shape = self.obj(locus)
            if isinstance(shape, Line):
                self.values[f"t_{name}"] = _line_param(shape, z)
                self._add(name, Call("on_line", (self._refs(locus),)))
            else:
                self.values[f"t_{name}"] = _circle_param(shape, z)
                self._add(name, Call("on_circle", (self._refs(locus),)))
        elif len(loci) == 2:
            why = _ray_reason(loci) or self.fig.choices.get(ag_name, "")
            self.point(name, Call("intersection", (loci[0].call, loci[1].call)), z, why=why)
        else:
            raise Untranslatable(f"{ag_name}: {len(loci)} loci")
        self._fit(ag_name)

    def fixed_point(self, ag_name, call):
        name = self.ref(ag_name)
        self.point(name, call, self.target(ag_name))
        self._fit(ag_name)


def _line_param(line, z):
    base, d = complex(*line.base), complex(*line.direction)
    return S._dot(z - base, d) / abs(d) ** 2


def _circle_param(circle, z):
    """t = tan(θ/2), θ the angle from the radius through `through` to z (model._on_circle)."""
    c, r = complex(*circle.centre), complex(*circle.through)
    w = (z - c) / (r - c)
    theta = cmath.phase(w)
    return math.tan(theta / 2)


def _ray_reason(loci):
    return "the intersection on the ray" if any(lc.ray for lc in loci) else ""


def _on_ray(tail, direction):
    def pick(cands):
        return max((0, 1), key=lambda k: S._dot(cands[k] - tail, direction))

    return pick


# ---------------------------------------------------------------------------------------------------
# the constructions: each returns {output: _Point | _Locus} or emits its own steps ({} then)


def _bisector_point(e, a, b, c):
    """A point M ≠ B of the internal bisector of angle ABC: the midpoint of A and the point of ray BC at
    distance BA (the + square root on the ray; a known point when the triangle is isosceles)."""
    p = e.point(
        e.new_hidden(),
        Call("intersection", (_line(b, c), Call("circle", (b, a)))),
        pick=_on_ray(e.at(b), e.at(c) - e.at(b)),
        why="the internal bisector",
    )
    return e.point(e.new_hidden(), Call("midpoint", (a, p)))


def _bisector(e, a, b, c):
    return _line(b, _bisector_point(e, a, b, c))


def _exbisector(e, a, b, c):
    return Call("perpendicular", (b, _bisector(e, a, b, c)))


def _angle_circle(e, a, b, u1, u2, v1, v2):
    """The circle through a, b of the points X with ∠(XA, XB) = ∠(u1u2, v1v2): through the point where the
    parallel to u1u2 through A meets the parallel to v1v2 through B."""
    x0 = e.point(
        e.new_hidden(),
        Call("intersection", (Call("parallel", (a, _line(u1, u2))), Call("parallel", (b, _line(v1, v2))))),
    )
    return Call("circle3", (a, b, x0))


def _tan_degrees(y):
    """tan y° as an exact number: a rational, the minimal polynomial's coefficients, or None (90°)."""
    y = sympy.Rational(int(y)) % 180
    if y == 90:
        return None
    t = sympy.tan(sympy.pi * y / 180)
    if t.is_Rational:
        return t
    poly = sympy.Poly(sympy.minimal_polynomial(t, sympy.Symbol("t")), sympy.Symbol("t"))
    return poly


def _s_angle(e, m):
    a, b, x, y = m["a"], m["b"], m["x"], int(m["y"])
    ray = (e.at(b), (e.at(a) - e.at(b)) * cmath.exp(1j * math.radians(y)))
    tan = _tan_degrees(y)
    if tan is None:
        return {x: _Locus(Call("perpendicular", (b, _line(b, a))), ray)}
    if isinstance(tan, sympy.Poly):
        if tan.degree() != 2:
            raise Untranslatable(f"s_angle {y}: tan {y}° has degree {tan.degree()} (only quadratic numbers)")
        k2, k1, k0 = tan.all_coeffs()
        target = e.at(b) + math.tan(math.radians(y)) * (e.at(a) - e.at(b))
        t = e.point(e.new_hidden(), Call("quadratic_point", (b, a, k2, k1, k0)), target, why=f"tan {y}°")
    else:
        t = e.point(e.new_hidden(), Call("ratio", (b, a, tan)))
    r = e.point(e.new_hidden(), Call("rotate90", (t, b)))
    q = e.point(e.new_hidden(), Call("translate", (r, b, a)))
    return {x: _Locus(_line(b, q), ray)}


def _loci(name):
    """Handlers of the one-locus constructions: arguments → the locus (and its ray)."""
    table = {
        "on_line": lambda e, m: _Locus(_line(m["a"], m["b"])),
        "on_pline": lambda e, m: _Locus(Call("parallel", (m["a"], _line(m["b"], m["c"])))),
        "on_tline": lambda e, m: _Locus(Call("perpendicular", (m["a"], _line(m["b"], m["c"])))),
        "lc_tangent": lambda e, m: _Locus(Call("perpendicular", (m["a"], _line(m["a"], m["o"])))),
        "on_bline": lambda e, m: _Locus(Call("bisector", (m["a"], m["b"]))),
        "on_circle": lambda e, m: _Locus(Call("circle", (m["o"], m["a"]))),
        "on_circum": lambda e, m: _Locus(Call("circle3", (m["a"], m["b"], m["c"]))),
        "on_dia": lambda e, m: _Locus(
            Call("circle", (e.point(e.new_hidden(), Call("midpoint", (m["a"], m["b"]))), m["a"]))
        ),
        "on_opline": lambda e, m: _Locus(_line(m["a"], m["b"]), (e.at(m["a"]), e.at(m["a"]) - e.at(m["b"]))),
        "eqdistance": lambda e, m: _Locus(
            Call("circle", (m["a"], e.point(e.new_hidden(), Call("translate", (m["a"], m["b"], m["c"])))))
        ),
        "angle_bisector": lambda e, m: _Locus(_bisector(e, m["a"], m["b"], m["c"])),
        "angle_mirror": lambda e, m: _amirror(e, m),
        "on_aline": lambda e, m: _aline(e, m),
        "on_aline2": lambda e, m: _Locus(_angle_circle(e, m["a"], m["b"], m["d"], m["c"], m["d"], m["e"])),
        "eqangle3": lambda e, m: _Locus(_angle_circle(e, m["a"], m["b"], m["d"], m["e"], m["d"], m["f"])),
    }
    return table.get(name)


def _amirror(e, m):
    r = e.point(e.new_hidden(), Call("mirror", (m["a"], _line(m["b"], m["c"]))))
    return _Locus(_line(m["b"], r), (e.at(m["b"]), e.at(r) - e.at(m["b"])))


def _aline(e, m):
    a, b, c, d, x = m["a"], m["b"], m["c"], m["d"], m["e"]
    q = e.point(e.new_hidden(), Call("similar", (a, b, d, x, c)))
    return _Locus(_line(a, q), (e.at(a), e.at(q) - e.at(a)))


def _points(name):
    """Handlers of the constructions that give the point itself: arguments → the call."""
    table = {
        "foot": lambda m: Call("foot", (m["a"], _line(m["b"], m["c"]))),
        "midpoint": lambda m: Call("midpoint", (m["a"], m["b"])),
        "mirror": lambda m: Call("reflect_point", (m["a"], m["b"])),
        "circle": lambda m: Call("circumcentre", (m["a"], m["b"], m["c"])),
        "circumcenter": lambda m: Call("circumcentre", (m["a"], m["b"], m["c"])),
        "orthocenter": lambda m: Call("orthocentre", (m["a"], m["b"], m["c"])),
        "reflect": lambda m: Call("mirror", (m["a"], _line(m["b"], m["c"]))),
        "nsquare": lambda m: Call("rotate270", (m["b"], m["a"])),
        "psquare": lambda m: Call("rotate90", (m["b"], m["a"])),
        "shift": lambda m: Call("translate", (m["b"], m["d"], m["c"])),
        "parallelogram": lambda m: Call("translate", (m["c"], m["b"], m["a"])),
        "intersection_ll": lambda m: Call("intersection", (_line(m["a"], m["b"]), _line(m["c"], m["d"]))),
        "intersection_lp": lambda m: Call(
            "intersection", (_line(m["a"], m["b"]), Call("parallel", (m["c"], _line(m["m"], m["n"]))))
        ),
        "intersection_lt": lambda m: Call(
            "intersection", (_line(m["a"], m["b"]), Call("perpendicular", (m["c"], _line(m["d"], m["e"]))))
        ),
        "intersection_pp": lambda m: Call(
            "intersection",
            (
                Call("parallel", (m["a"], _line(m["b"], m["c"]))),
                Call("parallel", (m["d"], _line(m["e"], m["f"]))),
            ),
        ),
        "intersection_tt": lambda m: Call(
            "intersection",
            (
                Call("perpendicular", (m["a"], _line(m["b"], m["c"]))),
                Call("perpendicular", (m["d"], _line(m["e"], m["f"]))),
            ),
        ),
        "intersection_lc": lambda m: Call(
            "other_intersection", (_line(m["b"], m["a"]), Call("circle", (m["o"], m["b"])), m["b"])
        ),
        "intersection_cc": lambda m: Call(
            "other_intersection", (Call("circle", (m["o"], m["a"])), Call("circle", (m["w"], m["a"])), m["a"])
        ),
    }
    return table.get(name)


# constructions that emit their own steps ----------------------------------------------------------


def _free_all(e, m, outs):
    for p in outs:
        e.free(m[p])


def _shape(free, rules):
    """A free shape: `free` points free, then each rule ``(point, handler(e, m) -> item)`` in order."""

    def emit(e, m, outs):
        for p in free:
            e.free(m[p])
        for p, rule in rules:
            _emit_item(e, m[p], [rule(e, m)])

    return emit


def _rotation(p, centre):
    """The point p turned a quarter turn about `centre`, the way the figure turned it."""

    def rule(e, m):
        return _Choice([Call("rotate90", (m[p], m[centre])), Call("rotate270", (m[p], m[centre]))])

    return rule


@dataclass
class _Choice:
    """Points of which the figure's is one (the orientation of a free shape, which the figure drew)."""

    calls: list


def _incenter(e, m, outs, ex=False, feet=False):
    a, b, c = m["a"], m["b"], m["c"]
    i = m["i"] if feet else m["x"]
    l1 = _bisector(e, b, a, c)
    l2 = _exbisector(e, b, c, a) if ex else _bisector(e, a, b, c)
    e.fixed_point(i, Call("intersection", (l1, l2)))
    if feet:
        for out, (p, q) in (("x", (b, c)), ("y", (c, a)), ("z", (a, b))):
            e.fixed_point(m[out], Call("foot", (i, _line(p, q))))


def _excenter2(e, m, outs):
    a, b, c, i = m["a"], m["b"], m["c"], m["i"]
    e.fixed_point(i, Call("intersection", (_bisector(e, b, a, c), _exbisector(e, a, b, c))))
    for out, (p, q) in (("x", (b, c)), ("y", (c, a)), ("z", (a, b))):
        e.fixed_point(m[out], Call("foot", (i, _line(p, q))))


def _centroid(e, m, outs, nine=False):
    a, b, c = m["a"], m["b"], m["c"]
    for out, (p, q) in (("x", (b, c)), ("y", (c, a)), ("z", (a, b))):
        e.fixed_point(m[out], Call("midpoint", (p, q)))
    last = Call("circumcentre", (m["x"], m["y"], m["z"])) if nine else Call("centroid", (a, b, c))
    e.fixed_point(m["i"], last)


def _eqangle2(e, m, outs):
    a, b, c, x = m["a"], m["b"], m["c"], m["x"]
    # E on BC and Y on BA with BY·BA = BE·BC (A, C, E, Y concyclic): X = CY ∩ AE (the figure's X fixes E)
    ex = S.line_line(S.Ray(e.at(a), e.target(x) - e.at(a)), S.Ray(e.at(b), e.at(c) - e.at(b)))
    en = e.new_hidden()
    e.values[f"t_{en}"] = S._dot(ex - e.at(b), e.at(c) - e.at(b)) / abs(e.at(c) - e.at(b)) ** 2
    e._add(en, Call("on_line", (_line(b, c),)))
    y = e.point(e.new_hidden(), Call("other_intersection", (_line(b, a), Call("circle3", (a, c, en)), a)))
    e.fixed_point(x, Call("intersection", (_line(c, y), _line(a, en))))


def _e5128(e, m, outs):
    a, b, c, d = m["a"], m["b"], m["c"], m["d"]
    e.fixed_point(m["y"], Call("midpoint", (a, b)))
    e.fixed_point(m["x"], Call("other_intersection", (_line(d, m["y"]), Call("circle", (c, b)), d)))


def _3peq(e, m, outs):
    a, b, c, x, y, z = m["a"], m["b"], m["c"], m["x"], m["y"], m["z"]
    e.locus_point(z, [_Locus(_line(b, c))])
    z2 = e.point(e.new_hidden(), Call("reflect_point", (c, z)))
    e.fixed_point(x, Call("intersection", (Call("parallel", (z2, _line(c, a))), _line(a, b))))
    e.fixed_point(y, Call("reflect_point", (x, z)))


def _trisegment(e, m, outs):
    a, b = m["a"], m["b"]
    e.fixed_point(m["x"], Call("ratio", (a, b, sympy.Rational(1, 3))))
    e.fixed_point(m["y"], Call("ratio", (a, b, sympy.Rational(2, 3))))


def _tangent(e, m, outs):
    a, o, b, x, y = m["a"], m["o"], m["b"], m["x"], m["y"]
    mid = e.point(e.new_hidden(), Call("midpoint", (a, o)))
    circles = (Call("circle", (o, b)), Call("circle", (mid, a)))
    e.fixed_point(x, Call("intersection", circles))
    e.fixed_point(y, Call("other_intersection", (*circles, x)))


def _cc_tangent(e, m, outs):
    o, a, w, b = m["o"], m["a"], m["w"], m["b"]
    pairs = [(m["x"], m["y"])] + ([(m["z"], m["i"])] if "z" in m else [])
    ra, rb = abs(e.at(a) - e.at(o)), abs(e.at(b) - e.at(w))
    if abs(ra - rb) <= 1e-9 * max(ra, rb):  # equal radii: the tangents are parallel to OW
        circles = (Call("perpendicular", (o, _line(o, w))), Call("circle", (o, a)))
        e.fixed_point(pairs[0][0], Call("intersection", circles))
        e.fixed_point(pairs[0][1], Call("translate", (pairs[0][0], o, w)))
        if len(pairs) > 1:
            e.fixed_point(pairs[1][0], Call("other_intersection", (*circles, pairs[0][0])))
            e.fixed_point(pairs[1][1], Call("translate", (pairs[1][0], o, w)))
        return
    # the external centre of similitude Q: on OW and on the line through A and its parallel image on ow
    rw = e.point(e.new_hidden(), Call("translate", (o, w, b)))
    k = e.point(
        e.new_hidden(),
        Call("intersection", (_line(o, a), Call("circle", (o, rw)))),
        pick=_on_ray(e.at(o), e.at(a) - e.at(o)),
        why="the point of ray OA at distance WB",
    )
    a2 = e.point(e.new_hidden(), Call("translate", (w, o, k)))
    q = e.point(e.new_hidden(), Call("intersection", (_line(a, a2), _line(o, w))))
    mid = e.point(e.new_hidden(), Call("midpoint", (o, q)))
    circles = (Call("circle", (mid, o)), Call("circle", (o, a)))
    x, y = pairs[0]
    e.fixed_point(x, Call("intersection", circles))
    e.fixed_point(y, Call("foot", (w, _line(x, q))))
    if len(pairs) > 1:
        z, i = pairs[1]
        e.fixed_point(z, Call("other_intersection", (*circles, x)))
        e.fixed_point(i, Call("foot", (w, _line(z, q))))


def _2l1c(e, m, outs):
    """AlphaGeometry's 2l1c: the circle touching lines CA, CB and the circle of centre O through A."""
    a, b, c, o = m["a"], m["b"], m["c"], m["o"]
    side = S._side

    def opposite(line_pts, other):
        p, q = (e.at(n) for n in line_pts)
        ray = S.Ray(p, q - p)
        return lambda cands: 0 if side(ray, cands[0]) * side(ray, e.at(other)) < 0 else 1

    d = e.point(
        e.new_hidden(),
        Call("intersection", (Call("perpendicular", (o, _line(b, c))), Call("circle", (o, a)))),
        pick=opposite((b, c), a),
        why="the point of the circle beyond BC",
    )
    f = e.point(
        e.new_hidden(),
        Call("intersection", (Call("perpendicular", (o, _line(a, c))), Call("circle", (o, a)))),
        pick=opposite((a, c), b),
        why="the point of the circle beyond AC",
    )
    g0 = e.point(
        e.new_hidden(),
        Call(
            "intersection", (Call("perpendicular", (d, _line(o, d))), Call("perpendicular", (f, _line(o, f))))
        ),
    )
    e.fixed_point(m["z"], Call("intersection", (_line(c, g0), Call("circle", (o, a)))))
    e.fixed_point(m["i"], Call("intersection", (_bisector(e, a, c, b), _line(o, m["z"]))))
    e.fixed_point(m["x"], Call("foot", (m["i"], _line(a, c))))
    e.fixed_point(m["y"], Call("foot", (m["i"], _line(b, c))))


def _trisect(e, m, outs):
    """The trisectors of angle ABC meeting AC.

    At a vertex of a triangle drawn in the angle frame (:func:`_angle_frame`) they are rational lines of
    the frame; otherwise the root of the cubic (:meth:`Builder._trisection`) whose line meets AC at the
    figure's X (or Y), the other trisector by turning its direction once more (``(1 + is)²u``).
    """
    a, b, c = m["a"], m["b"], m["c"]
    frame = e.frame
    if frame is not None and {a, b, c} == set(frame.points):
        first, second = frame.trisectors(e, b, a)
    else:
        name, call = e.new_hidden(), Call("trisection", (a, b, c))
        ac = S.Ray(e.at(a), e.at(c) - e.at(a))
        meets = [S.line_line(S.Ray(e.at(b), z - e.at(b)), ac) for z in e._candidates(name, call, 3)]
        k = min(range(3), key=lambda k: min(abs(meets[k] - e.target(m[p])) for p in ("x", "y")))
        e.roots[f"t_{name}"] = k
        e._add(name, call)
        e.choices.append(f"{name}: the trisector of the figure (root {k + 1} of 3)")
        first, second = name, e.point(e.new_hidden(), Call("similar", (b, name, b, a, name)))
    meet = [
        S.line_line(S.Ray(e.at(b), e.at(z) - e.at(b)), S.Ray(e.at(a), e.at(c) - e.at(a)))
        for z in (first, second)
    ]
    swap = abs(meet[0] - e.target(m["y"])) + abs(meet[1] - e.target(m["x"])) < abs(
        meet[0] - e.target(m["x"])
    ) + abs(meet[1] - e.target(m["y"]))
    for out, z in zip(("y", "x") if swap else ("x", "y"), (first, second), strict=True):
        e.fixed_point(m[out], Call("intersection", (_line(b, z), _line(a, c))))


class _AngleFrame:
    """A triangle P0 P1 P2 drawn from the thirds of its angles (Morley's parametrisation).

    P0 and P1 are free; A1 is P1 turned about P0 by α (a point of the circle, parameter tan(α/2)), B1 is
    P0 turned about P1 by β; A2, A3 and B2, B3 turn twice and three times (spiral similarities, rational);
    P2 is where the rays P0A3 and P1B3 meet. The trisectors at P0 and P1 are the lines P0A1, P0A2, P1B1,
    P1B2; at P2 the direction turns by the third of its angle, ``±α ± β`` and ±60° (the only square root,
    √3 by its minimal polynomial, with the figure's sign) — so no cubic is left.
    """

    def __init__(self, points):
        self.points = points
        self.turns = {}
        self.at_p2 = None

    def emit(self, e):
        p0, p1, p2 = self.points
        e.free(p0)
        e.free(p1)
        z2 = e.target(p2)
        for vertex, other, name in ((p0, p1, "a"), (p1, p0, "b")):
            base = e.at(vertex)
            third = cmath.phase((z2 - base) / (e.at(other) - base)) / 3
            one = e.new_hidden(f"{name}1_")
            e.values[f"t_{one}"] = math.tan(third / 2)
            e._add(one, Call("on_circle", (Call("circle", (vertex, other)),)))
            two = e.point(e.new_hidden(f"{name}2_"), Call("similar", (vertex, one, vertex, other, one)))
            three = e.point(e.new_hidden(f"{name}3_"), Call("similar", (vertex, two, vertex, other, one)))
            self.turns[vertex] = (other, one, two, three, third)
        a3, b3 = self.turns[p0][3], self.turns[p1][3]
        e.fixed_point(p2, Call("intersection", (_line(p0, a3), _line(p1, b3))))
        e.choices.append(f"{p2}: drawn from the thirds of the angles at {p0} and {p1}")

    def trisectors(self, e, vertex, arm):
        """Two points whose lines from `vertex` are its trisectors (the first next to `arm`, or the other)."""
        if vertex in self.turns:
            other, one, two, _, _ = self.turns[vertex]
            return (one, two) if arm == other else (two, one)
        return self._at_p2(e, arm)

    def _at_p2(self, e, arm):
        p0, p1, p2 = self.points
        if self.at_p2 is None:
            self.at_p2 = self._p2_lines(e)
        first, second = self.at_p2
        return (first, second) if arm == p0 else (second, first)

    def _p2_lines(self, e):
        p0, p1, p2 = self.points
        z2 = e.at(p2)
        gamma = cmath.exp(1j * cmath.phase((e.at(p1) - z2) / (e.at(p0) - z2)) / 3)
        alpha, beta = (cmath.exp(1j * self.turns[v][4]) for v in (p0, p1))

        # the third of the angle at P2: ε1·α + ε2·β + k·60° (as lines, mod 180°)
        def error(c):
            turn = alpha ** c[0] * beta ** c[1] * cmath.exp(1j * math.pi * c[2] / 3)
            return abs((gamma / turn) ** 2 - 1)

        s1, s2, k = min(((s1, s2, k) for s1 in (1, -1) for s2 in (1, -1) for k in range(3)), key=error)
        _, a1, _, _, _ = self.turns[p0]
        _, b1, _, _, _ = self.turns[p1]
        x = p0
        turn_a = (p0, p1, a1) if s1 > 0 else (p0, a1, p1)
        x = e.point(e.new_hidden(), Call("similar", (p2, x, *turn_a)))
        turn_b = (p1, p0, b1) if s2 > 0 else (p1, b1, p0)
        x = e.point(e.new_hidden(), Call("similar", (p2, x, *turn_b)))
        if k:  # ±60°: tan = ±√3, the root of t² − 3 the figure takes
            target = e.at(p2) + math.tan(math.pi * k / 3) * (e.at(x) - e.at(p2))
            t = e.point(e.new_hidden(), Call("quadratic_point", (p2, x, 1, 0, -3)), target, why="tan ±60°")
            r = e.point(e.new_hidden(), Call("rotate90", (t, p2)))
            x = e.point(e.new_hidden(), Call("translate", (r, p2, x)))
        second = e.point(e.new_hidden(), Call("similar", (p2, x, p2, p0, x)))
        return x, second


def _angle_frame(problem, defs):
    """The triangle clause to draw in the angle frame: three free points whose angles are trisected later."""
    for k, clause in enumerate(problem.clauses):
        if len(clause.constructions) == 1 and clause.constructions[0].name == "triangle":
            pts = set(clause.points)
            later = problem.clauses[k + 1 :]
            if any(c.name == "trisect" and set(c.args[2:]) == pts for cl in later for c in cl.constructions):
                return k, _AngleFrame(list(clause.points))
    return None, None


def _cc_tangent0(e, m, outs):
    _cc_tangent(e, m, outs)


EMITTERS = {
    "free": _free_all,
    "segment": _free_all,
    "triangle": _free_all,
    "quadrangle": _free_all,
    "pentagon": _free_all,
    "iso_triangle": _shape("ab", [("c", lambda e, m: _Locus(Call("circle", (m["a"], m["b"]))))]),
    "r_triangle": _shape(
        "ab", [("c", lambda e, m: _Locus(Call("perpendicular", (m["a"], _line(m["a"], m["b"])))))]
    ),
    "risos": _shape("ab", [("c", _rotation("b", "a"))]),
    "ieq_triangle": _shape(
        "ab", [("c", lambda e, m: _Two(Call("circle", (m["a"], m["b"])), Call("circle", (m["b"], m["a"]))))]
    ),
    "triangle12": _shape(
        "ab",
        [
            (
                "c",
                lambda e, m: _Locus(
                    Call("circle", (m["a"], e.point(e.new_hidden(), Call("ratio", (m["a"], m["b"], 2)))))
                ),
            )
        ],
    ),
    "eq_quadrangle": _shape(
        "abc",
        [
            (
                "d",
                lambda e, m: _Locus(
                    Call(
                        "circle",
                        (m["a"], e.point(e.new_hidden(), Call("translate", (m["a"], m["b"], m["c"])))),
                    )
                ),
            )
        ],
    ),
    "eqdia_quadrangle": _shape(
        "abc",
        [
            (
                "d",
                lambda e, m: _Locus(
                    Call(
                        "circle",
                        (m["b"], e.point(e.new_hidden(), Call("translate", (m["b"], m["a"], m["c"])))),
                    )
                ),
            )
        ],
    ),
    "eq_trapezoid": _shape(
        "abc", [("d", lambda e, m: _Point(Call("mirror", (m["c"], Call("bisector", (m["a"], m["b"]))))))]
    ),
    "r_trapezoid": _shape(
        "abc",
        [
            (
                "d",
                lambda e, m: _Point(
                    Call(
                        "intersection",
                        (
                            Call("perpendicular", (m["a"], _line(m["a"], m["b"]))),
                            Call("parallel", (m["c"], _line(m["a"], m["b"]))),
                        ),
                    )
                ),
            )
        ],
    ),
    "trapezoid": _shape(
        "abc", [("d", lambda e, m: _Locus(Call("parallel", (m["c"], _line(m["a"], m["b"])))))]
    ),
    "rectangle": _shape(
        "ab",
        [
            ("c", lambda e, m: _Locus(Call("perpendicular", (m["b"], _line(m["a"], m["b"]))))),
            ("d", lambda e, m: _Point(Call("translate", (m["a"], m["b"], m["c"])))),
        ],
    ),
    "isquare": _shape(
        "ab",
        [("c", _rotation("a", "b")), ("d", lambda e, m: _Point(Call("translate", (m["a"], m["b"], m["c"]))))],
    ),
    "square": _shape(
        "",
        [
            ("x", lambda e, m: _Point(Call("rotate270", (m["a"], m["b"])))),
            ("y", lambda e, m: _Point(Call("rotate90", (m["b"], m["a"])))),
        ],
    ),
    "incenter": functools.partial(_incenter),
    "excenter": functools.partial(_incenter, ex=True),
    "incenter2": functools.partial(_incenter, feet=True),
    "excenter2": _excenter2,
    "centroid": _centroid,
    "ninepoints": functools.partial(_centroid, nine=True),
    "eqangle2": _eqangle2,
    "e5128": _e5128,
    "3peq": _3peq,
    "trisegment": _trisegment,
    "trisect": _trisect,
    "tangent": _tangent,
    "cc_tangent": _cc_tangent,
    "cc_tangent0": _cc_tangent0,
    "2l1c": _2l1c,
    "eq_triangle": None,  # two loci (see _clause_items)
    "s_angle": None,
}


@dataclass
class _Two:
    """Two loci of one point of a free shape (their intersection)."""

    a: Call
    b: Call


def _emit_item(e, ag_name, items):
    points = [it for it in items if isinstance(it, _Point)]
    choices = [it for it in items if isinstance(it, _Choice)]
    twos = [it for it in items if isinstance(it, _Two)]
    loci = [it for it in items if isinstance(it, _Locus)] + [
        lc for t in twos for lc in (_Locus(t.a), _Locus(t.b))
    ]
    if points:
        e.fixed_point(ag_name, points[0].call)
    elif choices:
        name = e.ref(ag_name)
        z = e.target(ag_name)
        dists = []
        for call in choices[0].calls:
            x, y = e.builder.construct(name, e._refs(call))
            dists.append(abs(complex(x, y) - z))
        best = choices[0].calls[dists.index(min(dists))]
        e._add(name, best)
        e._fit(ag_name)
        e.choices.append(f"{name}: {best.name} (the figure's orientation)")
    else:
        e.locus_point(ag_name, loci[:2])


def _clause(e, clause, defs):
    """Emit the steps of one clause."""
    items = {p: [] for p in clause.points}
    for c in clause.constructions:
        d = defs[c.name]
        m = dict(zip(d.args, c.args, strict=True))
        if c.name == "s_angle":
            for p, it in _s_angle(e, m).items():
                items[p].append(it)
            continue
        if c.name == "eq_triangle":
            items[m["x"]] += [
                _Locus(Call("circle", (m["b"], m["c"]))),
                _Locus(Call("circle", (m["c"], m["b"]))),
            ]
            continue
        locus, point = _loci(c.name), _points(c.name)
        if locus is not None:
            items[m[d.outputs[0]]].append(locus(e, m))
        elif point is not None:
            items[m[d.outputs[0]]].append(_Point(point(m)))
        elif c.name in EMITTERS and EMITTERS[c.name] is not None:
            if len(clause.constructions) > 1:
                raise Untranslatable(f"{c.name} together with another construction in one clause")
            EMITTERS[c.name](e, m, d.outputs)
            return
        else:
            raise Untranslatable(f"construction {c.name!r}")
    for p in clause.points:
        _emit_item(e, p, items[p])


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


def translate(problem, defs, figure=None, seed=0):
    """The :class:`Translation` of `problem` (its figure drawn with `seed` unless given).

    Raises
    ------
    Untranslatable
        For a construction or goal with no translation (the message names it).
    SketchError
        When the statement cannot be fitted to the figure.
    """
    figure = figure if figure is not None else S.draw(problem, defs, seed=seed)
    names = point_names(problem)
    e = _Emitter(figure, names)
    at, e.frame = _angle_frame(problem, defs)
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


__all__ = ["FIT_TOL", "RESERVED", "Translation", "Untranslatable", "goal_calls", "point_names", "translate"]
