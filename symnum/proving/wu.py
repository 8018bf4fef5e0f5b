"""Wu–Ritt characteristic sets (Bondyfalat 2000, III §1.1.2) with SymPy at the edge: class, initial, prem,
ascending chains, CharSet (Theorem 10), factorisation over the extension tower and component splitting
(Lemmas 26–27).

The algorithms are those of :mod:`symnum.polys.triangular` on the exact engine; the functions here take
and return SymPy expressions with an explicit variable order ``order = [x_1, …, x_n]`` (smallest first)
and convert once at the edge. :func:`to_ring` gives the engine ring of an order. The polynomial
arguments may also be engine elements (:class:`~symnum.polys.ring.PolyElement`), for which
:func:`pclass`, :func:`lead_var` and :func:`initial` answer in the engine.

For constructive statements the triangular set is built in construction order (spec §11.2 performance
note: a naive CharSet loop on the butterfly does not finish); the general loop is used for algebraic
statements and for non-constructive hypotheses.

Examples
--------
>>> import sympy
>>> x1, x2, u = sympy.symbols("x1 x2 u")
>>> order = [u, x1, x2]
>>> pclass(x1**2 - u, order), initial(u * x2**2 + x1, order)
(2, u)
>>> chain = characteristic_set([x2**2 - x1, x1 - u], order)
>>> [str(p) for p in chain]
['-u + x1', '-u + x2**2']
>>> remainder(x2**4 - u**2, chain, order)
0
"""

import sympy

from symnum._compat import renamed_keywords
from symnum.polys import triangular
from symnum.polys.ring import PolyElement, PolyRing, RingError, prem_raw

from .proof import Deadline


def to_ring(order, exprs=(), domain=None):
    """The engine ring of a variable order (``PolyRing(reversed(order))``: lex, the largest first) and
    the expressions converted into it.

    `domain` ``None`` picks ℤ when every coefficient is an integer, else ℚ (results are then exactly
    SymPy's, whose rings of :mod:`sympy.polys.rings` were used here before).

    Examples
    --------
    >>> x, u = sympy.symbols("x u")
    >>> R, (f,) = to_ring([u, x], [x / 2 - u])
    >>> R, f
    (PolyRing(x, u; QQ; lex), 1/2*x - u)
    """
    gens = list(reversed(order))
    if domain is not None:
        R = PolyRing(gens, domain)
        return R, R.from_sympy_list(exprs)
    try:
        R = PolyRing(gens, "ZZ")
        return R, R.from_sympy_list(exprs)
    except RingError:
        R = PolyRing(gens, "QQ")
        return R, R.from_sympy_list(exprs)


def _engine(p, order):
    return p if isinstance(p, PolyElement) else to_ring(order, [p])[1][0]


def pclass(p, order):
    """Class of `p`: 1 + index of the largest variable of `order` in `p` (0 for a constant)."""
    return triangular.pclass(_engine(p, order))


def lead_var(p, order):
    c = pclass(p, order)
    return order[c - 1] if c else None


def initial(p, order):
    """Leading coefficient of `p` in its class variable (III §1.1.2)."""
    if isinstance(p, PolyElement):
        return triangular.initial(p)
    return triangular.initial(_engine(p, order)).to_sympy()


def prem(f, g, x):
    """Pseudo-remainder of `f` by `g` in `x` (Prop.-Def. 6): ``init(g)^s f = g q + r``."""
    f, g = sympy.sympify(f, strict=True), sympy.sympify(g, strict=True)  # safe: strict, SymPy objects only
    others = sorted((f.free_symbols | g.free_symbols) - {x}, key=str)
    R, (F, G) = to_ring(others + [x], [f, g])
    return R._new(prem_raw(F.raw, G.raw, 0)).to_sympy()


def rank(p, order):
    """Sort key of the partial order on polynomials: (class, degree in the class variable)."""
    return triangular.rank(_engine(p, order))


def is_reduced(p, q, order):
    """Def. 16: `p` is reduced w.r.t. `q` (degree in the class variable of `q` below that of `q`)."""
    _, (P, Q) = to_ring(order, [p, q])
    return triangular.is_reduced(P, Q)


def is_ascending_chain(chain, order):
    """Def. 17: classes increase and every element is reduced w.r.t. the earlier ones."""
    return triangular.is_ascending_chain(to_ring(order, chain)[1])


@renamed_keywords(deadline="timeout")
def remainder(p, chain, order, timeout=None, strip=False):
    """prem of `p` by the chain: successive pseudo-division by A_r, …, A_1 (Theorem 10, step 4).

    With ``strip=True`` factors of the initials (and the integer content) are divided out of the
    intermediate remainders (they are non-zero under the NDG conditions, so "remainder = 0" is
    unchanged).
    """
    deadline = None if timeout is None else Deadline.of(timeout)
    _, polys = to_ring(order, [p, *chain])
    if len(polys) == 1:
        return polys[0].to_sympy()
    return triangular.remainder(polys[0], polys[1:], strip, deadline).to_sympy()


def basic_set(polys, order):
    """A minimal ascending chain of `polys` (Lemma 24)."""
    return [a.to_sympy() for a in triangular.basic_set(to_ring(order, polys)[1])]


@renamed_keywords(deadline="timeout")
def characteristic_set(polys, order, timeout=None):
    """Ritt's CharSet loop (Theorem 10; erratum III Thm 10 proof: Σ_{i+1} = Σ_i ∪ ℛ_i, spec §12)."""
    deadline = Deadline.of(timeout)
    chain = triangular.characteristic_set(to_ring(order, polys)[1], deadline)
    return [a.to_sympy() for a in chain]


def initials(chain, order):
    """The initials of a chain: the non-degeneracy conditions of a Wu proof."""
    return [initial(a, order) for a in chain]


@renamed_keywords(deadline="timeout")
def split(chain, order, timeout=None):
    """Decompose a triangular set into components by factoring (Lemma 27, Thm 13, partial).

    Each element, after reduction by the earlier ones of its component, is factored over ℚ(u)[x]; the
    factors that contain its class variable start one component each. A factor of degree ≥ 2 is also
    tested for a root ``v = w`` over the tower, w an earlier symbol (a coincidence such as "D = B" in
    the butterfly): ``prem(f(w), earlier elements) = 0`` splits off ``v − w`` and the cofactor.

    Examples
    --------
    >>> import sympy
    >>> u, x = sympy.symbols("u x")
    >>> split([x**2 - u**2], [u, x])
    [[-u + x], [u + x]]
    """
    deadline = None if timeout is None else Deadline.of(timeout)
    comps = triangular.split(to_ring(order, chain)[1], deadline)
    return [[a.to_sympy() for a in comp] for comp in comps]


@renamed_keywords(deadline="timeout")
def prove_chain(conclusions, chain, order, timeout=None):
    """Remainders of each conclusion polynomial by `chain`; all zero means proved (III §1.1.2)."""
    deadline = None if timeout is None else Deadline.of(timeout)
    return [remainder(c, chain, order, deadline, strip=True) for c in conclusions]
