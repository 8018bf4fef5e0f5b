"""`Multivector`: one sparse multivector core for Grassmann–Cayley and Clifford algebra (the algebra
itself, its metric, blades and generated product code, is :class:`symnum.algebra.algebras.Algebra`).

A multivector stores only the blades present (a tuple of bitmasks in canonical order: by grade, then
lexicographic) and one coefficient per blade. Coefficients are Python ints, ``Fraction``, sympy expressions
or numpy arrays sharing one batch shape: a batch of multivectors is one object, and every product runs the
same generated straight-line code on whatever the coefficients are (see :mod:`symnum.algebra._codegen`).

Mixed coefficient types follow the *widest* operand (Richard 2011 §1 products, DESIGN.md "three backends,
one algorithm"): exact ⊕ exact stays exact; exact ⊕ float gives float (numbers only: a sympy number such as
``sqrt(2)`` becomes a Python float, a coefficient with free symbols stays symbolic); exact ⊕ mpmath gives
mpmath numbers at the current ``mp.dps``. So ``rotor(e12 + e23, 0.9)`` has float coefficients.

Operators follow the geometric-algebra convention: ``*`` geometric, ``^`` outer (the thesis's join ∨),
``&`` regressive product (the thesis's meet ∧, Bondyfalat 2000 Def. 12), ``~`` reverse, ``>>`` versor
sandwich. Bondyfalat writes ∨ for join and ∧ for meet: the reverse of these symbols.
"""

import numbers
from fractions import Fraction

import mpmath
import numpy as np
import sympy

from symnum._sympy import as_sympy
from symnum.numbers import Exact, Float, MPMath

from ._tables import bits, popcount

EXACT_TYPES = (int, Fraction, sympy.Basic)
SCALAR_TYPES = (numbers.Number, sympy.Basic, np.ndarray, np.generic)

# The number contexts of the coefficients (symnum.numbers). Exact coefficients are ints, Fractions and SymPy
# polynomials in symbols and radicals: zero when their expansion is (complete for polynomials, far cheaper
# than simplify), and the root of an int square an int. A numeric coefficient is zero below 1e-9 of the
# operand's scale: relative, as the rounding error of A Ã grows with A.
_EXACT = Exact(simplify=sympy.expand, int_roots=True)
_FLOAT = Float(tol=1e-9)
_MPMATH = MPMath(tol=1e-9)


def _batch_shape(values):
    shapes = [v.shape for v in values if isinstance(v, np.ndarray)]
    if not shapes:
        return ()
    try:
        return np.broadcast_shapes(*shapes)
    except ValueError:
        raise ValueError(
            f"coefficient arrays of one multivector must share a batch shape, got {shapes}"
        ) from None


def _is_exact(values):
    return all(isinstance(v, EXACT_TYPES) and not isinstance(v, bool) for v in values)


def describe(x):
    """A short description of an operand for error messages."""
    if not isinstance(x, Multivector):
        return f"{type(x).__name__} {x!r}"
    grades = ", ".join(str(g) for g in x.grades) or "none"
    batch = f", batch shape {x.batch_shape}" if x.batch_shape else ""
    return f"multivector of {x.algebra!r} (grades {grades}{batch})"


