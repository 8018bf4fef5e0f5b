"""`Algebra`: one geometric algebra given by its metric (a dimension, a signature (p, q, r) or a symmetric
matrix), its blades in canonical order and the generated straight-line product code of its multivectors.
"""

import numbers
from fractions import Fraction

import numpy as np
import sympy

from . import _codegen
from ._tables import BladeTables, bits, popcount
from .multivector import EXACT_TYPES, Multivector


def _exact_entry(x):
    """Normalise one metric entry: numpy and sympy numbers to int/Fraction, other sympy kept as is."""
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, sympy.Integer):
        return int(x)
    if isinstance(x, sympy.Rational):
        return Fraction(int(x.p), int(x.q))
    if isinstance(x, Fraction) and x.denominator == 1:
        return int(x)
    if isinstance(x, (int, float, Fraction, sympy.Basic)):
        return x
    raise TypeError(f"metric entries must be numbers or sympy expressions, not {type(x).__name__}")


def _metric_matrix(n, signature, metric):
    given = [x is not None for x in (n, signature, metric)]
    if sum(given) != 1:
        raise TypeError("Algebra takes exactly one of n, signature=(p, q, r) or metric=M")
    if n is not None:
        if not isinstance(n, numbers.Integral) or n < 1:
            raise ValueError(f"Algebra(n) needs a positive integer dimension, got {n!r}")
        metric = [1] * int(n)
    elif signature is not None:
        p, q, r = (tuple(signature) + (0, 0))[:3]
        metric = [1] * p + [-1] * q + [0] * r
    rows = [list(row) if isinstance(row, (list, tuple, np.ndarray)) else row for row in _rows(metric)]
    if all(not isinstance(r, list) for r in rows):  # a diagonal given as a flat sequence
        rows = [[rows[i] if i == j else 0 for j in range(len(rows))] for i in range(len(rows))]
    size = len(rows)
    if size == 0 or any(len(r) != size for r in rows):
        raise ValueError(f"the metric must be a square matrix, got row lengths {[len(r) for r in rows]}")
    m = tuple(tuple(_exact_entry(x) for x in r) for r in rows)
    if any(m[i][j] != m[j][i] for i in range(size) for j in range(i)):
        raise ValueError("the metric must be symmetric")
    return m


def _rows(metric):
    if isinstance(metric, sympy.MatrixBase):
        return metric.tolist()
    if isinstance(metric, np.ndarray):
        return metric.tolist()
    return list(metric)


