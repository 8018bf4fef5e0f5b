"""The routes of :func:`~symnum.polys.solve_system` from a checked system to :class:`.Solutions`
(Bondyfalat 2000, Algs. 1 and 2).

Linear equations are eliminated first and the unknowns and equations balanced (:func:`balance`). Two matrix
routes build the operators M_{x_i} on a quotient basis (:mod:`.quotient`):

* ``"macaulay"``: the thesis's route, Schur complements M = A − B D⁻¹ C of the square Macaulay matrix
  (Prop. 3). D does not depend on f_0, so one factorisation of D gives M_{x_i} for every variable and
  M_{f0} = u_0 I + Σ u_i M_{x_i} for any linear form. It needs no roots at infinity.
* ``"nullspace"``: the null space of a Macaulay matrix of multiples at a degree high enough, a normal set
  by QR with column pivoting and shift-invariance; it works with roots at infinity (eco, cyclic, noon) and
  is the route of §1.4 (over-determined systems). For rational coefficients the degree and every rank are
  decided exactly, modulo a prime (:mod:`.modular`), on the multiples that the Koszul criterion keeps; the
  float null space is then computed once, at the chosen degree.

Then the eigenvectors of M_{f0}ᵀ for a random linear form f_0 are the evaluation vectors (Theorem 1); the
coordinates come from Rayleigh quotients with the M_{x_i} (:func:`eigen_roots`), or from a Schur form of
the Gröbner quotient (:func:`groebner_roots`); :func:`~.solutions._finish` polishes them with Newton's
method (float64, or mpmath at `dps` digits) and checks the count against dim A and the Bézout bound;
nothing is dropped silently. The exact routes, ``"groebner"`` (:mod:`.gbsolve`) and ``"msolve"``
(:mod:`.msolve`), are delegated to.
"""

from math import prod

import mpmath
import numpy as np
import scipy.linalg as sla
import sympy as sp

from symnum.numbers import FLOAT

from . import _core
from .errors import (
    IllPosedError,
    InconsistentSystemError,
    InputError,
    PositiveDimensionalError,
    SingularBlockError,
    SolverBudgetError,
    SolverError,
)
from .quotient import nullspace_quotient, schur_quotient
from .solutions import _collide, _finish, _verified


def _eliminate_linear(polys, gens):
    """Use the degree-1 equations to eliminate variables (largest pivot), keeping the back-substitutions."""
    polys = [sp.expand(p.as_expr() if isinstance(p, sp.Poly) else p) for p in polys]
    gens = list(gens)
    subs = []
    while True:
        lin = [p for p in polys if sp.Poly(p, *gens).total_degree() == 1] if gens else []
        if not lin:
            return polys, gens, subs
        p = lin[0]
        poly = sp.Poly(p, *gens)
        coeffs = [poly.coeff_monomial(g) for g in gens]
        k = max(range(len(gens)), key=lambda i: abs(complex(coeffs[i])))
        var = gens[k]
        expr = sp.expand(-(p - coeffs[k] * var) / coeffs[k])
        polys = [sp.expand(q.subs(var, expr)) for q in polys if q is not p]
        gens.pop(k)
        subs.append((var, expr))
        for q in polys:
            if q != 0 and q.is_number:
                raise InconsistentSystemError(f"the linear equations imply {q} = 0")
        polys = [q for q in polys if q != 0]


_NOT_FINITE = (sp.nan, sp.oo, -sp.oo, sp.zoo)


def _finite_number(c):
    try:
        v = complex(c)
    except (TypeError, ValueError):
        return False
    return bool(np.isfinite(v.real) and np.isfinite(v.imag))


