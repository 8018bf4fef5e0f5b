"""The Gröbner route to the roots: exact dimension, normal set, multiplication matrices (Bondyfalat 2000,
§1.1).

The thesis's chapter 1 builds the multiplication operators M_{x_i} of A = K[x]/I from resultant matrices;
here they come from a reduced Gröbner basis G of I (grevlex) on the exact engine (:mod:`.groebner`):

* the leading monomials of G decide everything exactly: G = {1} ⇔ no root (weak Nullstellensatz);
  the Hilbert dimension of I is the largest number of variables no leading monomial is a product of
  (:func:`hilbert_dimension`); I is zero-dimensional ⇔ every variable has a pure power among them, and
  then the normal set B (monomials no leading monomial divides) is a basis of A, |B| = number of roots
  counted with multiplicity;
* column j of M_{x_i} holds the coordinates of the normal form NF_G(x_i b_j) in B, exactly over ℚ, then in
  floats: a :class:`~symnum.polys.quotient.Quotient` with ``method="groebner"``, solved by the eigenvectors of
  M_fᵀ as for the other routes;
* multiplicities are exact too: the characteristic polynomial χ_t of M_t for a random integer form
  t = Σ c_i x_i is computed modulo a prime; when it is squarefree every root is simple (and t separates
  them); otherwise χ_t over ℚ, its squarefree decomposition Π p_m^m and the certified roots of each p_m
  (FLINT's ``complex_roots``) say which eigenvalues form an m-fold root (:func:`multiplicity_structure`).

Over 𝔽ₚ the same basis costs less (no coefficient growth): :func:`modular_dimension` gives the dimension
from several random 62-bit primes, and :func:`modular_lift` lifts the reduced bases modulo primes to ℚ
(Chinese remainders, rational reconstruction, then an exact check) when the loop over ℚ is slow
(cyclic-6: 6 s instead of 36 s; :func:`exact_basis_how` says which way a basis was obtained).
A prime p is *unlucky* only if it divides one of finitely many nonzero integers fixed by the input (the
leading coefficients of the ℚ-basis and the denominators of its cofactors, Arnold 2003); for a good
prime LT(I mod p) = LT(I). Primes are drawn uniformly from the ≈ 2.1·10¹⁶ primes in [2⁶¹, 2⁶²); if at
most U of them are unlucky, k primes agreeing are all unlucky with probability ≤ (U / 2.1·10¹⁶)^k. That
bound is printed with every modular claim.
"""

import itertools
import math
import random
import time
from fractions import Fraction

import flint
import mpmath
import numpy as np
import sympy as sp

from symnum._compat import python_random, renamed_keywords
from symnum._deadline import Deadline

from . import _core
from .budget import Budget, budget_of  # noqa: F401 (gbsolve.Budget, where routes and callers take it)
from .groebner import groebner
from .ring import PolyRing

PRIMES_IN_RANGE = 2.1e16  # ≈ π(2⁶²) − π(2⁶¹)


class NotExact(ValueError):
    """A coefficient is not real-rational (complex or symbolic): the exact route does not apply."""


def exact_coefficient(c):
    """A coefficient of a term dict as an exact Fraction (floats and mpmath numbers by their binary value).

    Examples
    --------
    >>> exact_coefficient(0.5), exact_coefficient(sp.Rational(-2, 3))
    (Fraction(1, 2), Fraction(-2, 3))
    """
    if isinstance(c, sp.Rational):
        return Fraction(int(c.p), int(c.q))
    if isinstance(c, Fraction):
        return c
    if isinstance(c, (int, np.integer)):
        return Fraction(int(c))
    if isinstance(c, sp.Float):
        c = mpmath.mpf(c._mpf_)
    if isinstance(c, mpmath.mpf):
        man, exp = c.man_exp
        return Fraction(int(man)) * Fraction(2) ** int(exp)
    if isinstance(c, (float, np.floating)):
        return Fraction(float(c))
    if isinstance(c, (complex, np.complexfloating, mpmath.mpc)) and complex(c).imag == 0:
        return exact_coefficient(float(complex(c).real))
    raise NotExact(f"coefficient {c} is not a real rational number")


