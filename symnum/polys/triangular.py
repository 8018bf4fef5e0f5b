"""Triangular sets on the exact engine (Bondyfalat 2000, III §1.1.2): successive pseudo-division,
basic sets, Ritt–Wu characteristic sets (Theorem 10) and splitting into components (Lemmas 26–27).

The polynomials are elements of one :class:`~symnum.polys.ring.PolyRing` whose **first variable is the
largest** — the order of ``lex``: for Wu's order ``x_1 < … < x_n`` the ring is
``PolyRing([x_n, …, x_1])`` (free parameters u last, or as the ring's parameters ℚ(u)). The *class* of
a polynomial is the rank of its largest variable counted from the smallest (1 for the ring's last
variable, 0 for a constant), its *initial* the leading coefficient in that variable; FLINT's
factorisation then normalises every factor to a positive initial.

Every loop below runs on FLINT polynomials (``raw``): the coefficients of ``x_i^k`` are taken by
evaluation at ``x_i = 0`` and exact division by ``x_i`` — C loops, no Python loop over terms — and a
pseudo-remainder by a member of degree m is one Horner pass over the coefficients of the dividend,
reducing ``x^m`` by the member (``m`` products per coefficient); each member's coefficients and the
factors of its initial are computed once (:class:`TriangularSet`). Single pseudo-remainders of FLINT
polynomials: :func:`~symnum.polys.ring.prem_raw`.

Examples
--------
>>> import sympy
>>> u, x1, x2 = sympy.symbols("u x1 x2")
>>> R = PolyRing([x2, x1, u], "ZZ")                     # x2 > x1 > u
>>> chain = characteristic_set([R(x2**2 - x1), R(x1 - u)])
>>> chain
[x1 - u, x2**2 - u]
>>> TriangularSet(chain).remainder(R(x2**4 - u**2))
0
>>> split([R(x2**2 - u**2)])                            # x2² − u² = (x2 − u)(x2 + u) over ℚ(u)
[[x2 - u], [x2 + u]]
"""

import math

import flint
from flint.utils.flint_exceptions import DomainError

from symnum._compat import renamed_keywords

from .budget import budget_of
from .ring import PolyElement, PolyRing, RingError, split_by_degree  # noqa: F401 (PolyRing: the doctests)

__all__ = [
    "TriangularSet",
    "basic_set",
    "characteristic_set",
    "coefficients_raw",
    "factor_member",
    "initial",
    "is_ascending_chain",
    "is_reduced",
    "pclass",
    "pdiv_raw",
    "prem",
    "prem_by",
    "rank",
    "remainder",
    "split",
]


# ---------------------------------------------------------------------------------------------------
# raw FLINT layer: the inner loops


def class_raw(f, nvars):
    """Class of a FLINT polynomial of a ring with `nvars` variables (largest first): ``nvars − i`` for
    its first variable ``i``, 0 for a constant."""
    degs = f.degrees()
    for i in range(nvars):
        if degs[i] > 0:
            return nvars - i
    return 0


def coefficients_raw(f, i):
    """``[f_0, …, f_D]``: the coefficients of ``x_i^k`` in `f` (D = degree in x_i; ``[f]`` if D ≤ 0), the
    zero ones included (:func:`~symnum.polys.ring.split_by_degree`: C passes, no loop over terms)."""
    d = f.degrees()[i] if not f.is_zero() else 0
    if d <= 0:
        return [f]
    parts = split_by_degree(f, i)
    zero = f.context().from_dict({})
    return [parts.get(k, zero) for k in range(d + 1)]


def _from_coefficients(coeffs, x):
    acc = coeffs[-1]
    for c in reversed(coeffs[:-1]):
        acc = acc * x + c
    return acc


class _Divisor:
    """A member prepared for repeated pseudo-division: variable, coefficients, factors of the initial."""

    __slots__ = ("raw", "i", "coeffs", "_factors")

    def __init__(self, raw, i):
        self.raw, self.i = raw, i
        self.coeffs = coefficients_raw(raw, i)
        self._factors = None

    @property
    def degree(self):
        return len(self.coeffs) - 1

    @property
    def initial_factors(self):
        """Non-constant irreducible factors of the initial (non-zero under the NDG conditions)."""
        if self._factors is None:
            lc = self.coeffs[-1]
            self._factors = (
                () if lc.is_constant() else tuple(f for f, _ in lc.factor()[1] if not f.is_constant())
            )
        return self._factors


