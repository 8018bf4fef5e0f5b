"""Join and meet of named points, lines and planes, expanded into brackets (Cayley expansion).

A :class:`GCExpression` is a linear combination of extensors of *named* points (``a ^ b`` is the line
``ab``) whose coefficients are :class:`~symnum.algebra.brackets.BracketPolynomial`. Joining and meeting
such expressions (bilinearly) expands any incidence construction into brackets; an expression of step 0
or ``d`` *is* a bracket polynomial (:meth:`GCExpression.to_brackets`).

Notation. The thesis (Bondyfalat 2000, Part II §1.1) writes ∨ for the **join** and ∧ for the **meet**;
this library follows the geometric-algebra convention instead: ``^`` is the join (outer product) and
``&`` the meet (regressive product). So the thesis's ``(A∨B) ∧ (C∨D)`` is ``(a ^ b) & (c ^ d)`` here.

Meet, Def. 12 (split of the first factor): for ``A = a_1…a_k``, ``B = b_1…b_h``, ``k + h ≥ d``::

    A & B = Σ_{σ ∈ 𝔖(d-h, k+h-d)} sign(σ) [a_σ(1) … a_σ(d-h) b_1 … b_h] a_σ(d-h+1) ^ … ^ a_σ(k)

(0 when ``k + h < d``). In the plane this gives the intersection of two lines as

    (a ^ b) & (c ^ d) = [acd] b - [bcd] a

(the thesis's point ``I = |C,D,F| E − |C,D,E| F`` for ``(E∨F)∧(C∨D)`` is the same projective point with
the opposite sign; spec §1.3). The split of the second factor is available as a cross-check in its
corrected form (spec §12, Prop. 24: the kept block first) and in the printed one.

Examples
--------
>>> from symnum.algebra.bracket_gc import points
>>> a, b, c, d = points("abcd")
>>> print((a ^ b) & (c ^ d))
-[bcd] a + [acd] b
>>> e, f = points("ef")
>>> x = (a ^ b) & (c ^ d)
>>> print((x ^ e ^ f).to_brackets())
[acd][bef] - [aef][bcd]
"""

import itertools

import sympy

from symnum import kernels
from symnum.algebra.bracket_eval import BracketKernel, to_sympy
from symnum.algebra.bracket_points import point_key, sort_with_sign
from symnum.algebra.bracket_ring import BracketPolynomial, _split, bracket, constant

__all__ = ["GCExpression", "point", "points", "join", "meet"]


