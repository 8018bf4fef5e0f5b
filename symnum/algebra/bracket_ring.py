"""The bracket ring of Bondyfalat 2000, Part II §1.2 (Remark 18): :class:`BracketPolynomial` in canonical
form, with 𝓗 and 𝓠 atoms, and its constructors (:func:`bracket`, :func:`hyperplane`, :func:`dot`,
:func:`constant`). The public door is :mod:`symnum.algebra.brackets`.
"""

import functools
import itertools
import re
from fractions import Fraction

import numpy as np
import sympy

from symnum._sympy import as_sympy
from symnum.numbers import Exact

from .bracket_eval import (
    compile_polynomial,
    evaluate,
    to_sympy,
)
from .bracket_points import INFINITY, point_key, sort_with_sign


def _bracket_key(b):
    return tuple(point_key(p) for p in b)


def _coefficient(c):
    """A sympy coefficient from a number or a sympy expression; text is refused (never parsed)."""
    if isinstance(c, str):
        raise TypeError("coefficients must be numbers or sympy expressions, not text (see brackets.parse)")
    if isinstance(c, Fraction):
        return sympy.Rational(c.numerator, c.denominator)
    return as_sympy(c)


# the zero test of the exact coefficients (symnum.numbers): polynomials, zero when their expansion is
_is_zero = Exact(simplify=sympy.expand).is_zero


def _monomial(brackets=(), dots=()):
    """Canonical monomial key: (sorted brackets, sorted Q-pairs)."""
    return tuple(sorted(brackets, key=_bracket_key)), tuple(sorted(dots, key=_bracket_key))