class Algebra:
    """The Clifford algebra of a symmetric bilinear form, with its Grassmann–Cayley operations.

    Parameters
    ----------
    n : int, optional
        Dimension of a Euclidean space (metric = identity).
    signature : tuple of int, optional
        ``(p, q)`` or ``(p, q, r)``: ``p`` vectors squaring to +1, then ``q`` to −1, then ``r`` to 0.
    metric : sequence or matrix, optional
        The diagonal of the metric (a flat sequence) or the full symmetric matrix ``B(e_i, e_j)``; entries
        may be ints, Fractions, floats or sympy expressions. Non-diagonal forms (null bases) are supported
        exactly, by the Chevalley recursion.
    start : int, default 1
        Index of the first basis vector in blade names (``start=0`` gives ``e0, e1, …``).

    Notes
    -----
    Algebras with the same metric and ``start`` are the same object, so they share the generated code.
    Basis blades are attributes (``alg.e12``); canonical blade order is by grade, then lexicographic.

    Examples
    --------
    >>> alg = Algebra(3)
    >>> alg.e1 * alg.e2
    Multivector(Algebra(3): e12)
    >>> (alg.e1 + alg.e2) ^ (alg.e2 + alg.e3)
    Multivector(Algebra(3): e12 + e13 + e23)
    >>> cga = Algebra(signature=(4, 1))
    >>> (cga.e5 * cga.e5).coefficients()
    [-1]
    >>> null = Algebra(metric=[[0, -1], [-1, 0]])   # e1 = n_o, e2 = n_∞ with n_o · n_∞ = -1
    >>> null.e1 * null.e2
    Multivector(Algebra(metric=((0, -1), (-1, 0))): -1 + e12)
    """

    _interned = {}

    def __new__(cls, n=None, *, signature=None, metric=None, start=1):
        m = _metric_matrix(n, signature, metric)
        # Entry types are part of the key: 1.0 == 1, but a float metric must not make Algebra(n) inexact.
        key = (m, int(start), tuple(type(x) for row in m for x in row))
        alg = cls._interned.get(key)
        if alg is None:
            alg = super().__new__(cls)
            alg._setup(m, int(start))
            cls._interned[key] = alg
        return alg

    def __getnewargs_ex__(self):
        return (), {"metric": self.metric, "start": self.start}

    def _setup(self, metric, start):
        self.metric, self.start, self.n = metric, start, len(metric)
        self.tables = BladeTables(metric)
        self.exact = all(isinstance(x, EXACT_TYPES) for row in metric for x in row)
        order = sorted(range(1 << self.n), key=lambda m: (popcount(m), bits(m)))
        self.blade_masks = tuple(order)
        self._rank = {m: i for i, m in enumerate(order)}
        self._names = {self.blade_name(m): m for m in order}
        self._cache = {}

    # --- naming ------------------------------------------------------------------------------------------
    def blade_name(self, mask):
        """Name of a basis blade: ``e12`` (or ``e1_10`` once an index has two digits); ``1`` is ``e``."""
        idx = [i + self.start for i in bits(mask)]
        sep = "_" if self.n + self.start > 10 else ""
        return "e" + sep.join(str(i) for i in idx)

    def masks(self, grade):
        """Bitmasks of the blades of one grade, in canonical order."""
        return tuple(m for m in self.blade_masks if popcount(m) == grade)

    def blade_names(self, grade=None):
        """Names of the blades of one grade (all blades when ``grade`` is None), in canonical order.

        Examples
        --------
        >>> Algebra(4).blade_names(2)
        ['e12', 'e13', 'e14', 'e23', 'e24', 'e34']
        """
        masks = self.blade_masks if grade is None else self.masks(grade)
        return [self.blade_name(m) for m in masks]

    def order_key(self, mask):
        return self._rank[mask]

    def __getattr__(self, name):
        # Only called when normal lookup fails: basis blades by name.
        names = self.__dict__.get("_names")
        if names is not None and name in names and name != "e":
            return Multivector._new(self, (names[name],), (1,), (), True)
        raise AttributeError(f"{type(self).__name__} has no attribute or basis blade {name!r}")

    def __dir__(self):
        return [*super().__dir__(), *self.blade_names()[1:]]

    def __repr__(self):
        diag = self.tables.diagonal
        values = [self.metric[i][i] for i in range(self.n)] if diag else None
        if diag and self.start == 1 and all(v == 1 for v in values):
            return f"Algebra({self.n})"
        if diag and self.start == 1 and values == sorted(values, key=lambda v: {1: 0, -1: 1, 0: 2}.get(v, 3)):
            if all(v in (1, -1, 0) for v in values):
                p, q, r = values.count(1), values.count(-1), values.count(0)
                return f"Algebra(signature=({p}, {q}, {r}))"
        metric = tuple(values) if diag else self.metric
        extra = f", start={self.start}" if self.start != 1 else ""
        return f"Algebra(metric={metric}{extra})"

    # --- constructors ---------------------------------------------------------------------------------
    def blade(self, *indices):
        """The blade ``e_{i_1} ∧ … ∧ e_{i_k}`` of basis vectors given by index, in any order (with its sign).

        Examples
        --------
        >>> alg = Algebra(3)
        >>> alg.blade(2, 1)
        Multivector(Algebra(3): -e12)
        """
        out = self.scalar(1)
        for i in indices:
            if not self.start <= i < self.start + self.n:
                raise ValueError(
                    f"{self!r} has basis vectors e{self.start}..e{self.start + self.n - 1}, not e{i}"
                )
            out = out ^ Multivector._new(self, (1 << (i - self.start),), (1,), (), True)
        return out

    def scalar(self, value):
        """The scalar multivector ``value`` (a number, sympy expression or numpy array of a batch)."""
        return Multivector._from_values(self, (0,), (value,))

    def vector(self, coordinates):
        """The vector ``Σ x_i e_i``.

        Parameters
        ----------
        coordinates : sequence of n numbers or array of shape ``batch + (n,)``
            Exact numbers (ints, Fractions, sympy) stay exact; a float array gives a batch of vectors.

        Examples
        --------
        >>> alg = Algebra(3)
        >>> alg.vector([1, 0, 2])
        Multivector(Algebra(3): e1 + 2*e3)
        >>> import numpy as np
        >>> alg.vector(np.ones((5, 3))).batch_shape
        (5,)
        """
        return self.multivector(coordinates, grade=1)

    def multivector(self, coefficients, grade=None):
        """A multivector from ``{blade name or mask: coefficient}`` or from the coefficients of one grade.

        Parameters
        ----------
        coefficients : dict, sequence or array
            A dict maps blade names (``"e12"``, ``"e"`` or ``1`` for the scalar) or bitmasks to
            coefficients. A sequence (or an array whose last axis runs over the blades) gives the
            coefficients of ``grade`` in canonical order (all ``2^n`` blades when ``grade`` is None).
        grade : int, optional

        Examples
        --------
        >>> alg = Algebra(3)
        >>> alg.multivector({"e": 2, "e23": -1})
        Multivector(Algebra(3): 2 - e23)
        >>> alg.multivector([1, 2, 3], grade=2)
        Multivector(Algebra(3): e12 + 2*e13 + 3*e23)
        """
        if isinstance(coefficients, dict):
            masks = [self._mask_of(k) for k in coefficients]
            pairs = sorted(zip(masks, coefficients.values(), strict=True), key=lambda p: self._rank[p[0]])
            return Multivector._from_values(self, tuple(m for m, _ in pairs), tuple(v for _, v in pairs))
        masks = self.blade_masks if grade is None else self.masks(grade)
        if isinstance(coefficients, np.ndarray):
            if coefficients.ndim == 0 or coefficients.shape[-1] != len(masks):
                raise ValueError(self._count_message(grade, len(masks), coefficients.shape[-1:]))
            columns = np.ascontiguousarray(np.moveaxis(coefficients, -1, 0))
            values = tuple(columns[i] if columns.ndim > 1 else columns[i].item() for i in range(len(masks)))
        else:
            values = tuple(coefficients)
            if len(values) != len(masks):
                raise ValueError(self._count_message(grade, len(masks), (len(values),)))
        out = Multivector._from_values(self, masks, values)
        out._grade = grade
        return out

    def _count_message(self, grade, want, got):
        what = "coefficients" if grade is None else f"grade-{grade} coefficients"
        return f"{self!r} needs {want} {what}, got shape {tuple(got)}"

    def _mask_of(self, key):
        if isinstance(key, numbers.Integral) and not isinstance(key, bool):
            if 0 <= key < (1 << self.n):
                return int(key)
        if key in ("e", "1", ""):
            return 0
        if isinstance(key, str) and key in self._names:
            return self._names[key]
        raise KeyError(f"{self!r} has no basis blade {key!r}")

    @property
    def pseudoscalar(self):
        """The unit pseudoscalar ``I = e_1 ∧ … ∧ e_n`` (Bondyfalat's integral ``e``)."""
        return Multivector._new(self, ((1 << self.n) - 1,), (1,), (), True)

    # --- generated code -------------------------------------------------------------------------------
    def _product_code(self, name, masks_a, masks_b):
        key = (name, masks_a, masks_b)
        g = self._cache.get(key)
        if g is None:
            g = _codegen.bilinear(masks_a, masks_b, self.tables.bilinear(name), self.order_key)
            self._cache[key] = g
        return g

    def _linear_code(self, name, masks):
        key = (name, masks)
        g = self._cache.get(key)
        if g is None:
            if isinstance(name, tuple):  # ("grade", grades)
                keep = name[1]
                table = lambda m: {m: 1} if popcount(m) in keep else {}  # noqa: E731
            else:
                table = self.tables.linear(name)
            g = _codegen.linear(masks, table, self.order_key)
            self._cache[key] = g
        return g

    def _combination_code(self, sign, masks_a, masks_b):
        key = ("sum", sign, masks_a, masks_b)
        g = self._cache.get(key)
        if g is None:
            g = _codegen.combination(masks_a, masks_b, sign, self.order_key)
            self._cache[key] = g
        return g

    def _parity(self, masks):
        """0 when the blades `masks` are all even (or none), 1 when all odd, None when mixed (cached)."""
        key = ("parity", masks)
        if key not in self._cache:
            parities = {popcount(m) % 2 for m in masks} or {0}
            self._cache[key] = parities.pop() if len(parities) == 1 else None
        return self._cache[key]

    def _sandwich_code(self, masks_v, masks_x, grades):
        key = ("sandwich", grades, masks_v, masks_x)
        g = self._cache.get(key)
        if g is None:
            g = _codegen.sandwich(masks_v, masks_x, self.tables, grades, self.order_key)
            self._cache[key] = g
        return g
