"""Number contexts: one algorithm, written once, run on exact, float64 or mpmath numbers.

As mpmath's contexts (``mp``, ``fp``, ``iv``) give one API over several number systems, and as SymPy's
``polys`` pass the domain ``K`` explicitly, an algorithm of symnum takes its coefficients' arithmetic from a
context ``ctx`` passed to it: :data:`EXACT` (SymPy rationals and algebraic numbers), :data:`SYMBOLIC` (SymPy
expressions in parameters: exact arithmetic, kept unevaluated), :data:`FLOAT` (float64, numpy arrays of a
batch) and :data:`MPMATH` (mpmath at the current ``mp.dps``; ``MPMath(dps=50)`` at a fixed one). The
number type is decided once, at the edge (:func:`context_of` on the input's coefficients, :func:`context` on
a ``kind=`` argument), not by a second copy of the algorithm (DESIGN.md, "Three backends, one algorithm").

What the three former mechanisms needed in common (issue 18, item 4), and so what a context has:

- ``symnum.polys._core`` (its ``KINDS``: the number system of a polynomial system's coefficients, and the
  Macaulay/Sylvester/Bézout matrices assembled from them): tell the kind from the coefficients
  (:func:`context_of`), **convert** a coefficient to the kind (``convert``), build a matrix of it
  (``zeros``), and, in ``symnum.polys._linalg``, **solve** a linear system with the matrix type of the kind
  (exact LU over QQ, mpmath LU, dense or sparse LU: ``solve``, chosen by :func:`matrix_context`).
- ``symnum.algebra.multivector`` (coefficients that follow the widest operand): the kind of a multivector's
  coefficients (:func:`context_of`), conversion of exact numbers to float or mpmath (``convert``), a zero
  test relative to a scale (``is_zero(x, scale)``; its contexts ``Exact(simplify=sympy.expand,
  int_roots=True)``, ``Float(tol=1e-9)``, ``MPMath(tol=1e-9)``) and a square root that keeps exact data
  exact (``sqrt``).
- ``symnum.rotations.logexp`` (the rotor exponential and logarithm, Richard 2011 Prop. 3): a zero test with
  a tolerance (``is_zero``, ``tol``), ordering of real values (``size``, ``negative``), the elementary
  functions (``sqrt``, ``cos``, ``sin``, ``acos``, ``atan2``, ``pi``), simplification of exact results
  (``tidy``) and the eigenvalues of a symmetric matrix with their multiplicities (``eig``).

The FLINT rings of the exact engine (:mod:`symnum.polys.ring`) have their coefficient domains' contexts
:data:`ZZ`, :data:`QQ` and :func:`GF` (``fmpz``, ``fmpq``, ``nmod`` and their matrices), and a ring with
parameters the field ℚ(u)'s (:class:`RationalFunctionField`): exact conversion that refuses what lies
outside the domain, square roots of squares only, FLINT's linear solves (fraction-free elimination in ℤ[u]
over ℚ(u)); ``eig`` refused (eigenvalues are algebraic). They live in :mod:`symnum.numbers_flint`, and are
importable from here; :func:`domain_context` names them as the rings do, and :func:`context_of` tells them
from FLINT numbers.

Tolerances: ``FLOAT.tol = 1e-8`` and ``MPMath.tol = 10^(−dps/2)``, about the square root of the unit
roundoff. Two numeric eigenvalues closer than ``tol`` are taken as one: the error is then ``O(gap)``, and
``eps/gap`` otherwise, which balance at ``gap ≈ sqrt(eps)`` (``symnum.rotations.logexp``'s analysis).
Exact contexts have ``tol = 0``.

Examples
--------
>>> import sympy
>>> from symnum.numbers import EXACT, FLOAT, MPMATH, context_of
>>> context_of([1, sympy.Rational(1, 3)]), context_of([1, 0.5]), context_of([1, MPMATH.convert(2)])
(EXACT, FLOAT, MPMATH)
>>> [ctx.sqrt(ctx.convert(2)) for ctx in (EXACT, FLOAT)]
[sqrt(2), np.float64(1.4142135623730951)]
>>> EXACT.is_zero(sympy.sqrt(8) - 2 * sympy.sqrt(2)), FLOAT.is_zero(1e-12), FLOAT.is_zero(1e-3)
(True, True, False)
"""