def exact_ring(t, n, domain="QQ"):
    """The term dicts as elements of a grevlex :class:`PolyRing` over ℚ (or 𝔽ₚ); raises NotExact."""
    ring = PolyRing([f"_x{i}" for i in range(n)], domain, "grevlex")
    return ring, [ring.from_dict({m: exact_coefficient(c) for m, c in p.items()}) for p in t]


def leading_monomials(basis):
    """Exponents of the leading monomials of a Gröbner basis (elements of one PolyRing)."""
    return [tuple(g.raw.monomial(0)) for g in basis if not g.is_zero()]


def hilbert_dimension(leads, n):
    """Krull dimension of K[x]/I from the leading monomials of a Gröbner basis of I.

    The largest |S| such that no leading monomial involves only variables of S (then the monomials in S
    are all standard, and no larger such set exists: Cox–Little–O'Shea, ch. 9 §3); −1 for the unit ideal.

    Examples
    --------
    >>> hilbert_dimension([(2, 0), (0, 3)], 2), hilbert_dimension([(1, 1)], 2), hilbert_dimension([(0, 0)], 2)
    (0, 1, -1)
    """
    if any(sum(m) == 0 for m in leads):
        return -1
    supports = [frozenset(i for i, e in enumerate(m) if e) for m in leads]
    for size in range(n, -1, -1):
        for s in itertools.combinations(range(n), size):
            s = frozenset(s)
            if not any(sup <= s for sup in supports):
                return size
    return 0


def hilbert_degree(leads, n, dim, limit=20000):
    """Degree of the top-dimensional part of V(I) (with multiplicities), or None when not cheap.

    For a degree order the affine Hilbert function HF(s) = #{standard monomials of degree ≤ s} is a
    polynomial of degree `dim` with leading coefficient deg / dim! for s ≥ the degree of the lcm of the
    leading monomials (a bound on the regularity of a monomial ideal); the `dim`-th difference there is the
    degree. None when more than `limit` monomials would have to be counted.

    Examples
    --------
    >>> hilbert_degree([(2, 0, 0), (1, 1, 0)], 3, 2)  # x² = xy = 0: the plane x = 0, once
    1
    >>> hilbert_degree([(0, 2, 1)], 3, 2)  # y²z = 0: the planes y = 0 (twice) and z = 0
    3
    """
    from math import comb

    top = sum(max((m[i] for m in leads), default=0) for i in range(n))
    if comb(top + dim + n, n) > limit:
        return None
    counts = _standard_counts(leads, n, top + dim)
    values = [counts[s] for s in range(top, top + dim + 1)]
    for _ in range(dim):
        values = [b - a for a, b in zip(values, values[1:], strict=False)]
    return int(values[0])


def _standard_successors(m, leads):
    """The monomials m·x_i that no leading monomial (a row of `leads`) divides."""
    for i in range(len(m)):
        e = m[:i] + (m[i] + 1,) + m[i + 1 :]
        if not np.any(np.all(leads <= np.array(e), axis=1)):
            yield e


def _standard_counts(leads, n, cap):
    """Cumulative numbers of standard monomials of degree ≤ s, s = 0..cap."""
    leads = np.array(leads, dtype=np.int64).reshape(-1, n)
    level = {tuple([0] * n)}
    per = [1]
    for _ in range(cap):
        nxt = {e for m in level for e in _standard_successors(m, leads)}
        per.append(len(nxt))
        level = nxt
    return np.cumsum(per).tolist()


