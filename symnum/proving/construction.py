"""The construction semantics, written once: lines, circles and points from vector operations.

:class:`Builder` walks the steps of a statement and defines each object in a backend
(:mod:`~symnum.proving.backends`, :class:`~symnum.proving.vectors.VectorBackend`) by the rules of
Chou–Gao–Zhang (Bondyfalat 2000, III Props 3–6: point on a line, intersection of two lines, foot of a
perpendicular), in terms of ``add``, ``sub``, ``scale``, the quarter-turn ``J``, ``det`` and ``dot``.

Examples
--------
>>> from symnum.proving.backends import FloatBackend
>>> from symnum.proving.statement import parse_statement
>>> st = parse_statement("points A B C\\nH = orthocentre(A, B, C)\\nshow collinear(A, B, H)")
>>> values = {"x_A": 0.0, "y_A": 0.0, "x_B": 4.0, "y_B": 0.0, "x_C": 1.0, "y_C": 3.0}
>>> Builder(st, FloatBackend(values)).build().objects["H"]
(1.0, 1.0)
"""

import itertools
from dataclasses import dataclass

import sympy

from symnum._sympy import as_sympy

from .statement import Call, StatementSyntaxError

__all__ = ["Builder", "Circle", "Line"]

HALF = sympy.Rational(1, 2)


@dataclass
class Line:
    base: object
    direction: object
    text: str


@dataclass
class Circle:
    centre: object
    through: object
    text: str


