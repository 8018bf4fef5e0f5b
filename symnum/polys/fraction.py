"""Rational functions over the exact engine: a numerator and a denominator kept coprime by FLINT's gcd.

The area method's quantities, the coordinates of constructed points and the coefficients of ℚ(u) are
quotients of polynomials; :class:`FracField` holds them over a :class:`~symnum.polys.ring.PolyRing`
(ℤ or ℚ coefficients, or 𝔽ₚ), simplified after every operation by one multivariate gcd — what SymPy's
``together``/``cancel`` do on expression trees, here on FLINT's sparse polynomials.

Examples
--------
>>> import sympy
>>> a, b = sympy.symbols("a b")
>>> K = FracField([a, b])
>>> f = K.from_sympy(1 / (a - b) - 1 / (a + b))
>>> f
2*b/(a**2 - b**2)
>>> f * K.from_sympy(a**2 - b**2) == K.from_sympy(2 * b)
True
>>> f.to_sympy()
2*b/(a**2 - b**2)
"""

from numbers import Integral

import sympy

from .convert import MemoConverter
from .ring import NotPolynomialError, PolyElement, PolyRing, RingError, UnknownVariableError


class FracField:
    """The field of fractions of a polynomial ring over ℤ, ℚ or 𝔽ₚ (named variables, fixed order).

    Parameters
    ----------
    gens, domain, order
        As for :class:`~symnum.polys.ring.PolyRing`; ``ZZ`` and ``QQ`` give the same field ℚ(gens)
        (``ZZ`` keeps integer numerators and denominators, usually faster).
    """

    def __init__(self, gens, domain="ZZ", order="lex"):
        self.ring = gens if isinstance(gens, PolyRing) else PolyRing(gens, domain, order)
        if self.ring.param_names:
            raise ValueError("a fraction field over a ring with parameters: use the parameters as variables")

    def __eq__(self, other):
        return isinstance(other, FracField) and other.ring == self.ring

    def __hash__(self):
        return hash(("frac", self.ring))

    def __repr__(self):
        R = self.ring
        return f"FracField({', '.join(R.names)}; {R.domain})"

    @property
    def gens(self):
        return tuple(self.new(g) for g in self.ring.gens)

    @property
    def zero(self):
        return self.new(self.ring.zero)

    @property
    def one(self):
        return self.new(self.ring.one)

    def new(self, num, den=None):
        """``num / den`` from ring elements (or anything the ring converts), simplified."""
        num = num if isinstance(num, PolyElement) and num.ring == self.ring else self.ring(num)
        den = self.ring.one if den is None else den
        den = den if isinstance(den, PolyElement) and den.ring == self.ring else self.ring(den)
        return FracElement(self, num.raw, den.raw)

    def __call__(self, value):
        if isinstance(value, FracElement):
            if value.field != self:
                raise RingError(f"cannot convert an element of {value.field!r} to {self!r}")
            return value
        if isinstance(value, sympy.Basic):
            return self.from_sympy(value)
        return self.new(value)

    def from_sympy(self, expr):
        """A SymPy rational expression in the field's symbols (walked once, no ``together``)."""
        return _Converter(self).convert(expr)


class _Converter(MemoConverter):
    """SymPy tree → element of a :class:`FracField`."""

    def __init__(self, field):
        super().__init__()
        self.field = field
        self.gens = dict(zip(field.ring.symbols, field.gens, strict=True))

    def _convert(self, e):
        K = self.field
        if not isinstance(e, sympy.Basic):
            return K.new(e)
        if e.is_Symbol:
            if e in self.gens:
                return self.gens[e]
            raise UnknownVariableError(f"{e} is not a variable of {K!r}")
        if e.is_Rational:
            return K.new(K.ring.one * e.p, K.ring.one * e.q)
        if e.is_Add or e.is_Mul:
            parts = [self.convert(a) for a in e.args]
            out = parts[0]
            for p in parts[1:]:
                out = out + p if e.is_Add else out * p
            return out
        if e.is_Pow and e.exp.is_Integer:
            return self.convert(e.base) ** int(e.exp)
        if e.is_Float:
            raise NotPolynomialError(f"float {e} in an exact field: give it as a Rational")
        raise NotPolynomialError(f"{e} is not a rational function over {K.ring.domain}")


