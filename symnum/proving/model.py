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

import flint
import sympy

from symnum._sympy import as_sympy
from symnum.errors import SymnumError
from symnum.polys.fraction import FracElement, FracField
from symnum.polys.ring import PolyElement, PolyRing
from symnum.polys.triangular import coefficients_raw

from .statement import Call, StatementSyntaxError

HALF = sympy.Rational(1, 2)


class DegenerateConstruction(SymnumError, ValueError):
    """A construction that is impossible for every choice of the free parameters (e.g. ``AB ∩ AB``)."""


class NotSupported(SymnumError, ValueError):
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
class AlgebraicRoot:
    """A real root of ``Σ c_k t^k`` of degree ≥ 3 (an angle trisector): no formula in radicals is kept."""

    coefficients: list

    def to_sympy(self):
        raise NotSupported("a construction of degree 3 (an angle trisector) has no explicit formula")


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
    branches : list of str
        With a figure (``statement.figure``): the quadratic constructions whose root is rational over the
        earlier ones on the figure's component, and the square roots they were written with.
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
    branches: list = field(default_factory=list)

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

    def __init__(self, field, normalize=True, figure=None):
        self.field, self.ring = field, field.ring
        self.model = CoordinateModel(ring=field.ring)
        self.normalize = normalize
        self._one = self.ring.ctx.constant(1)
        self._numbers = {}
        # the figure's component (figure: every variable's value on the figure, see figure_values)
        self.branch = _FigureBranch(self, figure) if figure is not None else None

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
        linear = self.branch.root(t, qa, qb, qc) if self.branch is not None else None
        if linear is not None:  # rational over the earlier roots on the figure's component
            poly, initial, value = linear
            self._add(t, poly, initial, f"parameter of {name} (the figure's root)", value)
        else:
            root = QuadraticRoot(qa, qb, qc)
            self._add(t, self.ring._new(num), qa, f"parameter of {name} (quadratic)", root)
            self.model.quadratic = True
        return self.define(name, self.add(base, self.scale(direction, T)), ndg)

    def define_root(self, name, base, direction, coeffs, ndg=()):
        """New point ``base + t·direction`` with ``Σ coeffs[k] t^k = 0`` of degree ≥ 3 (a real root)."""
        t = f"t_{name}"
        T = self._gen(t)
        poly = self.constant(0)
        for c in reversed(coeffs):
            poly = poly * T + self.constant(c)
        num = poly.num
        degree = num.degrees()[self.ring.index(t)]
        if degree < len(coeffs) - 1:
            raise DegenerateConstruction(f"{name}: the equation of its parameter loses its degree")
        raw = coefficients_raw(num, self.ring.index(t))
        self._add(t, self.ring._new(num), self.ring._new(raw[-1]), f"parameter of {name} (degree {degree})",
                  AlgebraicRoot([self.ring._new(c) for c in raw]))  # fmt: skip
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


class _TooBig(Exception):
    """A rational function past the size the figure's branch test works with."""


