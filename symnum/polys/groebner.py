"""Gröbner bases on the exact engine: Buchberger with the Gebauer–Möller criteria and the sugar strategy.

Bondyfalat 2000, III §1.1.1 (Theorems 8–9) uses Gröbner bases to decide ideal membership, with a
Rabinowitsch variable for the non-degeneracy conditions; this module computes them on the elements of a
:class:`~symnum.polys.ring.PolyRing`, for every domain of the engine:

* ``QQ`` and ``ZZ``: on FLINT's integer polynomials (``fmpz_mpoly``) with primitive representatives — the
  S-polynomial (``fmpz_mpoly.spoly``) and the full reduction by the whole basis
  (``reduction_primitive_part``, FLINT's ``quasidivrem_ideal``) run in C. Over ``ZZ`` the basis is the
  one of the ideal over ℚ, returned with primitive integer representatives (positive leading
  coefficient); over ``QQ`` it is monic.
* ``GF(p)``: on ``nmod_mpoly``, monic; the reduction repeats FLINT's division by one polynomial
  (``divmod``, which removes in C every term divisible by the divisor's leading term) until no
  divisor applies.
* ``QQ(u)`` (a ring with ``params``, lex only): fraction-free over ℤ[x, u]. The leading term is the one
  in the variables x, its coefficient a polynomial in u; a reduction step is the pseudo-reduction
  ``a·r − c·m·g`` (``a``, ``c`` the x-leading coefficients, divided by their gcd), and the content in
  ℤ[u] (:func:`~symnum.polys.ring.content_in_params`) is removed from each new element. A divisor
  whose leading term is a pure power ``x_i^d`` (the common case: triangular sets) reduces all at once by
  the pseudo-remainder in ``x_i`` (:func:`~symnum.polys.ring.prem_raw`). The result is the reduced basis
  of the ideal of ℚ(u)[x], each element scaled to a primitive polynomial of ℤ[x, u].

Pairs are selected by the sugar degree, then the least lcm, in degree orders; by the least lcm alone
(the normal strategy) in lex, where the sugar degree lets reductions climb to huge degrees (katsura-4,
lex: an element of degree 90 where the basis needs 16).

Which algorithm runs where (``method="auto"``), measured (CPU seconds, QQ, grevlex unless said;
SymPy's ``groebner`` beside): katsura-5 0.017 (SymPy 1.5), cyclic-5 0.021 (0.7), katsura-6 0.13,
katsura-7 1.5, over GF(32003) cyclic-6 1.6. FLINT's own Buchberger (``fmpz_mpoly_vec.buchberger_naive``,
no criteria, all in C, not interruptible) is faster on cyclic-5 (0.005) and finishes cyclic-6 over ℚ
(36 s, the loop here as long), but is 4× slower on katsura-6 and does not finish katsura-7; past its
limits its partial result is not always a basis of the ideal (katsura-4, lex). So:

* degree orders (``ZZ``, ``QQ``, ``GF(p)``): this module's loop, after an autoreduction of the input;
* lex over ``ZZ``, ``QQ``, ``GF(p)``: the degrevlex basis first, then the lex loop from it (a Gröbner
  walk in one step: katsura-4 0.06 s instead of 1.0 s, cyclic-5 0.04 s instead of 0.6 s, SymPy 44 s
  and 21 s);
* ``QQ(u)`` (lex only): the loop on the input as given (a triangular set is nearly a basis already).

``method="buchberger"`` forces this module's loop on the input (no degrevlex detour), ``method="flint"``
FLINT's (``QQ``/``ZZ`` only). Cyclic-6 over ℚ shows what is left: its cost is coefficient growth in the
reductions (over 𝔽ₚ it takes 1.6 s), the case for a modular route — bases over several 𝔽ₚ
(:class:`_ModularArith`) lifted to ℚ by Chinese remaindering and rational reconstruction, checked by
:func:`is_groebner` — which plugs in beside these: the loop is written once over an arithmetic object per
domain (:class:`_Arith`).

Examples
--------
>>> from symnum.polys.ring import PolyRing
>>> R = PolyRing(["y", "x", "z"], "QQ", "lex")
>>> y, x, z = R.gens
>>> groebner([x - y**2, z - y**3])  # the twisted cubic (t, t², t³), y = t eliminated first
[y**2 - x, y*x - z, y*z - x**2, x**3 - z**2]
>>> ideal_member(x**3 - z**2, [x - y**2, z - y**3])
True
>>> eliminate([x - y**2, z - y**3], [y])
[x**3 - z**2]
"""