import contextlib
import math
from fractions import Fraction

import flint
import mpmath
import numpy as np
import sympy
from sympy.polys.matrices import DomainMatrix

from symnum._numbers_base import NumberContext
from symnum._sympy import as_sympy
from symnum.numbers_flint import (
    GF,
    QQ,
    ZZ,
    FlintDomain,
    IntegerRing,
    PrimeField,
    RationalField,
    RationalFunctionField,
    as_fraction,
    domain_context,
    domain_of,
)

__all__ = ["EXACT", "FLOAT", "MPMATH", "SYMBOLIC", "GF", "QQ", "ZZ", "Exact", "Float", "FlintDomain",
           "IntegerRing", "MPMath", "NumberContext", "PrimeField", "RationalField",
           "RationalFunctionField", "as_fraction", "context", "context_of", "domain_context", "domain_of",
           "matrix_context"]  # fmt: skip

_MPNUMBER = mpmath.ctx_mp_python.mpnumeric


class Exact(NumberContext):
    """SymPy numbers: rationals, and the algebraic numbers (radicals) that exact data lead to.

    Parameters
    ----------
    simplify : callable, default sympy.simplify
        What brings an expression to 0 when it is zero (:meth:`is_zero`); ``sympy.expand`` decides it for
        polynomials in symbols and radicals, as the multivector algebra needs, at a fraction of the cost.
    int_roots : bool, default False
        :meth:`sqrt` of an int square is a Python int, and other numbers pass through
        :func:`symnum._sympy.as_sympy` (the multivector algebra computes with ints and ``Fraction``).

    Examples
    --------
    >>> import sympy
    >>> EXACT.convert(0.5), EXACT.eig([[2, 1], [1, 2]])
    (1/2, [(3, 1), (1, 1)])
    >>> EXACT.solve(sympy.Matrix([[2, 0], [0, 4]]), sympy.Matrix([1, 1])).T
    Matrix([[1/2, 1/4]])
    >>> x = sympy.Symbol("x")
    >>> trig, poly = sympy.sin(x) ** 2 + sympy.cos(x) ** 2 - 1, (x + 1) ** 2 - x**2 - 2 * x - 1
    >>> EXACT.is_zero(trig), Exact(sympy.expand).is_zero(trig), Exact(sympy.expand).is_zero(poly)
    (True, False, True)
    >>> EXACT.sqrt(4), type(Exact(int_roots=True).sqrt(4)).__name__
    (2, 'int')
    """

    name = "exact"
    exact = True
    tol = 0
    pi = sympy.pi
    cos, sin, acos, atan2 = map(staticmethod, (sympy.cos, sympy.sin, sympy.acos, sympy.atan2))

    def __init__(self, simplify=sympy.simplify, int_roots=False):
        self._simplify, self._int_roots = simplify, int_roots

    def __repr__(self):
        if self._simplify is sympy.simplify and not self._int_roots:
            return self.name.upper()
        return f"{type(self).__name__}(simplify={self._simplify.__name__}, int_roots={self._int_roots})"

    def sqrt(self, x):
        """``sympy.sqrt(x)``: exact, a radical when `x` is not a square. With ``int_roots`` the root of an
        int square is a Python int (callers computing in ints and ``Fraction`` then stay off SymPy)."""
        if self._int_roots and isinstance(x, int) and x >= 0 and math.isqrt(x) ** 2 == x:
            return math.isqrt(x)
        return sympy.sqrt(as_sympy(x)) if self._int_roots else sympy.sqrt(x)

    def convert(self, x):
        """`x` as a SymPy number; a float is read as the rational it is (``nsimplify`` would guess)."""
        if isinstance(x, _MPNUMBER):
            x = complex(x) if isinstance(x, mpmath.mpc) else float(x)
        if isinstance(x, (float, np.floating)):
            return sympy.Rational(float(x))
        return as_sympy(x)

    def is_zero(self, x, scale=1, anywhere=False):
        """True when `x` simplifies to 0 (with the context's ``simplify``: ``sympy.simplify``, or e.g.
        ``sympy.expand``, complete for polynomials and much cheaper); `scale` and `anywhere` do not apply."""
        if isinstance(x, sympy.Basic) and not x.is_Number:
            return self._simplify(x) == 0
        return x == 0  # a number: nothing to simplify

    def size(self, x):
        """A float close to the real number `x` (30 digits, then rounded), to order values."""
        return float(sympy.N(x, 30))

    def sign(self, x):
        """The sign of the real number `x`, decided exactly by SymPy's assumptions (not by its digits);
        ``ValueError`` naming `x` when they cannot decide it.

        Examples
        --------
        >>> x = sympy.Symbol("x", positive=True)
        >>> EXACT.sign(-x**2 - 1), EXACT.sign(sympy.sqrt(2) - sympy.Rational(141, 100)), EXACT.sign(0)
        (-1, 1, 0)
        >>> EXACT.sign(sympy.Symbol("y"))
        Traceback (most recent call last):
        ...
        ValueError: cannot decide the sign of y; give the symbols real/positive assumptions
        """
        x = as_sympy(x)
        if x.is_zero:
            return 0
        if x.is_negative:
            return -1
        if x.is_positive:
            return 1
        raise ValueError(f"cannot decide the sign of {x}; give the symbols real/positive assumptions")

    def tidy(self, x):
        return sympy.radsimp(sympy.simplify(x)) if isinstance(x, sympy.Basic) else x

    def zeros(self, rows, cols):
        return sympy.zeros(rows, cols)

    def solve(self, a, b):
        """``a⁻¹ b`` for SymPy matrices, by LU over the field of the entries (QQ, or the fraction field of
        the parameters): SymPy's ``DomainMatrix``, much faster than ``Matrix.LUsolve``."""
        da, db = a.to_DM(), b.to_DM()
        da, db = da.unify(db)
        return da.to_field().lu_solve(db.to_field()).to_Matrix()

    def eig(self, a):
        """Eigenvalues ``[(value, multiplicity), …]``, largest first, of the symmetric matrix `a` (rows or a
        SymPy Matrix): the roots of its characteristic polynomial over the field of the entries (e.g.
        ``QQ<sqrt(3)>``), in closed form."""
        m = sympy.Matrix(a).applyfunc(self.tidy)
        dm = DomainMatrix.from_Matrix(m, extension=True)
        t = sympy.Dummy("t")
        poly = sympy.Poly(dm.charpoly(), t, domain=dm.domain)
        out = {}
        for factor, mult in poly.factor_list()[1]:
            for root, k in sympy.roots(factor).items():
                root = self.tidy(root)
                out[root] = out.get(root, 0) + k * mult
        if sum(out.values()) != m.rows:
            raise ValueError(f"could not find the eigenvalues of {m} in closed form")
        return sorted(out.items(), key=lambda p: -self.size(p[0]))