def prem_by(f, d):
    """Pseudo-remainder of the FLINT polynomial `f` by a prepared member `d` (SymPy's ``prem``:
    ``lc^(deg f − m + 1) · f = q · g + r``, deg r < m = deg g).

    Horner over the coefficients of f from the top, each step ``acc ← lc · acc · x + lc^(e+1) f_k``
    with ``lc · x^m`` replaced by ``−(g_{m−1} x^{m−1} + … + g_0)``: m products per coefficient.
    """
    g, m = d.coeffs, d.degree
    if m == 0:  # a member free of its variable: lc^(deg f + 1) f is a multiple of it
        return f.context().from_dict({})
    if f.is_zero() or f.degrees()[d.i] < m:
        return f
    fc = coefficients_raw(f, d.i)
    top = len(fc) - 1
    lc = g[m]
    acc = fc[top - m + 1 :]
    power = lc
    for k in range(top - m, -1, -1):
        high = acc[-1]
        new = [None] * m
        for j in range(m):
            t = lc * acc[j - 1] if j else None
            if not high.is_zero():
                t = -(high * g[j]) if t is None else t - high * g[j]
            new[j] = t if t is not None else high  # high == 0 here
        if not fc[k].is_zero():
            new[0] = new[0] + power * fc[k]
        if k:
            power = power * lc
        acc = new
    if m == 1:
        return acc[0]
    return _from_coefficients(acc, f.context().gen(d.i))


def pdiv_raw(f, g, i):
    """Pseudo-division in variable `i`: ``(q, r)`` with ``lc(g)^(deg f − deg g + 1) · f = q·g + r``,
    deg r < deg g (SymPy's ``pdiv`` convention)."""
    coeffs = coefficients_raw(g, i)
    m, lc = len(coeffs) - 1, coeffs[-1]
    zero = f.context().from_dict({})
    if f.is_zero() or f.degrees()[i] < m:
        return zero, f
    x = f.context().gen(i)
    steps = f.degrees()[i] - m + 1
    q, r = zero, f
    while not r.is_zero() and r.degrees()[i] >= m:
        k = r.degrees()[i]
        t = coefficients_raw(r, i)[-1] * x ** (k - m)
        q, r = q * lc + t, r * lc - t * g
        steps -= 1
    if steps:
        scale = lc**steps
        q, r = q * scale, r * scale
    return q, r


def _strip_raw(r, factors):
    """Divide out of `r` the given factors (of initials, non-zero by the NDG conditions) and its integer
    content: "r = 0" is unchanged and the remainders stay small."""
    for p in factors:
        while not r.is_zero():
            try:
                r = r / p
            except DomainError:
                break
    if not r.is_zero() and hasattr(r, "primitive"):
        c, q = r.primitive()
        if c != 1:
            r = q
    return r


def remainder_raw(f, divisors, strip=False, deadline=None):
    """Successive pseudo-division of `f` by prepared members A_r, …, A_1 (the list in reverse)."""
    for d in reversed(divisors):
        if deadline is not None:
            deadline.check()
        if f.is_zero():
            break
        f = prem_by(f, d)
        if strip and not f.is_zero():
            f = _strip_raw(f, d.initial_factors)
    return f


# ---------------------------------------------------------------------------------------------------
# polynomials of a ring: class, initial, rank


def _nvars(f):
    return f.ring.nvars


def pclass(f):
    """Class of `f`: the rank of its largest variable from the smallest (0 for a constant).

    Examples
    --------
    >>> R = PolyRing(["y", "x", "u"], "ZZ")
    >>> y, x, u = R.gens
    >>> pclass(x**2 - u), pclass(u * y + 1), pclass(R(7))
    (2, 3, 0)
    """
    return class_raw(f.raw, _nvars(f))