class Multivector:
    """A sparse multivector (or a batch of them) of an :class:`Algebra`.

    Build one from an algebra (``alg.e12``, ``alg.vector(...)``, ``alg.multivector(...)``) or as
    ``Multivector(alg, {"e1": 2, "e23": x})``.

    Attributes
    ----------
    algebra : Algebra
    masks : tuple of int
        Bitmasks of the blades present, canonical order.
    values : tuple
        One coefficient per blade: numbers, sympy expressions or numpy arrays of shape ``batch_shape``.
    batch_shape : tuple of int
    exact : bool
        True when every coefficient is an int, Fraction or sympy expression (zeros are then dropped).

    Examples
    --------
    >>> from symnum.algebra import Algebra
    >>> import sympy
    >>> alg = Algebra(2)
    >>> x, y = sympy.symbols("x y")
    >>> v = alg.vector([x, y])
    >>> (v * v).coefficients()
    [x**2 + y**2]
    """

    __slots__ = ("algebra", "masks", "values", "batch_shape", "exact", "_grade")
    __array_ufunc__ = None  # numpy must hand `array * mv` to __rmul__ instead of looping over the array

    def __init__(self, algebra, blades):
        other = algebra.multivector(dict(blades))
        for name in self.__slots__:
            setattr(self, name, getattr(other, name))

    @classmethod
    def _new(cls, algebra, masks, values, batch, exact):
        self = object.__new__(cls)
        self.algebra, self.batch_shape, self._grade = algebra, batch, None
        if exact:
            kept = [(m, v) for m, v in zip(masks, values, strict=True) if v != 0]
            masks, values = tuple(m for m, _ in kept), tuple(v for _, v in kept)
        self.masks, self.values, self.exact = masks, values, exact
        return self

    @classmethod
    def _from_values(cls, algebra, masks, values):
        values = tuple(_normalise(v) for v in values)
        if not _is_exact(values) and (ctx := _widest_context(values)) is not None:
            values = tuple(_widened(v, ctx) for v in values)  # the widest type (module doc)
        return cls._new(algebra, tuple(masks), values, _batch_shape(values), _is_exact(values))

    # --- inspection --------------------------------------------------------------------------------------
    @property
    def grades(self):
        """Sorted grades of the blades present."""
        return tuple(sorted({popcount(m) for m in self.masks}))

    def __getitem__(self, blade):
        """The coefficient of one blade (name or mask); 0 when absent."""
        mask = self.algebra._mask_of(blade)
        for m, v in zip(self.masks, self.values, strict=True):
            if m == mask:
                return v
        return 0

    def coefficients(self, grade=None):
        """Coefficients in canonical blade order: of ``grade``, of the only grade present, or of all blades.

        Returns
        -------
        list or numpy.ndarray
            A list for exact coefficients; for float ones an array of shape ``batch_shape + (count,)``.

        Examples
        --------
        >>> from symnum.algebra import Algebra
        >>> alg = Algebra(3)
        >>> (alg.e1 ^ alg.vector([1, 2, 3])).coefficients()
        [2, 3, 0]
        >>> alg.vector([1.0, 2.0, 3.0]).grade(2).coefficients()
        array([0., 0., 0.])
        """
        if grade is None:
            grade = (
                self._grade
                if self._grade is not None
                else (self.grades[0] if len(self.grades) == 1 else None)
            )
        masks = self.algebra.blade_masks if grade is None else self.algebra.masks(grade)
        present = dict(zip(self.masks, self.values, strict=True))
        values = [present.get(m, 0) for m in masks]
        if self.exact:
            return values
        return np.stack(
            [np.broadcast_to(np.asarray(v, dtype=_dtype(values)), self.batch_shape) for v in values], -1
        )

    def __iter__(self):
        raise TypeError("a Multivector is not iterable; use .coefficients() or .masks/.values")

    def map(self, func):
        """Apply ``func`` to every coefficient (e.g. ``sympy.expand``, ``sympy.nsimplify``)."""
        return Multivector._from_values(self.algebra, self.masks, tuple(func(v) for v in self.values))

    def expand(self):
        """Expand sympy coefficients (dropping those that cancel)."""
        return self.map(lambda v: sympy.expand(v) if isinstance(v, sympy.Basic) else v)

    # --- text ---------------------------------------------------------------------------------------
    def _terms(self, fmt, blade, times="*"):
        terms = []
        for m, v in zip(self.masks, self.values, strict=True):
            text = fmt(v)
            if m == 0:
                terms.append(text)
            elif text == "1":
                terms.append(blade(m))
            elif text == "-1":
                terms.append("-" + blade(m))
            else:
                terms.append(f"{text}{times}{blade(m)}")
        out = " + ".join(terms) if terms else "0"
        return out.replace("+ -", "- ")

    def __str__(self):
        if self.batch_shape:
            names = ", ".join(self.algebra.blade_name(m) for m in self.masks)
            return f"batch {self.batch_shape} on blades [{names}]"

        def fmt(v):
            text = str(v)
            return f"({text})" if isinstance(v, sympy.Add) else text

        return self._terms(fmt, self.algebra.blade_name)

    def __repr__(self):
        return f"Multivector({self.algebra!r}: {self})"

    def _repr_latex_(self):
        """LaTeX for notebooks: exact coefficients through ``sympy.latex``."""

        def blade(m):
            idx = (
                ",".join(str(i + self.algebra.start) for i in bits(m))
                if self.algebra.n + self.algebra.start > 10
                else "".join(str(i + self.algebra.start) for i in bits(m))
            )
            return f"e_{{{idx}}}"

        def fmt(v):
            if isinstance(v, np.ndarray):
                return r"[\dots]"
            text = sympy.latex(as_sympy(v)) if isinstance(v, (int, Fraction, sympy.Basic)) else repr(v)
            return rf"\left({text}\right)" if isinstance(v, sympy.Add) else text

        batch = rf"\quad \text{{(batch {self.batch_shape})}}" if self.batch_shape else ""
        return f"${self._terms(fmt, blade, ' ')}{batch}$"

    # --- arithmetic -----------------------------------------------------------------------------------
    def _coerce(self, other, what, left):
        if isinstance(other, Multivector):
            if other.algebra is not self.algebra:
                a, b = (self, other) if left else (other, self)
                raise TypeError(
                    f"{what}: the left operand is a {describe(a)}, the right operand a {describe(b)}"
                )
            return other
        if isinstance(other, SCALAR_TYPES):
            return self.algebra.scalar(other)
        a, b = (self, other) if left else (other, self)
        raise TypeError(f"{what}: unsupported operands: left {describe(a)}, right {describe(b)}")

    def _binary(self, name, other, what, left=True):
        other = self._coerce(other, what, left)
        x, y = _widen(*((self, other) if left else (other, self)))
        batch = _joint_batch(x, y, what)
        g = x.algebra._product_code(name, x.masks, y.masks)
        exact = x.exact and y.exact and x.algebra.exact
        return Multivector._new(x.algebra, g.masks, g.fn(x.values, y.values), batch, exact)

    def _combine(self, other, sign, left=True):
        other = self._coerce(other, "sum" if sign == 1 else "difference", left)
        x, y = _widen(*((self, other) if left else (other, self)))
        batch = _joint_batch(x, y, "sum" if sign == 1 else "difference")
        g = x.algebra._combination_code(sign, x.masks, y.masks)
        return Multivector._new(x.algebra, g.masks, g.fn(x.values, y.values), batch, x.exact and y.exact)

    def _linear(self, name):
        g = self.algebra._linear_code(name, self.masks)
        return Multivector._new(self.algebra, g.masks, g.fn(self.values), self.batch_shape, self.exact)

    def __add__(self, other):
        return self._combine(other, 1)

    def __radd__(self, other):
        return self._combine(other, 1, left=False)

    def __sub__(self, other):
        return self._combine(other, -1)

    def __rsub__(self, other):
        return self._combine(other, -1, left=False)

    def __neg__(self):
        return self._binary("geometric", -1, "negation", left=False)

    def __pos__(self):
        return self

    def __mul__(self, other):
        return self._binary("geometric", other, "geometric product")

    def __rmul__(self, other):
        return self._binary("geometric", other, "geometric product", left=False)

    def __xor__(self, other):
        return self._binary("outer", other, "outer product")

    def __rxor__(self, other):
        return self._binary("outer", other, "outer product", left=False)

    def __and__(self, other):
        return self._binary("meet", other, "regressive product (meet)")

    def __rand__(self, other):
        return self._binary("meet", other, "regressive product (meet)", left=False)

    def __truediv__(self, other):
        if isinstance(other, Multivector):
            return self * other.inverse()
        return self * _reciprocal(other)

    def __invert__(self):
        return self.reverse()

    def __rshift__(self, other):
        return self.sandwich(other)

    def __eq__(self, other):
        if not isinstance(other, (Multivector, *SCALAR_TYPES)):
            return NotImplemented
        diff = self - other
        return all(_is_zero(v, diff.exact) for v in diff.values)

    __hash__ = None

    def __bool__(self):
        raise TypeError("the truth value of a Multivector is ambiguous; compare with == or test .masks")

    # --- products by name -------------------------------------------------------------------------------
    def left_contraction(self, other):
        """Left contraction ``self ⌋ other`` (Richard 2011 §1: ``e_A ⌋ e_B = e_A e_B`` if ``A ⊆ B``)."""
        return self._binary("left", other, "left contraction")

    def right_contraction(self, other):
        """Right contraction ``self ⌊ other``."""
        return self._binary("right", other, "right contraction")

    def scalar_product(self, other):
        """Scalar product ``⟨self other⟩_0``, as a grade-0 multivector."""
        return self._binary("scalar", other, "scalar product")

    def sandwich(self, other, grades=None):
        """Grade-preserving sandwich ``V X̂ Ṽ`` by this versor ``V`` (``V >> X``), as kingdon's ``sw``.

        For a unit versor (``V Ṽ = 1``) this is ``V X V^{-1}`` up to the sign ``(-1)^{kl}`` that makes it the
        outermorphism (Dorst et al. eq. 7.18); ``X̂`` is the grade involution when ``V`` is odd. Only the
        grades of ``X`` (or ``grades``) are computed.

        Examples
        --------
        >>> from symnum.algebra import Algebra
        >>> alg = Algebra(3)
        >>> alg.e1 >> alg.vector([1, 2, 3])   # reflection in the hyperplane e1^⊥
        Multivector(Algebra(3): -e1 + 2*e2 + 3*e3)
        """
        other = self._coerce(other, "sandwich", True)
        grades = frozenset(other.grades if grades is None else grades)
        versor, other = _widen(self._nonzero(), other)
        if self.algebra._parity(versor.masks) is None:
            raise TypeError(f"sandwich: the versor must be even or odd, got a {describe(self)}")
        batch = _joint_batch(versor, other, "sandwich")
        g = self.algebra._sandwich_code(versor.masks, other.masks, grades)
        exact = versor.exact and other.exact and self.algebra.exact
        return Multivector._new(self.algebra, g.masks, g.fn(versor.values, other.values), batch, exact)

    def _nonzero(self):
        """This multivector without its float blades that are zero everywhere (exact zeros are never stored).

        A float array from ``Algebra.multivector(array)`` keeps every blade; the parity of a versor is that of
        the blades with a value, so ``[1, 0, 0, 0, 0.5, …]`` is an even versor.
        """
        if self.exact:
            return self
        keep = [i for i, v in enumerate(self.values) if _nonzero_anywhere(v)]
        if len(keep) == len(self.masks):
            return self
        masks = tuple(self.masks[i] for i in keep)
        return Multivector._new(
            self.algebra, masks, tuple(self.values[i] for i in keep), self.batch_shape, False
        )

    # --- unary operations -------------------------------------------------------------------------------
    def grade(self, k):
        """Grade projection ``⟨self⟩_k``; ``coefficients()`` of the result lists that grade."""
        out = self._linear(("grade", frozenset([k])))
        out._grade = k
        return out

    def reverse(self):
        """Reverse ``Ã``: ``e_A ↦ (-1)^{k(k-1)/2} e_A`` (Richard 2011 §1)."""
        return self._linear("reverse")

    def involute(self):
        """Grade involution ``Â``: ``e_A ↦ (-1)^k e_A``."""
        return self._linear("involute")

    def conjugate(self):
        """Clifford conjugate: reverse of the grade involution."""
        return self._linear("conjugate")

    def hodge(self):
        """Hodge star of Bondyfalat 2000 Def. 15 (metric-free, ``|e_1, …, e_n| = 1``): ``e(s) ↦ α(s)``."""
        return self._linear("hodge")

    def hodge_inverse(self):
        """Inverse of :meth:`hodge` (``**A = (-1)^{k(n-k)} A``, Bondyfalat 2000 Theorem 7 (ii))."""
        return self._linear("hodge_inverse")

    def dual(self, pseudoscalar=None):
        """Metric dual ``A* = A I^{-1}`` (Richard 2011 §1; in 2D ``e1* = -e2``).

        ``pseudoscalar`` chooses ``I`` (default ``e_1 ∧ … ∧ e_n``); a degenerate metric has no dual —
        use :meth:`hodge`.

        Examples
        --------
        >>> from symnum.algebra import Algebra
        >>> alg = Algebra(2)
        >>> alg.e1.dual()
        Multivector(Algebra(2): -e2)
        >>> alg.e1.dual().undual()
        Multivector(Algebra(2): e1)
        """
        unit = self.algebra.pseudoscalar if pseudoscalar is None else pseudoscalar
        return self * unit.inverse()

    def undual(self, pseudoscalar=None):
        """Inverse of :meth:`dual`: ``A I``."""
        unit = self.algebra.pseudoscalar if pseudoscalar is None else pseudoscalar
        return self * unit

    def norm2(self):
        """Squared norm ``⟨A Ã⟩_0`` (Richard 2011 §1: the sum of squared coefficients if Euclidean)."""
        return _scalar_value(self.scalar_product(self.reverse()))

    def norm(self):
        """Norm ``sqrt(|⟨A Ã⟩_0|)``: exact (sympy) for exact coefficients."""
        s = self.norm2()
        if isinstance(s, np.ndarray) or isinstance(s, float):
            return np.sqrt(np.abs(s))
        return sympy.sqrt(sympy.Abs(as_sympy(s)))

    def inverse(self):
        """Inverse of a blade or versor: ``Ã / (A Ã)`` when ``A Ã`` is a nonzero scalar.

        Raises
        ------
        ValueError
            When ``A Ã`` is not a scalar (not a blade/versor) or is zero (a null blade).

        Examples
        --------
        >>> from symnum.algebra import Algebra
        >>> alg = Algebra(3)
        >>> (2 * alg.e12).inverse()
        Multivector(Algebra(3): -1/2*e12)
        """
        rev = self.reverse()
        square = self * rev
        scalar = _scalar_value(square.grade(0))
        others = [v for m, v in zip(square.masks, square.values, strict=True) if m != 0]
        scale = np.max(np.abs(scalar)) if not square.exact else 1
        if any(not _is_zero(v, square.exact, scale) for v in others):
            raise ValueError(
                f"not invertible as a blade or versor: A*~A is not a scalar for the {describe(self)}"
            )
        if _is_zero(scalar, square.exact, 1.0, elementwise=True):
            raise ValueError(f"not invertible: A*~A = 0 for the {describe(self)} (a null blade or versor)")
        return rev * _reciprocal(scalar)