def normal_set(leads, n):
    """The standard monomials (not divisible by a leading monomial), in increasing grevlex; finite leads only.

    Examples
    --------
    >>> normal_set([(2, 0), (0, 2)], 2)
    [(0, 0), (0, 1), (1, 0), (1, 1)]
    """
    leads = np.array(leads, dtype=np.int64).reshape(-1, n)
    seen, frontier = {tuple([0] * n)}, [tuple([0] * n)]
    while frontier:
        nxt = []
        for m in frontier:
            for e in _standard_successors(m, leads):
                if e not in seen:
                    seen.add(e)
                    nxt.append(e)
        frontier = nxt
    return sorted(seen, key=lambda m: (sum(m), tuple(-k for k in reversed(m))))


def random_prime(rng):
    """A random prime in [2⁶¹, 2⁶²) (nmod_mpoly works with word-size moduli)."""
    while True:
        p = rng.getrandbits(61) | (1 << 61) | 1
        if flint.fmpz(p).is_prime():
            return p


@renamed_keywords(seed="rng", budget="timeout")
def modular_dimension(t, n, primes=2, rng=None, timeout=None):
    """Hilbert dimension and degree of the ideal from Gröbner bases over `primes` random 𝔽ₚ.

    The primes are drawn from `rng` (a seed, a numpy Generator or None; an integer seeds Python's
    :class:`random.Random`; ``seed=`` is its deprecated alias).

    Returns
    -------
    dict
        ``dimension`` (−1: no root), ``degree`` (|normal set| when zero-dimensional, else None),
        ``primes`` used, ``agree`` (all primes gave the same leading monomials) and ``bound``, the text of
        the probability statement of the module docstring.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> info = modular_dimension(_core.terms([x * y - 1, x**2 - y], [x, y]), 2)
    >>> info["dimension"], info["degree"], info["agree"]
    (0, 3, True)
    """
    budget = budget_of(timeout)
    rng = python_random(rng)
    seen = []
    for _ in range(primes):
        p = random_prime(rng)
        try:
            ring, polys = exact_ring(t, n, f"GF({p})")
        except ZeroDivisionError:  # a denominator divisible by p: that prime is bad, draw another
            continue
        basis = groebner(polys, timeout=budget)
        seen.append((p, sorted(leading_monomials(basis))))
    if not seen:
        raise NotExact("every prime drawn divides a denominator")
    leads = seen[0][1]
    dim = hilbert_dimension(leads, n)
    agree = all(s[1] == leads for s in seen)
    k = len(seen)
    return {
        "dimension": dim,
        "degree": len(normal_set(leads, n)) if dim == 0 else None,
        "primes": [s[0] for s in seen],
        "agree": agree,
        "bound": (
            f"decided over {k} random primes in [2^61, 2^62): wrong only if all are unlucky, probability "
            f"≤ (U / 2.1e16)^{k} where U is the number of unlucky primes (the prime divisors of finitely "
            "many nonzero integers fixed by the input)"
        ),
    }


def modular_verdict(polys, gens, exc, primes=3):
    """The error to raise when the basis over ℚ ran out of budget: the modular answer, with its bound.

    Over `primes` random primes (:func:`modular_dimension`): positive dimension → PositiveDimensionalError,
    the unit ideal → InconsistentSystemError, both saying they are modular and giving the probability
    bound; zero-dimensional → the SolverBudgetError `exc`, with the modular degree added.
    """
    from .errors import InconsistentSystemError, PositiveDimensionalError, SolverBudgetError

    t = _core.terms(polys, gens)
    try:
        info = modular_dimension(t, len(gens), primes=primes)
    except (NotExact, SolverBudgetError):
        return exc
    if not info["agree"]:
        return SolverBudgetError(f"{exc}; the primes tried disagree on the leading monomials")
    if info["dimension"] > 0:
        return PositiveDimensionalError(
            f"the solution set is positive-dimensional, of dimension {info['dimension']}, {info['bound']} "
            f"(the basis over ℚ did not finish: {exc})"
        )
    if info["dimension"] < 0:
        return InconsistentSystemError(f"the system has no root: its basis is {{1}}, {info['bound']} ({exc})")
    return SolverBudgetError(
        f"{exc}; modulo {len(info['primes'])} primes it is zero-dimensional of degree {info['degree']}"
    )


