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
    """F and its Jacobian on acb vectors: C_F · m(x) and C_J · m(x), with m(x) the distinct monomials of F
    and J (each one product of a shorter monomial and one unknown, in Python) and the exact coefficient
    matrices C_F, C_J (products in C, FLINT's acb_mat)."""

    def __init__(self, t, n):
        self.n, self.m = n, len(t)
        rows_f, rows_j = [dict(p) for p in t], []
        for p in t:
            for j in range(n):
                rows_j.append({_lower(e, j): c * e[j] for e, c in p.items() if e[j]})
        self.chain = _monomial_chain({e for row in rows_f + rows_j for e in row}, n)
        index = {e: k for k, (e, _, _) in enumerate(self.chain)}
        self.cf = _coefficient_matrix(rows_f, index)
        self.cj = _coefficient_matrix(rows_j, index)
        self.eye = flint.acb_mat(n, n, [1 if i == j else 0 for i in range(n) for j in range(n)])

    def monomials_at(self, xs):
        """The monomials at k acb vectors, as the columns of a (T, k) acb_mat."""
        one = flint.acb(1)
        rows = []
        for _, parent, j in self.chain:
            rows.append(
                [one] * len(xs) if parent < 0 else [v * x[j] for v, x in zip(rows[parent], xs, strict=True)]
            )
        return flint.acb_mat(len(rows), len(xs), [v for row in rows for v in row])

    def values_at(self, xs):
        """F at k acb vectors: a list of k (m, 1) acb_mats (one product in C for all of them)."""
        return _columns(self.cf * self.monomials_at(xs), self.m, 1)

    def jacobians_at(self, xs):
        """J at k acb vectors (or boxes): a list of k (m, n) acb_mats."""
        return _columns(self.cj * self.monomials_at(xs), self.m, self.n)

    def values(self, x):
        return self.values_at([x])[0].entries()

    def jacobian(self, x):
        """J(x) as an (m, n) acb_mat."""
        return self.jacobians_at([x])[0]


def _columns(mat, rows, cols):
    """The k columns of an (rows·cols, k) acb_mat, each reshaped to (rows, cols)."""
    k = mat.ncols()
    flat = mat.entries()
    return [flint.acb_mat(rows, cols, flat[c::k]) for c in range(k)]


def _lower(e, j):
    return e[:j] + (e[j] - 1,) + e[j + 1 :]


def _monomial_chain(needed, n):
    """Every needed exponent with its chain to 1: (exponent, index of the exponent one lower, the unknown
    that multiplies it), parents first."""
    closure = set()
    for e in needed:
        while e not in closure:
            closure.add(e)
            j = next((j for j, k in enumerate(e) if k), None)
            if j is None:
                break
            e = _lower(e, j)
    closure.add((0,) * n)
    chain, index = [], {}
    for e in sorted(closure, key=lambda e: (sum(e), e)):
        j = next((j for j, k in enumerate(e) if k), None)
        parent = -1 if j is None else index[_lower(e, j)]
        index[e] = len(chain)
        chain.append((e, parent, -1 if j is None else j))
    return chain


def _coefficient_matrix(rows, index):
    out = flint.acb_mat(len(rows), len(index))
    for i, row in enumerate(rows):
        for e, c in row.items():
            out[i, index[e]] = _ball(c)
    return out


def krawczyk_one(system, x, real=False, tries=4, y=None):
    """Radius r of a box x ± r (real and imaginary parts) proven to hold exactly one root, or None.

    `y` ≈ J(x)⁻¹ (any matrix: the test is rigorous for every Y; a good one makes it pass); computed from
    the ball Jacobian's midpoints when not given.
    """
    n = system.n
    mid = np.array(x, dtype=complex)
    if real:
        mid = mid.real.astype(complex)
    xt = [flint.acb(complex(v)) for v in mid]
    if y is None:
        jac = system.jacobian(xt)
        y = _inverse(np.array([complex(e.mid()) for e in jac.entries()]).reshape(jac.nrows(), jac.ncols()))
    if y is None or y.shape != (n, n) or not np.all(np.isfinite(y)):
        return None
    ymat, centre, r = _newton_step(y, xt, flint.acb_mat(n, 1, system.values(xt)))
    rho = max(1.0, float(np.max(np.abs(mid))))
    for _ in range(tries):
        box = _box(mid, r)
        if _contracts(system, box, centre, ymat, system.jacobian(box), r):
            return r
        r *= 1e3
        if r > 1e-3 * rho:
            break
    return None