def main_index(f):
    """Ring index of the class variable of `f` (−1 for a constant)."""
    c = pclass(f)
    return _nvars(f) - c if c else -1


def initial(f):
    """Leading coefficient of `f` in its class variable (III §1.1.2); `f` itself for a constant.

    Examples
    --------
    >>> R = PolyRing(["y", "x", "u"], "ZZ")
    >>> y, x, u = R.gens
    >>> initial(u * y**2 + x), initial(3 * x - u)
    (u, 3)
    """
    i = main_index(f)
    if i < 0:
        return f
    return PolyElement(f.ring, coefficients_raw(f.raw, i)[-1], f.den)


def rank(f):
    """Sort key of the partial order on polynomials: (class, degree in the class variable)."""
    i = main_index(f)
    return (pclass(f), int(f.raw.degrees()[i]) if i >= 0 else 0)


def is_reduced(f, g):
    """Def. 16: `f` is reduced w.r.t. `g` (its degree in the class variable of `g` is below g's)."""
    i = main_index(g)
    return i >= 0 and f.raw.degrees()[i] < g.raw.degrees()[i]


def is_ascending_chain(chain):
    """Def. 17: classes increase and every member is reduced w.r.t. the earlier ones."""
    if len(chain) == 1:
        return not chain[0].is_zero()
    classes = [pclass(p) for p in chain]
    if classes[0] == 0 or any(a >= b for a, b in zip(classes, classes[1:], strict=False)):
        return False
    return all(is_reduced(chain[j], chain[i]) for i in range(len(chain)) for j in range(i + 1, len(chain)))


def prem(f, g):
    """Pseudo-remainder of `f` by `g` in the class variable of `g` (Prop.-Def. 6).

    Examples
    --------
    >>> R = PolyRing(["x", "u"], "ZZ")
    >>> x, u = R.gens
    >>> prem(x**3 + 1, u * x - 1)
    u**3 + 1
    """
    ring = _same_ring([f, g])
    i = main_index(g)
    if i < 0:
        return ring.zero
    return ring._new(prem_by(f.raw, _Divisor(g.raw, i)))


def _same_ring(polys):
    ring = polys[0].ring
    for p in polys:
        if not isinstance(p, PolyElement) or p.ring != ring:
            raise RingError(f"{p!r} is not an element of {ring!r}")
    return ring


# ---------------------------------------------------------------------------------------------------
# triangular sets


class TriangularSet:
    """A chain of polynomials ``A_1, …, A_r`` of one ring, prepared for repeated pseudo-division.

    The members are kept in the given order (classes increasing for an ascending chain); each one's
    coefficients in its class variable and the factors of its initial are computed once.

    Parameters
    ----------
    polys : sequence of PolyElement
        The members (non-zero), all of one ring.
    ring : PolyRing, optional
        Their ring (needed for an empty chain, whose remainders are the polynomials themselves).

    Examples
    --------
    >>> R = PolyRing(["y", "x", "u"], "ZZ")
    >>> y, x, u = R.gens
    >>> T = TriangularSet([u * x - 1, x * y - u])
    >>> T.remainder(y - u**2), T.remainder(u * y), T.initials()
    (0, u**2, [u, x])
    """

    def __init__(self, polys, ring=None):
        self.polys = list(polys)
        if not self.polys and ring is None:
            raise ValueError("an empty triangular set needs its ring")
        self.ring = _same_ring(self.polys) if self.polys else ring
        if ring is not None and self.ring != ring:
            raise RingError(f"the members are not elements of {ring!r}")
        self._divisors = None

    def __len__(self):
        return len(self.polys)

    def __iter__(self):
        return iter(self.polys)

    def __getitem__(self, k):
        return self.polys[k]

    def __repr__(self):
        return f"TriangularSet({self.polys})"

    @property
    def divisors(self):
        if self._divisors is None:
            n = self.ring.nvars
            self._divisors = [_Divisor(p.raw, n - pclass(p) if pclass(p) else 0) for p in self.polys]
            for d, p in zip(self._divisors, self.polys, strict=True):
                if pclass(p) == 0:
                    d.coeffs = [p.raw]  # a constant member: everything reduces to 0 (contradictory chain)
        return self._divisors

    def initials(self):
        return [initial(p) for p in self.polys]

    def initial_factors(self):
        """The distinct non-constant factors of the initials (the NDG conditions of a Wu proof)."""
        seen = {}
        for d in self.divisors:
            for f in d.initial_factors:
                seen.setdefault(str(f), f)
        return [self.ring._new(f) for f in seen.values()]

    @renamed_keywords(deadline="timeout")
    def remainder(self, f, strip=False, timeout=None):
        """prem of `f` by the chain: successive pseudo-division by A_r, …, A_1 (Theorem 10, step 4).

        With ``strip=True`` the factors of each member's initial and the integer content are divided out
        of the intermediate remainders (non-zero under the NDG conditions: "remainder = 0" is unchanged).
        """
        deadline = budget_of(timeout)
        if not isinstance(f, PolyElement) or f.ring != self.ring:
            f = self.ring(f)
        return self.ring._new(remainder_raw(f.raw, self.divisors, strip, deadline))


