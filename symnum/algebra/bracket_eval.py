"""Bracket polynomials evaluated: exactly at coordinates, as sympy expressions in coordinates, and compiled to
batched numpy kernels (one bracket = one determinant; 𝓗 and 𝓠 from the chart H and the metric).
"""

import itertools
from fractions import Fraction

import sympy

from symnum import kernels
from symnum._sympy import as_sympy

from .bracket_points import INFINITY, point_key


def default_metric(rank):
    """𝓠 of the Euclidean absolute: ``diag(1, ..., 1, 0)`` (Bondyfalat 2000, §0: no T term)."""
    return sympy.diag(*([1] * (rank - 1) + [0]))


def infinity_points(rank, H=None):
    """Coordinates of the virtual points ∞1..∞(d-1) such that ``[x ∞1 ... ∞(d-1)] = H · x`` exactly.

    Parameters
    ----------
    rank : int
    H : sequence of numbers, optional
        The covector of the hyperplane at infinity (default ``(0, ..., 0, 1)``: last coordinate).

    Examples
    --------
    >>> from symnum.algebra.brackets import hyperplane
    >>> pts = infinity_points(4, H=(1, 2, 0, 3))
    >>> hyperplane("x", rank=4).evaluate({"x": (1, 1, 1, 1), **pts})
    6
    """
    h = sympy.Matrix([list(H) if H is not None else [0] * (rank - 1) + [1]])
    if h.shape != (1, rank) or h.is_zero_matrix:
        raise ValueError(f"H must be a non-zero covector of length {rank}")
    basis = h.nullspace()
    x = sympy.Matrix(sympy.symbols(f"x0:{rank}"))
    scale = sympy.cancel(sympy.Matrix.hstack(x, *basis).det() / (h * x)[0])
    basis[0] = basis[0] / scale
    return {name: tuple(v) for name, v in zip(INFINITY, basis, strict=False)}


def _exact_det(rows):
    """Determinant of a small square matrix of exact numbers (Leibniz: d <= 4 means <= 24 terms)."""
    n = len(rows)
    total = 0
    for perm in itertools.permutations(range(n)):
        inversions = sum(1 for i, j in itertools.combinations(range(n), 2) if perm[i] > perm[j])
        term = (-1) ** inversions
        for i, j in enumerate(perm):
            term = term * rows[j][i]
            if term == 0:
                break
        total = total + term
    return total


def _exact(v):
    if isinstance(v, float):
        return sympy.Float(v)
    if isinstance(v, (int, Fraction)):
        return v
    return as_sympy(v)


def _fill_coordinates(p, coordinates, H):
    coords = {k: tuple(_exact(v) for v in vec) for k, vec in coordinates.items()}
    if any(name in p.points() and name not in coords for name in INFINITY[: p.rank - 1]):
        coords = {**infinity_points(p.rank, H), **coords}
    missing = sorted(p.points() - coords.keys(), key=point_key)
    if missing:
        raise KeyError(f"no coordinates for point(s) {missing}")
    for name in p.points():
        if len(coords[name]) != p.rank:
            raise ValueError(f"point {name} has {len(coords[name])} coordinates, rank is {p.rank}")
    return coords


def evaluate(p, coordinates, metric=None, H=None):
    """Exact value of a bracket polynomial at given coordinates; see :meth:`BracketPolynomial.evaluate`.

    Examples
    --------
    >>> from symnum.algebra.brackets import parse
    >>> evaluate(parse("[abc] + 2Q(a,a)"), {"a": (1, 2, 1), "b": (0, 1, 0), "c": (0, 0, 1)})
    11
    """
    coords = _fill_coordinates(p, coordinates, H)
    q = sympy.Matrix(metric) if metric is not None else default_metric(p.rank)
    cache = {}

    def value(kind, atom):
        if (kind, atom) not in cache:
            if kind == "B":
                cache[kind, atom] = _exact_det([coords[name] for name in atom])
            else:
                x, y = (sympy.Matrix(coords[name]) for name in atom)
                cache[kind, atom] = (x.T * q * y)[0]
        return cache[kind, atom]

    total = sympy.Integer(0)
    for (brackets, dots), c in p.terms.items():
        term = c
        for b in brackets:
            term = term * value("B", b)
        for pair in dots:
            term = term * value("Q", pair)
        total += term
    return sympy.expand(total)


def _symbolic_det(columns):
    n = len(columns)
    total = sympy.Integer(0)
    for perm in itertools.permutations(range(n)):
        inversions = sum(1 for i, j in itertools.combinations(range(n), 2) if perm[i] > perm[j])
        total += (-1) ** inversions * sympy.Mul(*(columns[j][i] for i, j in enumerate(perm)))
    return total