def _check_equation(i, f, gens):
    """InputError naming equation `i` unless it is a polynomial in `gens` with finite numeric coefficients."""
    if isinstance(f, str):
        raise InputError(f"equation {i} is text ({f!r}): text is not parsed; give a sympy expression")
    if isinstance(f, dict):
        for m, c in f.items():
            if len(tuple(m)) != len(gens) or min(tuple(m), default=0) < 0:
                raise InputError(f"equation {i}: exponent {m} does not fit the {len(gens)} unknowns")
            if not _finite_number(c):
                raise InputError(
                    f"equation {i}: coefficient {c!r} of the monomial {m} is not a finite number"
                )
        return
    expr = f.as_expr() if isinstance(f, sp.Poly) else f
    if isinstance(expr, (int, float, complex, np.number, mpmath.mpf, mpmath.mpc)):
        if not _finite_number(expr):
            raise InputError(f"equation {i} is the non-finite number {expr!r}")
        return
    if not isinstance(expr, sp.Basic):
        raise InputError(f"equation {i} ({expr!r}) is not a sympy expression, Poly, number or term dict")
    bad = [a for a in expr.atoms(sp.Number) if a in _NOT_FINITE or (a.is_Float and not _finite_number(a))]
    if bad or any(expr.has(v) for v in _NOT_FINITE):
        raise InputError(
            f"equation {i} ({expr}) has a non-finite coefficient ({bad[0] if bad else 'nan/oo'})"
        )
    unknown = expr.free_symbols - set(gens)
    if unknown:
        names = ", ".join(sorted(map(str, unknown)))
        raise InputError(
            f"equation {i} ({expr}) contains {names}, which are not unknowns ({', '.join(map(str, gens))}); "
            "substitute numbers for parameters first"
        )
    if not expr.is_polynomial(*gens):
        raise InputError(f"equation {i} ({expr}) is not a polynomial in {', '.join(map(str, gens))}")


def _check_input(polys, gens):
    """Validated term dicts of the nonzero equations (InputError names a bad one); a nonzero constant
    equation is an exact InconsistentSystemError. No claim about the dimension is made here."""
    try:
        gens = _core.as_gens(gens)
    except TypeError as exc:
        raise InputError(f"gens: {exc}") from None
    if isinstance(polys, (str, sp.Basic, dict)):
        raise InputError("polys must be a sequence of equations (a list of sympy expressions)")
    polys = list(polys)
    for i, f in enumerate(polys):
        _check_equation(i, f, gens)
    try:
        t = _core.terms(polys, gens)
    except (TypeError, ValueError) as exc:
        raise InputError(f"the equations could not be read as polynomials in {gens}: {exc}") from None
    for i, p in enumerate(t):
        if p and _core.degree(p) == 0:
            raise InconsistentSystemError(f"equation {i} is the nonzero constant {polys[i]}: no root")
    t = [p for p in t if p]
    if not t:
        raise PositiveDimensionalError(
            f"every equation is zero: the solution set is all of C^{len(gens)} (dimension {len(gens)})"
        )
    return gens, t


def quotient(polys, gens, method="auto"):
    """The quotient (operators M_{x_i}) of a zero-dimensional system, by ``"macaulay"`` or ``"nullspace"``.

    The expensive, seed-independent part of :func:`solve_system`. Linear equations must already be
    eliminated for ``"macaulay"`` on non-square input.
    """

    gens, t = _check_input(polys, gens)
    square = len(t) == len(gens)
    if method == "macaulay" or (method == "auto" and square):
        if not square:
            raise SolverError("method='macaulay' needs a square system (n equations in n unknowns)")
        try:
            return schur_quotient(t, gens)
        except SingularBlockError:
            if method == "macaulay":
                raise
    if method not in ("auto", "nullspace", "macaulay"):
        raise ValueError(f"method must be 'auto', 'macaulay' or 'nullspace', got {method!r}")
    return nullspace_quotient(t, gens)


#: `auto` takes the thesis's Macaulay route when the square Macaulay matrix has at most this many rows
#: (measured with benchmarks/polys.py --families, CPU s: at katsura-5's 462 rows the two routes are even,
#: 0.16 and 0.14; beyond, the Gröbner route wins: katsura-6, 1716 rows, Macaulay 2.7 s against 0.8 s)
AUTO_MACAULAY_SIZE = 500


def _back_substitute(roots, reduced, subs, gens):
    values = {g: roots[:, i] for i, g in enumerate(reduced)}
    for var, expr in reversed(subs):
        if not values:  # a linear system: the last variable eliminated is a constant
            values[var] = np.full(len(roots), complex(FLOAT.convert(expr)))
            continue
        t = _core.terms([expr], list(values))[0]
        keys = list(values)
        out = np.zeros(len(roots), dtype=complex)
        for m, c in t.items():
            term = np.full(len(roots), complex(FLOAT.convert(c)))
            for g, e in zip(keys, m, strict=True):
                term = term * values[g] ** e
            out = out + term
        values[var] = out
    return np.stack([values[g] for g in gens], axis=1) if len(roots) else np.zeros((0, len(gens)), complex)


