"""From a statement to algebra: one construction semantics, two backends (coordinates, vectors).

Every construction is written once, in terms of vector operations (``add``, ``sub``, ``scale``, the
quarter-turn ``J``, the 2-D determinant ``det`` and the dot product ``dot``): the rules of Chou–Gao–Zhang
(Bondyfalat 2000, III Props 3–6: point on a line, intersection of two lines, foot of a perpendicular).

* :class:`CoordinateBackend` gives each constructed point two variables and two polynomials
  ``d·x − n`` in construction order — a triangular set whose initials ``d`` are the non-degeneracy
  conditions (III §1.1.2); free points give parameters u (the first at the origin, the second on the
  x-axis, as Chou does: every predicate is invariant under similarities).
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
>>> [str(e.poly) for e in m.chain]
['-x_B - x_C + 2*x_M', '-y_C + 2*y_M']
>>> m.conclusions
[x_B**2 - 2*x_B*x_M - x_C**2 + 2*x_C*x_M - y_C**2 + 2*y_C*y_M]
"""

import itertools
import math
from dataclasses import dataclass, field

import sympy

from symnum._sympy import as_sympy

from .statement import Call, StatementSyntaxError

HALF = sympy.Rational(1, 2)


class DegenerateConstruction(ValueError):
    """A construction that is impossible for every choice of the free parameters (e.g. ``AB ∩ AB``)."""


class NotSupported(ValueError):
    """A statement a method cannot handle (the reason is the message)."""


