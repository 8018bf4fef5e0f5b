"""The exact engine: sparse multivariate polynomials over ℤ, ℚ, 𝔽ₚ and ℚ(u₁…uₖ), on python-flint.

Every exact loop of symnum — Wu's pseudo-remainders, characteristic sets, Gröbner bases, gcds and
factorisations, the area method's rational functions — runs on FLINT's sparse polynomials
(``fmpz_mpoly``, ``fmpq_mpoly``, ``nmod_mpoly``) through this module. SymPy stays the language users
write in and read certificates in: :meth:`PolyRing.from_sympy` and :meth:`PolyElement.to_sympy` convert
once, at the edges, never inside a loop.

A :class:`PolyRing` has named variables (SymPy symbols or names) in a fixed order — the first variable is
the largest for ``lex`` — and a domain:

* ``"ZZ"``, ``"QQ"``, ``"GF(p)"`` (a prime p < 2⁶³): one FLINT context over the variables;
* ``params=(u1, …)``: the field of rational functions ℚ(u) as coefficients. An element is stored as a
  numerator in ℤ[x, u] (one FLINT context, ``lex``, the variables x before the parameters u, so the
  terms of one x-monomial are contiguous) over a denominator in ℤ[u]. By Gauss's lemma a factorisation
  or gcd over ℚ(u)[x] is one over ℤ[x, u] with the factors free of x dropped (they are units).

The names of the levels follow SymPy's ``sympy.polys.rings`` (``PolyRing``, ``PolyElement``), which
this module replaces inside symnum.

Examples
--------
>>> import sympy
>>> x, y, u = sympy.symbols("x y u")
>>> R = PolyRing([x, y], "QQ")
>>> f = R.from_sympy(x**2 - y**2 / 4)
>>> f.factor()
(1/4, [(2*x - y, 1), (2*x + y, 1)])
>>> f.prem(R(x - y), x)
3/4*y**2
>>> R.to_sympy(f.gcd(R(2 * x + y)))
x + y/2
>>> K = PolyRing([x], params=[u])
>>> g = K.from_sympy(u * x - 1) / K.from_sympy(u)
>>> g, g.to_sympy()
((x*u - 1)/u, (u*x - 1)/u)
"""

import functools
import math
import re
from fractions import Fraction
from numbers import Integral

import flint
import sympy

from symnum.numbers import RationalFunctionField, as_fraction, domain_context

# the errors, the raw FLINT helpers and the SymPy conversions were defined here: importable from here still
from .convert import _Converter, _format, _mono, _sympy_number  # noqa: F401
from .errors import ExactDivisionError, NotPolynomialError, RingError, UnknownVariableError  # noqa: F401
from .flint_raw import (  # noqa: F401
    _drop_units,
    _normal_fraction,
    coefficient_raw,
    content_in_params,
    exquo_raw,
    prem_raw,
    split_by_degree,
    x_coefficients_raw,
)

#: monomial orders by their FLINT names, with SymPy's aliases
ORDERS = {
    "lex": "lex",
    "deglex": "deglex",
    "grlex": "deglex",
    "degrevlex": "degrevlex",
    "grevlex": "degrevlex",
}
_NMOD_LIMIT = 2**63
_RATIONALS = (int, Fraction, sympy.Rational, flint.fmpz, flint.fmpq)


def _parse_domain(domain):
    """``("ZZ" | "QQ" | "GF", p)`` from ``"ZZ"``, ``"QQ"``, ``"GF(7)"`` or ``("GF", 7)``."""
    if isinstance(domain, tuple) and len(domain) == 2 and domain[0] == "GF":
        p = domain[1]
    elif domain in ("ZZ", "QQ"):
        return domain, None
    else:
        match = re.fullmatch(r"GF\((\d+)\)", str(domain).replace(" ", ""))
        if not match:
            raise ValueError(f"unknown domain {domain!r}: use 'ZZ', 'QQ', 'GF(p)' or params=...")
        p = int(match.group(1))
    if not isinstance(p, Integral) or not 2 <= p < _NMOD_LIMIT or not flint.fmpz(p).is_prime():
        raise ValueError(f"GF(p) needs a prime p < 2**63, not {p!r}")
    return "GF", int(p)