class BracketPolynomial:
    """A polynomial in brackets of rank ``d``, with 𝓗 and 𝓠 atoms (Bondyfalat 2000, II Remark 18).

    Build one with :func:`bracket`, :func:`hyperplane`, :func:`dot`, :func:`parse` and the operators
    ``+ - *`` and ``**`` (integer powers); compare with ``==``. Instances are immutable.

    Parameters
    ----------
    terms : dict
        ``{(brackets, dots): coefficient}`` where ``brackets`` is a tuple of canonical brackets (sorted
        tuples of ``rank`` point names, themselves sorted) and ``dots`` a tuple of sorted name pairs.
        Non-canonical input is canonicalised.
    rank : int
        ``d``, the number of points in a bracket (3: plane, 4: space).

    Attributes
    ----------
    terms : dict
        Canonical ``{monomial: sympy coefficient}`` without zero coefficients.
    rank : int

    Examples
    --------
    >>> from symnum.algebra.brackets import bracket
    >>> p = 2 * bracket("abc") ** 2 - bracket("abc") * bracket("cba")
    >>> print(p)
    3[abc]^2
    >>> p.degree(), sorted(p.points())
    (2, ['a', 'b', 'c'])
    """

    __slots__ = ("terms", "rank", "_hash")

    def __init__(self, terms=None, rank=3):
        if not isinstance(rank, int) or rank < 2:
            raise ValueError(f"rank must be an integer >= 2, got {rank!r}")
        self.rank = rank
        self.terms = {}
        self._hash = None
        for (brackets, dots), c in (terms or {}).items():
            self._add_term(brackets, dots, _coefficient(c))

    def _add_term(self, brackets, dots, c):
        sign = 1
        canon = []
        for b in brackets:
            if len(b) != self.rank:
                raise ValueError(f"bracket {list(b)} has {len(b)} points, rank is {self.rank}")
            s, sb = sort_with_sign(tuple(b))
            sign *= s
            canon.append(sb)
        if sign == 0:
            return
        pairs = [tuple(sorted(pair, key=point_key)) for pair in dots]
        key = _monomial(canon, pairs)
        total = self.terms.get(key, 0) + sign * c
        if _is_zero(total):
            self.terms.pop(key, None)
        else:
            self.terms[key] = total

    @classmethod
    def _from_canonical(cls, terms, rank):
        p = cls.__new__(cls)
        p.rank, p.terms, p._hash = rank, terms, None
        return p

    # --- arithmetic -------------------------------------------------------------------------------
    def _coerce(self, other):
        if isinstance(other, BracketPolynomial):
            if other.rank != self.rank and not (other.is_constant() or self.is_constant()):
                raise ValueError(f"cannot combine brackets of rank {self.rank} and {other.rank}")
            return other
        if isinstance(other, str):
            raise TypeError("use brackets.parse(text) to read a bracket polynomial from text")
        if isinstance(other, (int, Fraction, sympy.Expr)) or np.isscalar(other):
            return constant(other, self.rank)
        return NotImplemented

    def _rank_with(self, other):
        return other.rank if self.is_constant() else self.rank

    def __add__(self, other):
        other = self._coerce(other)
        if other is NotImplemented:
            return other
        terms = dict(self.terms)
        for key, c in other.terms.items():
            total = terms.get(key, 0) + c
            if _is_zero(total):
                terms.pop(key, None)
            else:
                terms[key] = total
        return BracketPolynomial._from_canonical(terms, self._rank_with(other))

    __radd__ = __add__

    def __neg__(self):
        return BracketPolynomial._from_canonical({k: -c for k, c in self.terms.items()}, self.rank)

    def __sub__(self, other):
        other = self._coerce(other)
        if other is NotImplemented:
            return other
        return self + (-other)

    def __rsub__(self, other):
        return (-self) + other

    def __mul__(self, other):
        other = self._coerce(other)
        if other is NotImplemented:
            return other
        terms = {}
        for (b1, q1), c1 in self.terms.items():
            for (b2, q2), c2 in other.terms.items():
                key = _monomial(b1 + b2, q1 + q2)
                total = terms.get(key, 0) + c1 * c2
                if _is_zero(total):
                    terms.pop(key, None)
                else:
                    terms[key] = total
        return BracketPolynomial._from_canonical(terms, self._rank_with(other))

    __rmul__ = __mul__

    def __pow__(self, n):
        if not isinstance(n, int) or n < 0:
            raise ValueError("only non-negative integer powers of a bracket polynomial are defined")
        result = constant(1, self.rank)
        for _ in range(n):
            result = result * self
        return result

    def __eq__(self, other):
        other = self._coerce(other)
        if other is NotImplemented:
            return other
        return (self - other).terms == {}

    def __hash__(self):
        if self._hash is None:
            self._hash = hash((self.rank, frozenset(self.terms.items())))
        return self._hash

    def __bool__(self):
        return bool(self.terms)

    # --- queries ----------------------------------------------------------------------------------
    def is_constant(self):
        """True when no bracket nor 𝓠 atom occurs."""
        return all(key == ((), ()) for key in self.terms)

    def points(self):
        """The set of point names occurring (virtual ∞ points included)."""
        names = set()
        for brackets, dots in self.terms:
            for atom in brackets + dots:
                names.update(atom)
        return names

    def degree(self):
        """Largest number of atoms (brackets and 𝓠 pairs) in a monomial; -1 for the zero polynomial."""
        return max((len(b) + len(q) for b, q in self.terms), default=-1)

    def monomials(self):
        """The monomials ``(brackets, dots)`` in printing order."""
        return sorted(self.terms, key=_monomial_sort_key)

    def coefficient(self, *brackets):
        """Coefficient of a product of brackets (point strings or tuples), with its sign.

        Examples
        --------
        >>> from symnum.algebra.brackets import parse
        >>> parse("[abc][ade] - 2[abd][ace]").coefficient("dba", "ace")
        2
        """
        probe = functools.reduce(lambda x, y: x * y, (bracket(*_split(b)) for b in brackets))
        (key, sign) = next(iter(probe.terms.items()))
        return self.terms.get(key, sympy.Integer(0)) / sign

    def map_points(self, mapping):
        """Rename points by ``mapping`` (a dict or a function); unnamed points are kept.

        Examples
        --------
        >>> from symnum.algebra.brackets import bracket
        >>> print(bracket("abc").map_points({"a": "e", "b": "d"}))
        -[cde]
        """
        rename = (lambda p: mapping.get(p, p)) if isinstance(mapping, dict) else mapping
        result = BracketPolynomial({}, self.rank)
        for (brackets, dots), c in self.terms.items():
            renamed = [tuple(map(rename, b)) for b in brackets]
            result._add_term(renamed, [tuple(map(rename, q)) for q in dots], c)
        return result

    # --- evaluation -------------------------------------------------------------------------------
    def evaluate(self, coordinates, metric=None, H=None):
        """Exact value at given point coordinates (Python ints, Fractions or sympy numbers).

        Parameters
        ----------
        coordinates : dict
            ``name -> sequence of rank numbers`` (homogeneous coordinates).
        metric : sympy.Matrix or nested sequence, optional
            The matrix of 𝓠 (default ``diag(1, ..., 1, 0)``).
        H : sequence, optional
            The covector of 𝓗 (default ``(0, ..., 0, 1)``): fills in the virtual ∞ points unless
            ``coordinates`` gives them.

        Returns
        -------
        sympy.Expr
            An exact number (expanded).

        Examples
        --------
        >>> from symnum.algebra.brackets import bracket, hyperplane
        >>> (bracket("abc") * hyperplane("a")).evaluate({"a": (1, 2, 3), "b": (0, 1, 0), "c": (0, 0, 1)})
        3
        """
        return evaluate(self, coordinates, metric=metric, H=H)

    def compile(self, points=None, constants=None, metric=None, H=None):
        """Batched numpy kernel of point coordinates; see :func:`compile_polynomial`."""
        return compile_polynomial(self, points, constants=constants, metric=metric, H=H)

    def to_sympy(self, symbols, metric=None, H=None):
        """The polynomial in coordinate symbols; see :func:`to_sympy`."""
        return to_sympy(self, symbols, metric=metric, H=H)

    # --- printing ---------------------------------------------------------------------------------
    def __str__(self):
        return _format(self, _atom_text, latex=False)

    def __repr__(self):
        return f"BracketPolynomial({str(self)!r}, rank={self.rank})"

    def _repr_latex_(self):
        return "$" + _format(self, _atom_latex, latex=True) + "$"


