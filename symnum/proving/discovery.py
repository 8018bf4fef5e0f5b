"""Property discovery in the bracket algebra (Bondyfalat 2000, III ch. 3, Algorithm 6).

For a homogeneous component (bracket monomials with the same *support*, Def. 22–23) the generic linear
combination ``P = Σ u_i m_i`` is reduced by the configuration's reducing set; the ``u`` with remainder
``R ≡ 0`` are the relations the configuration satisfies. Two kinds of solutions are true of every
configuration and are quotiented out before interpretation (spec §6, [VER] note): Grassmann–Plücker
syzygies (``P`` straightens to 0 for generic points) and monomials that reduce to 0 by themselves.

Two reductions are provided: :func:`bracket_reducer` (rewriting rules ``A' → B + C`` substituted
multilinearly, then straightening) and :func:`coordinate_reducer` (coordinates, then prem by a
characteristic set, III §3.2 rectangle). :func:`describe` puts a two-term relation into words
(concurrency, harmonic division, parallelism, orthogonality; Lemmas 9, 14, 18 of Part II).

Examples
--------
>>> rules = {"A'": {"B": 1, "C": 1}, "B'": {"A": 1, "C": 1}, "C'": {"A": 1, "B": 1}}
>>> comps = components(["A", "B", "C", "A'", "B'", "C'"], degree=2)
>>> support = tuple(sorted(["A", "B", "C", "A'", "B'", "C'"]))
>>> found = discover(comps[support], bracket_reducer(rules), rules=rules)   # Bondyfalat 2000, Alg. 6
>>> len(found.relations), describe(found.relations[0], rules)
(1, "(B' C') ∥ (B C)")
"""

import functools
import itertools
from collections import Counter
from dataclasses import dataclass

import sympy

from symnum.algebra.brackets import BracketPolynomial
from symnum.algebra.straighten import straighten
from symnum.polys import triangular
from symnum.polys.ring import prem_raw

from .wu import to_ring


def substitute(p, rules):
    """Replace points by linear combinations of points, multilinearly in every bracket.

    Parameters
    ----------
    p : BracketPolynomial
    rules : dict
        ``name -> {point: coefficient}`` (e.g. the unnormalised midpoint rule ``{"A'": {"B": 1, "C": 1}}``).

    Examples
    --------
    >>> from symnum.algebra.brackets import bracket
    >>> print(substitute(bracket("A", "B", "M"), {"M": {"A": 1, "C": 1}}))
    [ABC]
    """
    out = BracketPolynomial({}, p.rank)
    for (brackets, dots), c in p.terms.items():
        choices = [_expand_bracket(b, rules) for b in brackets]
        for combo in itertools.product(*choices):
            coeff = c * sympy.Mul(*(k for _, k in combo))
            out._add_term([b for b, _ in combo], list(dots), coeff)
    return out


def _expand_bracket(b, rules):
    options = [list(rules[name].items()) if name in rules else [(name, 1)] for name in b]
    return [
        (tuple(n for n, _ in pick), sympy.Mul(*(k for _, k in pick))) for pick in itertools.product(*options)
    ]


def components(points, degree=2, rank=3):
    """Homogeneous components of bracket monomials (Bondyfalat 2000, III Defs 22–23).

    Returns
    -------
    dict
        ``support -> [monomial, ...]`` where a support is the sorted tuple of the points with
        multiplicity and monomials are :class:`BracketPolynomial` (coefficient 1); only components with
        at least two monomials (the ones that can carry a relation) are kept.

    Examples
    --------
    >>> comps = components(["A", "B", "C", "A'", "B'", "C'"], degree=2)
    >>> len(comps), len(comps[tuple(sorted("A B C A' B' C'".split()))])   # spec §6.1: 31 components, 10
    (31, 10)
    """
    atoms = [BracketPolynomial({((b,), ()): 1}, rank) for b in itertools.combinations(points, rank)]
    groups = {}
    for combo in itertools.combinations_with_replacement(range(len(atoms)), degree):
        m = functools.reduce(lambda x, y: x * y, (atoms[i] for i in combo))
        support = tuple(sorted(itertools.chain.from_iterable(next(iter(m.terms))[0])))
        groups.setdefault(support, []).append(m)
    return {s: ms for s, ms in groups.items() if len(ms) > 1}


def bracket_reducer(rules):
    """Reduction by rewriting rules (multilinear substitution, then straightening to normal form)."""

    def reduce(p):
        return straighten(substitute(p, rules)) if rules else straighten(p)

    return reduce


