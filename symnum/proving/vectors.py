"""The vector backend of the construction semantics: points as rules in earlier points (area method).

:class:`VectorBackend` keeps each constructed point as a vector over the earlier points (vectors from
the first free point O) for the Chou–Gao–Zhang area/vector method (Bondyfalat 2000, III §1.2.2); the
construction rules themselves are :class:`~symnum.proving.model.Builder`'s, written once for every
backend.

The scalars are rational functions of the exact engine (:class:`~symnum.polys.fraction.FracField` over
ℤ, kept coprime by FLINT's gcd) in the *invariants* ``[P,Q]`` (2-D determinant of OP, OQ, a signed
double area) and ``<P,Q>`` (dot product), the free parameters ``t_X`` of points on lines and circles, and
the roots ``t_X`` of the quadratic constructions (a line and a circle without a known common point, see
:meth:`VectorBackend.define_quadratic`). The invariants appear while the statement is built, so the
field has a fixed number of *slots* given out in order of first use; a statement that needs more is
built again in a larger field (:func:`vector_model`).

Examples
--------
>>> from symnum.proving import corpus_statement
>>> st = corpus_statement("reflection-equidistant")   # Q = mirror(P, line(A, B)): AP = AQ
>>> backend, (concl,) = vector_model(st)
>>> {key: backend.to_sympy(c) for key, c in backend.rules["Q"].items()}, backend.to_sympy(concl)
({('B', 0): 2*<B,P>/<B,B>, ('P', 0): -1}, <P,P> - <Q,Q>)
"""

from fractions import Fraction
from numbers import Integral

import flint
import sympy

from symnum.polys.fraction import FracElement, FracField
from symnum.polys.ring import _format

from .backends import CoordinateBackend
from .construction import Builder
from .errors import DegenerateConstruction, NotSupported
from .predicates import _predicate_args, predicate


class FieldFull(Exception):
    """Every slot of the backend's field is in use: build the statement again with more slots."""


