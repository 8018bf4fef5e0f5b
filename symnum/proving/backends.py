"""The scalars of the construction semantics: coordinates (exact), floats, and the names of the variables.

The :class:`~symnum.proving.construction.Builder` writes every construction once in vector operations;
a backend says what a scalar is. :class:`CoordinateBackend` gives each constructed point two variables
and two polynomials ``d·x − n`` (the triangular set of :func:`~symnum.proving.model.coordinate_model`,
coordinates as rational functions of the exact engine); :class:`FloatBackend` runs the construction on
floats (one numeric instance); ``_Names`` only names the variables (the first pass that makes the ring).

Examples
--------
>>> from fractions import Fraction
>>> from symnum.polys.fraction import FracField
>>> b = CoordinateBackend(FracField(["y_M", "x_M", "x_B"]))
>>> A, B = b.free_point("A"), b.free_point("B")
>>> M = b.define("M", b.scale(b.add(A, B), Fraction(1, 2)))
>>> [str(e.poly) for e in b.model.chain], b.model.params
(['2*x_M - x_B', 'y_M'], [x_B])
>>> f = FloatBackend({"x_A": 0.0, "y_A": 0.0, "x_B": 3.0, "y_B": 1.0})
>>> f.define("M", f.scale(f.add(f.free_point("A"), f.free_point("B")), 0.5))
(1.5, 0.5)
"""

import math
from fractions import Fraction
from numbers import Rational

import sympy

from symnum.polys.fraction import FracElement
from symnum.polys.triangular import coefficients_raw

from .chain import AlgebraicRoot, ChainElement, CoordinateModel, QuadraticRoot
from .errors import DegenerateConstruction, NotSupported
from .figure_branch import _FigureBranch

__all__ = ["CoordinateBackend", "FloatBackend"]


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
    >>> from symnum.proving.construction import Builder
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