def _solve_matrices(t, gens, method, rng, polish, dps, tol, linear_form, budget, why=None):
    from . import gbsolve

    if linear_form is not None:
        linear_form = _check_linear_form(linear_form, len(gens))
    exprs = [sum(_core_expr(p, gens)) for p in t]
    reduced, rgens, subs = _eliminate_linear(exprs, gens)
    if rgens and not reduced:  # the linear equations were all: the other unknowns are free
        raise PositiveDimensionalError(
            f"the linear equations leave {', '.join(map(str, rgens))} free: the solution set is "
            f"positive-dimensional, of dimension {len(rgens)}"
        )
    if not rgens:
        roots = _back_substitute(np.zeros((1, 0), complex), [], subs, gens)
        return _finish(roots, np.ones(1, int), t, gens, 1, polish, dps, tol, "linear", None, 1)
    if any(sp.Poly(q, *rgens).total_degree() == 0 for q in reduced):
        raise InconsistentSystemError("the system reduces to a nonzero constant")
    balanced, sigma = balance(reduced, rgens)
    if linear_form is not None and not subs:
        linear_form = np.asarray(linear_form, dtype=complex) * np.concatenate([[1.0], sigma])
    args = (t, gens, rgens, subs, rng, polish, dps, tol, linear_form, sigma)
    exact = _is_exact(balanced, rgens)

    def by_groebner(why=None):
        if not exact:
            raise SolverError(
                "the Gröbner route needs real rational (or float) coefficients; this system has complex "
                "ones" + (f" ({why})" if why else "")
            )
        try:
            q = gbsolve.groebner_quotient(balanced, rgens, gbsolve.Budget(budget))
        except SolverBudgetError as exc:
            raise gbsolve.modular_verdict(balanced, rgens, exc) from None
        out = _solve_from_quotient(q, *args)
        out.info["basis"] = q.info["basis"]
        if why:
            out.info["fallback"] = why
        return out

    if method == "groebner":
        return by_groebner(why)
    if len(reduced) < len(rgens):  # under-determined: empty or of dimension ≥ n − m; the basis decides
        if exact:
            return by_groebner()
        raise SolverError(
            f"{len(reduced)} equations in {len(rgens)} unknowns with complex coefficients: the solution set "
            "is empty or of positive dimension, and only the Gröbner route (rational coefficients) decides"
        )
    if method == "auto" and exact and _macaulay_size(balanced, rgens) > AUTO_MACAULAY_SIZE:
        return by_groebner()
    try:
        q = quotient(balanced, rgens, method=method)
        out = _solve_from_quotient(q, *args)
        if method == "auto" and q.method == "macaulay" and not _verified(out, tol):
            q = nullspace_quotient(balanced, rgens)
            out = _solve_from_quotient(q, *args)
    except (SolverBudgetError, IllPosedError, InconsistentSystemError, SingularBlockError) as exc:
        # the matrix routes decide ranks numerically (or mod one prime): only an exact basis may claim
        if method == "auto" and exact:
            return by_groebner(f"{type(exc).__name__}: {exc}")
        raise
    if method == "auto" and exact and not out.mask.all():
        # unverified or multiple roots: the Gröbner route has exact multiplicities (x² − 10¹², y² − 10⁻⁶x
        # came back from the Macaulay route as two "double" roots with y = 0)
        return by_groebner("the matrix route left roots uncertified")
    return out


def _check_linear_form(form, n):
    """`linear_form` as a complex array (u_0, u_1..u_n), or an InputError naming it."""
    try:
        u = np.asarray(form, dtype=complex)
    except (TypeError, ValueError):
        u = None
    if u is None or u.shape != (n + 1,) or not np.isfinite(u).all():
        raise InputError(f"linear_form: expected {n + 1} finite numbers (u_0, u_1..u_{n}), got {form!r}")
    return u


def _delegate(t, gens, polish, tol, by_groebner):
    """`auto` beyond the Macaulay size when msolve is installed (and not switched off by
    ``SYMNUM_MSOLVE=off``). msolve's dimension claims are modular: they are confirmed by the exact basis;
    its failures, multiple and uncertified roots go to the Gröbner route (``by_groebner(why)``)."""
    from . import msolve

    try:
        out = msolve.solve(t, gens, polish=polish, tol=tol)
    except (PositiveDimensionalError, InconsistentSystemError, msolve.MsolveError, SolverBudgetError) as exc:
        return by_groebner(f"msolve: {type(exc).__name__}: {exc}")
    if out.info["msolve"]["degree"] != len(out) or not out.mask.all():
        return by_groebner(
            "msolve's roots: multiple or uncertified ones (the Gröbner route has exact multiplicities)"
        )
    out.info["delegated"] = "msolve"
    return out


