"""The number contexts of the exact engine's rings: ℤ, ℚ, 𝔽ₚ on python-flint, and ℚ(u₁…uₖ).

The FLINT rings of :mod:`symnum.polys.ring` have their coefficient domains' contexts (re-exported by
:mod:`symnum.numbers`): :data:`ZZ`, :data:`QQ` and :func:`GF` (``fmpz``, ``fmpq``, ``nmod`` and their
matrices): exact conversion that refuses what lies outside the domain, square roots of squares only,
FLINT's linear solves; ``eig`` refused (eigenvalues are algebraic numbers). :func:`domain_context` names
them as the rings do, :func:`domain_of` tells the domain of a FLINT number.

A ring with parameters u has the field of rational functions ℚ(u) as coefficients, and
:class:`RationalFunctionField` as its context (``PolyRing(..., params=...).number_context``): its numbers
are the ring's elements free of the variables, kept as a numerator over a denominator in ℤ[u] with no
common factor (FLINT's gcd), and its linear solve is Bareiss's fraction-free elimination in ℤ[u] (there
are no FLINT matrices over ℚ(u)).

Examples
--------
>>> from fractions import Fraction
>>> ZZ.convert(6), QQ.convert(Fraction(1, 3)), GF(7).convert(Fraction(1, 2)), domain_of(flint.fmpq(1, 2))
(6, 1/3, 4, QQ)
"""

import functools
import numbers
from fractions import Fraction

import flint
import sympy
from flint.utils.flint_exceptions import DomainError as _FlintDomainError

from symnum._numbers_base import NumberContext

__all__ = ["GF", "QQ", "ZZ", "FlintDomain", "IntegerRing", "PrimeField", "RationalField",
           "RationalFunctionField", "as_fraction", "domain_context", "domain_of"]  # fmt: skip


def as_fraction(x):
    """`x` as a ``Fraction``: ints, Fractions, SymPy and FLINT rationals; ``TypeError`` for anything else
    (floats included: a FLINT domain holds exact numbers only).

    Examples
    --------
    >>> as_fraction(sympy.Rational(-2, 6)), as_fraction(flint.fmpz(3))
    (Fraction(-1, 3), Fraction(3, 1))
    """
    if isinstance(x, sympy.Basic):
        if not x.is_Rational:
            raise TypeError(f"{x} is not a rational number")
        return Fraction(int(x.p), int(x.q))
    if isinstance(x, flint.fmpq):
        return Fraction(int(x.p), int(x.q))
    if isinstance(x, (flint.fmpz, flint.nmod, flint.fmpz_mod)):
        return Fraction(int(x))
    if isinstance(x, bool) or not isinstance(x, numbers.Rational):
        raise TypeError(f"{x!r} is not an exact rational number")
    return Fraction(x)


class FlintDomain(NumberContext):
    """The exact coefficient domains of symnum's FLINT rings (:mod:`symnum.polys.ring`): ℤ, ℚ and 𝔽ₚ, their
    numbers python-flint's ``fmpz``, ``fmpq``, ``nmod`` and their matrices ``fmpz_mat``, ``fmpq_mat``,
    ``nmod_mat``.

    What exists over the domain and nothing else: exact conversion (a number outside the domain is refused,
    not rounded), exact square roots (of squares only), linear solves by FLINT. The elementary functions
    and eigenvalues leave the domain (the eigenvalues of a rational matrix are algebraic numbers): for them
    :meth:`eig` says to use :data:`EXACT` or :data:`FLOAT`, and ``cos`` & co. are not defined.
    """

    exact = True
    tol = 0

    def is_zero(self, x, scale=1, anywhere=False):
        """True when `x` is 0 (exactly; `scale` and `anywhere` do not apply)."""
        return x == 0

    def size(self, x):
        return x

    def sqrt(self, x):
        """The square root of `x` in the domain; ``ValueError`` when `x` is not a square there."""
        try:
            return self.convert(x).sqrt()
        except _FlintDomainError:
            raise ValueError(f"sqrt: {x} is not a square in {self!r}") from None

    def eig(self, a):
        raise ValueError(
            f"eig: the eigenvalues of a matrix over {self!r} are algebraic numbers, not elements of "
            f"{self!r}; use EXACT.eig (closed form) or FLOAT.eig"
        )

    def _matrix(self, *args):
        return self._matrix_type(*args)

    def matrix(self, rows):
        """`rows` (a list of rows, or a FLINT matrix) as a matrix of the domain."""
        if isinstance(rows, self._matrix_type):
            return rows
        return self._matrix([[self.convert(v) for v in r] for r in rows])

    def zeros(self, rows, cols):
        return self._matrix(rows, cols)

    def solve(self, a, b):
        """``a⁻¹ b`` by FLINT (``ZeroDivisionError`` when `a` is singular); `a`, `b` matrices or lists of
        rows."""
        return self.matrix(a).solve(self.matrix(b))


