"""The figure's branch of a quadratic construction: its root rational over the earlier roots, or not.

With a figure (AlphaGeometry's problems: the figure decides the branch), a quadratic construction whose
discriminant is, up to a square, a product of earlier discriminants splits over the earlier roots; the
coordinate model then writes its root rationally, with the sign the figure takes (:class:`_FigureBranch`,
used by :class:`~symnum.proving.backends.CoordinateBackend`). The square classes are compared over 𝔽₂
(:func:`_in_span`).

Examples
--------
>>> fac = lambda *keys: {k: (k, 1) for k in keys}
>>> _in_span(fac("u", "v"), [fac("u"), fac("w"), fac("v")]), _in_span(fac("z"), [fac("u")])
([0, 2], None)
"""

import flint
import sympy

from symnum.polys.fraction import FracElement


class _TooBig(Exception):
    """A rational function past the size the figure's branch test works with."""


class _FigureBranch:
    """The figure's component of the quadratic constructions (AlphaGeometry: the figure decides the branch).

    Each quadratic ``a t² + b t + c`` has the root ``t = (−b + √D) / 2a``, D = b² − 4ac. Its discriminant,
    written in the free parameters u (the coordinates substituted), is compared with those of the
    earlier quadratics by its *square class* — the irreducible factors over ℤ[u] (and the primes and the
    sign of its content) of odd multiplicity. When the class is a product of earlier ones (over 𝔽₂), the
    tower ℚ(u)(√D_1, …, √D_k) already holds √D = ±ρ·∏√D_j with ρ ∈ ℚ(u) (and ``√D_j = 2a_j t_j + b_j``):
    the quadratic splits there, and t is rational in the earlier roots — the sign ± is the one the
    figure takes (its component). An empty class (D a square in ℚ(u)) is the split over ℚ(u).
    Discriminants that involve an earlier root, and larger ones than :data:`LIMIT` terms, are left as
    they are (the quadratic stays, both roots).
    """

    LIMIT = 4000

    def __init__(self, backend, figure):
        self.b, self.figure = backend, figure
        self.ring = backend.ring
        self._forms = {}
        self._generators = []  # (factorisation of N·D, D, δ = 2a t + b) of the independent roots

    # the discriminant in the free parameters ---------------------------------------------------------
    def _form_of_var(self, i):
        hit = self._forms.get(i)
        if hit is None:
            var = sympy.Symbol(self.ring.names[i])
            value = self.b.model.explicit.get(var)
            if not isinstance(value, FracElement):  # a parameter or a root: itself
                hit = FracElement(self.b.field, self.ring.ctx.gen(i), self.b._one)
            else:
                hit = self._form(value.num) / self._form(value.den)
            self._forms[i] = hit
        return hit

    def _form(self, raw):
        """`raw` with every dependent variable of a rational construction replaced by its value in the
        free parameters (and the roots left quadratic): one common denominator, one gcd."""
        explicit = self.b.model.explicit
        degrees = raw.degrees()
        deps = [self.ring.index(v) for v in self.b.model.variables
                if degrees[self.ring.index(v)] > 0 and isinstance(explicit.get(v), FracElement)]  # fmt: skip
        if raw.is_zero() or not deps:
            return FracElement(self.b.field, raw, self.b._one)
        forms = {i: self._form_of_var(i) for i in deps}
        top = {i: degrees[i] for i in deps}
        ctx = self.ring.ctx
        powers = {}

        def power(p, i, e):
            key = (p, i, e)
            if key not in powers:
                base = forms[i].num if p == "n" else forms[i].den
                powers[key] = base ** int(e)
            return powers[key]

        num = ctx.from_dict({})
        for mono, c in raw.terms():
            rest = list(mono)
            for i in deps:
                rest[i] = 0
            term = ctx.from_dict({tuple(rest): c})
            for i in deps:
                e = int(mono[i])
                term = term * power("n", i, e) * power("d", i, top[i] - e)
            num += term
            if len(num) > self.LIMIT:
                raise _TooBig()
        den = ctx.constant(1)
        for i in deps:
            den = den * power("d", i, top[i])
        return FracElement(self.b.field, num, den)

    def _roots_in(self, raw):
        """True when `raw` (a discriminant in the free parameters) involves a root left quadratic."""
        degrees = raw.degrees()
        explicit = self.b.model.explicit
        return not raw.is_zero() and any(degrees[self.ring.index(v)] > 0 for v in self.b.model.variables
                                         if not isinstance(explicit.get(v), FracElement))  # fmt: skip

    # numbers at the figure ---------------------------------------------------------------------------
    def _at(self, raw):
        values = [self.figure.get(n, 0.0) for n in self.ring.names]
        total = 0.0
        for mono, c in raw.terms():
            term = float(c)
            for v, e in zip(values, mono, strict=True):
                if e:
                    term *= v ** int(e)
            total += term
        return total

    # the root --------------------------------------------------------------------------------------
    def root(self, t, qa, qb, qc):
        """``(poly, initial, value)`` of t linear over the earlier roots, or None (t stays quadratic)."""
        a, b, c = qa.raw, qb.raw, qc.raw
        delta = 2 * a * self.ring.ctx.gen(self.ring.index(t)) + b
        try:
            disc = self._form(b * b - 4 * a * c)
        except _TooBig:
            return None
        if disc.is_zero() or self._roots_in(disc.num) or self._roots_in(disc.den):
            return None
        fac = _factorisation(disc.num * disc.den)
        combo = _in_span(fac, [g[0] for g in self._generators])
        if combo is None:
            self._generators.append((fac, disc.den, delta))
            return None
        # √D = ρ'·∏√(N_j D_j) / D  with ρ'² = N D / ∏ N_j D_j, and √(N_j D_j) = D_j δ_j on the tower
        exps = dict((k, e) for k, (_, e) in fac.items())
        bases = {k: base for k, (base, _) in fac.items()}
        sqrt_d = FracElement(self.b.field, self.b._one, disc.den)
        for j in combo:
            gfac, gden, gdelta = self._generators[j]
            for k, (base, e) in gfac.items():
                exps[k] = exps.get(k, 0) - e
                bases[k] = base
            sqrt_d = sqrt_d * FracElement(self.b.field, gden * gdelta, self.b._one)
        rho = _power_product(self.b, bases, exps) * sqrt_d
        t_fig = self.figure.get(str(t))
        if t_fig is None:
            return None
        found = []
        for sign in (1, -1):  # t = (−b + ±√D) / 2a, the sign of the figure's root
            num = -(rho.den * b) + sign * rho.num
            den = 2 * a * rho.den
            value_den = self._at(den)
            if value_den == 0:
                return None
            found.append((abs(self._at(num) / value_den - t_fig), sign, num, den))
        found.sort(key=lambda f: f[0])
        scale = max(1.0, abs(t_fig))
        # the figure's root, and the other root clearly away from it (not a figure near a double root)
        if found[0][0] > 1e-6 * scale or found[1][0] < 1e-3 * scale:
            return None
        _, sign, num, den = found[0]
        gen = self.ring.ctx.gen(self.ring.index(t))
        poly = den * gen - num
        value = FracElement(self.b.field, num, den)
        roots = ", ".join(str(self._generators[j][2]) for j in combo) or "none"
        self.b.model.branches.append(
            f"{t}: √disc = {'+' if sign > 0 else '−'}ρ·∏ over the earlier roots (2a t + b = {roots}): "
            "rational on the figure's component"
        )
        return self.ring._new(poly), self.ring._new(den), value


