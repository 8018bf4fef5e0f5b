"""The coordinate model of a constructive statement: its triangular set (the chain) and explicit values.

:class:`CoordinateModel` is what :func:`~symnum.proving.model.coordinate_model` returns (Bondyfalat 2000,
III §1.1): one :class:`ChainElement` per dependent variable, in construction order, and for each
variable its value in the earlier ones — a rational function, the :class:`QuadraticRoot` of a quadratic
construction, or the :class:`AlgebraicRoot` of an angle trisector.

Examples
--------
>>> from symnum.polys.ring import PolyRing
>>> R = PolyRing(["t", "u"], "ZZ")
>>> t, u = R.gens
>>> root = QuadraticRoot(R.one, R.zero, -u)  # t² − u
>>> root.to_sympy()
sqrt(u)
>>> ChainElement(t**2 - u, R.symbols[0], R.one).degree
2
"""

import functools
from dataclasses import dataclass, field

import sympy

from symnum.polys.ring import PolyElement, PolyRing
from symnum.polys.triangular import coefficients_raw

from .errors import NotSupported

__all__ = ["AlgebraicRoot", "ChainElement", "CoordinateModel", "QuadraticRoot"]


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