def coordinate_reducer(coordinates, chain, order):
    """Reduction in coordinates: brackets expanded at ``coordinates``, then prem by ``chain`` (Wu).

    The reduction runs on the exact engine: the imaginary unit of the circular points becomes a variable
    ``i`` reduced modulo ``i² + 1``, the bracket polynomial's coefficients (u) and ``i`` are the lowest
    variables, below `order`; the remainder comes back as a SymPy expression.
    """
    iota = sympy.Dummy("i")  # the imaginary unit as a variable: the engine's rings are over ℤ and ℚ
    chain = [sympy.sympify(a, strict=True).xreplace({sympy.I: iota}) for a in chain]  # safe: SymPy only

    def reduce(p):
        e = p.to_sympy(coordinates).xreplace({sympy.I: iota})
        extra = sorted((e.free_symbols | {iota}) - set(order), key=str)  # u and i: lowest in the order
        R, polys = to_ring(extra + list(order), [e, iota**2 + 1, *chain])
        k = R.index(iota)
        f, *members = (R._new(prem_raw(q.raw, polys[1].raw, k)) for q in polys[:1] + polys[2:])
        r = triangular.remainder(f, [a for a in members if not a.is_zero()])
        r = R._new(prem_raw(r.raw, polys[1].raw, k))  # i² = −1 in the remainder too
        return sympy.expand(r.to_sympy().xreplace({iota: sympy.I}))

    return reduce


def _equations(r, u):
    """Linear equations in ``u``: every coefficient of the remainder (brackets or coordinates) vanishes."""
    if isinstance(r, BracketPolynomial):
        return [sympy.expand(c) for c in r.terms.values()]
    r = sympy.expand(r)
    if r == 0:
        return []
    others = sorted(r.free_symbols - set(u), key=str)
    return list(sympy.Poly(r, *others).coeffs()) if others else [r]


def _nullspace(equations, u):
    if not equations:
        return [sympy.Matrix.eye(len(u))[:, i] for i in range(len(u))]
    A = sympy.Matrix([[sympy.expand(e).coeff(x) for x in u] for e in equations])
    return A.nullspace()


def _integer(v):
    den = functools.reduce(sympy.ilcm, (sympy.fraction(x)[1] for x in v), 1)
    w = [x * den for x in v]
    g = functools.reduce(sympy.igcd, [int(x) for x in w if x != 0], 0) or 1
    return [int(x / g) for x in w]


def _two_term(space, n):
    """The vectors ``e_i ± e_j`` of ``space``: readable representatives of relations."""
    if not space:
        return []
    S = sympy.Matrix.hstack(*space)
    out = []
    for i, j in itertools.combinations(range(n), 2):
        for s in (1, -1):
            v = sympy.zeros(n, 1)
            v[i], v[j] = 1, s
            if sympy.Matrix.hstack(S, v).rank() == S.shape[1]:
                out.append(v)
    return out


def _quotient(space, known):
    """Basis of ``space`` modulo span(``known``), as integer vectors (two-term ones first)."""
    basis = [v for v in known if any(v)]
    extra = []
    for v in space:
        M = sympy.Matrix.hstack(*(basis + [v])) if basis else v
        if M.rank() > len(basis):
            basis.append(v)
            extra.append(_integer(list(v)))
    return extra


@dataclass
class Discovery:
    """Output of :func:`discover` for one homogeneous component.

    ``remainder`` is R (linear in ``u``); ``solutions`` a basis of the u with R ≡ 0; ``syzygies`` a
    basis of the identically true combinations; ``vanishing`` the indices of monomials reducing to 0;
    ``relations`` the new relations modulo both, as bracket polynomials; ``forms`` every two-term
    relation that is not a consequence of syzygies and vanishing monomials (equivalent readings).
    """

    monomials: list
    u: tuple
    remainder: object
    solutions: list
    syzygies: list
    vanishing: list
    relations: list
    forms: list

    def combination(self, coefficients):
        """The bracket polynomial Σ c_i m_i."""
        return sum((m * c for c, m in zip(coefficients, self.monomials, strict=True)), BracketPolynomial())


def discover(monomials, reduce, rules=None, symbol="u"):
    """Algorithm 6 of Bondyfalat 2000 (III §3.2) on one homogeneous component.

    Parameters
    ----------
    monomials : list of BracketPolynomial
    reduce : callable
        ``BracketPolynomial -> remainder`` (:func:`bracket_reducer` or :func:`coordinate_reducer`).
    rules : dict, optional
        Rewriting rules, only to recognise monomials that vanish by incidence.
    symbol : str
        Name of the indeterminate coefficients (``u1, u2, …``).

    Returns
    -------
    Discovery

    Examples
    --------
    >>> from symnum.algebra.brackets import parse
    >>> ms = [parse("[ABM][CDE]"), parse("[ABC][DEM]")]
    >>> discover(ms, bracket_reducer({"M": {"A": 1, "B": 1}})).vanishing   # M ∈ (AB); Bondyfalat 2000, Alg. 6
    [0]
    """
    u = sympy.symbols(f"{symbol}1:{len(monomials) + 1}")
    P = sum((m * ui for ui, m in zip(u, monomials, strict=True)), BracketPolynomial({}, monomials[0].rank))
    R = reduce(P)
    solutions = _nullspace(_equations(R, u), u)
    syzygies = _nullspace(_equations(straighten(P), u), u)
    vanishing = [i for i, m in enumerate(monomials) if not _equations(reduce(m), ())]
    unit = [sympy.Matrix.eye(len(u))[:, i] for i in vanishing]
    known = syzygies + unit
    d = Discovery(monomials, u, R, solutions, syzygies, vanishing, [], [])
    forms = [v for v in _two_term(solutions, len(u)) if not _inside(v, known)]
    # readable first: concurrency / parallelism / orthogonality before harmonic divisions
    forms.sort(key=lambda v: _readability(describe(d.combination(_integer(list(v))), rules)))
    d.forms = [d.combination(_integer(list(v))) for v in forms]
    d.relations = [d.combination(c) for c in _quotient(forms + list(solutions), known)]
    return d