class FracElement:
    """``num / den`` with FLINT polynomials, coprime, the denominator normalised (positive leading
    coefficient over ℤ, monic over a field)."""

    __slots__ = ("field", "num", "den")

    def __init__(self, field, num, den):
        if den.is_zero():
            raise ZeroDivisionError("fraction with a zero denominator")
        self.field = field
        if num.is_zero():
            self.num, self.den = num, field.ring.ctx.constant(1)
            return
        if not den.is_one():
            g = num.gcd(den)
            if not g.is_one():
                num, den = _exquo(num, g), _exquo(den, g)
            lc = den.leading_coefficient()
            if field.ring.kind == "ZZ":
                if lc < 0:
                    num, den = -num, -den
            elif lc != 1:
                num, den = num * (1 / lc), den * (1 / lc)
        self.num, self.den = num, den

    # access ------------------------------------------------------------------------------------------
    @property
    def numer(self):
        return self.field.ring._new(self.num)

    @property
    def denom(self):
        return self.field.ring._new(self.den)

    def is_zero(self):
        return self.num.is_zero()

    def is_polynomial(self):
        return self.den.is_one()

    def to_sympy(self):
        num, den = self.numer.to_sympy(), self.denom.to_sympy()
        return num if self.den.is_one() else num / den

    def __str__(self):
        num, den = str(self.numer), str(self.denom)
        if self.den.is_one():
            return num
        if len(self.num) > 1:
            num = f"({num})"
        product = len(self.den) > 1 or "*" in den.replace("**", "")  # a/(2*b), not a/2*b = a·b/2
        return f"{num}/({den})" if product else f"{num}/{den}"

    __repr__ = __str__

    # arithmetic --------------------------------------------------------------------------------------
    def _coerce(self, other):
        if isinstance(other, FracElement):
            if other.field != self.field:
                raise RingError(f"cannot combine elements of {self.field!r} and {other.field!r}")
            return other
        if isinstance(other, PolyElement):
            return self.field.new(other)
        return self.field(other)

    def __eq__(self, other):
        try:
            other = self._coerce(other)
        except (RingError, NotPolynomialError, UnknownVariableError, TypeError):
            return False
        return self.num == other.num and self.den == other.den

    def __hash__(self):
        return hash((str(self.num), str(self.den)))

    def __bool__(self):
        return not self.num.is_zero()

    def __neg__(self):
        return FracElement(self.field, -self.num, self.den)

    def __add__(self, other):
        other = self._coerce(other)
        if self.den == other.den:
            return FracElement(self.field, self.num + other.num, self.den)
        if self.den.is_one():
            return FracElement(self.field, self.num * other.den + other.num, other.den)
        if other.den.is_one():
            return FracElement(self.field, self.num + other.num * self.den, self.den)
        g = self.den.gcd(other.den)  # add over the lcm of the denominators: smaller numerators
        a, b = _exquo(self.den, g), _exquo(other.den, g)
        return FracElement(self.field, self.num * b + other.num * a, a * other.den)

    __radd__ = __add__

    def __sub__(self, other):
        return self + (-self._coerce(other))

    def __rsub__(self, other):
        return self._coerce(other) - self

    def __mul__(self, other):
        other = self._coerce(other)
        if self.den.is_one() and other.den.is_one():
            return FracElement(self.field, self.num * other.num, self.den)
        # cross-cancel first: gcd(a, d) and gcd(c, b) keep the products small
        g1, g2 = self.num.gcd(other.den), other.num.gcd(self.den)
        num = _exquo(self.num, g1) * _exquo(other.num, g2)
        den = _exquo(self.den, g2) * _exquo(other.den, g1)
        return FracElement(self.field, num, den)

    __rmul__ = __mul__

    def __truediv__(self, other):
        other = self._coerce(other)
        if other.num.is_zero():
            raise ZeroDivisionError("division by the zero rational function")
        return self * FracElement(self.field, other.den, other.num)

    def __rtruediv__(self, other):
        return self._coerce(other) / self

    def __pow__(self, k):
        if not isinstance(k, Integral):
            raise ValueError(f"power {k!r}: only integer powers of rational functions")
        if k < 0:
            if self.num.is_zero():
                raise ZeroDivisionError("negative power of zero")
            return FracElement(self.field, self.den ** int(-k), self.num ** int(-k))
        return FracElement(self.field, self.num ** int(k), self.den ** int(k))


def _exquo(f, g):
    q, r = divmod(f, g)
    if not r.is_zero():
        raise ArithmeticError(f"{g} does not divide {f}")
    return q


__all__ = ["FracElement", "FracField"]