def _factorisation(poly):
    """``{key: (base, exponent)}``: irreducible factors over ℤ, the primes of the content and its sign."""
    content, factors = poly.factor()
    out = {}
    if content < 0:
        out["-1"] = (-1, 1)
        content = -content
    for p, e in flint.fmpz(int(content)).factor():
        out[f"#{p}"] = (int(p), int(e))
    for f, e in factors:
        out[str(f)] = (f, int(e))
    return out


def _odd(fac):
    return {k for k, (_, e) in fac.items() if e % 2}


def _in_span(fac, generators):
    """Indices of earlier square classes whose product is the class of `fac` (𝔽₂ elimination), or None."""
    target = _odd(fac)
    vectors = [(_odd(g), {j}) for j, g in enumerate(generators)]
    basis = []  # (pivot key, set of keys, combination)
    for vec, comb in vectors:
        vec, comb = set(vec), set(comb)
        for pivot, bvec, bcomb in basis:
            if pivot in vec:
                vec ^= bvec
                comb ^= bcomb
        if vec:
            basis.append((min(vec), vec, comb))
    vec, comb = set(target), set()
    for pivot, bvec, bcomb in basis:
        if pivot in vec:
            vec ^= bvec
            comb ^= bcomb
    return sorted(comb) if not vec else None


def _power_product(backend, bases, exps):
    """``∏ base^(e/2)`` (every e even; the sign −1 dropped: it is the ± of the root) as a field element."""
    out = FracElement(backend.field, backend._one, backend._one)
    ctx = backend.ring.ctx
    for k, e in exps.items():
        if e == 0 or k == "-1":
            continue
        if e % 2:
            raise ArithmeticError(f"odd exponent of {k} in a square")
        base = bases[k]
        base = ctx.constant(base) if isinstance(base, int) else base
        f = FracElement(backend.field, base, backend._one)
        out = out * f ** (e // 2) if e > 0 else out / f ** (-e // 2)
    return out