class _FigureBranch:
    """The figure's component of the quadratic constructions (AlphaGeometry: the figure decides the branch).

    Each quadratic ``a t² + b t + c`` has the root ``t = (−b + √D) / 2a``, D = b² − 4ac. Its discriminant,
    written in the free parameters u (the coordinates substituted), is compared with those of the
    earlier quadratics by its *square class* — the irreducible factors over ℤ[u] (and the primes and the
    sign of its content) of odd multiplicity. When the class is a product of earlier ones (over 𝔽₂), the
    tower ℚ(u)(√D_1, …, √D_k) already holds √D = ±ρ·∏√D_j with ρ ∈ ℚ(u) (and ``√D_j = 2a_j t_j + b_j``):
    the quadratic splits there, and t is rational in the earlier roots — the sign ± is the one the
    figure takes (its component). An empty class (D a square in ℚ(u)) is the split over ℚ(u).
    Discriminants that involve an earlier root, and larger ones than :data:`LIMIT` terms, are left as
    they are (the quadratic stays, both roots).
    """

    LIMIT = 4000

    def __init__(self, backend, figure):
        self.b, self.figure = backend, figure
        self.ring = backend.ring
        self._forms = {}
        self._generators = []  # (factorisation of N·D, D, δ = 2a t + b) of the independent roots

    # the discriminant in the free parameters ---------------------------------------------------------
    def _form_of_var(self, i):
        hit = self._forms.get(i)
        if hit is None:
            var = sympy.Symbol(self.ring.names[i])
            value = self.b.model.explicit.get(var)
            if not isinstance(value, FracElement):  # a parameter or a root: itself
                hit = FracElement(self.b.field, self.ring.ctx.gen(i), self.b._one)
            else:
                hit = self._form(value.num) / self._form(value.den)
            self._forms[i] = hit
        return hit

    def _form(self, raw):
        """`raw` with every dependent variable of a rational construction replaced by its value in the
        free parameters (and the roots left quadratic): one common denominator, one gcd."""
        explicit = self.b.model.explicit
        degrees = raw.degrees()
        deps = [self.ring.index(v) for v in self.b.model.variables
                if degrees[self.ring.index(v)] > 0 and isinstance(explicit.get(v), FracElement)]  # fmt: skip
        if raw.is_zero() or not deps:
            return FracElement(self.b.field, raw, self.b._one)
        forms = {i: self._form_of_var(i) for i in deps}
        top = {i: degrees[i] for i in deps}
        ctx = self.ring.ctx
        powers = {}

        def power(p, i, e):
            key = (p, i, e)
            if key not in powers:
                base = forms[i].num if p == "n" else forms[i].den
                powers[key] = base ** int(e)
            return powers[key]

        num = ctx.from_dict({})
        for mono, c in raw.terms():
            rest = list(mono)
            for i in deps:
                rest[i] = 0
            term = ctx.from_dict({tuple(rest): c})
            for i in deps:
                e = int(mono[i])
                term = term * power("n", i, e) * power("d", i, top[i] - e)
            num += term
            if len(num) > self.LIMIT:
                raise _TooBig()
        den = ctx.constant(1)
        for i in deps:
            den = den * power("d", i, top[i])
        return FracElement(self.b.field, num, den)

    def _roots_in(self, raw):
        """True when `raw` (a discriminant in the free parameters) involves a root left quadratic."""
        degrees = raw.degrees()
        explicit = self.b.model.explicit
        return not raw.is_zero() and any(degrees[self.ring.index(v)] > 0 for v in self.b.model.variables
                                         if not isinstance(explicit.get(v), FracElement))  # fmt: skip

    # numbers at the figure ---------------------------------------------------------------------------
    def _at(self, raw):
        values = [self.figure.get(n, 0.0) for n in self.ring.names]
        total = 0.0
        for mono, c in raw.terms():
            term = float(c)
            for v, e in zip(values, mono, strict=True):
                if e:
                    term *= v ** int(e)
            total += term
        return total

    # the root --------------------------------------------------------------------------------------
    def root(self, t, qa, qb, qc):
        """``(poly, initial, value)`` of t linear over the earlier roots, or None (t stays quadratic)."""
        a, b, c = qa.raw, qb.raw, qc.raw
        delta = 2 * a * self.ring.ctx.gen(self.ring.index(t)) + b
        try:
            disc = self._form(b * b - 4 * a * c)
        except _TooBig:
            return None
        if disc.is_zero() or self._roots_in(disc.num) or self._roots_in(disc.den):
            return None
        fac = _factorisation(disc.num * disc.den)
        combo = _in_span(fac, [g[0] for g in self._generators])
        if combo is None:
            self._generators.append((fac, disc.den, delta))
            return None
        # √D = ρ'·∏√(N_j D_j) / D  with ρ'² = N D / ∏ N_j D_j, and √(N_j D_j) = D_j δ_j on the tower
        exps = dict((k, e) for k, (_, e) in fac.items())
        bases = {k: base for k, (base, _) in fac.items()}
        sqrt_d = FracElement(self.b.field, self.b._one, disc.den)
        for j in combo:
            gfac, gden, gdelta = self._generators[j]
            for k, (base, e) in gfac.items():
                exps[k] = exps.get(k, 0) - e
                bases[k] = base
            sqrt_d = sqrt_d * FracElement(self.b.field, gden * gdelta, self.b._one)
        rho = _power_product(self.b, bases, exps) * sqrt_d
        t_fig = self.figure.get(str(t))
        if t_fig is None:
            return None
        found = []
        for sign in (1, -1):  # t = (−b + ±√D) / 2a, the sign of the figure's root
            num = -(rho.den * b) + sign * rho.num
            den = 2 * a * rho.den
            value_den = self._at(den)
            if value_den == 0:
                return None
            found.append((abs(self._at(num) / value_den - t_fig), sign, num, den))
        found.sort(key=lambda f: f[0])
        scale = max(1.0, abs(t_fig))
        # the figure's root, and the other root clearly away from it (not a figure near a double root)
        if found[0][0] > 1e-6 * scale or found[1][0] < 1e-3 * scale:
            return None
        _, sign, num, den = found[0]
        gen = self.ring.ctx.gen(self.ring.index(t))
        poly = den * gen - num
        value = FracElement(self.b.field, num, den)
        roots = ", ".join(str(self._generators[j][2]) for j in combo) or "none"
        self.b.model.branches.append(
            f"{t}: √disc = {'+' if sign > 0 else '−'}ρ·∏ over the earlier roots (2a t + b = {roots}): "
            "rational on the figure's component"
        )
        return self.ring._new(poly), self.ring._new(den), value