@dataclass
class ChainElement:
    """One polynomial of the triangular set: ``poly`` has class ``var`` and initial ``initial``."""

    poly: sympy.Expr
    var: sympy.Symbol
    initial: sympy.Expr
    why: str = ""

    @property
    def degree(self):
        return sympy.degree(self.poly, self.var)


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
    params : list of Symbol
        Free parameters u (free point coordinates, positions on lines and circles).
    variables : list of Symbol
        Dependent variables x, in construction order (the Wu order).
    chain : list of ChainElement
        Triangular set in construction order; ``chain[i].var == variables[i]``.
    points : dict
        ``name -> (x, y)``: coordinates (symbols or 0 for the normalised free points).
    explicit : dict
        ``variable -> expression`` in earlier symbols (rational, or with one square root), for kernels.
    assumptions, conclusions : list of Expr
        Polynomials of the ``assume`` and ``show`` predicates (conclusions: all must vanish).
    ndg : list of (Expr, str)
        Non-degeneracy conditions with their meaning.
    """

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


# ---------------------------------------------------------------------------------------------------
# backends


class CoordinateBackend:
    """Vectors are pairs of sympy expressions; points get variables and triangular polynomials."""

    def __init__(self, normalize=True):
        self.model = CoordinateModel()
        self.normalize = normalize
        self._names = set()

    # vector algebra
    def add(self, u, v):
        return (u[0] + v[0], u[1] + v[1])

    def sub(self, u, v):
        return (u[0] - v[0], u[1] - v[1])

    def scale(self, u, s):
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
        return a / b

    #: a direction no segment of a normalised construction is generically perpendicular to
    RATIO_DIRECTION = (sympy.Integer(1), sympy.Rational(7, 3))

    def parallel_ratio(self, u, v):
        """``u / v`` for parallel vectors, as ``⟨u, w⟩ / ⟨v, w⟩`` for a fixed w: half the degree of the
        ``⟨u, v⟩ / ⟨v, v⟩`` form (the parallelism itself is a separate conclusion, see :func:`predicate`)."""
        w = self.RATIO_DIRECTION
        den = self.dot(v, w)
        if sympy.expand(den) == 0:
            return self.dot(u, v) / self.dot(v, v)
        return self.dot(u, w) / den

    def components(self, u):
        return [u[0], u[1]]

    def is_zero(self, s):
        return sympy.expand(sympy.numer(sympy.together(s))) == 0

    def param(self, name):
        sym = sympy.Symbol(name)
        if sym not in self.model.params:
            self.model.params.append(sym)
        return sym

    def free_point(self, name):
        k = len(self.model.free_points)
        self.model.free_points.append(name)
        x, y = sympy.Symbol(f"x_{name}"), sympy.Symbol(f"y_{name}")
        if self.normalize and k == 0:
            x, y = sympy.Integer(0), sympy.Integer(0)
        elif self.normalize and k == 1:
            y = sympy.Integer(0)
        for s in (x, y):
            if isinstance(s, sympy.Symbol):
                self.model.params.append(s)
        self.model.points[name] = (x, y)
        return (x, y)

    def point(self, name):
        return self.model.points[name]

    def define(self, name, vec, ndg=()):
        """New point ``name`` with coordinates ``vec`` (rational in earlier symbols)."""
        self._ndg(ndg)  # first: a condition failing identically makes the coordinates 0/0
        out = []
        for axis, expr in zip("xy", vec, strict=True):
            var = sympy.Symbol(f"{axis}_{name}")
            num, den = sympy.fraction(sympy.together(sympy.cancel(sympy.together(expr))))
            if den == 0 or sympy.expand(den) == 0:
                raise DegenerateConstruction(f"{name}: {', '.join(t for _, t in ndg) or 'division by 0'}")
            num, den = sympy.expand(num), sympy.expand(den)
            self._add(var, den * var - num, den, f"{axis}-coordinate of {name}", expr)
            out.append(var)
        self.model.points[name] = tuple(out)
        return tuple(out)

    def define_quadratic(self, name, base, direction, a, b, c, ndg=()):
        """New point ``base + t·direction`` with ``a t² + b t + c = 0`` (a non-rational construction)."""
        t = sympy.Symbol(f"t_{name}")
        # one common denominator: the numerators of a, b, c taken separately are another quadratic
        num = sympy.numer(sympy.together(a * t**2 + b * t + c))
        c, b, a = (sympy.expand(num).coeff(t, k) for k in range(3))
        if a == 0:
            raise DegenerateConstruction(f"{name}: {', '.join(why for _, why in ndg) or 'no intersection'}")
        root = (-b + sympy.sqrt(b**2 - 4 * a * c)) / (2 * a)
        poly = sympy.expand(a * t**2 + b * t + c)
        self._add(t, poly, a, f"parameter of {name} (quadratic)", root)
        self.model.quadratic = True
        return self.define(name, self.add(base, self.scale(direction, t)), ndg)

    def _add(self, var, poly, initial, why, explicit):
        if poly.free_symbols.isdisjoint({var}):
            raise DegenerateConstruction(f"degenerate construction: {why} is not determined")
        self.model.variables.append(var)
        self.model.chain.append(ChainElement(sympy.expand(poly), var, sympy.expand(initial), why))
        self.model.explicit[var] = explicit

    def _ndg(self, ndg):
        for expr, text in ndg:
            num = sympy.expand(sympy.numer(sympy.together(expr)))
            if num == 0:
                raise DegenerateConstruction(f"degenerate construction: {text} fails identically")
            if not num.is_number:
                self.model.ndg.append((num, text))


class FloatBackend(CoordinateBackend):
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
        super().__init__(normalize=False)
        self.values, self.roots = values, roots or {}

    def param(self, name):
        return self.values[name]

    def free_point(self, name):
        self.model.points[name] = (self.values[f"x_{name}"], self.values[f"y_{name}"])
        return self.model.points[name]

    def is_zero(self, s):
        return s == 0

    def define(self, name, vec, ndg=()):
        vec = tuple(float(c) for c in vec)
        self.model.points[name] = vec
        return vec

    def define_quadratic(self, name, base, direction, a, b, c, ndg=()):
        disc = b * b - 4 * a * c
        if disc < -1e-12 * max(b * b, abs(4 * a * c), 1e-300):
            raise DegenerateConstruction(f"{name}: no real point (discriminant {disc:.3g} < 0)")
        root = math.sqrt(max(disc, 0.0)) * (1 if self.roots.get(f"t_{name}", 0) == 0 else -1)
        return self.define(name, self.add(base, self.scale(direction, (-b + root) / (2 * a))), ndg)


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
    def _meet(self, l1, l2):
        b = self.b
        den = b.det(l1.direction, l2.direction)
        t = b.divide(b.det(b.sub(l2.base, l1.base), l2.direction), den)
        return b.add(l1.base, b.scale(l1.direction, t)), [(den, f"{l1.text} ∦ {l2.text}")]

    def _midpoint(self, name, a, c):
        return self.b.scale(self.b.add(a, c), HALF), []

    def _centroid(self, name, a, c, d):
        return self.b.scale(self.b.add(self.b.add(a, c), d), sympy.Rational(1, 3)), []

    def _circumcentre(self, name, a, c, d):
        b = self.b
        l1 = Line(b.scale(b.add(a, c), HALF), b.J(b.sub(c, a)), "bisector 1")
        l2 = Line(b.scale(b.add(a, d), HALF), b.J(b.sub(d, a)), "bisector 2")
        vec, _ = self._meet(l1, l2)
        return vec, [(b.det(b.sub(c, a), b.sub(d, a)), "the triangle is not flat")]

    def _orthocentre(self, name, a, c, d):
        b = self.b
        l1 = Line(a, b.J(b.sub(d, c)), "altitude 1")
        l2 = Line(c, b.J(b.sub(d, a)), "altitude 2")
        vec, _ = self._meet(l1, l2)
        return vec, [(b.det(b.sub(c, a), b.sub(d, a)), "the triangle is not flat")]

    def _foot(self, name, p, line):
        b = self.b
        d = line.direction
        den = b.dot(d, d)
        t = b.divide(b.dot(b.sub(p, line.base), d), den)
        return b.add(line.base, b.scale(d, t)), [(den, f"{line.text} is not isotropic")]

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
        t = b.divide(-2 * b.dot(b.sub(known, circle.centre), d), den)
        return b.add(known, b.scale(d, t)), [(den, f"{line.text} is not isotropic")]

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
    vector of backend `b` (anything with ``sub``, ``det`` and ``dot``: both backends, or floats). The
    quantities are the area method's invariants (Bondyfalat 2000, III §1.2.2; Chou–Gao–Zhang): signed
    ratio ``AB/CD`` of parallel segments, squared length, signed areas, Pythagoras difference
    ``P(A, B, C) = AB² + CB² − AC²``, and the oriented angle ∠ABC (mod π) as its tangent ``det/dot``.

    Examples
    --------
    >>> x, u, v = sympy.symbols("x u v")
    >>> pts = {"A": (0, 0), "B": (x, 0), "C": (u, v)}
    >>> b = CoordinateBackend()
    >>> quantity(b, ("signed_area3", "A", "B", "C"), pts.get), quantity(b, ("angle", "B", "A", "C"), pts.get)
    (v*x/2, v/u)
    >>> quantity(b, ("equal", ("segment", "A", "C"), ("segment", "B", "C")), pts.get).expand()
    2*u*x - x**2
    """
    if not isinstance(tree, tuple):
        return tree
    op, args = tree[0], tree[1:]
    if op in ("mult", "sum", "ratio", "equal"):
        u, v = (quantity(b, x, point) for x in args)
        return {"mult": u * v, "sum": u + v, "ratio": b.divide(u, v) if hasattr(b, "divide") else u / v,
                "equal": u - v}[op]  # fmt: skip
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
        return b.parallel_ratio(u, v) if hasattr(b, "parallel_ratio") else b.dot(u, v) / b.dot(v, v)
    if op in ("segment", "same_length"):
        return b.dot(u, u) if op == "segment" else b.dot(u, u) - b.dot(v, v)
    if op == "signed_area3" or op == "collinear":
        return b.det(u, v) * HALF if op == "signed_area3" else b.det(u, v)
    if op == "signed_area4":
        u, v, w = (b.sub(q, p[0]) for q in p[1:])
        return (b.det(u, v) + b.det(v, w)) * HALF
    if op == "pythagoras_difference3":
        return 2 * b.dot(b.sub(p[0], p[1]), b.sub(p[2], p[1]))
    if op == "angle":
        w, z = b.sub(p[0], p[1]), b.sub(p[2], p[1])
        return b.det(w, z) / b.dot(w, z)
    if op == "parallel":
        return b.det(u, v)
    if op == "perpendicular":
        return b.dot(u, v)
    raise StatementSyntaxError(f"unknown quantity {op!r}")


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
        return [sympy.Mul(*sq[: half // 2]) - sympy.Mul(*sq[half // 2 :])]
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


def _predicate_args(builder, call):
    if call.name == "vanishes":
        return [call.args[0], builder.objects.__getitem__]
    return [
        builder.objects[a] if isinstance(a, str) else as_sympy(a) for a in call.args
    ]  # safe: strict, no text


def coordinate_model(statement):
    """The :class:`CoordinateModel` of a constructive statement (triangular set in construction order)."""
    if statement.is_algebraic:
        raise NotSupported("an algebraic statement has no construction")
    backend = CoordinateBackend(statement.normalize)
    builder = Builder(statement, backend).build()
    m = backend.model
    for call in statement.assumptions:
        m.assumptions += [
            sympy.expand(q) for q in predicate(backend, call.name, _predicate_args(builder, call))
        ]
    for call in statement.conclusions:
        for q in predicate(backend, call.name, _predicate_args(builder, call)):
            num, den = sympy.fraction(sympy.together(q))
            m.conclusions.append(sympy.expand(num))
            if not den.is_number:  # the conclusion's quantities are defined where den ≠ 0
                m.ndg.append((sympy.expand(den), f"the quantities of {call.name} are defined"))
    return m
