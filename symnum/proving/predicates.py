"""Predicates and quantities: the scalars that vanish iff a conclusion holds (III §1.1, §1.2).

:func:`predicate` gives, for each predicate of the statement language (``collinear``, ``cocyclic``,
``equal_angle``, …), scalars of a backend that vanish iff it holds; :func:`quantity` evaluates a
quantity tree of GCLC's conjecture language (the area method's invariants) — both written once for every
backend that has ``sub``, ``det`` and ``dot``.

Examples
--------
>>> from symnum.proving.backends import FloatBackend
>>> predicate(FloatBackend({}), "collinear", [(0.0, 0.0), (1.0, 1.0), (3.0, 3.0)])
[0.0]
"""

import functools
import operator

from symnum._sympy import as_sympy

from .statement import StatementSyntaxError

__all__ = ["QUANTITIES", "RELATIONS", "predicate", "quantity"]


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
    >>> from symnum.polys.fraction import FracField
    >>> from symnum.proving.backends import CoordinateBackend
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