import heapq

import flint

from symnum._compat import renamed_keywords

from .budget import budget_of
from .groebner_arith import (
    _arith,
    _coprime,
    _divide_out,
    _divides,
    _IntegerArith,
    _lcm,
    _order_key,
)
from .ring import (
    PolyElement,
    PolyRing,
    RingError,
)

RABINOWITSCH = "z_rabinowitsch"


# ---------------------------------------------------------------------------------------------------
# Buchberger's loop


class _Pairs:
    """Critical pairs: a dict for the Gebauer–Möller deletions, a heap for the selection (sugar degree,
    then the least lcm)."""

    def __init__(self, key, sugar=True):
        self.key, self.sugar, self.live, self.heap = key, sugar, {}, []

    def add(self, i, j, elts):
        a, b = elts[i], elts[j]
        m = _lcm(a.lm, b.lm)
        d = sum(m)
        sugar = max(a.sugar + d - sum(a.lm), b.sugar + d - sum(b.lm))
        self.live[(i, j)] = m
        # lex: the normal strategy (least lcm first) completes the basis in the small variables first;
        # the sugar degree, made for degree orders, lets lex reductions climb to huge degrees
        heapq.heappush(self.heap, (sugar if self.sugar else 0, self.key(m), sugar, i, j))

    def pop(self):
        while self.heap:
            _, _, sugar, i, j = heapq.heappop(self.heap)
            if self.live.pop((i, j), None) is not None:
                return sugar, i, j
        return None

    def __bool__(self):
        return bool(self.live)


class _Loop:
    """Buchberger's algorithm with the Gebauer–Möller update (Becker–Weispfenning, GROEBNERNEWS2)."""

    def __init__(self, arith, deadline=None):
        self.arith, self.deadline = arith, deadline
        self.elts, self.basis, self.pairs = [], [], _Pairs(arith.key, arith.ring.order != "lex")

    def reducers(self):
        return sorted((self.elts[i] for i in self.basis), key=lambda e: e.key)

    def add(self, f, sugar=None):
        self.elts.append(self.arith.elt(f, sugar))
        self.update(len(self.elts) - 1)

    def update(self, ih):
        elts, h = self.elts, self.elts[ih]
        mh = h.lm
        # new pairs (h, g): keep one pair per minimal lcm, then drop the coprime ones (criterion 1)
        cand = {g: _lcm(mh, elts[g].lm) for g in self.basis}
        keep = []
        for g, m in cand.items():
            if _coprime(mh, elts[g].lm):
                keep.append((g, m, True))
                continue
            dominated = any(
                other != g and _divides(mo, m) and (mo != m or other < g) for other, mo in cand.items()
            )
            if not dominated:
                keep.append((g, m, False))
        # old pairs (g1, g2) whose lcm lt(h) divides strictly (criterion 2, chain criterion)
        for (i, j), m in list(self.pairs.live.items()):
            if _divides(mh, m) and _lcm(elts[i].lm, mh) != m and _lcm(elts[j].lm, mh) != m:
                del self.pairs.live[(i, j)]
        for g, _, coprime in keep:
            if not coprime:
                self.pairs.add(g, ih, elts)
        self.basis = [g for g in self.basis if not _divides(mh, elts[g].lm)] + [ih]

    def run(self, polys):
        arith = self.arith
        for f in sorted(polys, key=lambda f: arith.key(arith.lead(f))):
            self.add(f)
        while self.pairs:
            if self.deadline is not None:
                self.deadline.check()
            sugar, i, j = self.pairs.pop()
            h = arith.reduce(arith.spoly(self.elts[i], self.elts[j]), self.reducers())
            if h.is_zero():
                continue
            if arith.is_unit(h):
                return [h]
            # the reduction may raise the degree (lex): the sugar is at least the true degree
            self.add(h, max(sugar, sum(arith.lead(h)) if arith.ring.order != "lex" else _degree(arith, h)))
        return [self.elts[i].f for i in self.basis]