class Symbolic(Exact):
    """SymPy expressions in parameters (a parametric family): exact arithmetic on expressions."""

    name = "symbolic"


class Float(NumberContext):
    """float64: Python floats, numpy scalars and the arrays of a batch (operations are elementwise).

    Parameters
    ----------
    tol : float, default 1e-8
        The zero threshold (relative to the `scale` of :meth:`is_zero`, and the eigenvalue cluster width).

    Examples
    --------
    >>> import numpy as np
    >>> FLOAT.convert(sympy.Rational(1, 4)), FLOAT.is_zero(np.array([1e-10, -1e-9]))
    (0.25, True)
    >>> [(round(float(v), 12), k) for v, k in FLOAT.eig(np.array([[2.0, 0, 0], [0, 1, 0], [0, 0, 2]]))]
    [(2.0, 2), (1.0, 1)]
    """

    name = "float"
    pi = np.pi

    def __init__(self, tol=1e-8):  # ≈ sqrt(eps): see the module doc
        self.tol = tol

    def __repr__(self):
        return "FLOAT" if self.tol == 1e-8 else f"Float(tol={self.tol!r})"

    def __eq__(self, other):
        return isinstance(other, Float) and other.tol == self.tol

    def __hash__(self):
        return hash(("float", self.tol))

    # numpy's ufuncs, elementwise on arrays (methods, not the ufuncs as attributes: autodoc cannot sign those)
    def sqrt(self, x):
        return np.sqrt(x)

    def cos(self, x):
        return np.cos(x)

    def sin(self, x):
        return np.sin(x)

    def acos(self, x):
        return np.arccos(x)

    def atan2(self, y, x):
        return np.arctan2(y, x)

    def convert(self, x):
        """`x` as a float (complex when its imaginary part is nonzero); floats, arrays and expressions with
        free symbols are returned as they are."""
        if isinstance(x, sympy.Rational):
            return float(x)
        if isinstance(x, mpmath.mpc):
            return complex(x)
        if isinstance(x, (mpmath.mpf, Fraction)):
            return float(x)
        if isinstance(x, (flint.fmpz, flint.fmpq)):
            return float(as_fraction(x))  # Fraction's float: the nearest double
        if isinstance(x, sympy.Basic) and not x.free_symbols:
            if x.is_real:
                return float(x)
            # part by part: complex() of a SymPy number rounds twice (evalf, then to double), off by an ulp
            # on a few % of complex rationals, where float() of each rational part is the nearest double
            re, im = x.as_real_imag()
            return complex(float(re), float(im))
        return x

    def is_zero(self, x, scale=1, anywhere=False):
        """True when ``|x| <= tol · scale`` (a zero `scale` counts as 1); for an array everywhere, or
        somewhere when `anywhere`."""
        small = np.abs(x) <= self.tol * (scale if scale else 1.0)
        return bool(np.any(small)) if anywhere else bool(np.all(small))

    def size(self, x):
        return x

    def sign(self, x):
        return np.sign(x)

    def zeros(self, rows, cols):
        return np.zeros((rows, cols))

    def solve(self, a, b):
        """``a⁻¹ b`` by LU (never by forming the inverse): SciPy's dense ``solve``, or SuperLU for a sparse
        `a`."""
        # SciPy is loaded here: the contexts' other operations (and their importers) do not need it
        import scipy.linalg as sla
        import scipy.sparse as sps
        import scipy.sparse.linalg as spla

        rhs = b.toarray() if sps.issparse(b) else np.asarray(b)
        if sps.issparse(a):
            return spla.splu(sps.csc_matrix(a)).solve(rhs)
        return sla.solve(a, rhs)

    def eig(self, a):
        """Eigenvalues ``[(value, multiplicity), …]``, largest first, of the symmetric matrix `a`; values
        closer than ``tol`` are one eigenvalue (their mean)."""
        return _clusters(list(np.linalg.eigvalsh(np.asarray(a, dtype=float))[::-1]), self.tol)