@renamed_keywords(deadline="timeout")
def remainder(f, chain, strip=False, timeout=None):
    """prem of `f` by `chain` (a :class:`TriangularSet` or a list of polynomials), see
    :meth:`TriangularSet.remainder`."""
    chain = chain if isinstance(chain, TriangularSet) else TriangularSet(chain, f.ring)
    return chain.remainder(f, strip, timeout)


# ---------------------------------------------------------------------------------------------------
# basic sets and characteristic sets


def _rank_key(f, n):
    c = class_raw(f, n)
    return (c, int(f.degrees()[n - c]) if c else 0, len(f))


def _basic_set_raw(pool, n):
    pool = [p for p in pool if not p.is_zero()]
    chain = []
    while pool:
        best = min(pool, key=lambda p: _rank_key(p, n))
        chain.append(best)
        c = class_raw(best, n)
        if c == 0:
            return [best]  # contradictory chain
        i, m = n - c, best.degrees()[n - c]
        pool = [p for p in pool if p is not best and class_raw(p, n) > c and p.degrees()[i] < m]
    return chain


def basic_set(polys):
    """A minimal ascending chain of `polys` (Lemma 24): the least member, then recursively the least
    chain of the members of higher class reduced w.r.t. it (ties: fewest terms, then first given).

    Examples
    --------
    >>> R = PolyRing(["y", "x", "u"], "ZZ")
    >>> y, x, u = R.gens
    >>> basic_set([x * y - 1, x**2 - u, x - u, y**2])
    [x - u, y**2]
    """
    ring = _same_ring(polys)
    return [ring._new(p) for p in _basic_set_raw([p.raw for p in polys], ring.nvars)]


def _primitive_positive(p, n):
    """A new member of Σ: free of constant content, with a positive leading coefficient (lex); a
    polynomial in no variable becomes 1 (a contradiction)."""
    if class_raw(p, n) == 0:
        return p.context().constant(1)
    p = p.primitive()[1] if hasattr(p, "primitive") else _integer_primitive_q(p)
    lead = p.leading_coefficient()
    return -p if lead < 0 else p


def _integer_primitive_q(p):
    """A polynomial over ℚ scaled to coprime integer coefficients (sign kept)."""
    cs = p.coeffs()
    den = math.lcm(*(int(c.q) for c in cs))
    num = math.gcd(*(int(c.p) for c in cs))
    return p * flint.fmpq(den, num)