def to_sympy(p, symbols, metric=None, H=None):
    """The polynomial as a sympy expression in coordinates: one bracket = one explicit determinant.

    Parameters
    ----------
    p : BracketPolynomial
    symbols : dict
        ``name -> sequence of rank sympy expressions`` (symbols or numbers); the virtual ∞ points are
        filled in from ``H`` when absent.
    metric, H : optional
        As in :func:`evaluate`.

    Examples
    --------
    >>> import sympy
    >>> from symnum.algebra.brackets import parse
    >>> x = {n: sympy.symbols(f"{n}1:4") for n in "abc"}
    >>> to_sympy(parse("[abc]"), x) == sympy.Matrix([x["a"], x["b"], x["c"]]).det()
    True
    """
    coords = dict(symbols)
    if any(name in p.points() and name not in coords for name in INFINITY[: p.rank - 1]):
        coords = {**infinity_points(p.rank, H), **coords}
    q = sympy.Matrix(metric) if metric is not None else default_metric(p.rank)
    atoms = {}
    terms = []
    for (brackets, dots), c in p.terms.items():
        factors = [c]
        for b in brackets:
            atoms.setdefault(b, _symbolic_det([coords[name] for name in b]))
            factors.append(atoms[b])
        for x, y in dots:
            factors.append((sympy.Matrix(coords[x]).T * q * sympy.Matrix(coords[y]))[0])
        terms.append(sympy.Mul(*factors))
    return sympy.Add(*terms)


class BracketKernel:
    """A bracket polynomial (or an extensor's Plücker coordinates) compiled to a batched numpy function of
    point coordinates.

    Call it with one array of shape ``batch + (rank,)`` per point (in :attr:`points` order), or with one
    dict ``name -> array``; it returns an array of shape ``batch`` (float64, complex128 when a coefficient
    or a constant point is complex), ``batch + (n,)`` for Plücker coordinates.

    Attributes
    ----------
    polynomial : BracketPolynomial or Extensor
    points : tuple of str
        The argument order.
    kernel : symnum.kernels.Kernel
        The generated kernel, one shaped input ``(rank,)`` per point.
    """

    def __init__(self, polynomial, points, kernel):
        self.polynomial, self.points, self.kernel = polynomial, tuple(points), kernel

    def __repr__(self):
        return f"BracketKernel({self.polynomial}; points={list(self.points)})"

    def __call__(self, *arrays):
        if len(arrays) == 1 and isinstance(arrays[0], dict):
            try:
                arrays = [arrays[0][name] for name in self.points]
            except KeyError as err:
                raise KeyError(f"no coordinates for point {err.args[0]!r}") from None
        return self.kernel(*arrays)


def compile_polynomial(p, points=None, constants=None, metric=None, H=None, cse=True):
    """Compile a bracket polynomial through :func:`symnum.kernels.compile`: symbolic once, numeric many.

    Parameters
    ----------
    p : BracketPolynomial
    points : sequence of str, optional
        Argument order (default: the polynomial's points in natural order, ∞ points and ``constants``
        excluded).
    constants : dict, optional
        ``name -> coordinates`` of points fixed in the kernel (e.g. the circular points ``I, J``).
    metric, H : optional
        As in :func:`evaluate`; the virtual ∞ points are constants.

    Returns
    -------
    BracketKernel

    Examples
    --------
    >>> import numpy as np
    >>> from symnum.algebra.brackets import parse
    >>> k = compile_polynomial(parse("[abc]"))
    >>> pts = np.random.default_rng(0).standard_normal((5, 3, 3))
    >>> bool(np.allclose(k(pts[:, 0], pts[:, 1], pts[:, 2]), np.linalg.det(pts)))
    True
    """
    constants = dict(constants or {})
    if points is None:
        points = sorted(p.points() - set(INFINITY) - constants.keys(), key=point_key)
    points = tuple(points)
    symbols = {name: sympy.symbols(f"p{i}_0:{p.rank}") for i, name in enumerate(points)}
    coords = {**{k: tuple(as_sympy(v) for v in vec) for k, vec in constants.items()}, **symbols}
    missing = p.points() - coords.keys() - set(INFINITY)
    if missing:
        raise ValueError(f"points {sorted(missing, key=point_key)} are neither arguments nor constants")
    expr = to_sympy(p, coords, metric=metric, H=H)
    return BracketKernel(p, points, kernels.compile(expr, inputs=symbols, cse=cse))