class IntegerRing(FlintDomain):
    """ℤ (``fmpz``); a linear solve is over ℚ, the fraction field (``fmpz_mat.solve``: an ``fmpq_mat``).

    Examples
    --------
    >>> ZZ.convert(sympy.Integer(6)), ZZ.sqrt(49), ZZ.solve([[2, 0], [0, 4]], [[1], [1]]).entries()
    (6, 7, [1/2, 1/4])
    >>> ZZ.convert(Fraction(1, 2))
    Traceback (most recent call last):
    ...
    ValueError: 1/2 is not an integer (domain ZZ)
    """

    name = "ZZ"
    _matrix_type = flint.fmpz_mat

    def convert(self, x):
        c = as_fraction(x)
        if c.denominator != 1:
            raise ValueError(f"{c} is not an integer (domain ZZ)")
        return flint.fmpz(c.numerator)


class RationalField(FlintDomain):
    """ℚ (``fmpq``).

    Examples
    --------
    >>> QQ.convert(Fraction(1, 2)), QQ.sqrt(Fraction(4, 9)), QQ.solve([[2, 1], [1, 1]], [[1], [0]])
    (1/2, 2/3, [ 1]
    [-1])
    >>> QQ.sqrt(2)
    Traceback (most recent call last):
    ...
    ValueError: sqrt: 2 is not a square in QQ
    """

    name = "QQ"
    _matrix_type = flint.fmpq_mat

    def convert(self, x):
        c = as_fraction(x)
        return flint.fmpq(c.numerator, c.denominator)


class PrimeField(FlintDomain):
    """𝔽ₚ, the integers modulo a prime ``p`` (``nmod``); not ordered (no :meth:`size`).

    Examples
    --------
    >>> F = GF(7)
    >>> F, F.convert(Fraction(1, 2)), F.sqrt(2), F.solve([[2, 0], [0, 4]], [[1], [1]]).entries()
    (GF(7), 4, 3, [4, 2])
    """

    _matrix_type = flint.nmod_mat

    def __init__(self, p):
        if not isinstance(p, numbers.Integral) or not 2 <= p < 2**63 or not flint.fmpz(p).is_prime():
            raise ValueError(f"GF(p) needs a prime p < 2**63, not {p!r}")
        self.modulus = int(p)
        self.name = f"GF({self.modulus})"

    def __eq__(self, other):
        return isinstance(other, PrimeField) and other.modulus == self.modulus

    def __hash__(self):
        return hash(("GF", self.modulus))

    def convert(self, x):
        if isinstance(x, (flint.nmod, flint.fmpz_mod)) and domain_of(x) != self:
            raise ValueError(f"{x} is a number of {domain_of(x)!r}, not of {self!r}")
        c = as_fraction(x)
        if c.denominator % self.modulus == 0:
            raise ZeroDivisionError(f"{c}: the denominator vanishes in GF({self.modulus})")
        return flint.nmod(c.numerator, self.modulus) / c.denominator

    def size(self, x):
        raise ValueError(f"{self!r} is not ordered: its numbers have no size")

    def _matrix(self, *args):
        return flint.nmod_mat(*args, self.modulus)


ZZ, QQ = IntegerRing(), RationalField()


@functools.cache
def GF(p):  # noqa: N802 (the domain's name, as SymPy's GF)
    """The prime field 𝔽ₚ's context (one per p)."""
    return PrimeField(p)


def domain_context(kind, modulus=None):
    """The context of a FLINT ring's coefficient domain: ``"ZZ"``, ``"QQ"`` or ``"GF"`` with its `modulus`.

    Examples
    --------
    >>> domain_context("QQ"), domain_context("GF", 7)
    (QQ, GF(7))
    """
    if kind == "GF":
        return GF(modulus)
    try:
        return {"ZZ": ZZ, "QQ": QQ}[kind]
    except KeyError:
        raise ValueError(f"kind must be 'ZZ', 'QQ' or 'GF' (with a modulus), got {kind!r}") from None


