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

Examples
--------
>>> from symnum.proving.statement import parse_statement
>>> st = parse_statement('''
... expect: true
... points A B C
... M = midpoint(B, C)
... show equal_length(M, B, M, C)
... ''')
>>> m = coordinate_model(st)
>>> m.ring
PolyRing(y_M, x_M, y_C, x_C, x_B; ZZ; lex)
>>> [str(e.poly) for e in m.chain]
['2*x_M - x_C - x_B', '2*y_M - y_C']
>>> m.conclusions
[2*y_M*y_C + 2*x_M*x_C - 2*x_M*x_B - y_C**2 - x_C**2 + x_B**2]
"""

import functools
import itertools
import math
import operator
from dataclasses import dataclass, field
from fractions import Fraction
from numbers import Rational

import sympy

from symnum._sympy import as_sympy
from symnum.polys.fraction import FracElement, FracField
from symnum.polys.ring import PolyElement, PolyRing
from symnum.polys.triangular import coefficients_raw

from .statement import Call, StatementSyntaxError

HALF = sympy.Rational(1, 2)


class DegenerateConstruction(ValueError):
    """A construction that is impossible for every choice of the free parameters (e.g. ``AB ∩ AB``)."""


class NotSupported(ValueError):
    """A statement a method cannot handle (the reason is the message)."""


@dataclass
class ChainElement:
    """One polynomial of the triangular set: ``poly`` has class ``var`` and initial ``initial``
    (elements of the model's ring; ``var`` is the SymPy symbol of the variable)."""

    poly: PolyElement
    var: sympy.Symbol
    initial: PolyElement
    why: str = ""

    @property
    def degree(self):
        return self.poly.degree(self.var)

    def coefficients(self):
        """The coefficients of ``var**k``, k = 0 … degree (elements of the ring)."""
        i = self.poly.ring.index(self.var)
        return [self.poly.ring._new(c) for c in coefficients_raw(self.poly.raw, i)]


@dataclass
class QuadraticRoot:
    """The root ``(−b + √(b² − 4ac)) / (2a)`` of ``a t² + b t + c`` (a, b, c in the model's ring)."""

    a: PolyElement
    b: PolyElement
    c: PolyElement

    def to_sympy(self):
        a, b, c = (p.to_sympy() for p in (self.a, self.b, self.c))
        return (-b + sympy.sqrt(b**2 - 4 * a * c)) / (2 * a)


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


@dataclass
class CoordinateModel:
    """Polynomial form of a constructive statement (Bondyfalat 2000, III §1.1).

    Attributes
    ----------
    ring : PolyRing
        ℤ[x_n, …, x_1, u_k, …, u_1] (lex): the dependent variables, last constructed first, then the
        parameters; every polynomial of the model is an element of it.
    params : list of Symbol
        Free parameters u (free point coordinates, positions on lines and circles).
    variables : list of Symbol
        Dependent variables x, in construction order (the Wu order).
    chain : list of ChainElement
        Triangular set in construction order; ``chain[i].var == variables[i]``.
    points : dict
        ``name -> (x, y)``: SymPy symbols of the coordinates (or 0 for the normalised free points).
    explicit : dict
        ``variable -> value`` in earlier symbols: a rational function (FracElement) or a
        :class:`QuadraticRoot`; :meth:`explicit_sympy` gives SymPy expressions for kernels.
    assumptions, conclusions : list of PolyElement
        Polynomials of the ``assume`` and ``show`` predicates (conclusions: all must vanish).
    ndg : list of (PolyElement, str)
        Non-degeneracy conditions with their meaning.
    """

    ring: PolyRing = None
    params: list = field(default_factory=list)
    variables: list = field(default_factory=list)
    chain: list = field(default_factory=list)
    points: dict = field(default_factory=dict)
    explicit: dict = field(default_factory=dict)
    assumptions: list = field(default_factory=list)
    conclusions: list = field(default_factory=list)
    ndg: list = field(default_factory=list)
    quadratic: bool = False
    free_points: list = field(default_factory=list)

    @property
    def hypotheses(self):
        return [e.poly for e in self.chain] + list(self.assumptions)

    @property
    def order(self):
        """Wu's variable order: the parameters, then the dependent variables (smallest first)."""
        return list(self.params) + list(self.variables)

    def explicit_sympy(self, var):
        """The explicit value of a variable as a SymPy expression (numeric kernels; the edge)."""
        value = self.explicit[var]
        return value.to_sympy()

    @functools.cached_property
    def sympy_conclusions(self):
        """The conclusions as SymPy expressions (converted once, for the numeric kernels)."""
        return [c.to_sympy() for c in self.conclusions]


# ---------------------------------------------------------------------------------------------------
# backends


class _Vectors:
    """Vector algebra on pairs of scalars (anything with ``+ − ×``); the scalars' own division."""

    #: a direction no segment of a normalised construction is generically perpendicular to
    RATIO_DIRECTION = (sympy.Integer(1), sympy.Rational(7, 3))

    def constant(self, c):
        return c

    def add(self, u, v):
        return (u[0] + v[0], u[1] + v[1])

    def sub(self, u, v):
        return (u[0] - v[0], u[1] - v[1])

    def scale(self, u, s):
        s = self.constant(s)
        return (s * u[0], s * u[1])

    def J(self, u):
        return (-u[1], u[0])

    def zero_vector(self):
        return (0, 0)

    def det(self, u, v):
        return u[0] * v[1] - u[1] * v[0]

    def dot(self, u, v):
        return u[0] * v[0] + u[1] * v[1]

    def divide(self, a, b):
        return self.constant(a) / self.constant(b)

    def is_zero(self, s):
        return s == 0

    def parallel_ratio(self, u, v):
        """``u / v`` for parallel vectors, as ``⟨u, w⟩ / ⟨v, w⟩`` for a fixed w: half the degree of the
        ``⟨u, v⟩ / ⟨v, v⟩`` form (the parallelism itself is a separate conclusion, see :func:`predicate`)."""
        w = tuple(self.constant(c) for c in self.RATIO_DIRECTION)
        den = self.dot(v, w)
        if self.is_zero(den):
            return self.divide(self.dot(u, v), self.dot(v, v))
        return self.divide(self.dot(u, w), den)

    def components(self, u):
        return [u[0], u[1]]


class CoordinateBackend(_Vectors):
    """Vectors are pairs of engine rational functions; points get variables and triangular polynomials.

    Parameters
    ----------
    field : FracField
        Rational functions over the model's ring (its variables: every parameter and dependent variable
        of the statement, see :func:`coordinate_model`).
    normalize : bool
        The first free point at the origin, the second on the x-axis.
    """

    def __init__(self, field, normalize=True):
        self.field, self.ring = field, field.ring
        self.model = CoordinateModel(ring=field.ring)
        self.normalize = normalize
        self._one = self.ring.ctx.constant(1)
        self._numbers = {}

    def constant(self, c):
        """A scalar of the field: field elements pass, exact numbers (int, Fraction, SymPy) convert."""
        if isinstance(c, FracElement):
            return c
        hit = self._numbers.get(c)
        if hit is None:
            if isinstance(c, sympy.Basic):
                if not c.is_Rational:
                    raise NotSupported(f"the coordinate model needs exact rational numbers, not {c}")
                c = Fraction(int(c.p), int(c.q))
            if isinstance(c, bool) or not isinstance(c, Rational):
                raise NotSupported(f"the coordinate model needs exact rational numbers, not {c!r}")
            key, c = c, Fraction(c)
            ctx = self.ring.ctx
            hit = FracElement(self.field, ctx.constant(c.numerator), ctx.constant(c.denominator))
            self._numbers[key] = hit
        return hit

    def divide(self, a, b):
        b = self.constant(b)
        if b.is_zero():
            raise DegenerateConstruction("degenerate construction: a division by an expression that is 0")
        return self.constant(a) / b

    def _gen(self, name):
        return FracElement(self.field, self.ring.ctx.gen(self.ring.index(name)), self._one)

    def param(self, name):
        sym = sympy.Symbol(name)
        if sym not in self.model.params:
            self.model.params.append(sym)
        return self._gen(name)

    def free_point(self, name):
        k = len(self.model.free_points)
        self.model.free_points.append(name)
        names = [f"x_{name}", f"y_{name}"]
        if self.normalize and k == 0:
            names = [None, None]
        elif self.normalize and k == 1:
            names[1] = None
        self.model.points[name] = tuple(sympy.Symbol(n) if n else sympy.Integer(0) for n in names)
        self.model.params += [sympy.Symbol(n) for n in names if n]
        return tuple(self._gen(n) if n else self.constant(0) for n in names)

    def check_ndg(self, ndg):
        """Raise :class:`DegenerateConstruction` when a condition fails identically (before dividing)."""
        for expr, text in ndg:
            if self.constant(expr).is_zero():
                raise DegenerateConstruction(f"degenerate construction: {text} fails identically")

    def define(self, name, vec, ndg=()):
        """New point ``name`` with coordinates ``vec`` (rational in earlier symbols)."""
        self._ndg(ndg)  # first: a condition failing identically makes the coordinates 0/0
        out = []
        for axis, expr in zip("xy", vec, strict=True):
            expr = self.constant(expr)
            var = f"{axis}_{name}"
            gen = self.ring.ctx.gen(self.ring.index(var))
            poly = self.ring._new(expr.den * gen - expr.num)
            self._add(var, poly, self.ring._new(expr.den), f"{axis}-coordinate of {name}", expr)
            out.append(self._gen(var))
        self.model.points[name] = tuple(sympy.Symbol(f"{axis}_{name}") for axis in "xy")
        return tuple(out)

    def define_quadratic(self, name, base, direction, a, b, c, ndg=()):
        """New point ``base + t·direction`` with ``a t² + b t + c = 0`` (a non-rational construction)."""
        t = f"t_{name}"
        # one common denominator: the numerators of a, b, c taken separately are another quadratic
        T = self._gen(t)
        num = (self.constant(a) * T**2 + self.constant(b) * T + self.constant(c)).num
        coeffs = coefficients_raw(num, self.ring.index(t)) + [self.ring.ctx.from_dict({})] * 2
        if num.degrees()[self.ring.index(t)] < 2:
            raise DegenerateConstruction(f"{name}: {', '.join(why for _, why in ndg) or 'no intersection'}")
        qc, qb, qa = (self.ring._new(p) for p in coeffs[:3])
        self._add(t, self.ring._new(num), qa, f"parameter of {name} (quadratic)", QuadraticRoot(qa, qb, qc))
        self.model.quadratic = True
        return self.define(name, self.add(base, self.scale(direction, T)), ndg)

    def _add(self, var, poly, initial, why, explicit):
        self.model.variables.append(sympy.Symbol(var))
        self.model.chain.append(ChainElement(poly, sympy.Symbol(var), initial, why))
        self.model.explicit[sympy.Symbol(var)] = explicit

    def numerator(self, expr):
        """The numerator of a scalar, as an element of the ring."""
        return self.ring._new(self.constant(expr).num)

    def _ndg(self, ndg):
        for expr, text in ndg:
            num = self.numerator(expr)
            if num.is_zero():
                raise DegenerateConstruction(f"degenerate construction: {text} fails identically")
            if not num.raw.is_constant():
                self.model.ndg.append((num, text))


class FloatBackend(_Vectors):
    """Vectors are pairs of floats: one numeric instance of a construction (the same Builder).

    Free points and parameters take the values of ``values`` (``x_A``, ``y_A``, ``t_P``, …); a
    quadratic construction takes the root ``roots[t_X]`` (0: the ``+`` square root as in the
    coordinate model, 1: the other one). A negative discriminant raises :class:`DegenerateConstruction`
    (no real point).

    Examples
    --------
    >>> from symnum.proving.statement import parse_statement
    >>> st = parse_statement('''
    ... expect: true
    ... points A B
    ... X = intersection(bisector(A, B), circle(A, B))
    ... show equal_length(X, A, X, B)
    ... ''')
    >>> b = FloatBackend({"x_A": 0.0, "y_A": 0.0, "x_B": 2.0, "y_B": 0.0}, {"t_X": 1})
    >>> [round(c, 6) for c in Builder(st, b).build().objects["X"]]
    [1.0, -1.732051]
    """

    def __init__(self, values, roots=None):
        self.values, self.roots = values, roots or {}
        self.model = CoordinateModel()
        self.t = {}  # the root t_X taken by each quadratic construction

    def constant(self, c):
        return float(c)

    def divide(self, a, b):
        return float(a) / float(b)

    def param(self, name):
        return self.values[name]

    def free_point(self, name):
        self.model.points[name] = (self.values[f"x_{name}"], self.values[f"y_{name}"])
        return self.model.points[name]

    def define(self, name, vec, ndg=()):
        vec = tuple(float(c) for c in vec)
        self.model.points[name] = vec
        return vec

    def define_quadratic(self, name, base, direction, a, b, c, ndg=()):
        disc = b * b - 4 * a * c
        if disc < -1e-12 * max(b * b, abs(4 * a * c), 1e-300):
            raise DegenerateConstruction(f"{name}: no real point (discriminant {disc:.3g} < 0)")
        root = math.sqrt(max(disc, 0.0)) * (1 if self.roots.get(f"t_{name}", 0) == 0 else -1)
        self.t[f"t_{name}"] = t = (-b + root) / (2 * a)
        return self.define(name, self.add(base, self.scale(direction, t)), ndg)


class _Names(_Vectors):
    """First pass of :func:`coordinate_model`: the names of the parameters and of the dependent
    variables, in construction order (scalars are dummy zeros; nothing is computed)."""

    def __init__(self, normalize=True):
        self.normalize = normalize
        self.params, self.variables, self._free = [], [], 0

    def constant(self, c):
        return 0.0

    def divide(self, a, b):
        return 0.0

    def param(self, name):
        if name not in self.params:
            self.params.append(name)
        return 0.0

    def free_point(self, name):
        k, self._free = self._free, self._free + 1
        if not (self.normalize and k == 0):
            self.params.append(f"x_{name}")
        if not (self.normalize and k <= 1):
            self.params.append(f"y_{name}")
        return (0.0, 0.0)

    def define(self, name, vec, ndg=()):
        self.variables += [f"x_{name}", f"y_{name}"]
        return (0.0, 0.0)

    def define_quadratic(self, name, base, direction, a, b, c, ndg=()):
        self.variables.append(f"t_{name}")
        return self.define(name, base, ndg)


# ---------------------------------------------------------------------------------------------------
# construction semantics (written once for both backends)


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
    def _line(self, p, q):
        a, c = self.value(p), self.value(q)
        return Line(a, self.b.sub(c, a), f"({p}{q})")

    def _parallel(self, p, line):
        line_ = self.value(line)
        return Line(self.value(p), line_.direction, f"parallel to {line_.text} through {p}")

    def _perpendicular(self, p, line):
        line_ = self.value(line)
        return Line(self.value(p), self.b.J(line_.direction), f"perpendicular to {line_.text} through {p}")

    def _bisector(self, p, q):
        a, c = self.value(p), self.value(q)
        mid = self.b.scale(self.b.add(a, c), HALF)
        return Line(mid, self.b.J(self.b.sub(c, a)), f"perpendicular bisector of {p}{q}")

    def _tangent(self, circle, p):
        c, a = self.value(circle), self.value(p)
        return Line(a, self.b.J(self.b.sub(a, c.centre)), f"tangent at {p}")

    def _circle(self, o, a):
        return Circle(self.value(o), self.value(a), f"circle({o}, {a})")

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
        return self.b.add(a, self.b.scale(self.b.sub(c, a), r)), []

    def _translate(self, name, a, p, q):
        return self.b.add(a, self.b.sub(q, p)), []

    def _rotate90(self, name, p, centre):
        return self.b.add(centre, self.b.J(self.b.sub(p, centre))), []

    def _rotate270(self, name, p, centre):
        return self.b.sub(centre, self.b.J(self.b.sub(p, centre))), []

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


#: Quantities of a ``vanishes`` conclusion (GCLC's conjecture language): name -> number of points.
QUANTITIES = {"sratio": 4, "segment": 2, "signed_area3": 3, "signed_area4": 4, "pythagoras_difference3": 3,
              "angle": 3, "mult": None, "sum": None, "ratio": None}  # fmt: skip
#: Relations of a ``vanishes`` conclusion: name -> number of points (``None``: sub-quantities).
RELATIONS = {"collinear": 3, "parallel": 4, "perpendicular": 4, "harmonic": 4, "same_length": 4,
             "equal": None, "alg_sum_zero3": None}  # fmt: skip


def quantity(b, tree, point):
    """Value of a quantity tree — or, for a relation, the scalar that vanishes iff it holds.

    `tree` is ``(op, *args)`` with point names (str), numbers or sub-trees; `point` maps a name to a
    vector of backend `b` (anything with ``sub``, ``det`` and ``dot``: the backends, or floats). The
    quantities are the area method's invariants (Bondyfalat 2000, III §1.2.2; Chou–Gao–Zhang): signed
    ratio ``AB/CD`` of parallel segments, squared length, signed areas, Pythagoras difference
    ``P(A, B, C) = AB² + CB² − AC²``, and the oriented angle ∠ABC (mod π) as its tangent ``det/dot``.

    Examples
    --------
    >>> K = FracField(["x", "u", "v"])
    >>> x, u, v = K.gens
    >>> pts = {"A": (0, 0), "B": (x, 0), "C": (u, v)}
    >>> b = CoordinateBackend(K)
    >>> quantity(b, ("signed_area3", "A", "B", "C"), pts.get), quantity(b, ("angle", "B", "A", "C"), pts.get)
    (x*v/2, v/u)
    >>> quantity(b, ("equal", ("segment", "A", "C"), ("segment", "B", "C")), pts.get)
    -x**2 + 2*x*u
    """
    if not isinstance(tree, tuple):
        return b.constant(tree) if hasattr(b, "constant") else tree
    op, args = tree[0], tree[1:]
    if op in ("mult", "sum", "ratio", "equal"):
        u, v = (quantity(b, x, point) for x in args)
        return {"mult": lambda: u * v, "sum": lambda: u + v, "ratio": lambda: _divide(b, u, v),
                "equal": lambda: u - v}[op]()  # fmt: skip
    if op == "alg_sum_zero3":  # √u ± √v ± √w = 0 for squared quantities u, v, w
        u, v, w = (quantity(b, x, point) for x in args)
        return u * u + v * v + w * w - 2 * u * v - 2 * v * w - 2 * w * u
    if op == "harmonic":  # (A, B; C, D) = −1: AC/BC = AD/DB
        a, c, d, e = args
        return quantity(b, ("equal", ("sratio", a, d, c, d), ("sratio", a, e, e, c)), point)
    p = [point(a) for a in args]
    u = b.sub(p[1], p[0])
    v = b.sub(p[3], p[2]) if len(p) == 4 else b.sub(p[2], p[0]) if len(p) == 3 else u
    if op == "sratio":  # AB/CD for parallel AB, CD: ⟨AB, CD⟩ / ⟨CD, CD⟩, or the backend's lower-degree form
        return (
            b.parallel_ratio(u, v) if hasattr(b, "parallel_ratio") else _divide(b, b.dot(u, v), b.dot(v, v))
        )
    if op in ("segment", "same_length"):
        return b.dot(u, u) if op == "segment" else b.dot(u, u) - b.dot(v, v)
    if op == "signed_area3" or op == "collinear":
        return _divide(b, b.det(u, v), 2) if op == "signed_area3" else b.det(u, v)
    if op == "signed_area4":
        u, v, w = (b.sub(q, p[0]) for q in p[1:])
        return _divide(b, b.det(u, v) + b.det(v, w), 2)
    if op == "pythagoras_difference3":
        return 2 * b.dot(b.sub(p[0], p[1]), b.sub(p[2], p[1]))
    if op == "angle":
        w, z = b.sub(p[0], p[1]), b.sub(p[2], p[1])
        return _divide(b, b.det(w, z), b.dot(w, z))
    if op == "parallel":
        return b.det(u, v)
    if op == "perpendicular":
        return b.dot(u, v)
    raise StatementSyntaxError(f"unknown quantity {op!r}")


def _divide(b, u, v):
    """``u / v`` by the backend's division when it has one (it reports a division by 0)."""
    return b.divide(u, v) if hasattr(b, "divide") else u / v


def _ratios(tree):
    """The ``sratio`` nodes of a quantity tree (``harmonic`` stands for two)."""
    if not isinstance(tree, tuple):
        return []
    if tree[0] == "sratio":
        return [tree]
    if tree[0] == "harmonic":
        a, c, d, e = tree[1:]
        return [("sratio", a, d, c, d), ("sratio", a, e, e, c)]
    return [r for a in tree[1:] for r in _ratios(a)]


def predicate(backend, name, args):
    """Scalars (polynomials or atom expressions) that vanish iff the predicate holds (III §1.1, §1.2)."""
    b = backend
    p = list(args)
    if name == "vanishes":
        # a backend with its own ratio form must also show that the segments of each ratio are parallel
        sides = [("parallel", *r[1:]) for r in _ratios(p[0])] if hasattr(b, "parallel_ratio") else []
        return [quantity(b, p[0], p[1])] + [quantity(b, t, p[1]) for t in sides]
    if name == "collinear":
        return [b.det(b.sub(p[1], p[0]), b.sub(p[2], p[0]))]
    if name == "parallel":
        return [b.det(b.sub(p[1], p[0]), b.sub(p[3], p[2]))]
    if name == "perpendicular":
        return [b.dot(b.sub(p[1], p[0]), b.sub(p[3], p[2]))]
    if name == "equal_length":
        u, v = b.sub(p[1], p[0]), b.sub(p[3], p[2])
        return [b.dot(u, u) - b.dot(v, v)]
    if name == "on_circle":
        u, v = b.sub(p[0], p[1]), b.sub(p[2], p[1])
        return [b.dot(u, u) - b.dot(v, v)]
    if name == "cocyclic":
        u, v, w = (b.sub(q, p[0]) for q in p[1:])
        return [b.dot(u, u) * b.det(v, w) - b.dot(v, v) * b.det(u, w) + b.dot(w, w) * b.det(u, v)]
    if name == "concurrent":
        a, c, d, e, f = p[0], p[2], p[3], p[4], p[5]
        u, v, w = b.sub(p[1], a), b.sub(d, c), b.sub(f, e)
        # X = a + (det(c - a, v) / det(u, v)) u lies on EF, times det(u, v)
        return [b.det(b.sub(a, e), w) * b.det(u, v) + b.det(b.sub(c, a), v) * b.det(u, w)]
    if name == "midpoint":
        return b.components(b.sub(b.scale(p[0], 2), b.add(p[1], p[2])))
    if name == "equal_point":
        return b.components(b.sub(p[0], p[1]))
    if name == "ratio":
        return b.components(b.sub(b.sub(p[1], p[0]), b.scale(b.sub(p[3], p[2]), p[4])))
    if name == "equal_angle":
        u, v, w, z = (b.sub(p[2 * i + 1], p[2 * i]) for i in range(4))
        return [b.det(u, v) * b.dot(w, z) - b.dot(u, v) * b.det(w, z)]
    if name == "equal_products":
        half = len(p) // 2
        sq = [b.dot(b.sub(p[i + 1], p[i]), b.sub(p[i + 1], p[i])) for i in range(0, len(p), 2)]
        return [_product(sq[: half // 2]) - _product(sq[half // 2 :])]
    if name == "ptolemy":
        # AC·BD = AB·CD ± AD·BC without square roots: (c² − a² − b²)² = 4a²b² in squared lengths
        def sq(i, j):
            u = b.sub(p[j], p[i])
            return b.dot(u, u)

        a2, b2, c2 = sq(0, 1) * sq(2, 3), sq(0, 3) * sq(1, 2), sq(0, 2) * sq(1, 3)
        return [(c2 - a2 - b2) ** 2 - 4 * a2 * b2]
    if name == "pythagoras":
        u, v, w = b.sub(p[1], p[0]), b.sub(p[2], p[0]), b.sub(p[2], p[1])
        return [b.dot(w, w) - b.dot(u, u) - b.dot(v, v)]
    raise StatementSyntaxError(f"unknown predicate {name!r}")


def _product(factors):
    return functools.reduce(operator.mul, factors)


def _predicate_args(builder, call):
    if call.name == "vanishes":
        return [call.args[0], builder.objects.__getitem__]
    return [
        builder.objects[a] if isinstance(a, str) else as_sympy(a) for a in call.args
    ]  # safe: strict, no text


def model_ring(statement):
    """The ring of a statement's coordinate model: a first pass of the :class:`Builder` names its
    parameters and dependent variables; the ring is ℤ[x_n, …, x_1, u_k, …, u_1] (lex)."""
    names = _Names(statement.normalize)
    Builder(statement, names).build()
    return PolyRing(list(reversed(names.params + names.variables)), "ZZ")


def coordinate_model(statement):
    """The :class:`CoordinateModel` of a constructive statement (triangular set in construction order).

    Two passes of the :class:`Builder`: the first names the variables (:func:`model_ring`), the second
    computes the coordinates as rational functions of the engine and the triangular set.
    """
    if statement.is_algebraic:
        raise NotSupported("an algebraic statement has no construction")
    backend = CoordinateBackend(FracField(model_ring(statement)), statement.normalize)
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