def _is_exact(polys, gens):
    from . import gbsolve

    try:
        for p in _core.terms(polys, gens):
            for c in p.values():
                gbsolve.exact_coefficient(c)
    except gbsolve.NotExact:
        return False
    return True


def _macaulay_size(polys, gens):
    """Rows of the square Macaulay matrix: monomials of degree ≤ ν = Σ (d_i − 1) + 1 in n unknowns."""
    from math import comb

    n = len(gens)
    nu = sum(_core.degree(p) - 1 for p in _core.terms(polys, gens)) + 1
    return comb(nu + n, n)


def balance(polys, gens):
    """Scale the unknowns and the equations by powers of two to even out the coefficients' magnitudes.

    With ``x_j = σ_j x'_j`` and equation ``i`` times ``τ_i``, a term ``c x^α`` becomes
    ``τ_i c σ^α x'^α``; the exponents ``log₂ σ_j``, ``log₂ τ_i`` minimise
    ``Σ (log₂|c| + α·log₂ σ + log₂ τ_i)²`` (least squares, rounded to integers, so that rational
    coefficients stay exact and float ones lose nothing). The roots of the original system are ``σ ζ'``.
    When every exponent rounds to 0 the input is returned unchanged.
    The Macaulay and null-space routes decide ranks on these coefficients: a system with coefficients
    from 1e-24 to 1e36 (roots of size 1e4) had its roots lost without it (found by
    tests/property/test_solve_system.py). Returns the scaled expressions and ``σ``.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> scaled, sigma = balance([x**2 - 10**8, x*y - 10**8], [x, y])
    >>> sigma.tolist(), scaled
    ([8192.0, 8192.0], [x**2/2 - 390625/524288, x*y/2 - 390625/524288])
    """
    gens = list(gens)
    t = _core.terms(polys, gens)
    rows = [m for p in t for m in p]
    if not rows:
        return polys, np.ones(len(gens))
    logs = [_log2_abs(c) for p in t for c in p.values()]
    eq = np.repeat(np.arange(len(t)), [len(p) for p in t])
    a = np.zeros((len(rows), len(gens) + len(t)))
    a[:, : len(gens)] = np.array(rows, dtype=float)
    a[np.arange(len(rows)), len(gens) + eq] = 1.0
    sol = np.linalg.lstsq(a, -np.array(logs), rcond=None)[0]
    ks, kt = np.rint(sol[: len(gens)]).astype(int), np.rint(sol[len(gens) :]).astype(int)
    if not ks.any() and not kt.any():
        return polys, np.ones(len(gens))
    change = {g: sp.Integer(2) ** int(k) * g for g, k in zip(gens, ks, strict=True) if k}
    out = [
        sp.expand((p.as_expr() if isinstance(p, sp.Poly) else p).xreplace(change) * sp.Integer(2) ** int(k))
        for p, k in zip(polys, kt, strict=True)
    ]
    return out, 2.0 ** ks.astype(float)


def _log2_abs(c):
    """log₂ |c| of a sympy coefficient, exactly enough for balancing (rationals of any size)."""
    import math

    if isinstance(c, sp.Rational):
        return math.log2(abs(int(c.p))) - math.log2(int(c.q))
    return math.log2(max(abs(complex(c)), 1e-300))


def _core_expr(t, gens):
    return [_core.to_sympy(c) * _core.monomial_expr(m, gens) for m, c in t.items()]


def _solve_from_quotient(q, t, gens, rgens, subs, rng, polish, dps, tol, linear_form, sigma):
    rng = np.random.default_rng(rng)
    bezout = prod(_core.degree(p) for p in t) if len(t) == len(gens) else 0
    if q.method == "groebner":
        raw, mult = groebner_roots(q, rng)
        roots = _back_substitute(raw * sigma, rgens, subs, gens)
        return _finish(roots, mult, t, gens, q.dimension, polish, dps, tol, q.method, q, bezout, exact=True)
    coeffs = None if linear_form is None else np.asarray(linear_form, dtype=complex)
    if coeffs is not None and len(subs):
        coeffs = None  # the given form is in the original variables; after elimination use a random one
    raw, vals, _ = q.roots(rng, coeffs)
    if coeffs is not None and _collide(vals, raw):
        raw, vals, _ = q.roots(rng)  # random linear form when eigenvalues collide (spec §2.1 [R])
    roots = _back_substitute(raw * sigma, rgens, subs, gens)  # the quotient's unknowns are x / σ
    mult = np.ones(len(roots), dtype=int)
    return _finish(roots, mult, t, gens, q.dimension, polish, dps, tol, q.method, q, bezout)