def _widest_context(values):
    """The number context exact numbers among `values` widen to: mpmath when one is an mpmath number,
    float when one is a float or an array, else None (coefficients with free symbols do not count: they
    stay symbolic, unlike :func:`symnum.numbers.context_of`, for which they make the whole SYMBOLIC)."""
    ctx = None
    for v in values:
        if isinstance(v, mpmath.ctx_mp_python.mpnumeric):
            return _MPMATH
        if isinstance(v, (float, np.ndarray, np.floating)):
            ctx = _FLOAT
    return ctx


def _widened(v, ctx):
    """An exact number (SymPy, ``Fraction``) in `ctx`; other coefficients, and symbolic ones, as they are."""
    return ctx.convert(v) if isinstance(v, (sympy.Basic, Fraction)) else v


def _nonzero_anywhere(v):
    # np.any only on arrays: on one float it costs more than the whole generated product.
    return bool((v != 0).any()) if isinstance(v, np.ndarray) else v != 0


def _widen(x, y):
    """Both operands in the widest number type exact numbers of one become inexact (module doc)."""
    if x.exact == y.exact:
        return x, y
    exact, other = (x, y) if x.exact else (y, x)
    ctx = _widest_context(other.values)
    if ctx is None or not any(isinstance(v, (sympy.Basic, Fraction)) for v in exact.values):
        return x, y
    values = tuple(_widened(v, ctx) for v in exact.values)
    widened = Multivector._new(exact.algebra, exact.masks, values, exact.batch_shape, _is_exact(values))
    widened._grade = exact._grade
    return (widened, y) if x.exact else (x, widened)


