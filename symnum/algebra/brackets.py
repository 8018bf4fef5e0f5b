"""Bracket polynomials of named points: the bracket ring of Bondyfalat 2000, Part II §1.2 (Remark 18).

A *bracket* ``[a b c]`` is the determinant of the homogeneous coordinates of ``d`` named points (``d = 3``
for the plane, ``d = 4`` for space). A :class:`BracketPolynomial` is a polynomial in brackets with exact
(sympy) coefficients, plus two kinds of extra atoms the thesis's "algebra of determinants" needs
(Remark 18):

* the linear form 𝓗 of the line/plane at infinity, ``H(x)``. It is stored as the bracket
  ``[x ∞1 … ∞(d-1)]`` of ``x`` with ``d - 1`` *virtual points* spanning the hyperplane at infinity
  (:data:`INFINITY`), so that straightening treats 𝓗 like any other bracket (every linear form is such a
  bracket). Numerically the virtual points default to a chart in which 𝓗(x) is the last coordinate;
* the symmetric bilinear form 𝓠 of the metric, ``Q(x, y)`` (:func:`dot`), kept as a commuting atom; its
  matrix is chosen at evaluation time (default ``diag(1, …, 1, 0)``, the Euclidean absolute).

Canonical form: the letters of a bracket are sorted (natural order of names, ``p2 < p10``) with the sign of
the permutation; a bracket with a repeated point is 0.

Examples
--------
>>> from symnum.algebra.brackets import bracket, parse
>>> p = bracket("abc") * bracket("ade") - bracket("abd") * bracket("ace")
>>> print(p)
[abc][ade] - [abd][ace]
>>> bracket("bac") == -bracket("abc"), bracket("aab") == 0
(True, True)
>>> parse("[abc][ade] - [abd][ace]") == p
True
>>> p.evaluate({"a": (1, 0, 0), "b": (0, 1, 0), "c": (0, 0, 1), "d": (1, 1, 1), "e": (1, 2, 3)})
3
"""

from .bracket_eval import (
    BracketKernel,
    compile_polynomial,
    default_metric,
    evaluate,
    infinity_points,
    to_sympy,
)
from .bracket_parse import parse_polynomial
from .bracket_points import INFINITY, point_key, sort_with_sign
from .bracket_ring import BracketPolynomial, bracket, constant, dot, hyperplane

__all__ = [
    "INFINITY",
    "BracketKernel",
    "BracketPolynomial",
    "bracket",
    "compile_polynomial",
    "constant",
    "default_metric",
    "dot",
    "evaluate",
    "hyperplane",
    "infinity_points",
    "parse",
    "point_key",
    "sort_with_sign",
    "to_sympy",
]


def parse(text, rank=None):
    """Read a bracket polynomial from text with our own grammar (never ``eval``/``sympify``).

    See :mod:`symnum.algebra.bracket_parse` for the syntax (``"[abc][ade] - 2[abd][ace]"``,
    ``"|A,B,C|^2"``, ``"H(a)[bcd] - 1/2 Q(a,b)"``).

    Examples
    --------
    >>> print(parse("-[acb] + 1/2 [a1,b,c]^2"))
    [abc] + 1/2[a1,b,c]^2
    """
    return parse_polynomial(text, rank=rank)