class VectorBackend:
    """Vectors are ``{(point, turned): coefficient}`` over earlier points; scalars are engine fractions.

    Attributes
    ----------
    field : FracField
        Rational functions over ℤ in `capacity` slot variables ``s0, s1, …``.
    names : list of str
        The meaning of each slot in use: ``[P,Q]``, ``<P,Q>`` or ``t_X``.
    atoms : dict
        ``slot -> (kind, P, Q)`` for the invariants (``kind`` is ``"det"`` or ``"dot"``).
    params, roots : list of int
        Slots of the free parameters (points on lines and circles) and of the quadratic roots.
    quadratics : dict
        ``point -> (slot, a, b, c)``: the point's root t satisfies ``a t² + b t + c = 0`` (FLINT
        polynomials in the slots of earlier points).
    rules : dict
        ``point -> vector`` over earlier points, for every constructed point.

    Notes
    -----
    O is the first free point; ``J`` (quarter turn) is removed with ``det(Ju, v) = −⟨u, v⟩`` and
    ``⟨Ju, v⟩ = det(u, v)``.
    """

    def __init__(self, capacity=32):
        self.capacity = capacity
        self.field = FracField([f"s{i}" for i in range(capacity)], "ZZ")
        self.ctx = self.field.ring.ctx
        self._one_raw = self.ctx.constant(1)
        self._gens = [FracElement(self.field, g, self._one_raw) for g in self.ctx.gens()]
        self.one = FracElement(self.field, self._one_raw, self._one_raw)
        self.zero = FracElement(self.field, self.ctx.from_dict({}), self._one_raw)
        self.names, self.atoms, self.params, self.roots = [], {}, [], []
        self._slots = {}  # (kind, P, Q) or ("param", name) -> slot
        self._by_point = {}  # point -> slots of the invariants involving it
        self.order, self.free, self.rules, self.quadratics, self.ndg = [], [], {}, {}, []
        self._position = {}
        self.expansions = {}  # slot -> its value by the rule of its newest point (area.py's cache)

    # scalars -----------------------------------------------------------------------------------------
    def scalar(self, value):
        """An element of the field from a fraction of the field, an integer or an exact rational."""
        if isinstance(value, FracElement):
            return value
        if isinstance(value, Integral):
            return FracElement(self.field, self.ctx.constant(int(value)), self._one_raw)
        if isinstance(value, sympy.Rational):
            p, q = int(value.p), int(value.q)
        elif isinstance(value, (Fraction, flint.fmpq)):
            p, q = (
                int(value.numerator if isinstance(value, Fraction) else value.p),
                int(value.denominator if isinstance(value, Fraction) else value.q),
            )
        else:
            raise NotSupported(f"the area method needs exact rational numbers, not {value!r}")
        return FracElement(self.field, self.ctx.constant(p), self.ctx.constant(q))

    constant = scalar  # the Builder's name for the conversion of numbers

    def _slot(self, key, name):
        slot = self._slots.get(key)
        if slot is None:
            slot = len(self.names)
            if slot >= self.capacity:
                raise FieldFull(f"more than {self.capacity} invariants")
            self._slots[key] = slot
            self.names.append(name)
        return slot

    def gen(self, slot):
        return self._gens[slot]

    def text(self, s):
        """A scalar as text in the names of its slots (``[P,Q]``, ``<P,Q>``, ``t_X``), terms in the field's
        order: the engine's printing, for the trace."""
        s = self.scalar(s)
        num, den = (_format(p, self.names) for p in (s.num, s.den))
        if s.den.is_one():
            return num
        num = f"({num})" if len(s.num) > 1 else num
        return f"{num}/({den})" if len(s.den) > 1 else f"{num}/{den}"

    def to_sympy(self, s):
        """A scalar as a SymPy expression in symbols named ``[P,Q]``, ``<P,Q>``, ``t_X`` (for printing)."""
        s = self.scalar(s)
        syms = [sympy.Symbol(n) for n in self.names]
        num, den = (_sympy_poly(p, syms) for p in (s.num, s.den))
        return num * sympy.Rational(1, int(den)) if den.is_Integer else num / den

    # vector algebra ----------------------------------------------------------------------------------
    def add(self, u, v):
        out = dict(u)
        for k, c in v.items():
            c = out[k] + c if k in out else c
            if c:
                out[k] = c
            else:
                out.pop(k, None)
        return out

    def sub(self, u, v):
        return self.add(u, self.scale(v, -1))

    def scale(self, u, s):
        s = self.scalar(s)
        return {k: s * c for k, c in u.items()} if s else {}

    def zero_vector(self):
        return {}

    def J(self, u):
        out = {}
        for (p, turns), c in u.items():
            key = (p, 1 - turns)  # J J = -1
            out = self.add(out, {key: c if turns == 0 else -c})
        return out

    def atom(self, kind, p, q):
        """The invariant ``[p,q]`` (kind ``"det"``) or ``<p,q>`` (``"dot"``) as a field element."""
        ip, iq = self._position[p], self._position[q]
        if ip == 0 or iq == 0 or (kind == "det" and p == q):
            return self.zero
        sign = 1
        if ip > iq:
            p, q = q, p
            sign = -1 if kind == "det" else 1
        key = (kind, p, q)
        slot = self._slots.get(key)
        if slot is None:
            slot = self._slot(key, f"[{p},{q}]" if kind == "det" else f"<{p},{q}>")
            self.atoms[slot] = key
            for point in {p, q}:
                self._by_point.setdefault(point, []).append(slot)
        g = self._gens[slot]
        return g if sign == 1 else -g

    def slots_of(self, point):
        """Slots of the invariants that involve `point`."""
        return self._by_point.get(point, [])

    def _pair(self, kind, key1, key2):
        (p, a), (q, b) = key1, key2
        if a == b:
            return self.atom(kind, p, q)
        # one side turned: det(Ju, v) = -<u,v>, det(u, Jv) = <u,v>, <Ju,v> = det(u,v), <u,Jv> = -det(u,v)
        other = "dot" if kind == "det" else "det"
        sign = (-1 if a == 1 else 1) if kind == "det" else (1 if a == 1 else -1)
        s = self.atom(other, p, q)
        return s if sign == 1 else -s

    def _bilinear(self, kind, u, v):
        out = self.zero
        for ku, cu in u.items():
            for kv, cv in v.items():
                pair = self._pair(kind, ku, kv)
                if pair:
                    out = out + cu * cv * pair
        return out

    def det(self, u, v):
        return self._bilinear("det", u, v)

    def dot(self, u, v):
        return self._bilinear("dot", u, v)

    def divide(self, a, b):
        b = self.scalar(b)
        if not b:
            raise DegenerateConstruction("degenerate construction: a division by an expression that is 0")
        return self.scalar(a) / b

    def parallel_ratio(self, u, v):
        """``u / v`` for parallel vectors as ``⟨u, w⟩ / ⟨v, w⟩``, w = OP + (7/3)·J(OP) (P the second free
        point): the same direction as :meth:`CoordinateBackend.parallel_ratio` in Chou's frame."""
        if len(self.free) < 2:
            return self.divide(self.dot(u, v), self.dot(v, v))
        k = self.scalar(CoordinateBackend.RATIO_DIRECTION[1])
        w = {(self.free[1], 0): self.one, (self.free[1], 1): k}
        den = self.dot(v, w)
        if not den:
            return self.divide(self.dot(u, v), self.dot(v, v))
        return self.dot(u, w) / den

    def components(self, u):
        ref = {(self.free[1], 0): self.one} if len(self.free) > 1 else {}
        return [self.det(u, ref), self.dot(u, ref)]

    def is_zero(self, s):
        return not self.scalar(s)

    # points ------------------------------------------------------------------------------------------
    def param(self, name):
        slot = self._slot(("param", name), name)
        if slot not in self.params:
            self.params.append(slot)
        return self._gens[slot]

    def _new_point(self, name):
        self._position[name] = len(self.order)
        self.order.append(name)

    def free_point(self, name):
        self._new_point(name)
        self.free.append(name)
        return self.point(name)

    def point(self, name):
        return {} if self._position[name] == 0 else {(name, 0): self.one}

    def check_ndg(self, ndg):
        """Raise :class:`DegenerateConstruction` when a condition fails identically (before dividing)."""
        for expr, text in ndg:
            if self.is_zero(expr):
                raise DegenerateConstruction(f"degenerate construction: {text} fails identically")

    def define(self, name, vec, ndg=()):
        self.check_ndg(ndg)
        self.ndg += list(ndg)
        self._new_point(name)
        self.rules[name] = vec
        return self.point(name)

    def define_quadratic(self, name, base, direction, a, b, c, ndg=()):
        """New point ``base + t·direction`` with ``a t² + b t + c = 0``: t is a new slot (a root).

        The quadratic is kept over one common denominator (its numerators a, b, c are polynomials in
        the invariants of earlier points); :mod:`~symnum.proving.area` reduces by it once the point is
        eliminated, so a proof holds for both roots (both intersections of the line and the circle).
        """
        a, b, c = (self.scalar(x) for x in (a, b, c))
        den = _lcm(_lcm(a.den, b.den), c.den)
        qa, qb, qc = (x.num * _exquo(den, x.den) for x in (a, b, c))
        if qa.is_zero():
            raise DegenerateConstruction(f"{name}: {', '.join(t for _, t in ndg) or 'no intersection'}")
        slot = self._slot(("root", name), f"t_{name}")
        self.roots.append(slot)
        self.quadratics[name] = (slot, qa, qb, qc)
        return self.define(name, self.add(base, self.scale(direction, self._gens[slot])), ndg)

    def define_root(self, name, base, direction, coeffs, ndg=()):
        """A root of degree 3 (an angle trisector): not for the area method, which adjoins square roots."""
        raise NotSupported(
            f"{name}: a construction of degree 3 (an angle trisector): not for the area method"
        )