def _normalise(v):
    if isinstance(v, bool):
        return int(v)
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, Fraction) and v.denominator == 1:
        return int(v.numerator)
    if isinstance(v, np.ndarray) and v.dtype.kind in "iub":
        return v.astype(float)
    return v


def _dtype(values):
    return np.result_type(*[np.asarray(v).dtype if not isinstance(v, int) else np.float64 for v in values])


def _joint_batch(x, y, what):
    if x.batch_shape == y.batch_shape or not y.batch_shape:
        return x.batch_shape
    if not x.batch_shape:
        return y.batch_shape
    try:
        return np.broadcast_shapes(x.batch_shape, y.batch_shape)
    except ValueError:
        raise ValueError(
            f"{what}: the batch shapes do not broadcast: "
            f"left operand {describe(x)}, right operand {describe(y)}"
        ) from None


def _scalar_value(m):
    """The coefficient of the scalar blade (0 when absent)."""
    for mask, v in zip(m.masks, m.values, strict=True):
        if mask == 0:
            return v
    return 0


def _reciprocal(s):
    if isinstance(s, (int, Fraction)):
        return Fraction(1) / s
    return 1 / s


def value_context(v):
    """The number context of one coefficient: mpmath for an mpmath number, exact for an int (not a bool),
    ``Fraction`` or SymPy expression, float for the rest (floats, numpy scalars and arrays)."""
    if isinstance(v, mpmath.ctx_mp_python.mpnumeric):
        return _MPMATH
    return _EXACT if isinstance(v, EXACT_TYPES) and not isinstance(v, bool) else _FLOAT


def _is_zero(v, exact, scale=1.0, elementwise=False):
    """The zero test of `v`'s context: exact (after expansion), or ``|v| <= 1e-9 * scale`` for a number (for
    an array everywhere, or somewhere when `elementwise`)."""
    ctx = _EXACT if exact else value_context(v)
    return ctx.is_zero(v) if ctx.exact else bool(ctx.is_zero(v, scale, anywhere=elementwise))


def isqrt_exact(s):
    """``sqrt`` keeping exact rationals exact (sympy; the root of an int square an int), floats and arrays
    numeric (their context's ``sqrt``)."""
    return (_FLOAT if isinstance(s, (np.ndarray, float)) else _EXACT).sqrt(s)