@renamed_keywords(budget="timeout")
def exact_basis(t, n, timeout=None):
    """The reduced grevlex Gröbner basis over ℚ of the term dicts, and its leading monomials."""
    budget = budget_of(timeout)
    ring, basis, how = exact_basis_how(t, n, budget)
    return ring, basis, leading_monomials(basis)


@renamed_keywords(budget="timeout")
def exact_basis_how(t, n, timeout=None):
    """``(ring, basis, how)``: the reduced basis over ℚ, and how it was obtained.

    In order: this package's loop for :data:`FIRST_TRY` seconds; FLINT's Buchberger within its limits;
    the basis lifted from bases modulo primes (:func:`modular_lift`, checked to be a Gröbner basis whose
    ideal contains the system's); this package's loop uncapped. ``how`` is ``"exact"``, or for the lift
    the statement of what is proven and what is probable.
    """
    budget = budget_of(timeout)
    from .groebner import FLINT_LIMITS, _flint_buchberger, _reduced
    from .groebner_arith import _arith

    ring, polys = exact_ring(t, n)
    try:
        return ring, groebner(polys, timeout=_FirstTry(FIRST_TRY, budget)), "exact"
    except _FirstTry.Spent:
        pass
    arith = _arith(ring, budget)
    raw, finished = _flint_buchberger(
        arith, [arith.to_raw(p) for p in polys if not p.is_zero()], FLINT_LIMITS
    )
    if finished:
        return ring, [arith.from_raw(f) for f in _reduced(arith, raw, budget)], "exact"
    lifted = modular_lift(ring, polys, t, n, budget)
    if lifted is not None:
        return (ring, *lifted)
    return ring, groebner(polys, timeout=budget), "exact"