def _monomial_sort_key(key):
    brackets, dots = key
    return (len(brackets) + len(dots), [_bracket_key(b) for b in brackets], [_bracket_key(q) for q in dots])


def _is_hyperplane(b):
    """The point x when bracket b is 𝓗(x) = [x ∞1 ... ∞(d-1)] (x sorting before the ∞ points)."""
    d = len(b)
    if b[1:] == INFINITY[: d - 1] and b[0] not in INFINITY:
        return b[0]
    return None


def _names(points, sep=""):
    return sep.join(points) if all(len(p) == 1 for p in points) else ",".join(points)


def _atom_text(kind, atom):
    if kind == "Q":
        return f"Q({atom[0]},{atom[1]})"
    x = _is_hyperplane(atom)
    return f"H({x})" if x is not None else "[" + _names(atom) + "]"


def _atom_latex(kind, atom):
    if kind == "Q":
        return rf"\mathcal{{Q}}({atom[0]},{atom[1]})"
    x = _is_hyperplane(atom)
    if x is not None:
        return rf"\mathcal{{H}}({x})"
    return "[" + _names([p.replace("∞", r"\infty_{") + ("}" if "∞" in p else "") for p in atom], r"\,") + "]"


def _format(p, atom_text, latex):
    if not p.terms:
        return "0"
    pieces = []
    for key in p.monomials():
        c = p.terms[key]
        sign, c = ("-", -c) if c.could_extract_minus_sign() else ("+", c)
        body = _monomial_text(key, atom_text, latex)
        if body and c == 1:
            text = body
        elif c.is_Rational:
            text = (sympy.latex(c) if latex else str(c)) + body
        else:
            text = "(" + (sympy.latex(c) if latex else str(c)) + ")" + body
        pieces.append((sign, text))
    first_sign, first = pieces[0]
    out = ("-" if first_sign == "-" else "") + first
    return out + "".join(f" {s} {t}" for s, t in pieces[1:])


def _monomial_text(key, atom_text, latex):
    brackets, dots = key
    atoms = [("B", b) for b in brackets] + [("Q", q) for q in dots]
    out = []
    for atom, group in itertools.groupby(atoms):
        n = len(list(group))
        text = atom_text(*atom)
        out.append(text if n == 1 else (f"{text}^{{{n}}}" if latex else f"{text}^{n}"))
    return "".join(out)


# --- constructors -----------------------------------------------------------------------------------
def _split(points):
    """Point names from ``"abc"`` (one letter each, digits and primes attached) or a sequence."""
    if isinstance(points, str):
        if "," in points:
            return tuple(p.strip() for p in points.split(","))
        return tuple(re.findall(r"[^\W\d_'][\d']*|∞\d*", points))
    return tuple(points)


def constant(c, rank=3):
    """The constant polynomial ``c``.

    Examples
    --------
    >>> print(constant(sympy.Rational(1, 2)))
    1/2
    """
    return BracketPolynomial({((), ()): c}, rank)


def bracket(*points, rank=None):
    """The bracket ``[p1 ... pd]`` of named points (Bondyfalat 2000, II §1.1: determinant ``|p1,...,pd|``).

    Parameters
    ----------
    *points : str
        Either ``d`` names, or one string of one-letter names (``"abc"``; digits/primes stay attached to
        their letter: ``"a1b1c'"`` is ``a1, b1, c'``), or one comma-separated string.
    rank : int, optional
        Checked against the number of points when given.

    Examples
    --------
    >>> print(bracket("cab"), bracket("p1", "p10", "p2"), bracket("x,y,z,w"))
    [abc] -[p1,p2,p10] -[wxyz]
    """
    names = _split(points[0]) if len(points) == 1 else tuple(points)
    if rank is not None and len(names) != rank:
        raise ValueError(f"a bracket of rank {rank} needs {rank} points, got {list(names)}")
    return BracketPolynomial({((names,), ()): 1}, len(names))


def hyperplane(point, rank=3, at=None):
    """𝓗(point): the linear form of the line (plane) at infinity (Bondyfalat 2000, II §1.2, affine part).

    Parameters
    ----------
    point : str
    rank : int
        3 in the plane, 4 in space.
    at : sequence of str, optional
        ``rank - 1`` named points spanning the hyperplane at infinity (e.g. ``("I", "J")``): then 𝓗(x) is
        the bracket ``[x I J]``. Default: the virtual points :data:`INFINITY`, printed ``H(x)``.

    Examples
    --------
    >>> print(hyperplane("a"), hyperplane("a", at="IJ"), hyperplane("a", rank=4))
    H(a) [IJa] H(a)
    """
    spanning = INFINITY[: rank - 1] if at is None else _split(at)
    if len(spanning) != rank - 1:
        raise ValueError(f"the hyperplane at infinity in rank {rank} is spanned by {rank - 1} points")
    return bracket(point, *spanning)


def dot(x, y, rank=3):
    """𝓠(x, y): the metric's symmetric bilinear form on two points (Bondyfalat 2000, II Remark 18).

    Examples
    --------
    >>> print(dot("b", "a") * 2)
    2Q(a,b)
    """
    return BracketPolynomial({((), ((x, y),)): 1}, rank)