def _point_matrix(a):
    """A complex numpy matrix as an exact acb_mat (real and imaginary parts separately: half the cost)."""
    rows, cols = a.shape
    re = flint.acb_mat(flint.arb_mat(rows, cols, a.real.ravel().tolist()))
    im = flint.acb_mat(flint.arb_mat(rows, cols, a.imag.ravel().tolist()))
    return re + im * flint.acb(0, 1)


def _inverse(jac):
    if not np.all(np.isfinite(jac)):
        return None
    try:
        return np.linalg.inv(jac)
    except np.linalg.LinAlgError:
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
    n = roots.shape[1]
    system = BallSystem(t, n)
    centres = roots.real.astype(complex) if real else roots
    from .evaluate import PolyEval  # the batched float Jacobian: Y ≈ J(x̃)⁻¹ needs no rigour

    ys = [_inverse(j) for j in PolyEval(t, n).jacobian(centres)] if len(t) == n else [None] * len(roots)
    with _precision(PREC):
        first = _first_tries(system, centres, ys) if len(t) == n else [None] * len(roots)
        for k, x in enumerate(roots):
            r = first[k]
            if r is None:  # the first box was too small or too large: the one-root test tries others
                try:
                    r = krawczyk_one(system, x, real=real, y=ys[k])
                except (ValueError, ZeroDivisionError, OverflowError):
                    r = None
            if r is not None:
                ok[k], radius[k] = True, r
    return ok, radius


def _first_tries(system, centres, ys):
    """:func:`krawczyk_one`'s first box at every root at once (F and J(X) for all roots in two products
    in C): the radius where the test passed, None elsewhere."""
    live = [k for k, y in enumerate(ys) if y is not None and np.all(np.isfinite(centres[k]))]
    out = [None] * len(centres)
    if not live:
        return out
    xts = [[flint.acb(complex(v)) for v in centres[k]] for k in live]
    boxes, tests = [], []
    try:
        values = system.values_at(xts)
        for k, xt, fx in zip(live, xts, values, strict=True):
            ymat, centre, r = _newton_step(ys[k], xt, fx)
            boxes.append(_box(centres[k], r))
            tests.append((k, r, ymat, centre))
        jacs = system.jacobians_at(boxes)
    except (ValueError, ZeroDivisionError, OverflowError):
        return out
    for (k, r, ymat, centre), box, jx in zip(tests, boxes, jacs, strict=True):
        if _contracts(system, box, centre, ymat, jx, r):
            out[k] = r
    return out


def _newton_step(y, xt, fx):
    """Y as a ball matrix, the Newton point x̃ − Y F(x̃) (in balls), and the first radius: 10 steps, at
    least 1e-14 of the root's size."""
    ymat = _point_matrix(y)
    yf = ymat * fx
    step = max(abs(complex(v.mid())) for v in yf.entries())
    rho = max(1.0, max(abs(complex(v.mid())) for v in xt))
    return ymat, flint.acb_mat(len(xt), 1, xt) - yf, max(10.0 * step, 1e-14 * rho)


def _box(mid, r):
    """The box mid ± r in the real and the imaginary part of every coordinate (mid: complex doubles)."""
    return [flint.acb(flint.arb(v.real, r), flint.arb(v.imag, r)) for v in mid]


def _contracts(system, box, centre, ymat, jx, r):
    """Krawczyk's K(X) = x̃ − Y F(x̃) + (I − Y J(X))(X − x̃) lies inside the box X = x̃ ± r."""
    n = system.n
    around = flint.acb(flint.arb(0, r), flint.arb(0, r))  # X − x̃, the same in every coordinate
    k = centre + (system.eye - ymat * jx) * flint.acb_mat(n, 1, [around] * n)
    return all(b.contains_interior(v) for b, v in zip(box, k.entries(), strict=True))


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