def _degree(arith, f):
    """Total degree of `f` in the variables (not the parameters)."""
    if arith.ring.kind != "QQ(u)":
        return f.total_degree()
    return max(sum(m[: arith.n]) for m in f.monoms())


def _interreduce(arith, polys, deadline=None, rounds=8):
    """Reduce each polynomial by the smaller ones until nothing changes (the input's autoreduction)."""
    polys = [f for f in polys if not f.is_zero()]
    for _ in range(rounds):
        polys.sort(key=lambda f: arith.key(arith.lead(f)))
        out, changed = [], False
        for f in polys:
            if deadline is not None:
                deadline.check()
            r = arith.reduce(f, [arith.elt(g) for g in out]) if out else f
            if r.is_zero():
                changed = True
                continue
            if arith.is_unit(r):
                return [r]
            changed |= r != f
            out.append(r)
        polys = out
        if not changed:
            break
    return polys


def _reduced(arith, basis, deadline=None):
    """The reduced basis from a minimal one: each element's tail reduced by the others."""
    elts = [arith.elt(f) for f in basis]
    elts.sort(key=lambda e: e.key)
    # minimal: drop the elements whose leading term another one divides
    minimal = [
        e for e in elts if not any(o is not e and _divides(o.lm, e.lm) and o.key < e.key for o in elts)
    ]
    dedup = []
    for e in minimal:
        if not any(d.lm == e.lm for d in dedup):
            dedup.append(e)
    out = []
    for e in dedup:
        if deadline is not None:
            deadline.check()
        others = [o for o in dedup if o is not e]
        out.append(arith.reduce(e.f, others) if others else e.f)
    return sorted(out, key=lambda f: arith.key(arith.lead(f)), reverse=True)


#: (ideal length, polynomial length, coefficient bits) within which ``method="flint-first"`` lets FLINT's
#: Buchberger run: it either finishes quickly there or gives up in about 0.1 s
FLINT_LIMITS = (200, 2000, 2000)


def _flint_buchberger(arith, polys, limits=None):
    """FLINT's naive Buchberger in C within `limits`: ``(basis, finished)``."""
    vec = flint.fmpz_mpoly_vec(list(polys), arith.ctx)
    if limits is None:
        basis, ok = vec.buchberger_naive(), True
    else:
        basis, ok = vec.buchberger_naive(limits=limits)
    return [arith.normalise(basis[i]) for i in range(len(basis))], ok


# ---------------------------------------------------------------------------------------------------
# public API


def _common_ring(polys, what="polys"):
    polys = list(polys)
    ring = next((p.ring for p in polys if isinstance(p, PolyElement)), None)
    if ring is None:
        if not polys:
            raise ValueError(f"{what}: empty input (give at least one polynomial of a PolyRing)")
        raise TypeError(
            f"{what}: elements of a PolyRing expected (convert SymPy expressions with ring.from_sympy)"
        )
    out = []
    for p in polys:
        if isinstance(p, PolyElement):
            if p.ring != ring:
                raise RingError(f"{what}: elements of {ring!r} and {p.ring!r} mixed")
            out.append(p)
        else:
            out.append(ring(p))
    return ring, out