def groebner_roots(q, rng=None):
    """Distinct roots and their exact multiplicities from a Gröbner quotient (``q.method == "groebner"``).

    t = Σ c_i x_i comes from :func:`~symnum.polys.gbsolve.multiplicity_structure`. When χ_t is squarefree
    every root is simple: the eigenvectors of M_tᵀ give them (Rayleigh quotients, as
    :meth:`Quotient.roots`). Otherwise the eigenvalues are grouped around the certified roots τ of each
    squarefree factor p_m (m eigenvalues each), and an orthonormal basis Q of the invariant subspace of
    M_tᵀ for each group (a reordered Schur form) gives ζ_i = tr(Qᴴ M_{x_i}ᵀ Q) / m: the trace of a
    cluster is well-conditioned where its eigenvalues (spread by ≈ ε^{1/m}) and eigenvectors are not.
    """
    from . import gbsolve

    c, factors = gbsolve.multiplicity_structure(q.info["exact"], rng)
    coeffs = np.concatenate([[0.0], np.array(c, dtype=float)])
    if factors is None:
        raw, _, _ = q.roots(rng, coeffs)
        return raw, np.ones(len(raw), dtype=int)
    mt = q.operator(coeffs).T
    vals = np.linalg.eigvals(mt)
    free = np.ones(len(vals), dtype=bool)
    roots, mult = [], []
    centres = [(complex(r.mid()), m) for f, m in factors for r, _ in f.complex_roots()]
    for tau, m in sorted(centres, key=lambda cm: -cm[1]):
        dist = np.abs(vals - tau)
        order = np.argsort(np.where(free, dist, np.inf))
        pick = order[:m]
        free[pick] = False
        others = np.delete(dist, pick)
        # between the group and the next eigenvalue (the Schur reordering recomputes the eigenvalues)
        near, far = dist[pick].max(), others.min() if len(others) else np.inf
        # LAPACK's Schur form has its own rounding of the eigenvalues: a radius of a few ulps around an
        # isolated simple root selects nothing (sdim = 0), so never below a relative floor that stays
        # inside half the gap to the next eigenvalue.
        floor = 1e-8 * (1 + abs(tau))
        if np.isfinite(far) and far > near:
            radius = max(np.sqrt(near * far), min(floor, far / 2))
        else:
            radius = max(2 * near, floor)
        tf, z, sdim = sla.schur(mt, output="complex", sort=lambda v, tau=tau, r=radius: abs(v - tau) <= r)
        basis = z[:, : max(sdim, 1)]
        roots.append([np.trace(basis.conj().T @ mm.T @ basis) / basis.shape[1] for mm in q.mult])
        mult.append(m)
    return np.array(roots, dtype=complex), np.array(mult, dtype=int)


def eigen_roots(matrix, basis, gens):
    """Algorithm 1 (Bondyfalat 2000): roots from the eigenvectors of M_{f0}ᵀ in a monomial basis.

    Eigenvectors are normalised on the monomial 1; ζ_i is read at the monomial x_i. Exact (sympy) matrices
    give exact eigenvectors, float ones numpy's. Every x_i must be in the basis (Remark 1).

    Returns
    -------
    list of (eigenvalue, multiplicity, eigenvector, root) for sympy input; arrays (values, vectors, roots)
    for numeric input.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> M = sp.Matrix([[0, 0, sp.Rational(1, 6), sp.Rational(5, 54)], [0, 0, 0, sp.Rational(2, 27)],
    ...                [1, 0, 1, sp.Rational(55, 54)], [0, 1, -1, -1]])
    >>> [(val, mult, root) for val, mult, _, root in eigen_roots(M, [(0, 0), (0, 1), (1, 0), (1, 1)], [x, y])]
    [(-1/3, 2, (-1/3, 5/6)), (1/3, 2, (1/3, 7/6))]
    """
    n = len(gens)
    one = basis.index(tuple([0] * n))
    pos = [basis.index(tuple(1 if k_ == i else 0 for k_ in range(n))) for i in range(n)]
    if isinstance(matrix, sp.MatrixBase):
        out = []
        for val, alg, vecs in sorted(matrix.T.eigenvects(), key=lambda e: sp.re(e[0])):
            for v in vecs:
                v = v / v[one]
                out.append((val, alg, tuple(v), tuple(v[p] for p in pos)))
        return [(val, alg, vec, root) for val, alg, vec, root in out]
    vals, vecs = np.linalg.eig(np.asarray(matrix).T)
    vecs = vecs / vecs[one]
    return vals, vecs, vecs[pos].T