@renamed_keywords(deadline="timeout")
def characteristic_set(polys, timeout=None):
    """Ritt's CharSet loop (Theorem 10; erratum III Thm 10 proof: Σ_{i+1} = Σ_i ∪ ℛ_i, spec §12).

    Σ_1 = Σ; 𝒜_i = basic set of Σ_i; ℛ_i = the non-zero remainders (initial factors stripped, primitive)
    of the members of Σ_i outside 𝒜_i; stop when ℛ_i is empty (𝒜_i is a characteristic set) or 𝒜_i
    is contradictory (a constant). Returns the chain as a list.

    Examples
    --------
    >>> R = PolyRing(["x2", "x1", "u"], "ZZ")
    >>> x2, x1, u = R.gens
    >>> characteristic_set([x2 * x1 - u, x1**2 - u, x2**2 - 1])
    [u**2 - u, x1**2 - u, x2*x1 - u]
    """
    deadline = budget_of(timeout)
    ring = _same_ring(polys)
    n = ring.nvars
    sigma = [p.raw for p in polys if not p.is_zero()]
    while True:
        if deadline is not None:
            deadline.check()
        chain = _basic_set_raw(sigma, n)
        if class_raw(chain[0], n) == 0:
            break
        divisors = TriangularSet([ring._new(a) for a in chain]).divisors
        rest = [remainder_raw(p, divisors, True, deadline) for p in sigma if p not in chain]
        rest = [_primitive_positive(r, n) for r in rest if not r.is_zero()]
        if not rest:
            break
        sigma = sigma + rest
    return [ring._new(a) for a in chain]


# ---------------------------------------------------------------------------------------------------
# factorisation over ℚ(u) and components


def factor_member(f):
    """The irreducible factors of `f` that contain its class variable (over ℚ(u, earlier variables):
    Gauss's lemma — factor over ℤ on FLINT, drop the factors free of the variable, which are non-zero
    under the NDG conditions). Each factor has a positive leading coefficient.

    Examples
    --------
    >>> R = PolyRing(["x", "u"], "ZZ")
    >>> x, u = R.gens
    >>> factor_member(u * (x**2 - u**2))
    [x - u, x + u]
    """
    i = main_index(f)
    if i < 0:
        return []
    _, factors = f.raw.factor()
    return [f.ring._new(g) for g, _ in factors if g.degrees()[i] > 0]


@renamed_keywords(deadline="timeout")
def split(chain, timeout=None):
    """Decompose a triangular set into components by factoring (Lemma 27, Thm 13, partial).

    Each member, after reduction by the earlier members of its component, is factored over
    ℚ(u)[x] (:func:`factor_member`); the factors that contain its class variable start one component
    each. A factor of degree ≥ 2 is also tested for a root ``v = w`` over the tower, w an earlier
    variable (a coincidence such as "D = B" in the butterfly): ``prem(f(w), earlier members) = 0``
    splits off ``v − w`` and the cofactor. Returns a list of components (lists of polynomials).

    Examples
    --------
    >>> R = PolyRing(["y", "x", "u"], "ZZ")
    >>> y, x, u = R.gens
    >>> split([x**2 - u**2, y**2 - x * y])
    [[x - u, y], [x - u, y - u], [x + u, y], [x + u, y + u]]
    """
    deadline = budget_of(timeout)
    comps = [[]]
    for a in chain:
        new = []
        for comp in comps:
            if deadline is not None:
                deadline.check()
            r = remainder(a, comp) if comp else a
            factors = factor_member(r) if not r.is_zero() else []
            factors = [g for f in factors for g in _tower_factors(f, comp)]
            # a member reduced to 0 constrains nothing on this component: its variable stays free
            new += [comp + [f] for f in factors] if factors else [comp + [r] if not r.is_zero() else comp]
        comps = new
    return comps


def _tower_factors(f, comp):
    """Split `f` (degree ≥ 2 in its variable v) at a root ``v = w`` over the tower, w an earlier
    variable (the smallest first)."""
    i = main_index(f)
    if i < 0 or f.raw.degrees()[i] < 2:
        return [f]
    ctx = f.raw.context()
    gens = [ctx.gen(k) for k in range(ctx.nvars())]
    for j in range(f.ring.nvars - 1, i, -1):
        images = list(gens)
        images[i] = gens[j]
        at_w = f.raw.compose(*images)
        if remainder(f.ring._new(at_w), comp).is_zero() if comp else at_w.is_zero():
            q = (f.raw - at_w) / (gens[i] - gens[j])
            return [f.ring._new(gens[i] - gens[j])] + _tower_factors(f.ring._new(q), comp)
    return [f]