def _factorisation(poly):
    """``{key: (base, exponent)}``: irreducible factors over ℤ, the primes of the content and its sign."""
    content, factors = poly.factor()
    out = {}
    if content < 0:
        out["-1"] = (-1, 1)
        content = -content
    for p, e in flint.fmpz(int(content)).factor():
        out[f"#{p}"] = (int(p), int(e))
    for f, e in factors:
        out[str(f)] = (f, int(e))
    return out


def _odd(fac):
    return {k for k, (_, e) in fac.items() if e % 2}


def _in_span(fac, generators):
    """Indices of earlier square classes whose product is the class of `fac` (𝔽₂ elimination), or None."""
    target = _odd(fac)
    vectors = [(_odd(g), {j}) for j, g in enumerate(generators)]
    basis = []  # (pivot key, set of keys, combination)
    for vec, comb in vectors:
        vec, comb = set(vec), set(comb)
        for pivot, bvec, bcomb in basis:
            if pivot in vec:
                vec ^= bvec
                comb ^= bcomb
        if vec:
            basis.append((min(vec), vec, comb))
    vec, comb = set(target), set()
    for pivot, bvec, bcomb in basis:
        if pivot in vec:
            vec ^= bvec
            comb ^= bcomb
    return sorted(comb) if not vec else None


def _power_product(backend, bases, exps):
    """``∏ base^(e/2)`` (every e even; the sign −1 dropped: it is the ± of the root) as a field element."""
    out = FracElement(backend.field, backend._one, backend._one)
    ctx = backend.ring.ctx
    for k, e in exps.items():
        if e == 0 or k == "-1":
            continue
        if e % 2:
            raise ArithmeticError(f"odd exponent of {k} in a square")
        base = bases[k]
        base = ctx.constant(base) if isinstance(base, int) else base
        f = FracElement(backend.field, base, backend._one)
        out = out * f ** (e // 2) if e > 0 else out / f ** (-e // 2)
    return out


def _real_roots(coeffs):
    """The real roots of ``Σ coeffs[k] t^k`` in increasing order (numpy, up to 1e-9 imaginary parts)."""
    import numpy as np

    roots = np.roots(list(reversed(coeffs)))
    scale = max(1.0, float(np.max(np.abs(roots)))) if len(roots) else 1.0
    return sorted(float(r.real) for r in roots if abs(r.imag) <= 1e-9 * scale)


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

    def define_root(self, name, base, direction, coeffs, ndg=()):
        """The real root number ``roots[t_X]`` (0, 1, … in increasing order) of ``Σ coeffs[k] t^k``."""
        real = _real_roots([float(c) for c in coeffs])
        k = self.roots.get(f"t_{name}", 0)
        if k >= len(real):
            raise DegenerateConstruction(f"{name}: no real root number {k} ({len(real)} real roots)")
        self.t[f"t_{name}"] = t = real[k]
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

    def define_root(self, name, base, direction, coeffs, ndg=()):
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
    if name in ("equal_ratio", "similar_triangles", "congruent_triangles"):
        return _ratio_predicates(b, name, p)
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


def _ratio_predicates(b, name, p):
    """Unsigned lengths in proportion, squared so that no sign is lost: ``AB·GH = CD·EF`` ⟺
    ``AB²·GH² = CD²·EF²`` for lengths ≥ 0 (AlphaGeometry's eqratio, simtri, contri)."""

    def sq(i, j):
        u = b.sub(p[j], p[i])
        return b.dot(u, u)

    if name == "equal_ratio":
        return [sq(0, 1) * sq(6, 7) - sq(2, 3) * sq(4, 5)]
    s1, s2 = (sq(0, 1), sq(1, 2), sq(2, 0)), (sq(3, 4), sq(4, 5), sq(5, 3))
    if name == "congruent_triangles":
        return [x - y for x, y in zip(s1, s2, strict=True)]
    return [s1[0] * s2[1] - s1[1] * s2[0], s1[1] * s2[2] - s1[2] * s2[1]]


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


class _FigureFloats(FloatBackend):
    """The float instance of a figure: each quadratic takes the root nearest the figure's ``t_X``."""

    def define_quadratic(self, name, base, direction, a, b, c, ndg=()):
        want = self.values.get(f"t_{name}")
        if want is not None:
            disc = max(b * b - 4 * a * c, 0.0)
            roots = [(-b + math.sqrt(disc)) / (2 * a), (-b - math.sqrt(disc)) / (2 * a)]
            self.roots[f"t_{name}"] = min((0, 1), key=lambda k: abs(roots[k] - want))
        return super().define_quadratic(name, base, direction, a, b, c, ndg)

    def define_root(self, name, base, direction, coeffs, ndg=()):
        want = self.values.get(f"t_{name}")
        if want is not None:
            real = _real_roots([float(c) for c in coeffs])
            self.roots[f"t_{name}"] = min(range(len(real)), key=lambda k: abs(real[k] - want))
        return super().define_root(name, base, direction, coeffs, ndg)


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