def _ratrec(a, m):
    """r/s ≡ a (mod m) with |r|, s ≤ √(m/2), or None (rational reconstruction, Wang 1981)."""
    bound = math.isqrt(m // 2)
    r0, r1, s0, s1 = m, a % m, 0, 1
    while r1 > bound:
        q = r0 // r1
        r0, r1, s0, s1 = r1, r0 - q * r1, s1, s0 - q * s1
    if s1 == 0 or abs(s1) > bound or math.gcd(r1, abs(s1)) != 1:
        return None
    return Fraction(r1, s1)


@renamed_keywords(seed="rng", budget="timeout")
def modular_lift(ring, polys, t, n, timeout=None, max_primes=16, rng=0):
    """The reduced basis over ℚ lifted from reduced bases over random 𝔽ₚ, or None.

    Coefficients are combined by Chinese remaindering over the primes whose bases have the leading
    monomials of the majority, and rationally reconstructed; the lift is taken when two successive
    reconstructions agree, then checked exactly: every input reduces to 0 by it and it is a Gröbner basis
    (Buchberger's criterion). Then its ideal K contains the system's ideal J: V(K) ⊆ V(J), so a
    positive dimension of K is proven for J; K = J unless every prime used was unlucky (cyclic-6: a
    basis with 37-bit coefficients, while the loop over ℚ takes 36 s through far larger ones).

    Returns ``(basis, how)`` or None when the lift did not stabilise or failed its checks. The primes are
    drawn from `rng` (as in :func:`modular_dimension`; ``seed=`` is its deprecated alias).
    """
    budget = budget_of(timeout)
    from .groebner import is_groebner, normal_form

    rng = python_random(rng)
    groups = {}  # leading monomials → [modulus, {element: {monomial: residue}}, previous reconstruction]
    for _ in range(max_primes):
        if budget is not None:
            budget.check()
        p = random_prime(rng)
        try:
            _, mod = exact_ring(t, n, f"GF({p})")
        except ZeroDivisionError:
            continue
        basis = groebner(mod, timeout=budget)
        leads = tuple(leading_monomials(basis))
        if leads == ((0,) * n,):
            return None  # {1} modulo p: only the exact basis may say that the system has no root
        group = groups.setdefault(leads, [1, [{} for _ in basis], None, []])
        group[3].append(p)
        _crt(group, basis, p)
        best = max(groups.values(), key=lambda g: len(g[3]))
        if best is not group:
            continue
        lifted = _reconstruct(group)
        if lifted is None or lifted != group[2]:
            group[2] = lifted
            continue
        candidate = [ring.from_dict(g) for g in lifted]
        if all(normal_form(f, candidate).is_zero() for f in polys) and is_groebner(candidate, budget):
            k = len(group[3])
            how = (
                f"a Gröbner basis over ℚ lifted from {k} random primes and checked (its ideal contains the "
                f"system's); equal to the system's unless all {k} primes were unlucky, probability "
                f"≤ (U / 2.1e16)^{k}"
            )
            return candidate, how
        return None
    return None


def _crt(group, basis, p):
    modulus, coeffs = group[0], group[1]
    inv = pow(modulus, -1, p)
    for acc, g in zip(coeffs, basis, strict=True):
        terms = {tuple(m): int(c) for m, c in g.raw.to_dict().items()}
        for m in set(acc) | set(terms):
            a = acc.get(m, 0)
            c = terms.get(m, 0)
            acc[m] = a + modulus * ((c - a) * inv % p)
    group[0] = modulus * p


def _reconstruct(group):
    modulus, coeffs = group[0], group[1]
    out = []
    for acc in coeffs:
        g = {}
        for m, a in acc.items():
            q = _ratrec(a, modulus)
            if q is None:
                return None
            if q:
                g[m] = q
        out.append(g)
    return out


#: CPU seconds for this package's Buchberger loop before FLINT's is tried (measured: katsura-7 1.5 s
#: here, 6.7 s in FLINT's before it gives up; reimer-5 over 200 s here, 0.15 s in FLINT's)
FIRST_TRY = 2.0


class _FirstTry(Deadline):
    """A deadline that stops the first attempt after `seconds` (and honours the caller's budget)."""

    class Spent(Exception):
        pass

    error = Spent
    # CPU seconds, read at every pair (1.3 µs a reading): the wall clock of a loaded machine cut
    # katsura-7's first try short (load 6 on 2 cores), and readings far apart let one slow
    # reduction after another carry reimer-5's first try to 95 s
    clock = staticmethod(time.process_time)

    def __init__(self, seconds, budget=None):
        super().__init__(seconds)
        self.budget = budget

    def check(self):
        if self.budget is not None:
            self.budget.check()
        super().check()


@renamed_keywords(budget="timeout")
def decide(t, n, timeout=None, what="the system", names=None):
    """Raise the exact error when the ideal is (1) or not zero-dimensional; return (ring, basis, leads).

    The claims rest on the reduced Gröbner basis over ℚ (exact), or on a basis lifted from primes
    (:func:`modular_lift`): then a positive dimension is proven as a lower bound and the rest is
    probable, as the message says. Raises InconsistentSystemError, PositiveDimensionalError (naming the
    dimension), SolverBudgetError when the budget ran out. Returns ``(ring, basis, leads, how)``.
    """
    budget = budget_of(timeout)
    from .errors import InconsistentSystemError, PositiveDimensionalError

    ring, basis, how = exact_basis_how(t, n, budget)
    leads = leading_monomials(basis)
    dim = hilbert_dimension(leads, n)
    if dim < 0:
        raise InconsistentSystemError(
            f"{what} has no root: its reduced Gröbner basis over ℚ is {{1}} (1 lies in the ideal)"
        )
    if dim > 0:
        degree = hilbert_degree(leads, n, dim)
        if how != "exact":
            raise PositiveDimensionalError(
                f"{what} has infinitely many roots: its solution set is positive-dimensional, of dimension "
                f"≥ {dim} (proven: {how}; of dimension {dim}"
                + (f" and degree {degree}" if degree is not None else "")
                + f" unless those primes were unlucky; leading monomials {_format_leads(leads, names or n)})"
            )
        raise PositiveDimensionalError(
            f"{what} has infinitely many roots: its solution set is positive-dimensional, of dimension "
            f"{dim}" + (f" and degree {degree}" if degree is not None else "") + " (the Hilbert dimension "
            f"of the reduced Gröbner basis over ℚ, leading monomials {_format_leads(leads, names or n)})"
        )
    return ring, basis, leads, how


def _format_leads(leads, names, limit=6):
    names = [f"x{i}" for i in range(names)] if isinstance(names, int) else [str(v) for v in names]
    out = ["*".join(f"{v}^{e}" if e > 1 else v for v, e in zip(names, m, strict=True) if e) for m in leads]
    return ", ".join(out[:limit]) + (", …" if len(out) > limit else "")


class _Reducer:
    """Normal forms NF_G(x^e) over ℚ by one fraction-free reduction in C per monomial.

    FLINT's ``reduction_primitive_part`` (``fmpz_mpoly_quasidivrem_ideal``) returns the remainder only up
    to a rational factor λ. The monomial is reduced together with a new variable s that no leading
    monomial involves: NF(x^e − s) = NF(x^e) − s, so the coefficient of s in the primitive remainder is −λ
    and gives the normal form exactly (katsura-7: 0.8 s instead of 3.3 s by repeated divisions).
    """

    def __init__(self, ring, basis):
        self.n = ring.nvars
        self.ctx = flint.fmpz_mpoly_ctx.get([*ring.names, "_s_marker"], "degrevlex")
        self.vec = flint.fmpz_mpoly_vec([self._integer(g) for g in basis], self.ctx)
        self.marker = (0,) * self.n + (1,)

    def _integer(self, g):
        terms = g.raw.to_dict()
        den = math.lcm(*(int(c.q) for c in terms.values()))
        return self.ctx.from_dict({(*m, 0): int(c * den) for m, c in terms.items()})

    def normal_form(self, e, index):
        r = self.ctx.from_dict({(*e, 0): 1, self.marker: -1}).reduction_primitive_part(self.vec)
        terms = r.to_dict()
        lam = -int(terms.pop(self.marker))
        return {index[tuple(m[: self.n])]: Fraction(int(c), lam) for m, c in terms.items()}


@renamed_keywords(budget="timeout")
def multiplication_matrices(ring, basis, leads, timeout=None):
    """Exact M_{x_1}..M_{x_n} on the normal set of a zero-dimensional basis: per matrix a list of columns,
    each a dict {row: Fraction} of its nonzero entries.

    Column j of M_{x_i} = coordinates of NF(x_i b_j) in B; a product x_i b_j that is itself in B is a unit
    column; the others are reduced by :class:`_Reducer` (checked against
    :func:`~symnum.polys.groebner.normal_form` in the tests).
    """
    budget = budget_of(timeout)
    n = ring.nvars
    normal = normal_set(leads, n)
    index = {m: k for k, m in enumerate(normal)}
    reducer = _Reducer(ring, basis)
    mats = []
    for i in range(n):
        cols = []
        for b in normal:
            e = list(b)
            e[i] += 1
            e = tuple(e)
            if e in index:
                col = {index[e]: Fraction(1)}
            else:
                if budget is not None:
                    budget.check()
                col = reducer.normal_form(e, index)
            cols.append(col)
        mats.append(cols)
    return normal, mats


def _float_matrix(cols):
    out = np.zeros((len(cols), len(cols)))
    for j, col in enumerate(cols):
        for i, c in col.items():
            out[i, j] = float(c)
    return out


@renamed_keywords(budget="timeout")
def groebner_quotient(t, gens, timeout=None):
    """The :class:`~symnum.polys.quotient.Quotient` of a zero-dimensional system by the Gröbner route.

    `timeout` is CPU seconds (or a running :class:`~symnum.polys.budget.Budget`), as for every function of
    this module that takes one; ``budget=`` is its deprecated alias.

    Raises
    ------
    InconsistentSystemError, PositiveDimensionalError
        Decided by the reduced Gröbner basis over ℚ (:func:`decide`).
    NotExact
        A coefficient is complex.
    SolverBudgetError
        The `timeout` (CPU seconds) ran out.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> q = groebner_quotient([x**2 - 2, y**2 - x], [x, y])
    >>> q.dimension, q.basis
    (4, [(0, 0), (0, 1), (1, 0), (1, 1)])
    """
    budget = budget_of(timeout)
    from .quotient import Quotient

    gens = _core.as_gens(gens)
    t = _core.terms(t, gens)
    n = len(gens)
    ring, basis, leads, how = decide(t, n, budget, names=gens)
    normal, mats = multiplication_matrices(ring, basis, leads, budget)
    mult = [_float_matrix(cols) for cols in mats]
    unit = np.zeros(len(normal))
    unit[0] = 1.0  # the monomial 1 comes first in the normal set
    degree = max(sum(m) for m in leads)
    info = {"groebner": len(basis), "exact": mats, "ring": ring, "basis": how}
    return Quotient(normal, mult, unit, "groebner", degree, info)


def _combine(mats, c):
    """Columns (dicts) of Σ c_i M_i."""
    out = []
    for j in range(len(mats[0])):
        col = {}
        for ci, m in zip(c, mats, strict=True):
            if ci:
                for i, v in m[j].items():
                    col[i] = col.get(i, 0) + ci * v
        out.append(col)
    return out


def _fmpq_mat(cols):
    delta = len(cols)
    mat = flint.fmpq_mat(delta, delta)
    for j, col in enumerate(cols):
        for i, v in col.items():
            mat[i, j] = flint.fmpq(v.numerator, v.denominator)
    return mat


def _nmod_combined(mats, c, p):
    """Σ c_i M_i reduced modulo p (None when a denominator vanishes mod p)."""
    delta = len(mats[0])
    mat = flint.nmod_mat(delta, delta, p)
    inverse = {}
    for j in range(delta):
        acc = {}
        for ci, m in zip(c, mats, strict=True):
            if not ci:
                continue
            for i, v in m[j].items():
                den = v.denominator
                if den not in inverse:
                    if den % p == 0:
                        return None
                    inverse[den] = pow(den, -1, p)
                acc[i] = (acc.get(i, 0) + ci * v.numerator * inverse[den]) % p
        for i, v in acc.items():
            mat[i, j] = v
    return mat


def multiplicity_structure(mats, rng=None, tries=3):
    """Exact multiplicities of the roots: ``(c, [(p_m as fmpz_poly, m), …])`` for t = Σ c_i x_i.

    χ_t = det(T − M_t) is first reduced modulo a random prime; squarefree there ⇒ squarefree over ℚ
    (the discriminant is a nonzero rational, nonzero mod p) ⇒ every root simple and separated by t:
    returns ``(c, None)``. Otherwise χ_t over ℚ and its squarefree decomposition Π p_m^m; t is kept
    when some other random t gives the same decomposition degrees (a non-separating t merges roots
    and changes them).
    """
    rng = np.random.default_rng(rng)
    n = len(mats)
    best = None
    for _ in range(tries):
        c = [int(v) for v in rng.integers(-99, 100, n)]
        mod = _nmod_combined(mats, c, random_prime(random.Random(int(rng.integers(2**31)))))
        if mod is None:  # a denominator divisible by the prime
            continue
        chi = mod.charpoly()
        if chi.gcd(chi.derivative()).degree() == 0:
            return c, None
        exact = _fmpq_mat(_combine(mats, c)).charpoly()
        num = exact.numer()
        _, factors = num.factor_squarefree()
        degrees = sorted((f.degree(), int(m)) for f, m in factors)
        if best is not None and best[2] == degrees:
            return best[0], best[1]
        if best is None or sum(d for d, _ in degrees) > sum(d for d, _ in best[2]):
            best = (c, [(f, int(m)) for f, m in factors], degrees)
    return (best[0], best[1]) if best is not None else (c, None)