class MPMath(NumberContext):
    """mpmath numbers, at ``dps`` decimal digits (None: mpmath's current ``mp.dps``, read at each call).

    Parameters
    ----------
    dps : int, optional
        Decimal digits; None follows ``mpmath.mp.dps``.
    tol : number, optional
        The zero threshold; default ``10^(−dps/2)`` (module doc).

    Examples
    --------
    >>> ctx = MPMath(dps=30)
    >>> ctx, mpmath.nstr(ctx.convert(sympy.Rational(1, 3)), 28), ctx.tol
    (MPMath(dps=30), '0.3333333333333333333333333333', mpf('1.0e-15'))
    >>> [(ctx.size(v), k) for v, k in ctx.eig([[2, 0], [0, 2]])]
    [(mpf('2.0'), 2)]
    """

    name = "mpmath"

    def __init__(self, dps=None, tol=None):
        if dps is not None and (not isinstance(dps, int) or dps < 1):
            raise ValueError(f"MPMath: dps must be a positive int or None, got {dps!r}")
        self._dps, self._tol = dps, tol

    def __repr__(self):
        given = [f"{k}={v!r}" for k, v in (("dps", self._dps), ("tol", self._tol)) if v is not None]
        return f"MPMath({', '.join(given)})" if given else "MPMATH"

    def __eq__(self, other):
        return isinstance(other, MPMath) and (other._dps, other._tol) == (self._dps, self._tol)

    def __hash__(self):
        return hash(("mpmath", self._dps, self._tol))

    @property
    def dps(self):
        return mpmath.mp.dps if self._dps is None else self._dps

    def _digits(self):
        # at the current precision there is nothing to set (and conversions in loops stay cheap)
        return mpmath.workdps(self._dps) if self._dps is not None else contextlib.nullcontext()

    @property
    def tol(self):
        if self._tol is not None:
            return self._tol
        with self._digits():
            return mpmath.mpf(10) ** (-(self.dps // 2))  # ≈ sqrt(eps): see the module doc

    @property
    def pi(self):
        with self._digits():
            return +mpmath.pi

    def _call(self, fn, *args):
        with self._digits():
            return fn(*args)

    def sqrt(self, x):
        return self._call(mpmath.sqrt, x)

    def cos(self, x):
        return self._call(mpmath.cos, x)

    def sin(self, x):
        return self._call(mpmath.sin, x)

    def acos(self, x):
        return self._call(mpmath.acos, x)

    def atan2(self, y, x):
        return self._call(mpmath.atan2, y, x)

    def convert(self, x):
        """`x` as an mpmath number (rationals rounded once); expressions with free symbols are kept."""
        with self._digits():
            if isinstance(x, sympy.Rational):
                return mpmath.mpf(int(x.p)) / int(x.q)
            if isinstance(x, (Fraction, flint.fmpz, flint.fmpq)):
                x = as_fraction(x)
                return mpmath.mpf(x.numerator) / x.denominator
            if isinstance(x, sympy.Basic):
                return x if x.free_symbols else mpmath.mpmathify(x.evalf(self.dps + 5))
            return mpmath.mpmathify(x)

    def is_zero(self, x, scale=1, anywhere=False):
        """True when ``|x| <= tol · scale`` (a zero `scale` counts as 1; `anywhere` does not apply)."""
        return abs(x) <= self.tol * (scale if scale else 1)

    def size(self, x):
        return x

    def zeros(self, rows, cols):
        return mpmath.zeros(rows, cols)

    def solve(self, a, b):
        """``a⁻¹ b`` for mpmath matrices, one LU solve per column of `b`."""
        with self._digits():
            cols = [mpmath.lu_solve(a, b[:, j]) for j in range(b.cols)]
            return mpmath.matrix([[c[i] for c in cols] for i in range(a.rows)])

    def eig(self, a):
        """Eigenvalues ``[(value, multiplicity), …]``, largest first, of the real symmetric matrix `a`
        (``mpmath.eigsy``); values closer than ``tol`` are one eigenvalue (their mean)."""
        with self._digits():
            values, _ = mpmath.eigsy(mpmath.matrix(a))
            return _clusters(sorted(values, reverse=True), self.tol)


def _clusters(values, tol):
    """Group a decreasing list into ``(mean, multiplicity)``: the mean of a cluster is accurate to eps."""
    out, start = [], 0
    for i in range(1, len(values) + 1):
        if i == len(values) or abs(values[i - 1] - values[i]) > tol:
            group = values[start:i]
            out.append((sum(group) / len(group), len(group)))
            start = i
    return out


EXACT, SYMBOLIC, FLOAT, MPMATH = Exact(), Symbolic(), Float(), MPMath()
_BY_NAME = {ctx.name: ctx for ctx in (EXACT, SYMBOLIC, FLOAT, MPMATH)}


def context(kind):
    """The context a ``kind=`` argument names (a context is returned as it is).

    Examples
    --------
    >>> context("float"), context(EXACT)
    (FLOAT, EXACT)
    >>> context("double")
    Traceback (most recent call last):
    ...
    ValueError: kind must be one of 'exact', 'symbolic', 'float', 'mpmath' or a NumberContext, got 'double'
    """
    if isinstance(kind, NumberContext):
        return kind
    try:
        return _BY_NAME[kind]
    except (KeyError, TypeError):
        names = ", ".join(repr(n) for n in _BY_NAME)
        raise ValueError(f"kind must be one of {names} or a NumberContext, got {kind!r}") from None


def context_of(values):
    """The context of a collection of coefficients: the smallest number system holding them all.

    An expression with free symbols makes it :data:`SYMBOLIC`; else an mpmath number :data:`MPMATH`; else
    a float, complex or numpy value :data:`FLOAT`; ints, ``Fraction`` and SymPy numbers alone (or no values)
    are :data:`EXACT`. FLINT numbers give their domain (``fmpz`` :data:`ZZ`, ``fmpq`` :data:`QQ`, ``nmod``
    and ``fmpz_mod`` :func:`GF`), widened by the other values: to QQ by a non-integer rational, to the
    context above when one is not rational (:data:`EXACT` for a radical, :data:`FLOAT` for a float); a
    prime field holds rationals only (``ValueError`` beside a float or another field, as in SymPy).

    Examples
    --------
    >>> import flint
    >>> import numpy as np
    >>> a = sympy.Symbol("a")
    >>> context_of([sympy.sqrt(2), 3]), context_of([np.ones(4)]), context_of([2 * a, 1.5]), context_of([])
    (EXACT, FLOAT, SYMBOLIC, EXACT)
    >>> two = flint.fmpz(2)
    >>> context_of([two, 3]), context_of([two, Fraction(1, 2)]), context_of([flint.nmod(3, 7), 1])
    (ZZ, QQ, GF(7))
    >>> context_of([flint.fmpq(1, 2), 0.5]), context_of([two, sympy.sqrt(2)])
    (FLOAT, EXACT)
    """
    values = list(values)
    found, domains = EXACT, set()
    for v in values:
        if isinstance(v, sympy.Basic):
            if v.free_symbols:
                found = SYMBOLIC
        elif isinstance(v, _MPNUMBER):
            found = found if found is SYMBOLIC else MPMATH
        elif isinstance(v, _FLINT_NUMBERS):
            domains.add(domain_of(v))
        elif found is EXACT and (isinstance(v, bool) or not isinstance(v, (int, Fraction))):
            found = FLOAT
    return _flint_context(domains, [v for v in values if domain_of(v) is None], found) if domains else found


_FLINT_NUMBERS = (flint.fmpz, flint.fmpq, flint.nmod, flint.fmpz_mod)


def _flint_context(domains, others, found):
    """The smallest domain holding FLINT numbers of `domains` and the values `others` (of context `found`)."""
    rationals = []
    for v in others:
        try:
            rationals.append(as_fraction(v))
        except TypeError:
            rationals.append(None)
    fields = {d for d in domains if isinstance(d, PrimeField)}
    if fields:
        if len(fields) > 1:
            raise ValueError(
                f"context_of: numbers of {' and '.join(sorted(map(repr, fields)))}: no common field"
            )
        stranger = next((v for v, r in zip(others, rationals, strict=True) if r is None), None)
        if stranger is not None:
            raise ValueError(
                f"context_of: no number context holds both {next(iter(fields))!r} and {stranger!r}"
            )
        return fields.pop()
    if None in rationals:
        return found  # a float, radical, mpmath number or expression: its context holds ZZ and QQ too
    return QQ if QQ in domains or any(r.denominator != 1 for r in rationals) else ZZ


def matrix_context(m):
    """The context whose matrices `m` is: a SymPy Matrix is exact, an ``mpmath.matrix`` mpmath, a FLINT
    matrix its domain's (``fmpz_mat`` ZZ, ``fmpq_mat`` QQ, ``nmod_mat`` GF(p)), anything else (numpy, SciPy
    sparse) float. The one place linear algebra looks at a matrix's type.

    Examples
    --------
    >>> import numpy as np
    >>> matrix_context(sympy.eye(2)), matrix_context(mpmath.eye(2)), matrix_context(np.eye(2))
    (EXACT, MPMATH, FLOAT)
    >>> matrix_context(flint.fmpq_mat(2, 2)), matrix_context(flint.nmod_mat(2, 2, 5))
    (QQ, GF(5))
    """
    if isinstance(m, sympy.MatrixBase):
        return EXACT
    if isinstance(m, mpmath.matrix):
        return MPMATH
    if isinstance(m, flint.nmod_mat):
        return GF(m.modulus())
    if isinstance(m, (flint.fmpz_mat, flint.fmpq_mat)):
        return ZZ if isinstance(m, flint.fmpz_mat) else QQ
    return FLOAT
