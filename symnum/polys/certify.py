"""Certified roots: the Krawczyk test in ball arithmetic (Krawczyk 1969; Rump, Acta Numerica 2010, Thm 13.1).

For a box X around an approximate root x̃, a matrix Y ≈ J(x̃)⁻¹ and the interval Jacobian J(X),

    K(X) = x̃ − Y F(x̃) + (I − Y J(X)) (X − x̃).

If K(X) lies in the interior of X, then F has exactly one zero in X and J is regular on X (a simple root).
Every quantity is enclosed rigorously with FLINT's complex balls (``acb``, 106-bit midpoints): F(x̃) and
J(X) are evaluated term by term from the exact coefficients (rationals, and floats by their binary value),
so rounding errors cannot make the test pass. With a real centre and real coefficients the unique zero in
the (conjugation-symmetric) box is real: the test then isolates a real root (:func:`krawczyk` with
``real=True``), as msolve and Maple's ``RootFinding:-Isolate`` give them.

Examples
--------
>>> import sympy as sp
>>> from symnum.polys import _core
>>> x, y = sp.symbols("x y")
>>> t = _core.terms([x**2 - 2, y - x], [x, y])
>>> ok, radius = krawczyk(t, np.array([[1.4142135623730951, 1.4142135623730951]]), real=True)
>>> bool(ok[0]), bool(0 < radius[0] < 1e-10)
(True, True)
"""

import flint
import mpmath
import numpy as np
import sympy as sp

PREC = 106


def _ball(c):
    """An exact (or enclosing) acb of a coefficient: sympy Rational, float, complex, mpmath number."""
    if isinstance(c, sp.Rational):
        return flint.acb(flint.arb(flint.fmpq(int(c.p), int(c.q))))
    if isinstance(c, sp.Float):
        c = mpmath.mpf(c._mpf_)
    if isinstance(c, mpmath.mpc):
        return flint.acb(_ball(c.real).real, _ball(c.imag).real)
    if isinstance(c, mpmath.mpf):
        man, exp = c.man_exp
        return flint.acb(flint.arb(flint.fmpz(int(man))) * flint.arb(2) ** int(exp))
    if isinstance(c, (complex, np.complexfloating)):
        return flint.acb(float(c.real), float(c.imag))
    if isinstance(c, sp.Basic):
        v = complex(c)
        return flint.acb(v.real, v.imag)
    return flint.acb(c)


class BallSystem:
    """F and its Jacobian as term lists with ball coefficients, evaluated on acb vectors."""

    def __init__(self, t, n):
        self.n = n
        self.f = [[(m, _ball(c)) for m, c in p.items()] for p in t]
        self.df = []
        for p in t:
            row = []
            for j in range(n):
                terms = []
                for m, c in p.items():
                    if m[j]:
                        e = list(m)
                        e[j] -= 1
                        terms.append((tuple(e), _ball(c) * m[j]))
                row.append(terms)
            self.df.append(row)
        self.top = [max((m[j] for p in t for m in p), default=0) for j in range(n)]

    def _powers(self, x):
        out = []
        for j in range(self.n):
            pw = [flint.acb(1)]
            for _ in range(self.top[j]):
                pw.append(pw[-1] * x[j])
            out.append(pw)
        return out

    @staticmethod
    def _eval(terms, pw):
        acc = flint.acb(0)
        for m, c in terms:
            v = c
            for j, e in enumerate(m):
                if e:
                    v = v * pw[j][e]
            acc += v
        return acc

    def values(self, x):
        pw = self._powers(x)
        return [self._eval(terms, pw) for terms in self.f]

    def jacobian(self, x):
        pw = self._powers(x)
        return [[self._eval(terms, pw) for terms in row] for row in self.df]


def _point(v, real):
    return flint.acb(float(v.real), 0.0 if real else float(v.imag))


def krawczyk_one(system, x, real=False, tries=4):
    """Radius r of a box x ± r (real and imaginary parts) proven to hold exactly one root, or None."""
    n = system.n
    xt = [_point(v, real) for v in x]
    mid = np.array([complex(float(v.real.mid()), float(v.imag.mid())) for v in xt])
    jac = np.array(
        [[complex(float(e.real.mid()), float(e.imag.mid())) for e in row] for row in system.jacobian(xt)]
    )
    if jac.shape[0] != n or not np.all(np.isfinite(jac)):
        return None
    try:
        y = np.linalg.inv(jac)
    except np.linalg.LinAlgError:
        return None
    if not np.all(np.isfinite(y)):
        return None
    ymat = flint.acb_mat([[flint.acb(float(v.real), float(v.imag)) for v in row] for row in y])
    fx = flint.acb_mat([[v] for v in system.values(xt)])
    centre = flint.acb_mat([[v] for v in xt]) - ymat * fx
    step = np.array([abs(complex(float(v.real.mid()), float(v.imag.mid()))) for v in (ymat * fx).entries()])
    rho = max(1.0, float(np.max(np.abs(mid))))
    r = max(10.0 * float(step.max()), 1e-14 * rho)
    eye = flint.acb_mat([[flint.acb(1 if i == j else 0) for j in range(n)] for i in range(n)])
    for _ in range(tries):
        box = [flint.acb(flint.arb(v.real.mid(), r), flint.arb(v.imag.mid(), r)) for v in xt]
        jx = flint.acb_mat(system.jacobian(box))
        diff = flint.acb_mat([[b - v] for b, v in zip(box, xt, strict=True)])
        k = centre + (eye - ymat * jx) * diff
        if all(b.contains_interior(kv) for b, kv in zip(box, k.entries(), strict=True)):
            return r
        r *= 1e3
        if r > 1e-3 * rho:
            break
    return None


def krawczyk(t, roots, real=False):
    """The Krawczyk test at every root (rows of `roots`): ``(proven (k,), radius (k,))``.

    ``real=True`` centres each box on the real part of the root: success proves a real root there.
    The radius is inf where the test failed.
    """
    roots = np.asarray(roots, dtype=complex)
    ok = np.zeros(len(roots), dtype=bool)
    radius = np.full(len(roots), np.inf)
    if len(roots) == 0:
        return ok, radius
    system = BallSystem(t, roots.shape[1])
    with _precision(PREC):
        for k, x in enumerate(roots):
            try:
                r = krawczyk_one(system, x, real=real)
            except (ValueError, ZeroDivisionError, OverflowError):
                r = None
            if r is not None:
                ok[k], radius[k] = True, r
    return ok, radius


def disjoint(roots, radius):
    """True for each box x ± r that meets no other box (so that distinct boxes hold distinct roots)."""
    roots = np.asarray(roots, dtype=complex)
    k = len(roots)
    out = np.ones(k, dtype=bool)
    if k < 2:
        return out
    gap_re = np.abs(roots.real[:, None, :] - roots.real[None, :, :])
    gap_im = np.abs(roots.imag[:, None, :] - roots.imag[None, :, :])
    reach = radius[:, None] + radius[None, :]
    apart = np.any((gap_re > reach[..., None]) | (gap_im > reach[..., None]), axis=2)
    np.fill_diagonal(apart, True)
    return np.all(apart, axis=1)


class _precision:
    def __init__(self, prec):
        self.prec = prec

    def __enter__(self):
        self.old = flint.ctx.prec
        flint.ctx.prec = self.prec

    def __exit__(self, *exc):
        flint.ctx.prec = self.old
