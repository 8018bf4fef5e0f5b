"""The arithmetic of Buchberger's loop per domain (:mod:`.groebner`): raw FLINT S-polynomials, reductions and
normalisations over ℤ/ℚ (primitive representatives), 𝔽ₚ (monic) and ℚ(u) (fraction-free over ℤ[x, u]).
The loop is written once over an :class:`_Arith`; :func:`_arith` picks the one of a ring."""

import math

import flint

from .ring import _context, content_in_params, exquo_raw, prem_raw


def _order_key(order):
    """Sort key of exponent tuples for a FLINT order (larger key = larger monomial)."""
    if order == "lex":
        return tuple
    if order == "deglex":
        return lambda m: (sum(m), m)
    return lambda m: (sum(m), tuple(-e for e in reversed(m)))


def _lcm(a, b):
    return tuple(max(i, j) for i, j in zip(a, b, strict=True))


def _divides(a, b):
    """Monomial `a` divides `b`."""
    return all(i <= j for i, j in zip(a, b, strict=True))


def _coprime(a, b):
    return not any(i and j for i, j in zip(a, b, strict=True))


class _Elt:
    """One basis element in the loop: raw polynomial, leading exponent, order key and sugar degree."""

    __slots__ = ("f", "lm", "key", "sugar", "lc", "pure")

    def __init__(self, f, lm, key, sugar, lc=None):
        self.f, self.lm, self.key, self.sugar, self.lc = f, lm, key, sugar, lc
        nz = [i for i, e in enumerate(lm) if e]
        self.pure = nz[0] if len(nz) == 1 else -1  # lm = x_i^d: pseudo-remainder in x_i reduces by it


class _Arith:
    """Raw FLINT arithmetic of Buchberger's loop for one ring (subclasses: per domain)."""

    def __init__(self, ring, deadline=None):
        self.ring = ring
        self.n = ring.nvars
        self.key = _order_key(ring.order)
        self.deadline = deadline  # checked inside the long reductions (QQ(u): a Python loop)

    def lead(self, f):
        return f.monomial(0)[: self.n]

    def elt(self, f, sugar=None):
        lm = self.lead(f)
        return _Elt(f, lm, self.key(lm), sum(lm) if sugar is None else sugar, self.leading_coefficient(f))

    def leading_coefficient(self, f):
        return None

    def is_unit(self, f):
        return f.is_constant()

    def zero(self):
        return self.ctx.from_dict({})

    def term(self, exp):
        return self.ctx.term(exp_vec=exp)


class _IntegerArith(_Arith):
    """ZZ and QQ: primitive integer representatives; S-polynomials and reductions in C."""

    def __init__(self, ring, deadline=None):
        super().__init__(ring, deadline)
        self.ctx = ring.ctx if ring.kind == "ZZ" else _context("ZZ", ring.names, ring.order, None)
        self._vec_elts, self._vec = (), None

    def to_raw(self, e):
        return self.normalise(e.raw if self.ring.kind == "ZZ" else _clear_denominators(e.raw, self.ctx))

    def from_raw(self, f):
        if self.ring.kind == "ZZ":
            return self.ring._new(f)
        g = self.ring.ctx.from_dict(f.to_dict())
        return self.ring._new(g / g.leading_coefficient())

    def normalise(self, f):
        if f.is_zero():
            return f
        _, f = f.primitive()
        return -f if f.leading_coefficient() < 0 else f

    def spoly(self, a, b):
        return a.f.spoly(b.f)

    def reduce(self, f, elts):
        if not elts or f.is_zero():
            return self.normalise(f)
        old = self._vec_elts
        if len(old) != len(elts) or any(a is not b for a, b in zip(old, elts, strict=True)):
            # the basis changes only on update: one FLINT vector per basis
            self._vec_elts, self._vec = tuple(elts), flint.fmpz_mpoly_vec([e.f for e in elts], self.ctx)
        return self.normalise(f.reduction_primitive_part(self._vec))


class _ModularArith(_Arith):
    """GF(p): monic polynomials; reduction by repeated division by one polynomial (in C)."""

    def __init__(self, ring, deadline=None):
        super().__init__(ring, deadline)
        self.ctx = ring.ctx

    def to_raw(self, e):
        return self.normalise(e.raw)

    def from_raw(self, f):
        return self.ring._new(f)

    def normalise(self, f):
        if f.is_zero():
            return f
        return f / f.leading_coefficient()

    def spoly(self, a, b):
        m = _lcm(a.lm, b.lm)
        return a.f * self.term(_sub(m, a.lm)) - b.f * self.term(_sub(m, b.lm))

    def reduce(self, f, elts):
        return self.normalise(_divide_out(f, [e.f for e in elts]))