@renamed_keywords(deadline="timeout")
def groebner(polys, *, reduced=True, timeout=None, method="auto"):
    """Gröbner basis of the ideal generated by `polys` (elements of one :class:`PolyRing`).

    Parameters
    ----------
    polys : sequence of PolyElement
        Generators (zero polynomials are dropped); numbers are converted in their ring.
    reduced : bool, default True
        The reduced basis (monic over fields, primitive over ℤ and ℚ(u)), sorted by decreasing leading
        term in the ring's order; ``False`` returns the basis as the loop found it (minimal, not
        inter-reduced).
    timeout : float or deadline, optional
        CPU seconds (:class:`~symnum.polys.budget.Budget`: SolverBudgetError when spent), or a deadline
        already running (an object with ``check()``, e.g. :class:`symnum.proving.proof.Deadline`), checked
        in the pair loop. ``deadline=`` is its deprecated alias.
    method : {"auto", "buchberger", "flint", "flint-first"}
        See the module docstring. ``"flint-first"`` (``QQ``/``ZZ``, degree orders) tries FLINT's
        Buchberger within :data:`FLINT_LIMITS` and keeps its basis only when it finished, else runs this
        module's loop: reimer-5 0.15 s instead of more than 200 s, at a cost of ≈ 0.1 s where FLINT
        gives up (katsura-7, cyclic-6) and 0.4 s on katsura-6 (measured for issue 16).

    Returns
    -------
    list of PolyElement
        ``[1]`` for the unit ideal, ``[]`` for the zero ideal.

    Examples
    --------
    >>> from symnum.polys.ring import PolyRing
    >>> R = PolyRing(["x", "y"], "QQ", "grevlex")
    >>> x, y = R.gens
    >>> groebner([x**2 + y**2 - 1, x - y])
    [y**2 - 1/2, x - y]
    >>> K = PolyRing(["x", "y"], params=["u"])
    >>> x, y = K.gens
    >>> (u,) = K.params
    >>> groebner([u * x - 1, x * y - u])
    [x*u - 1, y - u**2]
    """
    deadline = budget_of(timeout)
    ring, polys = _common_ring(polys)
    if method not in ("auto", "buchberger", "flint", "flint-first"):
        raise ValueError(f"unknown method {method!r}: 'auto', 'buchberger', 'flint' or 'flint-first'")
    arith = _arith(ring, deadline)
    raw = [arith.to_raw(p) for p in polys if not p.is_zero()]
    if not raw:
        return []
    basis = _basis(arith, raw, deadline, method)
    if len(basis) == 1 and arith.is_unit(basis[0]):
        return [ring.one]
    if reduced:
        basis = _reduced(arith, basis, deadline)
    else:
        basis = sorted(basis, key=lambda f: arith.key(arith.lead(f)), reverse=True)
    return [arith.from_raw(f) for f in basis]


def _basis(arith, raw, deadline, method):
    """A (not necessarily reduced) Gröbner basis of raw polynomials, or ``[unit]``."""
    ring = arith.ring
    if method == "flint-first":
        if isinstance(arith, _IntegerArith) and ring.order != "lex":
            basis, finished = _flint_buchberger(arith, raw, FLINT_LIMITS)
            if finished:
                return basis
        method = "auto"
    if method == "flint":
        if not isinstance(arith, _IntegerArith):
            raise ValueError(f"method='flint' needs QQ or ZZ, not {ring.domain}")
        return _flint_buchberger(arith, raw, None)[0]
    if method == "auto" and ring.order == "lex" and ring.kind != "QQ(u)":
        # lex by way of the degrevlex basis (a Gröbner walk in one step): the lex loop started from
        # the input climbs to huge degrees (katsura-4: 1.4 s; from its degrevlex basis 0.05 s)
        grev = _arith(PolyRing(ring.symbols, ring.domain, "degrevlex"), deadline)
        first = _basis(grev, [f.project_to_context(grev.ctx) for f in raw], deadline, method)
        if len(first) == 1 and grev.is_unit(first[0]):
            return [first[0].project_to_context(arith.ctx)]
        raw = [arith.normalise(f.project_to_context(arith.ctx)) for f in _reduced(grev, first, deadline)]
    elif ring.order != "lex":
        # the input's autoreduction: cheap in a degree order (in lex it can climb as the loop does)
        raw = _interreduce(arith, raw, deadline)
        if len(raw) == 1 and arith.is_unit(raw[0]):
            return raw
    return _Loop(arith, deadline).run(raw)