def _lcm(a, b):
    if a.is_one():
        return b
    if b.is_one():
        return a
    return _exquo(a * b, a.gcd(b))


def _exquo(f, g):
    if g.is_one():
        return f
    q, r = divmod(f, g)
    if not r.is_zero():
        raise ArithmeticError(f"{g} does not divide {f}")
    return q


def _sympy_poly(f, syms):
    """A FLINT polynomial in the slots as a SymPy expression (printing only)."""
    terms = []
    for mono, c in f.terms():
        terms.append(
            sympy.Integer(int(c)) * sympy.Mul(*[s**e for s, e in zip(syms, mono, strict=False) if e])
        )
    return sympy.Add(*terms)


def _capacity(statement):
    """A first guess of the slots a statement needs (its objects, hidden points and parameters)."""
    return 8 + 2 * len(statement.steps)


def vector_model(statement, capacity=None):
    """The :class:`VectorBackend` of a constructive statement and its conclusion scalars.

    The backend's field gets `capacity` slots (default: a guess from the number of steps); a statement
    that needs more is built again with twice as many.
    """
    if statement.is_algebraic:
        raise NotSupported("an algebraic statement has no construction")
    if statement.assumptions:
        raise NotSupported("non-constructive hypotheses ('assume'): the area method needs constructions")
    capacity = capacity or _capacity(statement)
    while True:
        backend = VectorBackend(capacity)
        try:
            builder = Builder(statement, backend).build()
            concl = []
            for call in statement.conclusions:
                concl += [
                    backend.scalar(s) for s in predicate(backend, call.name, _predicate_args(builder, call))
                ]
            return backend, concl
        except FieldFull:
            capacity *= 2
        except ZeroDivisionError as exc:
            raise DegenerateConstruction(f"degenerate construction: {exc}") from None


__all__ = ["FieldFull", "VectorBackend", "vector_model"]