class _ParamArith(_Arith):
    """QQ(u): numerators in ℤ[x, u] (lex, x before u); coefficients of x-monomials in ℤ[u]."""

    def __init__(self, ring, deadline=None):
        super().__init__(ring, deadline)
        self.ctx = ring.ctx
        self.k = len(ring.param_names)

    def to_raw(self, e):
        return self.normalise(e.raw)  # the denominator in u is a unit

    def from_raw(self, f):
        return self.ring._new(f)

    def is_unit(self, f):
        return not any(f.degrees()[: self.n])

    def head(self, f):
        """Leading x-exponent, its coefficient in ℤ[u] (x-free) and the rest of `f`: one C division by the
        monomial (lex, x first: the terms divisible by it are exactly those of the leading x-monomial)."""
        xm = f.monomial(0)[: self.n]
        c, rest = divmod(f, self.term(xm + (0,) * self.k))
        return xm, c, rest

    def leading_coefficient(self, f):
        return self.head(f)[1]

    def normalise(self, f):
        if f.is_zero():
            return f
        c = content_in_params(self.ring, f)
        return f if c.is_one() else exquo_raw(f, c)

    def spoly(self, a, b):
        m = _lcm(a.lm, b.lm)
        ca, cb = _cofactors(a.lc, b.lc)
        pad = (0,) * self.k
        return a.f * (cb * self.term(_sub(m, a.lm) + pad)) - b.f * (ca * self.term(_sub(m, b.lm) + pad))

    def reduce(self, f, elts, exact=False):
        """Pseudo-reduction of `f` by `elts`: ``(r, scale)`` with ``scale·f − r`` in the ideal when
        `exact` (scale in ℤ[u]), else the primitive remainder."""
        done, scale = self.zero(), self.ctx.constant(1)
        r = f
        pad = (0,) * self.k
        while not r.is_zero():
            if self.deadline is not None:
                self.deadline.check()
            xm, c, rest = self.head(r)
            g = next((e for e in elts if _divides(e.lm, xm)), None)
            if g is None:  # an irreducible x-monomial: move it to the remainder
                done, r = done + (r - rest), rest
                continue
            if g.pure >= 0 and not exact:
                before = r.degrees()[g.pure]
                r = prem_raw(r, g.f, g.pure)
                if not done.is_zero():
                    done = done * g.lc ** (before - g.lm[g.pure] + 1)
                continue
            a, cr = _cofactors(g.lc, c)
            r = r * a - g.f * (cr * self.term(_sub(xm, g.lm) + pad))
            if not a.is_one():
                done, scale = done * a, scale * a
        if exact:
            return done, scale
        return self.normalise(done)


def _sub(a, b):
    return tuple(i - j for i, j in zip(a, b, strict=True))


def _cofactors(a, b):
    """``(a/h, b/h)`` with h = gcd(a, b) (polynomials in ℤ[u]): the least multipliers of a cancellation."""
    if a.is_constant() and b.is_constant():
        h = math.gcd(int(a.leading_coefficient()), int(b.leading_coefficient()))
    elif a.is_constant() or b.is_constant():
        h = math.gcd(int(a.content()), int(b.content()))
    else:
        h = a.gcd(b)
        if h.is_one():
            return a, b
        return exquo_raw(a, h), exquo_raw(b, h)
    if h == 1:
        return a, b
    return exquo_raw(a, a.context().constant(h)), exquo_raw(b, b.context().constant(h))


def _divide_out(f, divisors):
    """Remainder of `f` by `divisors` over a field: FLINT's division by each, repeated to a fixed point.

    A divisor whose leading exponent exceeds the degrees of the remainder in some variable cannot
    divide any of its terms: it is skipped without a call (most of them, once the remainder is small).
    """
    leads = [(g, g.monomial(0)) for g in divisors]
    r = f
    changed = True
    while changed and not r.is_zero():
        changed = False
        degs = r.degrees()
        for g, lm in leads:
            if any(a > b for a, b in zip(lm, degs, strict=True)):
                continue
            q, rem = divmod(r, g)
            if not q.is_zero():
                r, changed = rem, True
                if r.is_zero():
                    break
                degs = r.degrees()
    return r


def _clear_denominators(f, zctx):
    """The primitive integer multiple of an ``fmpq_mpoly`` in the integer context `zctx`."""
    terms = f.to_dict()
    den = math.lcm(*(int(c.q) for c in terms.values())) if terms else 1
    return zctx.from_dict({m: int(c.p) * (den // int(c.q)) for m, c in terms.items()})


def _arith(ring, deadline=None):
    if ring.kind in ("ZZ", "QQ"):
        return _IntegerArith(ring, deadline)
    if ring.kind == "GF":
        return _ModularArith(ring, deadline)
    return _ParamArith(ring, deadline)
