"""The vector backend of the construction semantics: points as rules in earlier points (area method).

:class:`VectorBackend` keeps each constructed point as a vector over the earlier points (vectors from
the first free point O) for the Chou–Gao–Zhang area/vector method (Bondyfalat 2000, III §1.2.2); the
construction rules themselves are :class:`~symnum.proving.model.Builder`'s, written once for every
backend.
"""

import sympy

from .model import (
    Builder,
    CoordinateBackend,
    DegenerateConstruction,
    NotSupported,
    _predicate_args,
    predicate,
)


class VectorBackend:
    """Vectors are ``{(point, turned): coefficient}`` over earlier points; scalars use atoms.

    Atoms are the symbols ``[P,Q]`` (2-D determinant of the vectors OP, OQ) and ``<P,Q>`` (dot product),
    O the first free point; ``J`` (quarter turn) is removed with ``det(Ju, v) = −⟨u, v⟩`` and
    ``⟨Ju, v⟩ = det(u, v)``.
    """

    def __init__(self):
        self.order = []  # points in construction order
        self.rules = {}  # constructed point -> vector over earlier points
        self.free = []
        self.params = []
        self.ndg = []
        self.atoms = {}  # symbol -> (kind, P, Q)
        self.steps = []

    def add(self, u, v):
        out = dict(u)
        for k, c in v.items():
            out[k] = out.get(k, 0) + c
        return {k: c for k, c in out.items() if c != 0}

    def sub(self, u, v):
        return self.add(u, self.scale(v, -1))

    def scale(self, u, s):
        return {k: s * c for k, c in u.items()} if s != 0 else {}

    def zero_vector(self):
        return {}

    def J(self, u):
        out = {}
        for (p, turns), c in u.items():
            key, sign = (p, 1 - turns), (1 if turns == 0 else -1)  # J J = -1
            out[key] = out.get(key, 0) + sign * c
        return out

    def atom(self, kind, p, q):
        ip, iq = self.order.index(p), self.order.index(q)
        if ip == 0 or iq == 0 or (kind == "det" and p == q):
            return sympy.Integer(0)
        sign = 1
        if ip > iq:
            p, q = q, p
            sign = -1 if kind == "det" else 1
        name = f"[{p},{q}]" if kind == "det" else f"<{p},{q}>"
        sym = sympy.Symbol(name)
        self.atoms[sym] = (kind, p, q)
        return sign * sym

    def _pair(self, kind, key1, key2):
        (p, a), (q, b) = key1, key2
        if a == b:
            return self.atom(kind, p, q)
        # one side turned: det(Ju, v) = -<u,v>, det(u, Jv) = <u,v>, <Ju,v> = det(u,v), <u,Jv> = -det(u,v)
        other = "dot" if kind == "det" else "det"
        sign = (-1 if a == 1 else 1) if kind == "det" else (1 if a == 1 else -1)
        return sign * self.atom(other, p, q)

    def det(self, u, v):
        return sympy.Add(
            *[cu * cv * self._pair("det", ku, kv) for ku, cu in u.items() for kv, cv in v.items()]
        )

    def dot(self, u, v):
        return sympy.Add(
            *[cu * cv * self._pair("dot", ku, kv) for ku, cu in u.items() for kv, cv in v.items()]
        )

    def divide(self, a, b):
        return a / b

    def parallel_ratio(self, u, v):
        """``u / v`` for parallel vectors as ``⟨u, w⟩ / ⟨v, w⟩``, w = OP + (7/3)·J(OP) (P the second free
        point): the same direction as :meth:`CoordinateBackend.parallel_ratio` in Chou's frame."""
        if len(self.free) < 2:
            return self.dot(u, v) / self.dot(v, v)
        k = CoordinateBackend.RATIO_DIRECTION[1]
        w = {(self.free[1], 0): sympy.Integer(1), (self.free[1], 1): k}
        den = self.dot(v, w)
        if self.is_zero(den):
            return self.dot(u, v) / self.dot(v, v)
        return self.dot(u, w) / den

    def components(self, u):
        ref = {(self.free[1], 0): 1} if len(self.free) > 1 else {}
        return [self.det(u, ref), self.dot(u, ref)]

    def is_zero(self, s):
        return sympy.cancel(sympy.together(s)) == 0

    def param(self, name):
        sym = sympy.Symbol(name)
        if sym not in self.params:
            self.params.append(sym)
        return sym

    def free_point(self, name):
        self.order.append(name)
        self.free.append(name)
        return self.point(name)

    def point(self, name):
        return {} if self.order.index(name) == 0 else {(name, 0): sympy.Integer(1)}

    def define(self, name, vec, ndg=()):
        for expr, text in ndg:
            if self.is_zero(expr):
                raise DegenerateConstruction(f"degenerate construction: {text} fails identically")
            self.ndg.append((expr, text))
        self.order.append(name)
        self.rules[name] = vec
        return self.point(name)

    def define_quadratic(self, name, *args, **kw):
        raise NotSupported(f"{name} is not constructible by a rational rule (line-circle or circle-circle)")


def vector_model(statement):
    """The :class:`VectorBackend` of a constructive statement and its conclusion scalars (atoms)."""
    if statement.is_algebraic:
        raise NotSupported("an algebraic statement has no construction")
    if statement.assumptions:
        raise NotSupported("non-constructive hypotheses ('assume'): the area method needs constructions")
    backend = VectorBackend()
    builder = Builder(statement, backend).build()
    concl = []
    for call in statement.conclusions:
        concl += predicate(backend, call.name, _predicate_args(builder, call))
    return backend, concl


__all__ = ["VectorBackend", "vector_model"]