def _readability(words):
    return 2 if words.startswith("relation") else 1 if words.startswith("((") else 0


def _inside(v, known):
    if not known:
        return not any(v)
    K = sympy.Matrix.hstack(*known)
    return sympy.Matrix.hstack(K, v).rank() == K.rank()


def _pattern(p):
    """Split a two-term relation as α[X,Y,E][Z,W,F] + β[X,Y,F][Z,W,E]; return (X,Y,Z,W,E,F, α, β)."""
    if p.rank != 3 or len(p.terms) != 2 or any(len(b) != 2 or q for b, q in p.terms):
        return None
    (m1, _), (m2, _) = p.terms.items()
    for b1, b2 in (m1[0], m1[0][::-1]):
        for b3, b4 in (m2[0], m2[0][::-1]):
            s1, s2, s3, s4 = map(set, (b1, b2, b3, b4))
            if len(s1 & s3) == 2 and len(s2 & s4) == 2 and s1 - s3 == s4 - s2 and s3 - s1 == s2 - s4:
                (e,), (f,) = s1 - s3, s3 - s1
                x, y = sorted(s1 & s3)
                z, w = sorted(s2 & s4)
                first = _br(x, y, e) * _br(z, w, f)
                second = _br(x, y, f) * _br(z, w, e)
                alpha = p.terms[next(iter(first.terms))] * first.terms[next(iter(first.terms))]
                beta = p.terms[next(iter(second.terms))] * second.terms[next(iter(second.terms))]
                return x, y, z, w, e, f, alpha, beta
    return None


def _br(*names):
    return BracketPolynomial({((names,), ()): 1}, 3)


def describe(relation, rules=None, circular=("I", "J")):
    """Words for a discovered two-term relation (Bondyfalat 2000, III §3.1: partial interpretation).

    ``α[X,Y,E][Z,W,F] + β[X,Y,F][Z,W,E]`` with ``α = −β``: (XY), (ZW), (EF) concurrent (II Lemma 9 [FIX]);
    parallel when {E, F} are the circular points (Lemma 14). With ``α = β``: (XY)∩(EF), (ZW)∩(EF)
    harmonic w.r.t. E, F; orthogonal when {E, F} are the circular points (Lemma 18); parallel when one of
    the two intersections is the midpoint of [EF] by the ``rules`` (its harmonic conjugate is at infinity).

    Examples
    --------
    >>> from symnum.algebra.brackets import parse
    >>> describe(parse("[ABI][ADJ] + [ABJ][ADI]"))
    '(A B) ⊥ (A D)'
    """
    found = _pattern(relation)
    if found is None:
        return f"relation {relation}"
    x, y, z, w, e, f, alpha, beta = found
    at_infinity = {e, f} == set(circular)
    if sympy.expand(alpha + beta) == 0:
        if at_infinity:
            return f"({x} {y}) ∥ ({z} {w})"
        return f"lines ({x} {y}), ({z} {w}), ({e} {f}) are concurrent"
    if sympy.expand(alpha - beta) != 0:
        return f"relation {relation}"
    if at_infinity:
        return f"({x} {y}) ⊥ ({z} {w})"
    for pair, other in (((x, y), (z, w)), ((z, w), (x, y))):
        if any(_is_midpoint(m, e, f, rules) for m in pair):
            return f"({other[0]} {other[1]}) ∥ ({e} {f})"
    return f"(({x} {y}) ∩ ({e} {f}), ({z} {w}) ∩ ({e} {f}); {e}, {f}) = −1"


def _is_midpoint(m, e, f, rules):
    rule = (rules or {}).get(m, {})
    return set(rule) == {e, f} and len(set(rule.values())) == 1


def support_of(monomial):
    """The support (Def. 22) of a bracket monomial as a Counter of points."""
    ((brackets, dots),) = monomial.terms
    return Counter(itertools.chain.from_iterable(brackets + dots))