def _shuffle_sign(chosen, n):
    """Sign of the shuffle putting positions ``chosen`` (sorted) first among ``range(n)``."""
    size = len(chosen)
    return (-1) ** (sum(chosen) - size * (size - 1) // 2)


class GCExpression:
    """A linear combination of extensors of named points, with bracket-polynomial coefficients.

    Build one with :func:`point` / :func:`points` and the operators ``^`` (join, thesis ∨), ``&`` (meet,
    thesis ∧), ``+``, ``-`` and ``*`` by scalars or bracket polynomials.

    Attributes
    ----------
    rank : int
        ``d``: 3 in the plane, 4 in space.
    terms : dict
        ``{sorted tuple of point names: BracketPolynomial}``; all keys have the same length, the step.
    """

    __slots__ = ("rank", "terms", "_step")

    def __init__(self, terms, rank, step=None):
        self.rank = rank
        self.terms = {}
        for ext, c in terms.items():
            sign, key = sort_with_sign(tuple(ext))
            if sign == 0 or len(key) > rank:
                continue
            total = self.terms.get(key, constant(0, rank)) + sign * c
            if total == 0:
                self.terms.pop(key, None)
            else:
                self.terms[key] = total
        steps = {len(k) for k in self.terms}
        if len(steps) > 1:
            raise ValueError(f"mixed steps {sorted(steps)} in one GC expression")
        self._step = steps.pop() if steps else step

    @property
    def step(self):
        """Number of points of each extensor (1 point, 2 line, 3 plane in space); None for 0."""
        return self._step

    def __repr__(self):
        return f"GCExpression({str(self)!r}, rank={self.rank})"

    def __str__(self):
        if not self.terms:
            return "0"
        pieces = []
        for ext in sorted(self.terms, key=lambda e: [point_key(p) for p in e]):
            c = self.terms[ext]
            name = "".join(ext) if all(len(p) == 1 for p in ext) else "^".join(ext)
            text = str(c)
            if len(c.terms) > 1:
                text = f"({text})"
            if not ext:
                pieces.append(text)
            elif text == "1":
                pieces.append(name)
            elif text == "-1":
                pieces.append("-" + name)
            else:
                pieces.append(f"{text} {name}")
        out = pieces[0]
        for piece in pieces[1:]:
            out += f" - {piece[1:]}" if piece.startswith("-") else f" + {piece}"
        return out

    def _repr_latex_(self):
        return f"$\\mathtt{{{self}}}$"

    # --- arithmetic -------------------------------------------------------------------------------
    def _check(self, other):
        if not isinstance(other, GCExpression):
            return NotImplemented
        if other.rank != self.rank:
            raise ValueError(f"cannot combine GC expressions of rank {self.rank} and {other.rank}")
        return other

    def __add__(self, other):
        other = self._check(other)
        if other is NotImplemented:
            return other
        merged = dict(self.terms)
        for ext, c in other.terms.items():
            merged[ext] = merged[ext] + c if ext in merged else c
        return GCExpression(merged, self.rank, self.step or other.step)

    def __neg__(self):
        return GCExpression({e: -c for e, c in self.terms.items()}, self.rank, self.step)

    def __sub__(self, other):
        return self + (-other)

    def __mul__(self, scalar):
        if isinstance(scalar, GCExpression):
            raise TypeError("use ^ (join) or & (meet) between GC expressions")
        return GCExpression({e: c * scalar for e, c in self.terms.items()}, self.rank, self.step)

    __rmul__ = __mul__

    def __xor__(self, other):
        return join(self, other)

    def __and__(self, other):
        return meet(self, other)

    def __eq__(self, other):
        other = self._check(other)
        if other is NotImplemented:
            return other
        return not (self - other).terms

    __hash__ = None

    def is_zero(self):
        """True when the expression vanishes for every configuration of its points.

        ``X`` of step ``k`` is 0 iff ``X ^ g`` is the zero bracket polynomial for a generic
        ``(d-k)``-extensor ``g`` (fresh points ``ξ1, ξ2, …``); that is decided by straightening.
        ``==`` instead compares the expressions term by term.
        """
        from symnum.algebra.straighten import straighten

        if self.step is None or not self.terms:
            return True
        fresh = [f"ξ{i + 1}" for i in range(self.rank - self.step)]
        generic = join(*(point(n, self.rank) for n in fresh)) if fresh else None
        full = self if generic is None else join(self, generic)
        return straighten(full.to_brackets()) == 0

    def equivalent(self, other):
        """True when ``self - other`` vanishes identically (see :meth:`is_zero`)."""
        return (self - other).is_zero()

    # --- conversions ------------------------------------------------------------------------------
    def to_brackets(self):
        """The bracket polynomial of a step-0 expression, or of a step-d one (coefficient of the integral
        ``e``, Prop. 27 (iii): ``b_1 ∨ … ∨ b_d = |b_1, …, b_d| e``).

        Examples
        --------
        >>> a, b, c = points("abc")
        >>> print((c ^ a ^ b).to_brackets(), ((a ^ b) & c).to_brackets())
        [abc] [abc]
        """
        if self.step not in (0, self.rank, None):
            raise ValueError(
                f"a step-{self.step} expression is not a bracket polynomial (step 0 or {self.rank})"
            )
        total = constant(0, self.rank)
        for ext, c in self.terms.items():
            total = total + (c * bracket(*ext) if ext else c)
        return total

    def plucker(self, symbols):
        """Plücker coordinates (Def. 9) as sympy expressions, indices in lexicographic order.

        A step-1 expression gives the point's ``d`` homogeneous coordinates. ``symbols`` maps each point
        name to its coordinates (symbols or numbers).

        Examples
        --------
        >>> import sympy
        >>> a, b, c, d = points("abcd")
        >>> x = (a ^ b) & (c ^ d)
        >>> xy = {"a": (0, 0, 1), "b": (1, 1, 1), "c": (1, 0, 1), "d": (0, 1, 1)}
        >>> [sympy.Rational(v, x.plucker(xy)[2]) for v in x.plucker(xy)]
        [1/2, 1/2, 1]
        """
        k = self.step or 0
        out = []
        for rows in itertools.combinations(range(self.rank), k):
            total = sympy.Integer(0)
            for ext, c in self.terms.items():
                minor = sympy.Matrix([[symbols[p][r] for p in ext] for r in rows]).det() if k else 1
                total += to_sympy(c, symbols) * minor
            out.append(sympy.expand(total))
        return out

    def compile(self, point_names=None):
        """A batched numpy kernel of the Plücker coordinates (shape ``batch + (C(d, k),)``).

        Each point argument has shape ``batch + (d,)``; see
        :func:`symnum.algebra.brackets.compile_polynomial` for the conventions.

        Examples
        --------
        >>> import numpy as np
        >>> a, b, c, d = points("abcd")
        >>> k = ((a ^ b) & (c ^ d)).compile()
        >>> pts = np.random.default_rng(1).standard_normal((4, 10, 3))
        >>> x = k(*pts)
        >>> bool(np.allclose(np.linalg.det(np.stack([x, pts[0], pts[1]], -1)), 0))
        True
        """
        names = set().union(*(set(e) for e in self.terms), *(c.points() for c in self.terms.values()))
        point_names = tuple(point_names or sorted(names, key=point_key))
        symbols = {n: sympy.symbols(f"p{i}_0:{self.rank}") for i, n in enumerate(point_names)}
        return BracketKernel(self, point_names, kernels.compile(self.plucker(symbols), inputs=symbols))


def point(name, rank=3):
    """The 1-extensor of a named point.

    Examples
    --------
    >>> print(point("a") ^ point("b"))
    ab
    """
    return GCExpression({(name,): constant(1, rank)}, rank)


def points(names, rank=3):
    """Several named points at once: ``a, b, c = points("abc")`` (or ``points(["p1", "p2"])``).

    Examples
    --------
    >>> a, b = points("ab", rank=4)
    >>> (a ^ b).step, (a ^ b).rank
    (2, 4)
    """
    return tuple(point(n, rank) for n in _split(names))


def _as_expression(x, rank):
    if isinstance(x, GCExpression):
        return x
    if isinstance(x, str):
        return GCExpression({_split(x): constant(1, rank)}, rank)
    raise TypeError(f"expected a GCExpression or a string of point names, got {type(x).__name__}")


def join(*factors, rank=None):
    """Join (thesis ∨, Def. 10; ``^`` here) of GC expressions or strings of point names.

    Examples
    --------
    >>> print(join("ab", "c"), join("a", "b", "a"))
    abc 0
    """
    rank = rank or next((f.rank for f in factors if isinstance(f, GCExpression)), 3)
    exprs = [_as_expression(f, rank) for f in factors]
    result = exprs[0]
    for other in exprs[1:]:
        terms = {}
        for e1, c1 in result.terms.items():
            for e2, c2 in other.terms.items():
                key = e1 + e2
                terms[key] = terms[key] + c1 * c2 if key in terms else c1 * c2
        result = GCExpression(terms, rank, (result.step or 0) + (other.step or 0))
    return result


def _meet_extensors(a, b, rank, form):
    """Meet of two extensors (tuples of names) as {extensor: BracketPolynomial}."""
    k, h = len(a), len(b)
    if k + h < rank:
        return {}
    out = {}
    if form == "A":  # Def. 12: split A, bracket the first d - h letters with B
        for chosen in itertools.combinations(range(k), rank - h):
            rest = tuple(a[i] for i in range(k) if i not in chosen)
            coeff = _shuffle_sign(chosen, k) * bracket(*(a[i] for i in chosen), *b)
            out[rest] = out[rest] + coeff if rest in out else coeff
        return out
    kept = k + h - rank
    for chosen in itertools.combinations(range(h), kept):
        rest = tuple(b[i] for i in range(h) if i not in chosen)
        if form == "B":  # corrected Prop. 24 (spec §12): kept block first in the shuffle
            sign = _shuffle_sign(chosen, h)
        elif form == "B-printed":  # Prop. 24 as printed: bracketed block first
            sign = _shuffle_sign(tuple(i for i in range(h) if i not in chosen), h)
        else:
            raise ValueError(f"form must be 'A', 'B' or 'B-printed', got {form!r}")
        ext = tuple(b[i] for i in chosen)
        coeff = sign * bracket(*a, *rest)
        out[ext] = out[ext] + coeff if ext in out else coeff
    return out


def meet(x, y, rank=None, form="A"):
    """Meet (thesis ∧, Def. 12; ``&`` here) of two GC expressions, extended bilinearly (Def. 13).

    Parameters
    ----------
    x, y : GCExpression or str
    form : {"A", "B", "B-printed"}
        ``"A"``: Def. 12 (split of ``x``); ``"B"``: split of ``y``, the corrected Prop. 24 (spec §12);
        ``"B-printed"``: Prop. 24 as printed, off by ``(-1)^((d-k)(k+h-d))``.

    Examples
    --------
    >>> a, b, c, d = points("abcd")
    >>> print(meet(a ^ b, c ^ d, form="B"))
    [abd] c - [abc] d
    >>> meet(a ^ b, c ^ d).equivalent(meet(a ^ b, c ^ d, form="B"))   # the same vector (Cramer)
    True
    >>> meet(a ^ b, c ^ d, form="B-printed").equivalent(-meet(a ^ b, c ^ d))
    True
    """
    rank = rank or next((f.rank for f in (x, y) if isinstance(f, GCExpression)), 3)
    x, y = _as_expression(x, rank), _as_expression(y, rank)
    terms = {}
    for e1, c1 in x.terms.items():
        for e2, c2 in y.terms.items():
            for ext, c in _meet_extensors(e1, e2, rank, form).items():
                value = c1 * c2 * c
                terms[ext] = terms[ext] + value if ext in terms else value
    step = None if x.step is None or y.step is None else max(x.step + y.step - rank, 0)
    return GCExpression(terms, rank, step)


def as_polynomial(x):
    """A bracket polynomial from a step-0 / step-d GC expression (identity on a BracketPolynomial)."""
    return x if isinstance(x, BracketPolynomial) else x.to_brackets()