_RATIONALS = (numbers.Rational, sympy.Rational, flint.fmpz, flint.fmpq)


def domain_of(x):
    """The domain's context of a FLINT number: ``fmpz`` ZZ, ``fmpq`` QQ, ``nmod`` and ``fmpz_mod`` GF(p)
    (``ValueError`` for a modulus that is not a prime < 2⁶³); None for anything else.

    Examples
    --------
    >>> domain_of(flint.fmpz(2)), domain_of(flint.nmod(3, 7)), domain_of(2)
    (ZZ, GF(7), None)
    """
    if isinstance(x, flint.fmpz):
        return ZZ
    if isinstance(x, flint.fmpq):
        return QQ
    if isinstance(x, flint.nmod):
        return GF(int(x.modulus()))
    if isinstance(x, flint.fmpz_mod):
        return GF(int(x * 0 - 1) + 1)  # −1 is p − 1 (python-flint 0.9 exposes no fmpz_mod's modulus)
    return None


class RationalFunctionField(FlintDomain):
    """ℚ(u₁…uₖ), the coefficients of a :class:`~symnum.polys.ring.PolyRing` with parameters u.

    Its numbers are the ring's elements free of the variables (``PolyElement``, a numerator over a
    denominator in ℤ[u] with no common factor), so that they multiply the ring's polynomials as they are.
    Exact: ``tol`` is 0, a zero is a zero; a square root only of a square (of ``n/d`` in lowest terms:
    ``sqrt(n·d)/d``, a square in ℤ[u] exactly when in ℚ(u), by Gauss's lemma); matrices are lists of rows
    and :meth:`solve` is fraction-free elimination in ℤ[u]; ``eig``, ``size`` refused (the eigenvalues are
    algebraic functions of u; ℚ(u) is not ordered).

    Parameters
    ----------
    ring : symnum.polys.ring.PolyRing
        A ring with parameters; the context is its :attr:`~symnum.polys.ring.PolyRing.number_context`.

    Examples
    --------
    >>> import sympy
    >>> from symnum.polys.ring import PolyRing
    >>> u, v = sympy.symbols("u v")
    >>> K = PolyRing(["x"], params=[u, v]).number_context
    >>> K, K.convert(sympy.Rational(1, 2)), K.convert((u**2 - v**2) / (u + v)), K.tol
    (QQ(u, v), 1/2, u - v, 0)
    >>> K.sqrt((u**2 + 2 * u * v + v**2) / (4 * v**2)), K.is_zero(u / v - u**2 / (u * v))
    ((u + v)/(2*v), True)
    >>> [[w.to_sympy() for w in row] for row in K.solve([[u, 1], [1, v]], [[1], [0]])]
    [[v/(u*v - 1)], [-1/(u*v - 1)]]
    >>> K.sqrt(u)
    Traceback (most recent call last):
    ...
    ValueError: sqrt: u is not a square in QQ(u, v)
    """

    def __init__(self, ring):
        if not ring.param_names:
            raise ValueError(
                f"RationalFunctionField: {ring!r} has no parameters (its domain is {ring.domain})"
            )
        self.ring, self.name = ring, ring.domain

    def __repr__(self):
        return self.name

    def __eq__(self, other):
        return isinstance(other, RationalFunctionField) and other.ring == self.ring

    def __hash__(self):
        return hash(("QQ(u)", self.ring))

    def convert(self, x):
        """`x` as an element of ℚ(u): rationals (ints, ``Fraction``, SymPy and FLINT), SymPy rational
        functions of the parameters, elements of polynomial rings free of the variables, and elements of a
        ``FracField`` over the parameters; ``TypeError`` for floats & co., ``ValueError`` for an element
        that has the ring's variables."""
        R = self.ring
        if isinstance(x, _RATIONALS) and not isinstance(x, bool):  # first: the ring's constants come here
            c = as_fraction(x)
            den = None if c.denominator == 1 else R.ctx.constant(c.denominator)
            return R._new(R.ctx.constant(c.numerator), den)
        if isinstance(x, sympy.Basic):
            x = R.from_sympy(x)
        elif hasattr(x, "field") and hasattr(x, "numer"):  # an element of a FracField over (some of) u
            x = R(x.numer) / R(x.denom)
        elif hasattr(x, "ring"):  # an element of a polynomial ring (this one or one that fits in it)
            x = R(x)
        else:
            raise TypeError(
                f"{x!r} is not an exact rational number, nor a rational function of the parameters"
            )
        if not x.is_coefficient():
            raise ValueError(
                f"{x} is not in {self!r}: it has the variables {', '.join(map(str, x.variables()))}"
            )
        return x

    def sqrt(self, x):
        """The square root of `x` in ℚ(u); ``ValueError`` when `x` is not a square there."""
        e = self.convert(x)
        try:
            root = (e.raw if e.den is None else e.raw * e.den).sqrt()
        except _FlintDomainError:
            raise ValueError(f"sqrt: {x} is not a square in {self!r}") from None
        return self.ring._new(root, e.den)

    def size(self, x):
        raise ValueError(f"{self!r} is not ordered: its numbers have no size")

    def eig(self, a):
        raise ValueError(
            f"eig: the eigenvalues of a matrix over {self!r} are algebraic functions of the parameters, not "
            f"elements of {self!r}; use EXACT.eig on the SymPy matrix (closed form) or FLOAT.eig at given "
            "parameter values"
        )

    def matrix(self, rows):
        """`rows` (a list of rows) as a list of rows of elements of ℚ(u)."""
        return [[self.convert(v) for v in r] for r in rows]

    def zeros(self, rows, cols):
        return [[self.ring.zero for _ in range(cols)] for _ in range(rows)]

    def solve(self, a, b):
        """``a⁻¹ b`` for a square `a` (lists of rows), by Bareiss's fraction-free elimination in ℤ[u].

        Each row of ``[a | b]`` is first multiplied by the lcm of its denominators (the same solution);
        elimination then divides each 2×2 determinant exactly by the previous pivot, so the entries stay
        polynomials of the size of minors, and the last pivot is ``det``. Back substitution solves for
        ``det · x``, a polynomial vector (``adj(a) · b``), by exact divisions; the solution is ``X / det``
        in lowest terms. ``ZeroDivisionError`` when `a` is singular.
        """
        a, b = self.matrix(a), self.matrix(b)
        n = len(a)
        if any(len(r) != n for r in a) or len(b) != n or len({len(r) for r in b}) > 1:
            shapes = f"a is {n}×{sorted({len(r) for r in a})}, b has {len(b)} rows"
            raise ValueError(f"solve: a must be square and b have as many rows ({shapes})")
        if n == 0:
            return []
        m = [self._polynomial_row(ra + rb) for ra, rb in zip(a, b, strict=True)]
        det = self._bareiss(m, n)
        k = len(m[0]) - n
        xs = [[None] * k for _ in range(n)]
        for i in reversed(range(n)):
            for c in range(k):
                s = det * m[i][n + c]
                for j in range(i + 1, n):
                    s -= m[i][j] * xs[j][c]
                xs[i][c] = s / m[i][i]  # exact: det · x is a polynomial
        return [[self.ring._new(v, det) for v in row] for row in xs]

    def _polynomial_row(self, row):
        """The numerators of `row` over the lcm of its denominators (raw polynomials in ℤ[u])."""
        one = self.ring.ctx.constant(1)
        lcm = one
        for e in row:
            if e.den is not None:
                lcm = lcm * e.den / lcm.gcd(e.den)
        return [e.raw * (lcm if e.den is None else lcm / e.den) for e in row]

    @staticmethod
    def _bareiss(m, n):
        """Bareiss's elimination on the rows `m` (in place, first nonzero pivot of each column); the last
        pivot, ``±det``."""
        prev = pivot = None
        for k in range(n):
            p = next((i for i in range(k, n) if not m[i][k].is_zero()), None)
            if p is None:
                raise ZeroDivisionError(f"solve: the matrix is singular over QQ(u) (column {k})")
            m[k], m[p] = m[p], m[k]
            pivot = m[k][k]
            for i in range(k + 1, n):
                f = m[i][k]
                row = m[i]
                for j in range(k + 1, len(row)):
                    row[j] = pivot * row[j] - f * m[k][j]
                    if prev is not None:
                        row[j] = row[j] / prev  # exact (Sylvester's identity)
            prev = pivot  # the entries under it are not read again: left as they are
        return pivot