@renamed_keywords(deadline="timeout")
def normal_form(f, basis, timeout=None):
    """The remainder of `f` by the division by `basis` (unique when `basis` is a Gröbner basis).

    Over ``QQ``, ``GF(p)`` and ``QQ(u)`` the normal form itself (``f − normal_form`` is in the ideal);
    over ``ZZ`` (no division) its primitive integer multiple.

    Examples
    --------
    >>> from symnum.polys.ring import PolyRing
    >>> R = PolyRing(["x", "y"], "QQ", "lex")
    >>> x, y = R.gens
    >>> G = groebner([x**2 - y, y**2 - 2])
    >>> normal_form(x**5, G)
    2*x
    """
    deadline = budget_of(timeout)
    ring, items = _common_ring([f, *basis], "normal_form")
    f, basis = items[0], [g for g in items[1:] if not g.is_zero()]
    if not basis or f.is_zero():
        return f
    if ring.kind == "QQ" or ring.kind == "GF":
        return ring._new(_divide_out(f.raw, [g.raw for g in _by_key(ring, basis)]))
    arith = _arith(ring, deadline)
    elts = sorted((arith.elt(arith.to_raw(g)) for g in basis), key=lambda e: e.key)
    if ring.kind == "ZZ":
        return ring._new(arith.reduce(f.raw, elts))
    r, scale = arith.reduce(f.raw, elts, exact=True)
    return PolyElement(ring, r, scale if f.den is None else scale * f.den)


def _by_key(ring, polys):
    key = _order_key(ring.order)
    return sorted(polys, key=lambda g: key(g.raw.monomial(0)[: ring.nvars]))


@renamed_keywords(deadline="timeout")
def is_groebner(basis, timeout=None):
    """True when every S-polynomial of `basis` reduces to 0 by `basis` (Buchberger's criterion).

    Examples
    --------
    >>> from symnum.polys.ring import PolyRing
    >>> R = PolyRing(["x", "y"], "QQ", "lex")
    >>> x, y = R.gens
    >>> is_groebner([x**2 - y, x * y - 1]), is_groebner(groebner([x**2 - y, x * y - 1]))
    (False, True)
    """
    deadline = budget_of(timeout)
    ring, basis = _common_ring(basis, "is_groebner")
    arith = _arith(ring, deadline)
    elts = sorted((arith.elt(arith.to_raw(g)) for g in basis if not g.is_zero()), key=lambda e: e.key)
    pending = {(i, j) for j in range(len(elts)) for i in range(j)}
    for i, j in sorted(pending, key=lambda p: arith.key(_lcm(elts[p[0]].lm, elts[p[1]].lm))):
        pending.discard((i, j))
        a, b = elts[i], elts[j]
        if _coprime(a.lm, b.lm):
            continue  # Buchberger's first criterion: the S-polynomial reduces to 0
        m = _lcm(a.lm, b.lm)
        if any(
            k not in (i, j)
            and _divides(elts[k].lm, m)
            and (min(i, k), max(i, k)) not in pending
            and (min(j, k), max(j, k)) not in pending
            for k in range(len(elts))
        ):
            continue  # the chain criterion: S(a, b) is a combination of two pairs already checked
        if deadline is not None:
            deadline.check()
        if not arith.reduce(arith.spoly(a, b), elts).is_zero():
            return False
    return True


@renamed_keywords(deadline="timeout")
def ideal_member(f, polys, timeout=None):
    """Is `f` in the ideal generated by `polys`? (its normal form by a Gröbner basis of them is 0)

    Examples
    --------
    >>> from symnum.polys.ring import PolyRing
    >>> R = PolyRing(["x", "y"], "GF(7)", "grevlex")
    >>> x, y = R.gens
    >>> ideal_member(x**3 - y**3, [x - y]), ideal_member(x + 1, [x - y])
    (True, False)
    """
    deadline = budget_of(timeout)
    ring, items = _common_ring([f, *polys], "ideal_member")
    f, polys = items[0], [p for p in items[1:] if not p.is_zero()]
    if f.is_zero():
        return True
    if not polys:
        return False
    # a Gröbner basis already is used as it is: a new basis from it can cost more than the first one
    # (katsura-4's lex basis, a univariate of degree 16, back through degrevlex)
    basis = polys if is_groebner(polys, deadline) else groebner(polys, timeout=deadline)
    return normal_form(f, basis, deadline).is_zero()