def _names(symbols):
    """Names and SymPy symbols of a sequence of symbols or strings (duplicates refused)."""
    syms = tuple(sympy.Symbol(s) if isinstance(s, str) else s for s in symbols)
    if not all(isinstance(s, sympy.Symbol) for s in syms):
        raise TypeError("ring variables must be sympy Symbols or names")
    names = tuple(str(s) for s in syms)
    if len(set(names)) != len(names):
        raise ValueError(f"repeated variable in {names}")
    return names, syms


@functools.cache
def _context(kind, names, order, p):
    if kind == "ZZ":
        return flint.fmpz_mpoly_ctx.get(names, order)
    if kind == "QQ":
        return flint.fmpq_mpoly_ctx.get(names, order)
    return flint.nmod_mpoly_ctx.get(names, p, order)


class PolyRing:
    """Sparse polynomials in named variables over ℤ, ℚ, 𝔽ₚ or ℚ(params), with a fixed monomial order.

    Parameters
    ----------
    gens : sequence of sympy.Symbol or str
        The variables, largest first (for ``lex``, the first variable is eliminated first).
    domain : {"QQ", "ZZ", "GF(p)"}, default "QQ"
        The coefficients; with `params` it must be ``"QQ"`` (the field ℚ(params)).
    order : {"lex", "deglex", "degrevlex"}, default "lex"
        Monomial order of the variables (``grlex``/``grevlex`` are accepted as in SymPy). With `params`
        only ``lex`` is available (FLINT orders all its variables, parameters included).
    params : sequence of sympy.Symbol or str, optional
        Free parameters u: the coefficient field becomes ℚ(u).

    Examples
    --------
    >>> R = PolyRing("x y".split(), "GF(7)", "degrevlex")
    >>> R
    PolyRing(x, y; GF(7); degrevlex)
    >>> x, y = R.gens
    >>> (x + y) ** 7 == x**7 + y**7
    True
    """

    def __init__(self, gens, domain="QQ", order="lex", params=()):
        self.names, self.symbols = _names(gens)
        if not self.names:
            raise ValueError("a ring needs at least one variable")
        if order not in ORDERS:
            raise ValueError(f"unknown order {order!r}; known: {', '.join(ORDERS)}")
        self.order = ORDERS[order]
        self.param_names, self.param_symbols = _names(params)
        clash = set(self.names) & set(self.param_names)
        if clash:
            raise ValueError(f"{sorted(clash)} cannot be both a variable and a parameter")
        self.kind, self.modulus = _parse_domain(domain)
        if self.param_names:
            if self.kind != "QQ":
                raise ValueError("parameters need the domain QQ (coefficients in QQ(params))")
            if self.order != "lex":
                raise ValueError("a ring with parameters supports only the lex order")
            self.kind = "QQ(u)"
            self.ctx = _context("ZZ", self.names + self.param_names, "lex", None)
            self.number_context = RationalFunctionField(self)  # its numbers: this ring's elements free of x
        else:
            self.ctx = _context(self.kind, self.names, self.order, self.modulus)
            self.number_context = domain_context(self.kind, self.modulus)
        self.nvars = len(self.names)
        self._index = {n: i for i, n in enumerate(self.names + self.param_names)}
        for s, n in zip(self.symbols + self.param_symbols, self.names + self.param_names, strict=True):
            self._index[s] = self._index[n]
        self._key = (self.names, self.kind, self.modulus, self.order, self.param_names)

    # identity ---------------------------------------------------------------------------------------
    def __eq__(self, other):
        return isinstance(other, PolyRing) and self._key == other._key

    def __hash__(self):
        return hash(self._key)

    @property
    def domain(self):
        """The coefficient domain as text: ``ZZ``, ``QQ``, ``GF(p)`` or ``QQ(u1, u2)``."""
        if self.kind == "GF":
            return f"GF({self.modulus})"
        if self.kind == "QQ(u)":
            return f"QQ({', '.join(self.param_names)})"
        return self.kind

    @property
    def is_field(self):
        return self.kind != "ZZ"

    def __repr__(self):
        return f"PolyRing({', '.join(self.names)}; {self.domain}; {self.order})"

    # elements ---------------------------------------------------------------------------------------
    def _new(self, raw, den=None):
        return PolyElement(self, raw, den)

    @property
    def gens(self):
        """The variables as elements, in the ring's order."""
        return tuple(self._new(g) for g in self.ctx.gens()[: self.nvars])

    @property
    def params(self):
        """The parameters as elements (of the coefficient field ℚ(u))."""
        return tuple(self._new(g) for g in self.ctx.gens()[self.nvars :])

    @property
    def zero(self):
        return self._new(self.ctx.from_dict({}))

    @property
    def one(self):
        return self._new(self.ctx.constant(1))

    def index(self, var):
        """Position of a variable (symbol, name or generator element) among the ring's variables."""
        if isinstance(var, PolyElement):
            var = self._variable_of(var)
        try:
            i = self._index[var]
        except (KeyError, TypeError):
            raise UnknownVariableError(
                f"{var} is not a variable of {self!r}"
                + (f" (parameters: {', '.join(self.param_names)})" if self.param_names else "")
            ) from None
        if i >= self.nvars:
            raise UnknownVariableError(f"{var} is a parameter of {self!r}, not a variable")
        return i

    def _variable_of(self, g):
        for i, gen in enumerate(self.ctx.gens()[: self.nvars]):
            if g.raw == gen and g.den is None:
                return self.names[i]
        raise UnknownVariableError(f"{g} is not a variable of {self!r}")

    def number(self, c):
        """A coefficient of the domain, by the domain's context (:attr:`number_context`): a FLINT number
        from ints, Fractions, SymPy and FLINT rationals; over ℚ(u) an element free of the variables (from
        those, SymPy rational functions of the parameters and elements free of the variables)."""
        try:
            return self.number_context.convert(c)
        except (RingError, NotPolynomialError, UnknownVariableError):
            raise
        except TypeError as err:
            raise NotPolynomialError(str(err)) from None
        except ValueError as err:  # a rational outside the domain (1/2 in ZZ), an x in ℚ(u)
            raise RingError(str(err)) from None

    def constant(self, c):
        c = self.number(c)
        return c if self.kind == "QQ(u)" else self._new(self.ctx.constant(c))

    def __call__(self, value):
        """An element from a number, a SymPy expression or Poly, another ring's element, or a term dict."""
        if isinstance(value, PolyElement):
            return value.set_ring(self)
        if isinstance(value, dict):
            return self.from_dict(value)
        if isinstance(value, (sympy.Basic, sympy.Poly)):
            return self.from_sympy(value)
        if isinstance(value, str):
            raise TypeError("text is not converted to polynomials (no parsing of user input)")
        return self.constant(value)

    def from_dict(self, terms):
        """An element from ``{exponent tuple over the variables: coefficient}``."""
        out = {}
        for mon, c in terms.items():
            mon = tuple(int(e) for e in mon)
            if len(mon) != self.nvars or min(mon, default=0) < 0:
                raise ValueError(f"monomial {mon} does not fit {self!r}")
            out[mon] = c
        if self.kind != "QQ(u)":
            return self._new(self.ctx.from_dict({m: self.number(c) for m, c in out.items()}))
        if all(isinstance(c, _RATIONALS) for c in out.values()):
            return self._from_rationals(out)  # the common case, in ints: the element the context would give
        cs = {m: self.number(c) for m, c in out.items()}  # elements of ℚ(u)
        den = self.ctx.constant(1)
        for c in cs.values():
            if c.den is not None:
                den = den * c.den / den.gcd(c.den)  # the lcm of the denominators (exact divisions)
        terms = {}
        for m, c in cs.items():
            num = c.raw * (den if c.den is None else den / c.den)
            for e, k in num.terms():  # e: 0 on the variables (c is free of them), then the parameters'
                terms[m + e[self.nvars :]] = k
        return self._new(self.ctx.from_dict(terms), None if den.is_one() else den)

    def _from_rationals(self, terms):
        """Over ℚ(u): the element of rational coefficients `terms` ``{x-exponent: rational}``, over the lcm of
        their denominators."""
        try:
            cs = {m: as_fraction(c) for m, c in terms.items()}
        except TypeError as err:  # a bool
            raise NotPolynomialError(str(err)) from None
        pad = (0,) * len(self.param_names)
        den = math.lcm(*(c.denominator for c in cs.values())) if cs else 1
        raw = self.ctx.from_dict({m + pad: c.numerator * (den // c.denominator) for m, c in cs.items()})
        return self._new(raw, None if den == 1 else self.ctx.constant(den))

    # SymPy at the edges ------------------------------------------------------------------------------
    def from_sympy(self, expr):
        """Convert a SymPy expression (or Poly) built from the ring's symbols and rational numbers.

        The expression tree is walked once with FLINT arithmetic (no ``expand``); floats, roots,
        functions and negative powers of variables raise :class:`NotPolynomialError`, other symbols
        :class:`UnknownVariableError`. Negative powers of parameters are allowed (ℚ(u) coefficients).
        """
        if isinstance(expr, sympy.Poly):
            expr = expr.as_expr()
        if isinstance(expr, str):
            raise TypeError("text is not converted to polynomials (no parsing of user input)")
        if not isinstance(expr, sympy.Basic):
            return self.constant(expr)
        return _Converter(self).convert(expr)

    def to_sympy(self, element):
        """The SymPy expression of an element of this ring."""
        return self(element).to_sympy()

    def from_sympy_list(self, exprs):
        convert = _Converter(self)
        return [convert.convert(e) if isinstance(e, sympy.Basic) else self(e) for e in exprs]


class PolyElement:
    """One polynomial of a :class:`PolyRing` (immutable; FLINT does the arithmetic).

    ``raw`` is the FLINT polynomial; for a ring with parameters ``raw`` is the numerator in ℤ[x, u] and
    ``den`` (None for 1) the denominator in ℤ[u], with no common factor and a positive leading
    coefficient.
    """

    __slots__ = ("ring", "raw", "den")

    def __init__(self, ring, raw, den=None):
        self.ring = ring
        if den is not None:
            raw, den = _normal_fraction(raw, den)
        self.raw, self.den = raw, den

    # conversions -------------------------------------------------------------------------------------
    def _coerce(self, other):
        if isinstance(other, PolyElement):
            if other.ring != self.ring:
                raise RingError(f"cannot combine elements of {self.ring!r} and {other.ring!r}")
            return other
        if isinstance(other, (sympy.Basic, dict)):
            return self.ring(other)
        return self.ring.constant(other)

    def set_ring(self, ring):
        """This polynomial in another ring whose variables (and parameters) include its own."""
        if ring == self.ring:
            return self
        src, names = self.ring, self.ring.names + self.ring.param_names
        used = {names[i] for i, d in enumerate(self.raw.degrees()) if d > 0}
        if self.den is not None:
            used |= {names[i] for i, d in enumerate(self.den.degrees()) if d > 0}
        missing = used - set(ring.names + ring.param_names)
        if missing:
            raise UnknownVariableError(f"{sorted(missing)} are not variables of {ring!r}")
        if ring.kind == "QQ(u)" and {ring.names[i] for i in range(ring.nvars)} & set(src.param_names):
            raise RingError(f"a parameter of {src!r} cannot become a variable of {ring!r}")
        storage = {"ZZ": "Z", "QQ(u)": "Z", "QQ": "Q", "GF": src.modulus}
        if storage[src.kind] == storage[ring.kind] and (ring.kind != "GF" or ring.modulus == src.modulus):
            num = self.raw.project_to_context(ring.ctx)
            den = None if self.den is None else self.den.project_to_context(ring.ctx)
            return PolyElement(ring, num, den)
        scale = 1
        if src.kind == "QQ(u)" and self.den is not None and ring.kind != "QQ(u)":
            if not self.den.is_constant():
                raise RingError(f"{self} has a denominator in the parameters: not an element of {ring!r}")
            scale = Fraction(1, int(self.den.leading_coefficient()))  # a number: 1/2 is in QQ
        # another coefficient type (ℤ ↔ ℚ ↔ ℚ(u), or to 𝔽ₚ): one pass over the terms
        index = [ring._index[n] for n in names]
        size = ring.nvars + len(ring.param_names)
        terms = {}
        for m, c in self.raw.terms():
            e = [0] * size
            for i, k in zip(index, m, strict=True):
                e[i] += k
            terms[tuple(e)] = (Fraction(int(c.p), int(c.q)) if isinstance(c, flint.fmpq) else int(c)) * scale
        if ring.kind != "QQ(u)":
            return ring._new(ring.ctx.from_dict({m: ring.number(c) for m, c in terms.items()}))
        den = math.lcm(*(Fraction(c).denominator for c in terms.values())) if terms else 1
        raw = ring.ctx.from_dict({m: int(c * den) for m, c in terms.items()})
        return PolyElement(ring, raw, None if den == 1 else ring.ctx.constant(den))

    def to_sympy(self):
        """The polynomial as a SymPy expression (for printing certificates, never inside a loop)."""
        R = self.ring
        syms = R.symbols + R.param_symbols
        num = sympy.Add(*[_sympy_number(c) * _mono(syms, m) for m, c in self.raw.terms()])
        if self.den is None:
            return num
        den = sympy.Add(*[_sympy_number(c) * _mono(syms, m) for m, c in self.den.terms()])
        return sympy.expand(num / den) if den.is_number else num / den

    def to_dict(self):
        """``{exponent tuple: coefficient}`` over the variables; coefficients are FLINT numbers, or
        elements of ℚ(u) as :class:`PolyElement` constants for a ring with parameters."""
        if self.ring.kind != "QQ(u)":
            return dict(self.raw.to_dict())
        return {m: self.ring._new(c, self.den) for m, c in self.coefficients().items()}

    def coefficients(self):
        """For a ring with parameters: ``{x-exponent: numerator coefficient in ℤ[u] (raw)}``."""
        return x_coefficients_raw(self.raw, self.ring.nvars)

    def __str__(self):
        names = self.ring.names + self.ring.param_names
        num = _format(self.raw, names)
        if self.den is None:
            return num
        den = _format(self.den, names)
        if len(self.raw) > 1:
            num = f"({num})"
        product = len(self.den) > 1 or "*" in den.replace("**", "")  # x/(2*v), not x/2*v = x·v/2
        return f"{num}/({den})" if product else f"{num}/{den}"

    def __repr__(self):
        return str(self)

    # arithmetic --------------------------------------------------------------------------------------
    def __eq__(self, other):
        try:
            other = self._coerce(other)
        except (RingError, NotPolynomialError, UnknownVariableError, TypeError):
            return NotImplemented if not isinstance(other, PolyElement) else False
        return self.raw == other.raw and _same(self.den, other.den)

    def __hash__(self):
        return hash((self.ring, str(self.raw), str(self.den)))

    def __bool__(self):
        return not self.raw.is_zero()

    def __neg__(self):
        return (
            PolyElement(self.ring, -self.raw, self.den) if self.den is not None else self.ring._new(-self.raw)
        )

    def __pos__(self):
        return self

    def __add__(self, other):
        try:
            other = self._coerce(other)
        except NotPolynomialError:
            return NotImplemented
        if self.den is None and other.den is None:
            return self.ring._new(self.raw + other.raw)
        a, b = _den(self), _den(other)
        if a == b:
            return PolyElement(self.ring, self.raw + other.raw, a)
        return PolyElement(self.ring, self.raw * b + other.raw * a, a * b)

    __radd__ = __add__

    def __sub__(self, other):
        try:
            other = self._coerce(other)
        except NotPolynomialError:
            return NotImplemented
        return self + (-other)

    def __rsub__(self, other):
        return (-self) + other

    def __mul__(self, other):
        try:
            other = self._coerce(other)
        except NotPolynomialError:
            return NotImplemented
        if self.den is None and other.den is None:
            return self.ring._new(self.raw * other.raw)
        return PolyElement(self.ring, self.raw * other.raw, _den(self) * _den(other))

    __rmul__ = __mul__

    def __pow__(self, k):
        if not isinstance(k, Integral) or k < 0:
            raise ValueError(f"power {k!r}: only non-negative integer powers of polynomials")
        if self.den is None:
            return self.ring._new(self.raw ** int(k))
        return PolyElement(self.ring, self.raw ** int(k), self.den ** int(k))

    def __truediv__(self, other):
        """Exact division (a unit of the domain, a parameter polynomial in ℚ(u), or an exact quotient)."""
        other = self._coerce(other)
        if other.raw.is_zero():
            raise ZeroDivisionError("division by the zero polynomial")
        if self.ring.kind == "QQ(u)" and other.is_coefficient():
            return PolyElement(self.ring, self.raw * _den(other), _den(self) * other.raw)
        return self.exquo(other)

    def __rtruediv__(self, other):
        return self._coerce(other) / self

    def exquo(self, other):
        """The exact quotient ``self / other``; :class:`ExactDivisionError` when it is not exact."""
        other = self._coerce(other)
        if other.raw.is_zero():
            raise ZeroDivisionError("division by the zero polynomial")
        q, r = divmod(self.raw, other.raw)
        if not r.is_zero():
            raise ExactDivisionError(f"{other} does not divide {self} in {self.ring!r}")
        if self.den is None and other.den is None:
            return self.ring._new(q)
        return PolyElement(self.ring, q * _den(other), _den(self))

    def divmod(self, other):
        """Multivariate division by one polynomial: ``self = q·other + r``, no term of r divisible by
        the leading term of `other` (fields only; a ring with parameters is divided over ℤ[x, u])."""
        other = self._coerce(other)
        if self.ring.kind == "ZZ":
            raise RingError("divmod needs a field domain (QQ or GF(p)); use prem over ZZ")
        q, r = divmod(self.raw, other.raw)
        return self.ring._new(q), self.ring._new(r)

    # structure ---------------------------------------------------------------------------------------
    def is_zero(self):
        return self.raw.is_zero()

    def is_coefficient(self):
        """True for an element of the coefficient domain (free of the variables)."""
        degs = self.raw.degrees()
        return not any(degs[: self.ring.nvars])

    def degree(self, var=None):
        """Degree in one variable, or the total degree in the variables (−1 for zero)."""
        if self.raw.is_zero():
            return -1
        if var is not None:
            return int(self.raw.degrees()[self.ring.index(var)])
        if self.ring.kind != "QQ(u)":
            return int(self.raw.total_degree())
        n = self.ring.nvars
        return max(sum(m[:n]) for m in self.raw.monoms())

    def degrees(self):
        return tuple(int(d) for d in self.raw.degrees()[: self.ring.nvars])

    def variables(self):
        """The variables the polynomial depends on (names, in the ring's order)."""
        return [n for n, d in zip(self.ring.names, self.raw.degrees(), strict=False) if d > 0]

    def main_variable(self):
        """Index of the *last* variable of the ring the polynomial depends on (the class − 1 in Wu's
        sense for the order "first constructed first"), or −1 for a constant."""
        degs = self.raw.degrees()
        for i in range(self.ring.nvars - 1, -1, -1):
            if degs[i] > 0:
                return i
        return -1

    def coefficient(self, var, k):
        """The coefficient of ``var**k`` (a polynomial in the other variables)."""
        i = self.ring.index(var)
        return PolyElement(self.ring, coefficient_raw(self.raw, i, k), self.den)

    def leading_coefficient(self, var):
        """The coefficient of the highest power of `var` (the *initial* for Wu's method)."""
        i = self.ring.index(var)
        return PolyElement(self.ring, coefficient_raw(self.raw, i, self.raw.degrees()[i]), self.den)

    def __len__(self):
        return len(self.raw)

    def terms(self):
        return list(self.raw.terms())

    # algebra -----------------------------------------------------------------------------------------
    def prem(self, other, var):
        """Pseudo-remainder in `var` (Bondyfalat 2000, III Prop.-Def. 6, as SymPy's ``prem``):
        ``lc(g)^(deg f − deg g + 1) · f = q·g + r`` with ``deg_var r < deg_var g``."""
        other = self._coerce(other)
        i = self.ring.index(var)
        return self.ring._new(prem_raw(self.raw, other.raw, i))

    def gcd(self, other):
        """Greatest common divisor (monic over ℚ and 𝔽ₚ, primitive over ℤ and ℚ(u))."""
        other = self._coerce(other)
        g = self.raw.gcd(other.raw)
        if self.ring.kind == "QQ(u)":
            g = _drop_units(self.ring, g)
        return self.ring._new(g)

    def content(self):
        """Content: the integer gcd of the coefficients (ℤ), or over ℚ(u) the gcd in ℤ[u] of the
        coefficients of the x-monomials (with the denominator: an element of ℚ(u))."""
        if self.ring.kind == "QQ(u)":
            return PolyElement(self.ring, content_in_params(self.ring, self.raw), self.den)
        if self.ring.kind == "ZZ":
            return self.ring.constant(int(self.raw.content()))
        lc = self.raw.leading_coefficient() if not self.raw.is_zero() else 1
        return self.ring.constant(lc if self.ring.kind == "QQ" else int(lc))

    def primitive(self):
        """``(content, primitive part)`` with ``self == content * part``."""
        c = self.content()
        if c.raw.is_zero():
            return c, self
        return c, self.ring._new(exquo_raw(self.raw, c.raw))

    def factor(self):
        """Irreducible factors: ``(unit, [(factor, multiplicity), ...])``.

        Over ℚ(u)[x] the factors are those of the numerator over ℤ[x, u] that contain a variable x;
        the unit collects the rest (Gauss's lemma).
        """
        unit, factors = self.raw.factor()
        R = self.ring
        if R.kind != "QQ(u)":
            return R.constant(unit if R.kind != "GF" else int(unit)), [
                (R._new(f), int(e)) for f, e in factors
            ]
        u = R.ctx.constant(int(unit))
        keep = []
        for f, e in factors:
            if any(f.degrees()[: R.nvars]):
                keep.append((R._new(f), int(e)))
            else:
                u = u * f ** int(e)
        return PolyElement(R, u, self.den), keep

    def resultant(self, other, var):
        other = self._coerce(other)
        return self.ring._new(self.raw.resultant(other.raw, self.ring.names[self.ring.index(var)]))

    def discriminant(self, var):
        """Discriminant in `var` (FLINT's; 0 for a polynomial free of `var`, as SymPy)."""
        i = self.ring.index(var)
        if self.raw.is_zero() or self.raw.degrees()[i] < 1:
            return self.ring.zero
        return self.ring._new(self.raw.discriminant(self.ring.names[i]))

    def diff(self, var):
        return PolyElement(self.ring, self.raw.derivative(self.ring.index(var)), self.den)

    def subs(self, values):
        """Substitute numbers of the domain for variables: ``{var: number}`` (over ℚ(u) rational functions
        of the parameters too); a polynomial in the others."""
        R = self.ring
        raw, den = self.raw, _den(self)
        for k, v in values.items():
            i, v = R.index(k), R.number(v)
            if R.kind != "QQ(u)":
                raw = raw.subs({R.names[i]: v})
            elif v.den is None and v.raw.is_constant():
                raw = raw.subs({R.names[i]: int(v.raw.leading_coefficient()) if len(v.raw) else 0})
            elif not raw.is_zero():  # ℚ(u): homogenise, x = a/b gives Σ c_j a^j b^(d−j) / b^d
                a, b = v.raw, _den(v)
                parts = split_by_degree(raw, i)
                d = max(parts)
                raw = sum((c * a**j * b ** (d - j) for j, c in parts.items()), R.ctx.from_dict({}))
                den = den * b**d
        # only a ring with parameters keeps a denominator (over GF(p) a fraction is not normalised)
        return PolyElement(R, raw, den if R.kind == "QQ(u)" else None)

    def compose(self, values):
        """Substitute polynomials for variables: ``{var: element}`` (the others unchanged)."""
        R = self.ring
        gens = list(R.ctx.gens())
        for k, v in values.items():
            v = self._coerce(v)
            if v.den is not None:
                raise RingError("compose with a fraction: multiply out the denominator first")
            gens[R.index(k)] = v.raw
        return PolyElement(R, self.raw.compose(*gens), self.den)


def _den(e):
    return e.den if e.den is not None else e.ring.ctx.constant(1)


def _same(a, b):
    if a is None or b is None:
        return a is None and b is None
    return a == b


__all__ = [
    "ExactDivisionError",
    "NotPolynomialError",
    "ORDERS",
    "PolyElement",
    "PolyRing",
    "RingError",
    "UnknownVariableError",
    "coefficient_raw",
    "content_in_params",
    "exquo_raw",
    "prem_raw",
    "split_by_degree",
]
