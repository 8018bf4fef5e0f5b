"""symnum.algebra: one multivector core for Grassmann–Cayley and Clifford algebra.

Bondyfalat 2000 Part II ch. 1 (Grassmann–Cayley: bracket, join, meet, Hodge, Plücker) and Richard 2011
Part I ch. 1 / App. B (Clifford: geometric product, contractions, rotors) on one sparse multivector type
:class:`Multivector` of an :class:`Algebra` of any metric (Euclidean, ``signature=(p, q, r)`` or a full
symmetric matrix). Coefficients are ints, Fractions, sympy expressions or numpy arrays of one batch shape;
products run straight-line code generated once per pair of blade supports and cached.

Bracket polynomials of *named* points (Bondyfalat 2000 II §1.2: the dictionary of geometric properties,
straightening to the standard-tableau normal form, compilation to batched kernels) live in
:mod:`symnum.algebra.brackets`, :mod:`~symnum.algebra.straighten`, :mod:`~symnum.algebra.bracket_gc` and
:mod:`~symnum.algebra.dictionary`; :func:`bracket`, :func:`join` and :func:`meet` accept either
coordinates (numeric or exact multivectors) or point names (symbolic expansion).

Operators: ``*`` geometric, ``^`` outer = join (the thesis's ∨), ``&`` regressive = meet (the thesis's ∧),
``~`` reverse, ``>>`` versor sandwich. Bondyfalat writes ∨ for join and ∧ for meet, the reverse of the
geometric-algebra symbols used here.

Examples
--------
>>> import sympy
>>> from symnum.algebra import Algebra, bracket, rotor
>>> alg = Algebra(3)
>>> line_1 = alg.vector([1, 0, 1]) ^ alg.vector([0, 1, 1])   # the line through two points of ℙ²
>>> line_2 = alg.vector([1, 1, 1]) ^ alg.vector([2, 0, 1])
>>> line_1 & line_2                                          # their intersection (1 : -1 : 0), Def. 12
Multivector(Algebra(3): e1 - e2)
>>> R = rotor(alg.e13, sympy.pi / 3)
>>> (R >> alg.e3).coefficients()
[-sqrt(3)/2, 0, 1/2]
"""

from . import clifford as _clifford
from . import dictionary
from . import straighten as _straighten
from .algebras import Algebra
from .bracket_gc import GCExpression, point, points
from .bracket_parse import BracketSyntaxError
from .brackets import BracketKernel, BracketPolynomial, compile_polynomial, evaluate, to_sympy
from .brackets import parse as parse_brackets
from .clifford import *  # noqa: F403 (its whole public API; __all__ below lists it from clifford.__all__)
from .dictionary import BracketRatio
from .grassmann import (
    bracket,
    cap,
    extensor,
    hyperplane,
    integral,
    is_extensor,
    join,
    meet,
    meet_printed,
    meet_prop24_printed,  # noqa: F401 (the deprecated alias of meet_printed stays importable)
    meet_shuffle,
    meet_split_b,
    plucker,
    plucker_relations,
    shuffles,
)
from .multivector import Multivector
from .straighten import *  # noqa: F403 (its whole public API; __all__ below lists it)


def geometric(a, b):
    """Geometric product ``a b``."""
    return a * b


def outer(a, b):
    """Outer product ``a ∧ b`` (GA) — the thesis's join ``a ∨ b`` (Bondyfalat 2000 Def. 10)."""
    return a ^ b


def left_contraction(a, b):
    """Left contraction ``a ⌋ b``."""
    return a.left_contraction(b)


def right_contraction(a, b):
    """Right contraction ``a ⌊ b``."""
    return a.right_contraction(b)


def scalar_product(a, b):
    """Scalar product ``⟨a b⟩_0`` (a grade-0 multivector)."""
    return a.scalar_product(b)


def regressive(a, b):
    """Regressive product ``a & b`` — the thesis's meet ``a ∧ b`` (Bondyfalat 2000 Def. 12)."""
    return a & b


def hodge(a):
    """Hodge star of Bondyfalat 2000 Def. 15 (metric-free, ``|e| = 1``)."""
    return a.hodge()


def dual(a, pseudoscalar=None):
    """Metric dual ``a I^{-1}`` (Richard 2011 §1: ``e1* = −e2`` in 2D)."""
    return a.dual(pseudoscalar)


def undual(a, pseudoscalar=None):
    """Inverse of :func:`dual`: ``a I``."""
    return a.undual(pseudoscalar)


def sandwich(versor, x):
    """Grade-preserving sandwich ``V x̂ Ṽ`` (``versor >> x``)."""
    return versor >> x


__all__ = [
    "Algebra",
    "Multivector",
    # products
    "geometric",
    "outer",
    "left_contraction",
    "right_contraction",
    "scalar_product",
    "regressive",
    "sandwich",
    "hodge",
    "dual",
    "undual",
    # Clifford (every public name of symnum.algebra.clifford)
    *_clifford.__all__,
    # Grassmann–Cayley
    "bracket",
    "join",
    "meet",
    "extensor",
    "hyperplane",
    "integral",
    "cap",
    "shuffles",
    "meet_shuffle",
    "meet_split_b",
    "meet_printed",
    "plucker",
    "plucker_relations",
    "is_extensor",
    # bracket polynomials (symbolic layer: named points)
    "BracketPolynomial",
    "BracketKernel",
    "BracketRatio",
    "BracketSyntaxError",
    "GCExpression",
    "point",
    "points",
    "parse_brackets",
    "evaluate",
    "to_sympy",
    "compile_polynomial",
    # straightening (every public name of symnum.algebra.straighten)
    *_straighten.__all__,
    "dictionary",
]