def extended_ring(ring, first=(), name=RABINOWITSCH, order=None):
    """`ring` with a new variable `name` placed first (largest) and the variables `first` moved before
    the others: the ring of a Rabinowitsch variable or of an elimination."""
    first = [ring.names[ring.index(v)] for v in first]
    rest = [n for n in ring.names if n not in first]
    names = ([name] if name else []) + first + rest
    if name in ring.names or name in ring.param_names:
        raise ValueError(f"{name!r} is already a variable of {ring!r}")
    domain = "QQ" if ring.kind == "QQ(u)" else ring.domain
    return PolyRing(names, domain, order or ring.order, params=ring.param_symbols)


@renamed_keywords(deadline="timeout")
def saturation(polys, s, timeout=None):
    """Reduced Gröbner basis of the saturation ``I : s^∞ = ⟨I, 1 − z·s⟩ ∩ K[x]`` (Rabinowitsch).

    The basis of ``⟨I, 1 − z·s⟩`` is computed in an extended ring with z first in lex order (an
    elimination order for z); its z-free elements generate the saturation and are returned in the
    original ring (recomputed in the ring's own order when it is not lex).

    Examples
    --------
    >>> from symnum.polys.ring import PolyRing
    >>> R = PolyRing(["x", "y"], "QQ", "lex")
    >>> x, y = R.gens
    >>> saturation([x * y, x**2], x)
    [1]
    >>> saturation([x**2 * y, x * y**2], x)  # x·y·⟨x, y⟩ : x^∞
    [y]
    """
    deadline = budget_of(timeout)
    ring, items = _common_ring([s, *polys], "saturation")
    s, polys = items[0], items[1:]
    E = extended_ring(ring, order="lex")
    z = E.gens[0]
    gens = [p.set_ring(E) for p in polys] + [E.one - z * s.set_ring(E)]
    basis = groebner(gens, timeout=deadline)
    keep = [g for g in basis if g.degree(z) <= 0]
    out = [_normalised(ring, g.set_ring(ring)) for g in keep]
    if ring.order != "lex" and out:
        out = groebner(out, timeout=deadline)
    return _sorted(ring, out)


@renamed_keywords(deadline="timeout")
def eliminate(polys, variables, timeout=None):
    """Generators of ``I ∩ K[other variables]`` (Bondyfalat 2000, III Theorem 9): the elements free of
    `variables` of the lex Gröbner basis with `variables` first; returned in the original ring.

    Examples
    --------
    >>> from symnum.polys.ring import PolyRing
    >>> R = PolyRing(["t", "x", "y"], "QQ", "grevlex")
    >>> t, x, y = R.gens
    >>> eliminate([x - t**2, y - t], [t])
    [y**2 - x]
    """
    deadline = budget_of(timeout)
    ring, polys = _common_ring(polys, "eliminate")
    E = extended_ring(ring, first=variables, name=None, order="lex")
    idx = [E.index(ring.names[ring.index(v)]) for v in variables]
    basis = groebner([p.set_ring(E) for p in polys], timeout=deadline)
    keep = [g.set_ring(ring) for g in basis if not any(g.degrees()[i] for i in idx)]
    return _sorted(ring, [_normalised(ring, g) for g in keep])


def _normalised(ring, g):
    """`g` monic (fields) or primitive with a positive leading coefficient in `ring`'s own order."""
    arith = _arith(ring)
    return arith.from_raw(arith.to_raw(g))


def _sorted(ring, polys):
    key = _order_key(ring.order)
    return sorted(polys, key=lambda g: key(g.raw.monomial(0)[: ring.nvars]), reverse=True)


__all__ = [
    "eliminate",
    "extended_ring",
    "groebner",
    "ideal_member",
    "is_groebner",
    "normal_form",
    "saturation",
]