class Builder:
    """Walk the steps of a statement and define every object in a backend."""

    def __init__(self, statement, backend):
        self.st, self.b = statement, backend
        self.objects = {}
        self._hidden = itertools.count(1)

    def build(self):
        for step in self.st.steps:
            self.objects[step.name] = self.construct(step.name, step.call)
        return self

    def value(self, arg):
        """A nested argument: an object name or a call (points get a hidden name)."""
        if isinstance(arg, str):
            return self.objects[arg]
        if isinstance(arg, Call):
            if arg.name in ("line", "parallel", "perpendicular", "bisector", "tangent", "circle", "circle3"):
                return self.construct(None, arg)
            name = f"_{next(self._hidden)}"
            self.objects[name] = self.construct(name, arg)
            return self.objects[name]
        return as_sympy(arg)

    def number(self, arg):
        if isinstance(arg, str) and arg not in self.objects:
            return self.b.param(arg)
        return self.value(arg)

    def construct(self, name, call):
        b = self.b
        kind = call.name
        if kind == "free":
            return b.free_point(name)
        if kind in ("line", "parallel", "perpendicular", "bisector", "tangent", "circle", "circle3"):
            return getattr(self, "_" + kind)(*call.args)
        args = [
            self.number(a) if i == 2 and kind == "ratio" else self.value(a) for i, a in enumerate(call.args)
        ]
        vec, ndg = getattr(self, "_" + kind)(name, *args)
        if vec is None:  # the construction defined the point itself (quadratic)
            return ndg
        return b.define(name, vec, ndg)

    # lines and circles -----------------------------------------------------------------------------
    def _distinct(self, a, c, text):
        """A construction on two points that are equal for every instance (``midpoint(A, A)``, a line
        through one point twice) is degenerate: reported before anything divides by 0."""
        u = self.b.sub(c, a)
        self._check([(self.b.dot(u, u), text)])

    def _line(self, p, q):
        a, c = self.value(p), self.value(q)
        self._distinct(a, c, f"the points of line({p}, {q}) differ")
        return Line(a, self.b.sub(c, a), f"({p}{q})")

    def _parallel(self, p, line):
        line_ = self.value(line)
        return Line(self.value(p), line_.direction, f"parallel to {line_.text} through {p}")

    def _perpendicular(self, p, line):
        line_ = self.value(line)
        return Line(self.value(p), self.b.J(line_.direction), f"perpendicular to {line_.text} through {p}")

    def _bisector(self, p, q):
        a, c = self.value(p), self.value(q)
        self._distinct(a, c, f"the points of bisector({p}, {q}) differ")
        mid = self.b.scale(self.b.add(a, c), HALF)
        return Line(mid, self.b.J(self.b.sub(c, a)), f"perpendicular bisector of {p}{q}")

    def _tangent(self, circle, p):
        c, a = self.value(circle), self.value(p)
        return Line(a, self.b.J(self.b.sub(a, c.centre)), f"tangent at {p}")

    def _circle(self, o, a):
        centre, through = self.value(o), self.value(a)
        self._distinct(centre, through, f"the centre and the point of circle({o}, {a}) differ")
        return Circle(centre, through, f"circle({o}, {a})")

    def _circle3(self, p, q, r):
        name = f"_{next(self._hidden)}"
        vec, ndg = self._circumcentre(name, self.value(p), self.value(q), self.value(r))
        self.objects[name] = self.b.define(name, vec, ndg)
        return Circle(self.objects[name], self.value(p), f"circle({p}{q}{r})")

    # points ----------------------------------------------------------------------------------------
    def _check(self, ndg):
        """A condition failing identically is reported before its division by 0 (coordinate backend)."""
        check = getattr(self.b, "check_ndg", None)
        if check is not None:
            check(ndg)
        return ndg

    def _meet(self, l1, l2):
        b = self.b
        den = b.det(l1.direction, l2.direction)
        ndg = self._check([(den, f"{l1.text} ∦ {l2.text}")])
        t = b.divide(b.det(b.sub(l2.base, l1.base), l2.direction), den)
        return b.add(l1.base, b.scale(l1.direction, t)), ndg

    def _midpoint(self, name, a, c):
        self._distinct(a, c, f"the points of midpoint {name} differ")
        return self.b.scale(self.b.add(a, c), HALF), []

    def _centroid(self, name, a, c, d):
        return self.b.scale(self.b.add(self.b.add(a, c), d), sympy.Rational(1, 3)), []

    def _circumcentre(self, name, a, c, d):
        b = self.b
        ndg = self._check([(b.det(b.sub(c, a), b.sub(d, a)), "the triangle is not flat")])
        l1 = Line(b.scale(b.add(a, c), HALF), b.J(b.sub(c, a)), "bisector 1")
        l2 = Line(b.scale(b.add(a, d), HALF), b.J(b.sub(d, a)), "bisector 2")
        vec, _ = self._meet(l1, l2)
        return vec, ndg

    def _orthocentre(self, name, a, c, d):
        b = self.b
        ndg = self._check([(b.det(b.sub(c, a), b.sub(d, a)), "the triangle is not flat")])
        l1 = Line(a, b.J(b.sub(d, c)), "altitude 1")
        l2 = Line(c, b.J(b.sub(d, a)), "altitude 2")
        vec, _ = self._meet(l1, l2)
        return vec, ndg

    def _foot(self, name, p, line):
        b = self.b
        d = line.direction
        den = b.dot(d, d)
        ndg = self._check([(den, f"{line.text} is not isotropic")])
        t = b.divide(b.dot(b.sub(p, line.base), d), den)
        return b.add(line.base, b.scale(d, t)), ndg

    def _mirror(self, name, p, line):
        foot, ndg = self._foot(name, p, line)
        return self.b.sub(self.b.scale(foot, 2), p), ndg

    def _reflect_point(self, name, p, centre):
        return self.b.sub(self.b.scale(centre, 2), p), []

    def _on_line(self, name, line):
        t = self.b.param(f"t_{name}")
        return self.b.add(line.base, self.b.scale(line.direction, t)), []

    def _on_circle(self, name, circle):
        # rational parametrisation: rotate `through` about the centre by θ with tan(θ/2) = t
        b, t = self.b, self.b.param(f"t_{name}")
        radius = b.sub(circle.through, circle.centre)
        cos, sin = (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)
        return b.add(circle.centre, b.add(b.scale(radius, cos), b.scale(b.J(radius), sin))), []

    def _ratio(self, name, a, c, r):
        self._distinct(a, c, f"the points of ratio {name} differ")
        return self.b.add(a, self.b.scale(self.b.sub(c, a), r)), []

    def _translate(self, name, a, p, q):
        return self.b.add(a, self.b.sub(q, p)), []

    def _rotate90(self, name, p, centre):
        return self.b.add(centre, self.b.J(self.b.sub(p, centre))), []

    def _rotate270(self, name, p, centre):
        return self.b.sub(centre, self.b.J(self.b.sub(p, centre))), []

    def _similar(self, name, a, c, d, e, f):
        """Q with triangle ACQ directly similar to DEF: ``A + (C − A)·(F − D)/(E − D)`` as complex numbers.

        ``z·w/v = (⟨v, w⟩ z + det(v, w) J z) / ⟨v, v⟩`` for vectors read as complex numbers (the real and
        imaginary parts of ``w·v̄``), so the point is rational in the coordinates.
        """
        b = self.b
        z, v, w = b.sub(c, a), b.sub(e, d), b.sub(f, d)
        den = b.dot(v, v)
        ndg = self._check([(den, "the reference triangle has two equal vertices")])
        turn = b.add(b.scale(z, b.dot(v, w)), b.scale(b.J(z), b.det(v, w)))
        return b.add(a, b.scale(turn, b.divide(1, den))), ndg

    def _quadratic_point(self, name, a, c, k2, k1, k0):
        """``A + t(C − A)`` with ``k2 t² + k1 t + k0 = 0`` (exact numbers): an algebraic number such as
        tan 15° = 2 − √3 (root of t² − 4t + 1) enters through its minimal polynomial, never as a float."""
        b = self.b
        ndg = self._check([(b.dot(b.sub(c, a), b.sub(c, a)), f"the points of {name} differ")])
        return None, b.define_quadratic(name, a, b.sub(c, a), b.constant(k2), b.constant(k1), b.constant(k0),
                                        ndg)  # fmt: skip

    def _trisection(self, name, a, c, d):
        """The point ``A + s·J(A − B)`` whose line from B trisects angle ABC (B = `c`, C = `d`).

        With u = A − B, w = C − B as complex numbers, the trisector's direction v = (1 + is)u has
        ``v³ ∝ u² w``: ``Im((1 + is)³ u w̄) = 0``, the cubic ``q + 3p s − 3q s² − p s³ = 0`` with
        ``u w̄ = p + iq`` (p = ⟨u, w⟩, q = −det(u, w)). Its three real roots are the three lines
        θ/3 + kπ/3 (mod π) — the figure says which.
        """
        b = self.b
        u, w = b.sub(a, c), b.sub(d, c)
        p, q = b.dot(u, w), -b.det(u, w)
        ndg = self._check([(b.det(u, w), "the angle is not flat")])
        return None, b.define_root(name, a, b.J(u), [q, 3 * p, -3 * q, -p], ndg)

    def _centre(self, name, circle):
        return self.b.add(circle.centre, self.b.zero_vector()), []

    def _intersection(self, name, x, y):
        if isinstance(x, Line) and isinstance(y, Line):
            return self._meet(x, y)
        if isinstance(x, Circle) and isinstance(y, Line):
            x, y = y, x
        if isinstance(x, Line):
            return None, self._line_circle(name, x, y)
        return None, self._line_circle(name, self._radical_axis(x, y), x)

    def _other_intersection(self, name, x, y, known):
        b = self.b
        if isinstance(x, Line) and isinstance(y, Line):
            raise StatementSyntaxError(f"{name}: other_intersection needs a circle")
        if isinstance(x, Circle) and isinstance(y, Circle):
            axis = Line(x.centre, b.sub(y.centre, x.centre), "line of centres")
            return self._mirror(name, known, axis)
        line, circle = (x, y) if isinstance(x, Line) else (y, x)
        d = line.direction
        den = b.dot(d, d)
        ndg = self._check([(den, f"{line.text} is not isotropic")])
        t = b.divide(-2 * b.dot(b.sub(known, circle.centre), d), den)
        return b.add(known, b.scale(d, t)), ndg

    def _radical_axis(self, c1, c2):
        b = self.b
        d = b.sub(c2.centre, c1.centre)
        r1 = b.dot(b.sub(c1.through, c1.centre), b.sub(c1.through, c1.centre))
        r2 = b.dot(b.sub(c2.through, c2.centre), b.sub(c2.through, c2.centre))
        # points X with |X-O1|^2 - r1 = |X-O2|^2 - r2: the foot on O1O2 at parameter s
        s = b.divide((r1 - r2 + b.dot(d, d)), 2 * b.dot(d, d))
        return Line(b.add(c1.centre, b.scale(d, s)), b.J(d), "radical axis")

    def _line_circle(self, name, line, circle):
        b = self.b
        d, w = line.direction, b.sub(line.base, circle.centre)
        r2 = b.dot(b.sub(circle.through, circle.centre), b.sub(circle.through, circle.centre))
        a2, a1, a0 = b.dot(d, d), 2 * b.dot(w, d), b.dot(w, w) - r2
        return b.define_quadratic(name, line.base, d, a2, a1, a0, [(a2, f"{line.text} is not isotropic")])
