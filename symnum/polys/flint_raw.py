"""Raw FLINT helpers: the inner loops of the exact algorithms (pseudo-remainders, coefficients by degree,
exact quotients, contents in the parameters) called on FLINT polynomials directly, without the
:class:`~symnum.polys.ring.PolyElement` wrapper (Wu's method and the triangular sets call them per step)."""

import math

from .errors import ExactDivisionError


def coefficient_raw(f, i, k):
    """Coefficient of ``x_i^k`` in the FLINT polynomial `f` (the other variables kept).

    Two C passes, no loop over terms: the quotient by the monomial ``x_i^k`` (FLINT's division moves
    every term divisible by it), then ``x_i = 0``.
    """
    if f.is_zero():
        return f
    if f.degrees()[i] < k:
        return f.context().from_dict({})
    q = divmod(f, f.context().gen(i) ** k)[0] if k else f
    return q.subs({i: 0}) if q.degrees()[i] > 0 else q


def split_by_degree(f, i):
    """``{k: coefficient of x_i^k}`` (the non-zero ones) of a FLINT polynomial.

    ``c_0 = f(x_i = 0)``, then ``(f − c_0)/x_i`` exactly, once per degree: C passes, no loop over terms.
    """
    parts = {}
    if f.is_zero():
        return parts
    x, d = f.context().gen(i), f.degrees()[i]
    for k in range(d):
        c = f.subs({i: 0})
        if not c.is_zero():
            parts[k] = c
            f = f - c
        f = f / x
    parts[d] = f
    return parts


def prem_raw(f, g, i):
    """Pseudo-remainder of FLINT polynomials in variable `i` (SymPy's ``prem`` convention)."""
    if g.is_zero():
        raise ZeroDivisionError("pseudo-remainder by the zero polynomial")
    m = g.degrees()[i]
    if m == 0:  # a polynomial free of the variable divides lc^(deg f + 1)·f
        return f.context().from_dict({})
    df = f.degrees()[i] if not f.is_zero() else -1
    if df < m:
        return f
    ctx = f.context()
    x = ctx.gens()[i]
    lc = coefficient_raw(g, i, m)
    steps = df - m + 1
    if m == 1:  # f(n/d)·d^deg f by Horner, d x − n = g: the common case of constructive statements
        n = -coefficient_raw(g, i, 0)
        parts = split_by_degree(f, i)
        acc = parts[df]
        for k in range(df - 1, -1, -1):
            acc = acc * n
            if k in parts:
                acc = acc + parts[k] * lc ** (df - k)
        return acc
    r = f
    while not r.is_zero():
        k = r.degrees()[i]
        if k < m:
            break
        r = r * lc - coefficient_raw(r, i, k) * x ** (k - m) * g
        steps -= 1
    return r * lc**steps if steps else r


def exquo_raw(f, g):
    q, r = divmod(f, g)
    if not r.is_zero():
        raise ExactDivisionError(f"{g} does not divide {f}")
    return q


def x_coefficients_raw(f, n):
    """``{x-exponent: coefficient}`` of a FLINT polynomial in x₁…xₙ (its first `n` variables) and the
    parameters u after them: the coefficients are polynomials in u, in the same context."""
    groups = {}
    for m, c in f.terms():
        groups.setdefault(m[:n], {})[(0,) * n + m[n:]] = c
    return {m: f.context().from_dict(t) for m, t in groups.items()}


def content_in_params(ring, f):
    """gcd in ℤ[u] of the coefficients of the x-monomials of `f` (sign of the leading one).

    One FLINT gcd: a common divisor of `f` and of its leading x-coefficient ``c`` (free of x) divides
    every x-coefficient, so the content is ``gcd(f, c)``.
    """
    if f.is_zero():
        return f
    ctx, n = f.context(), ring.nvars
    if ring.order == "lex":
        lead = divmod(f, ctx.term(exp_vec=f.monomial(0)[:n] + (0,) * (ctx.nvars() - n)))[0]
    else:  # the x-leading monomial is not the first term: the coefficients, shortest first
        lead = min(x_coefficients_raw(f, n).values(), key=len)
    if lead.is_constant():
        g = ctx.constant(math.gcd(int(lead.leading_coefficient()), int(f.content())))
    else:
        g = f.gcd(lead)
    if lead.leading_coefficient() * g.leading_coefficient() < 0:
        g = -g
    return g


def _drop_units(ring, g):
    """The primitive part over ℚ(u) of a numerator: its factors free of the variables removed."""
    if g.is_zero():
        return g
    c = content_in_params(ring, g)
    return exquo_raw(g, c)


def _normal_fraction(num, den):
    """Cancel a common factor of numerator and denominator; denominator with positive leading term."""
    if den.is_zero():
        raise ZeroDivisionError("zero denominator")
    if num.is_zero():
        return num, None
    g = num.gcd(den)
    if not g.is_one():
        num, den = exquo_raw(num, g), exquo_raw(den, g)
    c = den.content() if den.leading_coefficient() > 0 else -den.content()
    if c != 1:
        num_c = num.content()
        k = math.gcd(int(num_c), int(c))
        if k != 1 or c < 0:
            k = k if c > 0 else -k
            num, den = exquo_raw(num, num.context().constant(k)), exquo_raw(den, den.context().constant(k))
    if den.is_one():
        return num, None
    return num, den
