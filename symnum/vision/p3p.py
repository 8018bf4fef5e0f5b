"""The perspective-three-point problem: every real positive solution of system (2.1), batched.

Bondyfalat 2000, Part I ch. 2 §2.1. With P the optical centre, A, B, C three known points, a = |BC|,
b = |AC|, c = |AB| and the viewing angles α = ∠BPC, β = ∠APC, γ = ∠APB, the unknowns x_1 = PA, x_2 = PB,
x_3 = PC satisfy (p = cos γ, q = cos β, r = cos α)::

    f1 = x1² + x2² − 2p x1x2 − c²,  f2 = x1² + x3² − 2q x1x3 − b²,  f3 = x2² + x3² − 2r x2x3 − a².

Two solvers behind one interface:

``method="macaulay"``
    The thesis's route (Alg. 2 with f_0 = x_1): the 35×35 Macaulay matrix of (x_1, f_1, f_2, f_3) and the
    Schur complement M_{x1} = A − B D⁻¹ C (8×8, basis 1, x3, x2, x1, x2x3, x1x3, x1x2, x1x2x3). Symbolic
    once: M_{x1} is computed a single time with rational-function coefficients (its only denominator is
    1 − p² − q² − r² + 2pqr, zero exactly for coplanar rays), compiled into a batched kernel; numeric many
    times: the kernel fills M for a batch and the roots come from eigenvectors. Because x ↦ −x maps roots
    to roots, M_{x1} swaps the even and odd monomials and (M_{x1}ᵀ)² restricted to the even ones
    (1, x2x3, x1x3, x1x2) is a 4×4 matrix with eigenvalues x_1² and eigenvectors (1, x2x3, x1x3, x1x2).
``method="fast"``
    Lambda Twist (Persson & Nordberg, ECCV 2018): one real root of a cubic makes a pencil of the
    quadrics degenerate; its two lines give up to four solutions in closed form, elementwise over the
    batch.

Both end with a Gauss–Newton polish of (2.1) and a check of the constraints; a solution that fails the
check is masked, never returned as valid. :func:`poses` with ``method="fast"`` runs one Newton step, the
pose R = Y X⁻¹ and a cheap upper bound of the constraint violation on every candidate (X⁻¹ and the other
per-instance quantities computed once and gathered); the few candidates above the tolerance get the full
polish (three kept steps, a polar step on R, the exact check) before being accepted or masked.
"""

import functools

import numpy as np
import sympy as sp

from symnum import kernels, polys
from symnum.polys.newton import newton

__all__ = [
    "Distances",
    "Poses",
    "REASONS",
    "distances",
    "poses",
    "solution_count",
    "residuals",
    "pose_residuals",
    "coplanar_rays",
    "zero_crossing_angles",
    "jacobian_det",
    "jacobian_det_formula",
    "h_function",
    "phi_jacobian_det",
    "multiplication_matrix",
    "random_instances",
    "complex_roots",
    "count_grid",
    "change_points",
    "island_vertices",
]

METHODS = ("fast", "macaulay")
CHUNK = 4096  # instances per pass: the working set stays in cache
EVEN = [0, 4, 5, 6]  # basis positions of 1, x2x3, x1x3, x1x2 (Macaulay E_0 order)
ODD = [1, 2, 3, 7]  # x3, x2, x1, x1x2x3
POLISHED = 1e-13  # relative residual of (2.1) after which "fast" roots get no further Newton step
EPS = np.finfo(float).eps
ROUNDING_FACTOR = 20  # ≥ 2√3 · 3 · √3 = 18, see _pose_and_bound

#: Why a solution slot is masked out (index = the code in the results' ``reason``).
REASONS = (
    "",
    "no further real positive solution",
    "not finite",
    "ill-posed: parallel rays or a side of length 0",
    "collinear world points: the rotation about their line is free",
    "world points too far from their origin (|X| >> depth): float64 cannot check R X + t to tol;"
    " centre the world coordinates",
)
VALID, NO_MORE, NOT_FINITE, ILL_POSED, COLLINEAR, UNVERIFIABLE = range(len(REASONS))


class _Result(tuple):
    """A result tuple (unpacked as before) that also carries ``residual`` and ``reason`` per slot.

    ``code`` is per instance (``batch``): why its masked-out slots are empty (an index into REASONS)."""

    def __new__(cls, values, residual, code):
        out = super().__new__(cls, values)
        out.residual, out.code = residual, code
        return out

    def __getnewargs__(self):
        return tuple(self), self.residual, self.code

    @property
    def mask(self):
        """True where the slot holds a valid solution."""
        return self[-1]

    @property
    def reason(self):
        """Why each slot is masked out (:data:`REASONS`); the empty string where it is valid."""
        return np.where(self.mask, "", np.asarray(np.asarray(REASONS)[self.code])[..., None])


class Distances(_Result):
    """``(x, mask)`` of :func:`distances`, with ``residual`` and ``reason``."""

    @property
    def x(self):
        return self[0]


class Poses(_Result):
    """``(R, t, mask)`` of :func:`poses`, with ``residual`` and ``reason``."""

    @property
    def R(self):
        return self[0]

    @property
    def t(self):
        return self[1]


def _instance_code(world, y, independent, code):
    """Per instance: NOT_FINITE, COLLINEAR (``independent`` False) or ``code`` (from the (2.1) check).

    Only the instances that are not ``NO_MORE`` already are looked at (the finiteness test is the cost)."""
    out = np.where(independent, code, COLLINEAR).astype(np.int8)
    bad = np.flatnonzero(out != NO_MORE)
    if bad.size:
        finite = np.isfinite(world[bad]).all(axis=(-2, -1)) & np.isfinite(y[bad]).all(axis=(-2, -1))
        out[bad[~finite]] = NOT_FINITE
    return out


# ---------------------------------------------------------------------------------------------------
# Symbolic once: M_{x1} of the Macaulay matrix (Bondyfalat 2000, Prop. 3)


# f_0 for the solver: an odd linear form with fixed "random" rational coefficients. With f_0 = x_1 (the
# thesis's choice) roots sharing x_1² — e.g. all 8 when α = β = γ = 90° — give a repeated eigenvalue.
FORM = (sp.Rational(1), sp.Rational(7, 11), sp.Rational(5, 13))  # positive: f_0(ζ) > 0 at positive roots


@functools.lru_cache(maxsize=4)
def multiplication_matrix(form=(1, 0, 0)):
    """M_{f0} = A − B D⁻¹ C of the 35×35 Macaulay matrix of (f_0, f_1, f_2, f_3), in the parameters.

    Bondyfalat 2000, (2.1), Prop. 3 and Alg. 2; f_0 = u·x with u = `form` (default x_1, as in the thesis).
    The Macaulay matrix is :func:`symnum.polys.macaulay_matrix` with the parameters kept symbolic (ν = 4,
    |E_i| = 8, 8, 9, 10) and its Schur complement :func:`symnum.polys.multiplication_matrix`, computed once
    over the field Q(p, q, r, a, b, c).

    Returns
    -------
    M : sympy.Matrix (8, 8)
        Column j holds f_0·b_j mod (f_1, f_2, f_3) in the basis b.
    basis : list of exponent tuples
        1, x3, x2, x1, x2x3, x1x3, x1x2, x1x2x3.
    size : int
        N, the size of the Macaulay matrix (35).

    Examples
    --------
    >>> M, basis, size = multiplication_matrix()
    >>> size, M.shape, basis[:4]
    (35, (8, 8), [(0, 0, 0), (0, 0, 1), (0, 1, 0), (1, 0, 0)])
    >>> M[0, 3]  # x1·x1 = x1²: its constant coordinate modulo (f1, f2, f3)
    -(a**2 - b**2 - c**2)/2
    """
    system, gens = polys.systems.p3p()
    f0 = sum(sp.Rational(u) * x for u, x in zip(form, gens, strict=True))
    mac = polys.macaulay_matrix(system, gens, f0=f0, params=polys.systems.P3P_PARAMS)
    # the Schur complement over Q(p, q, r, a, b, c): D⁻¹C by one exact solve (symnum.polys, Prop. 3)
    m = polys.multiplication_matrix(mac)
    return m.applyfunc(sp.factor), list(mac.basis), mac.size


@functools.lru_cache(maxsize=2)
def _even_kernel(form):
    """Kernel of (M_{f0}ᵀ)² restricted to the even monomials, in (p, q, r, a², b², c²), f_0 = form·x."""
    m, _, _ = multiplication_matrix(form)
    mt = m.T
    p, q, r, a, b, c = polys.systems.P3P_PARAMS
    a2, b2, c2 = sp.symbols("a2 b2 c2")
    t = (mt[EVEN, ODD] * mt[ODD, EVEN]).subs({a: sp.sqrt(a2), b: sp.sqrt(b2), c: sp.sqrt(c2)})
    return kernels.compile(t.applyfunc(sp.expand), [p, q, r, a2, b2, c2])


# ---------------------------------------------------------------------------------------------------
# Numeric many times: the two solvers on flat batches of (a², b², c², p, q, r)


def _macaulay(a2, b2, c2, p, q, r):
    """Roots from the eigenvectors of (M_{f0}ᵀ)² on the even monomials (Alg. 1 on M_{f0}²).

    f_0 = x_1 as in the thesis; where two eigenvalues x_1² nearly coincide (their eigenvectors would mix,
    e.g. α = β = γ = 90°) the instance is solved again with the generic odd form f_0 = FORM·x.
    An eigenvector normalised on the monomial 1 reads w = (1, x2x3, x1x3, x1x2), so
    x1 = √(x1x2 · x1x3 / x2x3), x2 = x1x2 / x1, x3 = x1x3 / x1 (the representative with Re x1 ≥ 0).
    """
    lam, ok, w = _eigen_route(_even_kernel((1, 0, 0)), a2, b2, c2, p, q, r, x1_from_eigenvalue=True)
    close = np.zeros(len(w), dtype=bool)
    for i, j in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)):
        close |= np.abs(w[:, i] - w[:, j]) <= 1e-7 * (np.abs(w[:, i]) + np.abs(w[:, j]))
    if close.any():
        sub = [v[close] for v in (a2, b2, c2, p, q, r)]
        lam2, ok2, _ = _eigen_route(_even_kernel(FORM), *sub, x1_from_eigenvalue=False)
        lam[close], ok[close] = lam2, ok2
    return lam, ok


def _eigen_route(kernel, a2, b2, c2, p, q, r, x1_from_eigenvalue):
    with np.errstate(all="ignore"):  # coplanar rays: the kernel's denominator is 0, rows masked below
        t = kernel(p, q, r, a2, b2, c2)
    good = np.isfinite(t).all(axis=(-2, -1))
    t = np.where(good[:, None, None], t, 0.0)
    w, v = np.linalg.eig(t)
    with np.errstate(all="ignore"):
        v = v / v[:, 0:1, :]  # normalise on the monomial 1
        x23, x13, x12 = v[:, 1], v[:, 2], v[:, 3]
        # with f_0 = x_1 the eigenvalue is x_1² itself, more accurate than the ratio of coordinates
        x1 = np.sqrt(w.astype(complex) if x1_from_eigenvalue else x12 * x13 / x23)
        lam = np.stack([x1, x12 / x1, x13 / x1], axis=-1)  # (N, 4, 3)
        # loose: a real root blurred by an ill-conditioned eigenproblem is recovered by the polish, and
        # the residual check after it rejects whatever is not a root
        real = np.abs(lam.imag).max(axis=-1) <= 1e-2 * np.abs(lam).max(axis=-1)
    return lam, good[:, None] & real, w


def _lambda_twist(a2, b2, c2, p, q, r):
    """Lambda Twist (Persson & Nordberg 2018), elementwise: up to four real solutions of (2.1).

    Returns
    -------
    lam : ndarray (3, 4, N)
        (PA, PB, PC) of the four candidates (two lines of the degenerate conic × two roots each); NaN
        where a root is complex.
    """
    a12, a13, a23 = c2, b2, a2  # |AB|², |AC|², |BC|²
    b12, b13, b23 = -2 * p, -2 * q, -2 * r
    s31, s23, s12 = 1 - q * q, 1 - r * r, 1 - p * p
    blob = p * q * r - 1
    with np.errstate(all="ignore"):
        p3 = a13 * (a23 * s31 - a13 * s23)
        p2 = 2 * blob * a23 * a13 + a13 * (2 * a12 + a13) * s23 + a23 * (a23 - a12) * s31
        p1 = a23 * (a13 - a23) * s12 - a12 * a12 * s23 - 2 * a12 * (blob * a23 + a13 * s23)
        p0 = a12 * (a12 * s23 - a23 * s12)
        inv = 1 / p3
        g = _cubic_root(p2 * inv, p1 * inv, p0 * inv)
        # The degenerate member A of the pencil of conics (rank 2: one eigenvalue is 0).
        m00, m01, m02 = a23 * (1 - g), -a23 * p, a23 * q * g
        m11, m12, m22 = a23 - a12 + a13 * g, r * (a12 - a13 * g), g * (a13 - a23) - a12
        e1, e2, u, v = _eig_known_zero(m00, m01, m02, m11, m12, m22)
        # the two lines of A: directions u ± s v for unit eigenvectors; u, v are not normalised here,
        # so s carries |u| / |v|
        slope = np.sqrt(np.maximum(0.0, -e2 / e1) * (_dot(u, u) / _dot(v, v)))
        s = np.stack([slope, -slope])  # (2, N): both lines at once
        w2 = 1 / (s * v[0] - u[0])
        w0, w1 = (u[1] - s * v[1]) * w2, (u[2] - s * v[2]) * w2
        d13 = a13 - a12
        k = 1 / ((d13 * w1 - a12 * b13) * w1 - a12)
        bb = (a13 * b12 * w1 - a12 * b13 * w0 + 2 * d13 * w0 * w1) * k
        cc = ((d13 * w0 + a13 * b12) * w0 + a13) * k
        tau = _quadratic_roots(bb, cc)  # (2 roots, 2 lines, N); NaN where complex
        lam = np.empty((3, 2, 2, len(a2)))
        np.sqrt(a23 / (tau * (b23 + tau) + 1), out=lam[1])
        np.multiply(tau, lam[1], out=lam[2])
        np.multiply(w0, lam[1], out=lam[0])
        lam[0] += w1 * lam[2]
    return lam.reshape(3, 4, -1)


def _cubic_root(b, c, d, iterations=2):
    """A real root of g³ + b g² + c g + d: the only one, or the leftmost of three (Lambda Twist's
    choice), by Cardano's or the trigonometric formula, then Newton steps."""
    P = c - b * b / 3
    Q = (2 * b * b - 9 * c) * b / 27 + d
    disc = Q * Q / 4 + P * P * P / 27
    with np.errstate(all="ignore"):
        u = np.cbrt(-Q / 2 - np.copysign(np.sqrt(np.maximum(disc, 0.0)), Q))  # no cancellation
        one = u - P / (3 * u)  # u = 0 only for a triple root (disc = 0: the other branch)
        m = np.sqrt(np.maximum(-P / 3, 0.0))
        arg = np.clip(-Q / (2 * np.maximum(m**3, 1e-300)), -1, 1)
        three = 2 * m * np.cos(np.arccos(arg) / 3 - 4 * np.pi / 3)  # leftmost of the three
        g = np.where(disc > 0, one, three) - b / 3
        for _ in range(iterations):
            f = ((g + b) * g + c) * g + d
            df = (3 * g + 2 * b) * g + c
            # damped where f' vanishes (a double root), and bounded: the start is already close
            limit = 1e-2 * (1 + np.abs(g))
            g -= np.clip(f * df / (df * df + 1e-300), -limit, limit)
    return g


def _eig_known_zero(m00, m01, m02, m11, m12, m22):
    """The two non-zero eigenpairs of a symmetric 3×3 matrix of rank 2, |e1| ≥ |e2|, closed form.

    Eigenvectors (not normalised) are columns of the adjugate of A − eI (rank 1 for a simple e): the
    column of largest diagonal entry, i.e. the largest one."""
    tr = m00 + m11 + m22
    minors = m00 * m11 - m01 * m01 + m00 * m22 - m02 * m02 + m11 * m22 - m12 * m12
    e1, e2 = _quadratic_pair(-tr, minors)  # the first has the larger modulus
    vecs = []
    for e in (e1, e2):
        b00, b11, b22 = m00 - e, m11 - e, m22 - e
        c00, c11, c22 = b11 * b22 - m12 * m12, b00 * b22 - m02 * m02, b00 * b11 - m01 * m01
        c01, c02, c12 = m02 * m12 - m01 * b22, m01 * m12 - m02 * b11, m01 * m02 - b00 * m12
        d0, d1, d2 = np.abs(c00), np.abs(c11), np.abs(c22)
        # blend instead of np.where (3× dearer): c + w (c' − c) is c' to rounding of the larger |c'|
        one = (d1 > d0).astype(float)
        col = [y + one * (x - y) for x, y in ((c01, c00), (c11, c01), (c12, c02))]
        two = (d2 > np.maximum(d0, d1)).astype(float)
        vecs.append([y + two * (x - y) for x, y in zip((c02, c12, c22), col, strict=True)])
    return e1, e2, vecs[0], vecs[1]


def _quadratic_pair(b, c):
    """Both roots of x² + b x + c, stably (real parts when the discriminant is negative); the first
    has the larger modulus."""
    big = -0.5 * (b + np.copysign(np.sqrt(np.maximum(b * b - 4 * c, 0.0)), b))
    with np.errstate(all="ignore"):
        return big, c / big


def _quadratic_roots(b, c):
    """Real roots of τ² + b τ + c stacked on a new first axis (NaN where complex)."""
    out = np.empty((2,) + np.shape(b))
    big = out[0]
    with np.errstate(all="ignore"):
        np.sqrt(b * b - 4 * c, out=big)  # NaN when b² < 4c
        np.copysign(big, b, out=big)
        big += b
        big *= -0.5  # the root of larger modulus: no cancellation
        np.divide(c, big, out=out[1])
    return out


# ---------------------------------------------------------------------------------------------------
# Polish and checks, on the compressed list of candidate roots (one entry per candidate)


def _equations(l1, l2, l3, a2, b2, c2, p, q, r):
    return (
        l1 * l1 + l2 * l2 - 2 * p * l1 * l2 - c2,
        l1 * l1 + l3 * l3 - 2 * q * l1 * l3 - b2,
        l2 * l2 + l3 * l3 - 2 * r * l2 * l3 - a2,
    )


def _newton_correction(dist, par, f=None):
    """The Newton step J⁻¹ f of (2.1) at dist = (PA, PB, PC) (3, M), the 3×3 Jacobian solved in closed form.

    Jacobian rows ∂f1 = (j11, j12, 0), ∂f2 = (j21, 0, j23), ∂f3 = (0, j32, j33), written by halves. `f`:
    the values of (2.1) at dist if the caller has them (:func:`_equations`), else they are computed from
    the Jacobian's products."""
    a2, b2, c2, p, q, r = par
    l1, l2, l3 = dist
    with np.errstate(all="ignore"):  # candidates may hold inf/NaN: they fail the residual test later
        j11, j12 = l1 - p * l2, l2 - p * l1  # halves of the Jacobian entries
        j21, j23 = l1 - q * l3, l3 - q * l1
        j32, j33 = l2 - r * l3, l3 - r * l2
        if f is None:  # (2.1) through the same products: f1 = l1 (l1 − p l2) + l2 (l2 − p l1) − c², ...
            f = l1 * j11 + l2 * j12 - c2, l1 * j21 + l3 * j23 - b2, l2 * j32 + l3 * j33 - a2
        f1, f2, f3 = f
        inv = 0.5 / (-j11 * j23 * j32 - j12 * j21 * j33)
        out = np.empty((3,) + np.shape(inv), dtype=np.result_type(inv))
        np.multiply(-j23 * j32 * f1 - j12 * j33 * f2 + j12 * j23 * f3, inv, out=out[0])
        np.multiply(-j21 * j33 * f1 + j11 * j33 * f2 - j11 * j23 * f3, inv, out=out[1])
        np.multiply(j21 * j32 * f1 - j11 * j32 * f2 - j12 * j21 * f3, inv, out=out[2])
    return out


def _newton_step(dist, par):
    """One Newton step on (2.1), in place on dist = (PA, PB, PC) of shape (3, M)."""
    dist -= _newton_correction(dist, par)


def _polish(l1, l2, l3, a2, b2, c2, p, q, r, steps=3):
    """`steps` Newton steps on (2.1) (:func:`symnum.polys.newton.newton`, closed-form step); the end point
    is kept only where it lowers the residual of the start, so a polished root never gets worse. Returns
    (l1, l2, l3, relative residual)."""
    par = (a2, b2, c2, p, q, r)

    def size(dist):
        return sum(np.abs(f) for f in _equations(*dist, *par))

    start = np.array(np.broadcast_arrays(l1, l2, l3), dtype=np.result_type(l1, l2, l3, float))

    def step(dist):
        return _newton_correction(dist, par, _equations(*dist, *par))

    dist, _, _ = newton(start, step, size, steps, keep="last", axis=0)
    l1, l2, l3 = dist
    with np.errstate(all="ignore"):
        f1, f2, f3 = _equations(l1, l2, l3, *par)
        res = np.maximum(np.maximum(np.abs(f1) / c2, np.abs(f2) / b2), np.abs(f3) / a2)
    return l1, l2, l3, res


def residuals(x, a, b, c, alpha, beta, gamma):
    """Relative residuals max_i |f_i(x)| / (side²) of system (2.1) (Bondyfalat 2000, (2.1)).

    Examples
    --------
    >>> angles = np.radians([30, 30, 45])
    >>> x, mask = distances(150, 140, 170, *angles)
    >>> bool((residuals(x, 150, 140, 170, *angles)[mask] < 1e-12).all())
    True
    """
    a2, b2, c2, p, q, r = (v[..., None] for v in _params(a, b, c, alpha, beta, gamma))
    x = np.asarray(x)
    f1, f2, f3 = _equations(x[..., 0], x[..., 1], x[..., 2], a2, b2, c2, p, q, r)
    return np.maximum(np.maximum(np.abs(f1) / c2, np.abs(f2) / b2), np.abs(f3) / a2)


def _params(a, b, c, alpha, beta, gamma):
    values = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (a, b, c, alpha, beta, gamma)))
    a, b, c, alpha, beta, gamma = values
    return a * a, b * b, c * c, np.cos(gamma), np.cos(beta), np.cos(alpha)


def _solve_flat(a2, b2, c2, p, q, r, method, tol, sort=True):
    """Solve flat arrays of parameters.

    Returns
    -------
    inst, slot : int arrays (M,)
        Instance and solution slot of each accepted root; slots 0, 1, ... in increasing PA.
    l1, l2, l3 : float arrays (M,)
        PA, PB, PC, polished.
    res : float array (M,)
        Their relative residuals of (2.1).
    code : int array (N,)
        Per instance: ``NO_MORE`` for well-posed input, else why it is ill-posed (see :data:`REASONS`).
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    with np.errstate(invalid="ignore"):
        finite = np.isfinite(a2 + b2 + c2 + p + q + r)
        ok = finite & (a2 > 0) & (b2 > 0) & (c2 > 0)
        ok &= (np.abs(p) < 1) & (np.abs(q) < 1) & (np.abs(r) < 1)  # parallel rays: ill-posed
    code = np.where(ok, NO_MORE, np.where(finite, ILL_POSED, NOT_FINITE))
    defaults = (1.0, 1.0, 1.0, 0.5, 0.5, 0.5)
    vals = [np.where(ok, v, w) for v, w in zip((a2, b2, c2, p, q, r), defaults, strict=True)]
    if method == "fast":
        lam = _lambda_twist(*vals)
        flat = np.flatnonzero((np.isfinite(lam.sum(axis=0)) & ok).T)
        inst, slot = flat >> 2, flat & 3
        l1, l2, l3 = lam[:, slot, inst]
        par = [v[inst] for v in vals]
        # Lambda Twist's roots are already close: one Newton step, then two more only where the residual
        # is not yet at rounding level (a residual just under `tol` can still fail the pose check)
        l1, l2, l3, res = _polish(l1, l2, l3, *par, steps=1)
        with np.errstate(invalid="ignore"):
            again = np.nonzero(~(res <= POLISHED))[0]
        if len(again):
            sub = _polish(l1[again], l2[again], l3[again], *(v[again] for v in par), steps=2)
            l1[again], l2[again], l3[again], res[again] = sub
    else:
        lam, mask = _macaulay(*vals)
        inst, slot = np.nonzero(mask & ok[:, None])
        lam = lam[inst, slot].real
        par = [v[inst] for v in vals]
        l1, l2, l3, res = _polish(lam[:, 0], lam[:, 1], lam[:, 2], *par, steps=3)
    with np.errstate(invalid="ignore"):
        keep = (res <= tol) & (l1 > 0) & (l2 > 0) & (l3 > 0)
    inst, l1, l2, l3, res = inst[keep], l1[keep], l2[keep], l3[keep], res[keep]
    if not sort:  # poses: the order of the solutions is free; slots are the caller's (after its checks)
        return inst, None, l1, l2, l3, res, code
    # Sort by (instance, PA) and drop repeated copies of one root (a double root on two lines).
    order = np.lexsort((l1, inst))
    inst, l1, l2, l3, res = inst[order], l1[order], l2[order], l3[order], res[order]
    scale = 1e-9 * np.maximum(np.maximum(l1, l2), l3)
    same = np.abs(np.diff(l1)) + np.abs(np.diff(l2)) + np.abs(np.diff(l3)) <= scale[1:]
    first = np.ones(len(inst), dtype=bool)
    first[1:] = ~(same & (inst[1:] == inst[:-1]))
    inst, l1, l2, l3, res = inst[first], l1[first], l2[first], l3[first], res[first]
    return inst, _slots(inst), l1, l2, l3, res, code


def _slots(inst):
    """Rank of each entry within its instance, for a sorted instance array."""
    return np.arange(len(inst)) - np.searchsorted(inst, inst)


def distances(a, b, c, alpha, beta, gamma, *, method="fast", tol=1e-10):
    """Every real positive solution (PA, PB, PC) of the P3P system (Bondyfalat 2000, (2.1)).

    Parameters
    ----------
    a, b, c : array_like
        |BC|, |AC|, |AB| (broadcast together with the angles).
    alpha, beta, gamma : array_like
        The viewing angles ∠BPC, ∠APC, ∠APB in radians.
    method : {"fast", "macaulay"}
        Lambda Twist in closed form, or the thesis's Macaulay matrix (Alg. 2, f_0 = x_1).
    tol : float
        Largest relative residual of (2.1) accepted after the Gauss–Newton polish.

    Returns
    -------
    Distances
        A tuple ``(x, mask)`` (unpack it as before) that also carries ``residual`` and ``reason``:

        x : ndarray, shape ``batch + (4, 3)``
            (PA, PB, PC) per solution, valid ones first sorted by PA; NaN where masked.
        mask : ndarray of bool, shape ``batch + (4,)``
            True where the slot holds a real positive root whose relative residual of (2.1) is ≤ `tol`.
        residual : ndarray, shape ``batch + (4,)``
            That residual (:func:`residuals`); NaN where masked.
        reason : ndarray of str, shape ``batch + (4,)``
            "" where valid, else why not (:data:`REASONS`): no further real positive root, ill-posed
            input (parallel rays, a non-positive side), non-finite input.

    Examples
    --------
    Table 2.1, first parameter set: two real positive solutions.

    >>> x, mask = distances(150, 140, 170, *np.radians([30, 30, 45]))
    >>> np.round(x[mask], 4)
    array([[216.4272, 227.0617,  98.6068],
           [238.8186, 188.4363, 279.908 ]])
    >>> x, mask = distances(150, 140, 170, *np.radians([40, 39, 45]), method="macaulay")
    >>> int(mask.sum()), float(np.round(x[0, 0], 4))
    (4, 107.786)
    >>> out = distances(150, 140, 170, *np.radians([30, 30, 45]))
    >>> bool(out.residual[0].max() < 1e-12), out.reason.tolist()[2:]
    (True, ['no further real positive solution', 'no further real positive solution'])
    """
    a2, b2, c2, p, q, r = _params(a, b, c, alpha, beta, gamma)
    shape = a2.shape
    flat = [v.reshape(-1) for v in (a2, b2, c2, p, q, r)]
    x = np.full((a2.size, 4, 3), np.nan)
    res = np.full((a2.size, 4), np.nan)
    mask = np.zeros((a2.size, 4), dtype=bool)
    code = np.zeros(a2.size, dtype=np.int8)
    for start in range(0, a2.size, CHUNK):
        inst, slot, l1, l2, l3, r_, c_ = _solve_flat(*(v[start : start + CHUNK] for v in flat), method, tol)
        x[start + inst, slot] = np.stack([l1, l2, l3], axis=-1)
        res[start + inst, slot] = r_
        code[start : start + len(c_)] = c_
        mask[start + inst, slot] = True
    return Distances(
        (x.reshape(shape + (4, 3)), mask.reshape(shape + (4,))),
        res.reshape(shape + (4,)),
        code.reshape(shape),
    )


def solution_count(a, b, c, alpha, beta, gamma, *, method="fast"):
    """Number of real positive solutions of (2.1) (the map of the régionnement, §2.1.2).

    Examples
    --------
    >>> solution_count(150, 140, 170, *np.radians([[30, 40, 90], [30, 39, 90], [45, 45, 45]]))
    array([2, 4, 0])
    """
    return distances(a, b, c, alpha, beta, gamma, method=method)[1].sum(axis=-1)


# ---------------------------------------------------------------------------------------------------
# Poses: vectors are tuples of three component arrays, so every operation is one elementwise pass


def _dot(u, v):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def _cross(u, v):
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _sub(u, v):
    return (u[0] - v[0], u[1] - v[1], u[2] - v[2])


def _cofactors(rows):
    """Rows of the cofactor matrix (= det · inverse transpose) of the matrix with these rows."""
    return _cross(rows[1], rows[2]), _cross(rows[2], rows[0]), _cross(rows[0], rows[1])


def poses(world_points, bearings, *, method="fast", tol=1e-9):
    """Camera poses (R, t) with x_camera = R X_world + t from three points and their bearings.

    The distances come from :func:`distances` (system (2.1) of Bondyfalat 2000 with
    cos γ = y_1·y_2, cos β = y_1·y_3, cos α = y_2·y_3), then R = Y X⁻¹ with
    X = [X_1−X_2, X_1−X_3, (X_1−X_2)×(X_1−X_3)] and Y the same in the camera frame, as in Lambda Twist
    and OpenCV's ``solveP3P``.

    Parameters
    ----------
    world_points : array_like, shape ``batch + (3, 3)``
        X_1, X_2, X_3, one per row.
    bearings : array_like, shape ``batch + (3, 3)``
        Viewing directions y_1, y_2, y_3 in the camera frame, one per row (normalised here).
    method : {"fast", "macaulay"}
    tol : float
        Largest accepted violation of the constraints (:func:`pose_residuals`).

    Returns
    -------
    Poses
        A tuple ``(R, t, mask)`` (unpack it as before) that also carries ``residual`` and ``reason``:

        R : ndarray, ``batch + (4, 3, 3)``
            The rotations, one per slot.
        t : ndarray, ``batch + (4, 3)``
            The translations.
        mask : ndarray of bool, ``batch + (4,)``
            True where the slot holds a pose whose constraint violation (:func:`pose_residuals`) is
            ≤ `tol`. Degenerate input (collinear points, parallel bearings, NaN) gives an all-False mask.
        residual : ndarray, ``batch + (4,)``
            An upper bound of that violation (the exact value for the poses that needed the full
            polish); NaN where masked.
        reason : ndarray of str, ``batch + (4,)``
            "" where valid, else why not (:data:`REASONS`).

    Examples
    --------
    >>> X = np.array([[0.0, 0, 5], [1, 0, 6], [0, 1, 4]])
    >>> y = X / np.linalg.norm(X, axis=1, keepdims=True)  # identity pose
    >>> R, t, mask = poses(X, y)
    >>> err = np.where(mask, np.abs(R - np.eye(3)).max(axis=(-2, -1)), np.inf)
    >>> bool(err.min() < 1e-12), bool(np.abs(t[np.argmin(err)]).max() < 1e-12)
    (True, True)
    """
    world = np.asarray(world_points, dtype=float)
    y = np.asarray(bearings, dtype=float)
    if world.shape[-2:] != (3, 3) or y.shape[-2:] != (3, 3):
        raise ValueError(f"world_points and bearings need shape (..., 3, 3), got {world.shape} and {y.shape}")
    world, y = np.broadcast_arrays(world, y)
    shape = world.shape[:-2]
    n = int(np.prod(shape, dtype=int))
    world, y = world.reshape(n, 3, 3), y.reshape(n, 3, 3)
    R = np.empty((n, 4, 3, 3))
    T = np.empty((n, 4, 3))
    res = np.empty((n, 4))
    mask = np.zeros((n, 4), dtype=bool)
    code = np.empty(n, dtype=np.int8)
    for start in range(0, n, CHUNK):  # chunks that stay in cache: elementwise passes run ~2× faster
        part = slice(start, start + CHUNK)
        R[part], T[part], res[part] = np.nan, np.nan, np.nan  # filled chunk by chunk: still in cache
        if method == "fast":
            _poses_fast(world[part], y[part], tol, R[part], T[part], res[part], mask[part], code[part])
        else:
            _poses_chunk(
                world[part], y[part], method, tol, R[part], T[part], res[part], mask[part], code[part]
            )
    return Poses(
        (R.reshape(shape + (4, 3, 3)), T.reshape(shape + (4, 3)), mask.reshape(shape + (4,))),
        res.reshape(shape + (4,)),
        code.reshape(shape),
    )


def _poses_chunk(world, y, method, tol, R, T, res, mask, code):
    """poses() on one chunk, written into the output slices R, T, res (violation), mask and code."""
    X = [tuple(world[:, i, k].copy() for k in range(3)) for i in range(3)]
    Y = [tuple(y[:, i, k].copy() for k in range(3)) for i in range(3)]
    with np.errstate(all="ignore"):
        Y = [tuple(c / np.sqrt(_dot(v, v)) for c in v) for v in Y]
    d12, d13, d23 = _sub(X[0], X[1]), _sub(X[0], X[2]), _sub(X[1], X[2])
    normal = _cross(d12, d13)
    a2, b2, c2 = _dot(d23, d23), _dot(d13, d13), _dot(d12, d12)
    with np.errstate(invalid="ignore"):
        # Collinear points leave the rotation about their line free: rejected (relative area test).
        ok = _dot(normal, normal) > 1e-20 * np.maximum(np.maximum(a2, b2), c2) ** 2
    p, q, r = _dot(Y[0], Y[1]), _dot(Y[0], Y[2]), _dot(Y[1], Y[2])
    inst, slot, l1, l2, l3, _, instance = _solve_flat(a2, b2, c2, p, q, r, method, 1e-8, sort=False)
    code[:] = _instance_code(world, y, ok, instance)
    keep = ok[inst]
    inst, l1, l2, l3 = inst[keep], l1[keep], l2[keep], l3[keep]
    Xs = [[c[inst] for c in v] for v in X]
    Ys = [[c[inst] for c in v] for v in Y]
    rot, t = _align((l1, l2, l3), Xs, Ys)
    viol = _violation(rot, t, Xs, Ys, behind_check=not tol < 1)
    with np.errstate(all="ignore"):
        good = viol <= tol
        # the rounding of R X_i + t alone (see _rounding_bound): what float64 cannot check to `tol`
        size = np.max([np.abs(c) for v in Xs for c in v], axis=0) + np.max(np.abs(t), axis=0)
        unverifiable = np.unique(
            inst[size * ROUNDING_FACTOR * EPS / np.minimum(np.minimum(l1, l2), l3) > tol]
        )
    code[unverifiable] = UNVERIFIABLE
    inst = inst[good]
    slot = _slots(inst)
    R[inst, slot] = np.stack([np.stack(row, axis=-1) for row in rot], axis=-2)[good]
    T[inst, slot] = np.stack(t, axis=-1)[good]
    res[inst, slot] = viol[good]
    mask[inst, slot] = True


# Rows of the per-instance slab gathered for each candidate root in the "fast" pose path.
_XINV, _D, _X1, _Y, _PAR = slice(0, 9), slice(9, 15), slice(15, 18), slice(18, 27), slice(27, 33)
_ROWS = 33


def _poses_fast(world, y, tol, R, T, res, mask, code):
    """poses(method="fast") on one chunk, written into R, T, res, mask, code: Lambda Twist, one Newton
    step, the pose and a bound of its constraint violation; candidates above `tol` get the full polish of
    :func:`_retry` (accepted only if they then pass the exact check).

    Per-instance quantities (X⁻¹, X_1, edge vectors, bearings, parameters of (2.1)) are computed once and
    gathered per candidate root; :func:`_pose_and_bound` bounds the violation of
    :func:`pose_residuals` from above without square roots."""
    n = len(world)
    X = np.ascontiguousarray(world.transpose(1, 2, 0))  # X[k] = point k, shape (3, n)
    S = np.empty((_ROWS, n))
    Y = S[_Y].reshape(3, 3, n)
    Y[...] = y.transpose(1, 2, 0)
    with np.errstate(all="ignore"):
        Y *= 1 / np.sqrt((Y * Y).sum(axis=1, keepdims=True))
        d = S[_D].reshape(2, 3, n)
        d12, d13 = np.subtract(X[0], X[1], out=d[0]), np.subtract(X[0], X[2], out=d[1])
        d23 = X[1] - X[2]
        a2, b2, c2, p, q, r = S[_PAR]
        for out, u, v in ((a2, d23, d23), (b2, d13, d13), (c2, d12, d12), (p, Y[0], Y[1]), (q, Y[0], Y[2])):
            np.einsum("in,in->n", u, v, out=out)
        np.einsum("in,in->n", Y[1], Y[2], out=r)
        normal = np.array(_cross(d12, d13))
        area = np.einsum("in,in->n", normal, normal)
        # Collinear points leave the rotation about their line free: rejected (relative area test). The
        # comparisons are False for NaN: non-finite input is rejected too.
        collinear = ~(area > 1e-20 * np.maximum(np.maximum(a2, b2), c2) ** 2)
        parallel = ~((np.abs(p) < 1) & (np.abs(q) < 1) & (np.abs(r) < 1))
        ok = ~collinear & ~parallel
    code[:] = _instance_code(world, y, ~collinear, np.where(parallel, ILL_POSED, NO_MORE))
    lam = _lambda_twist(*S[_PAR])  # garbage where not ok: masked below
    with np.errstate(all="ignore"):
        cand = ok & (lam[0] > 0) & (lam[1] > 0) & (lam[2] > 0)  # False for NaN: complex roots
        # X⁻¹ for X = [d12, d13, normal] (columns): rows d13 × normal, normal × d12, normal, over
        # |normal|²; after Lambda Twist, so that the slab is still in cache when gathered
        xinv = S[_XINV].reshape(3, 3, n)
        xinv[0], xinv[1], xinv[2] = _cross(d13, normal), _cross(normal, d12), normal
        xinv /= area
        S[_X1] = X[0]
    flat = np.flatnonzero(cand.T)  # (instance, slot) pairs in instance order; 2-D nonzero is slower
    inst, slot = flat >> 2, flat & 3
    m = len(inst)
    g = np.empty((_ROWS, m))
    for row in range(_ROWS):
        S[row].take(inst, out=g[row], mode="clip")  # "clip": "raise" would copy S[row] first
    dist = np.empty((3, m))
    flat = slot * n + inst  # in lam[i], shape (4, n)
    for i in range(3):
        lam[i].reshape(-1).take(flat, out=dist[i], mode="clip")
    _newton_step(dist, g[_PAR])
    rot, t, bound = _pose_and_bound(dist, g)
    rounding = _rounding_bound(dist, g, t)  # pose_residuals evaluates R X_i + t in float64 too
    bound += rounding
    with np.errstate(invalid="ignore"):
        good = bound <= min(tol, 0.5)
        unverifiable = np.unique(inst[rounding > tol])
    if not good.all():
        retry = np.nonzero(~good & np.isfinite(dist).all(axis=0))[0]
        more = _retry(dist[:, retry], g[:, retry], inst[retry], tol)
        inst, rot, t, bound = inst[good], rot[:, good], t[:, good], bound[good]
        if len(more[0]):
            inst = np.concatenate([inst, more[0]])
            order = np.argsort(inst, kind="stable")
            inst = inst[order]
            rot = np.concatenate([rot, more[1]], axis=1)[:, order]
            t = np.concatenate([t, more[2]], axis=1)[:, order]
            bound = np.concatenate([bound, more[3]])[order]
    pos = 4 * inst + _slots(inst)  # valid solutions first
    R.reshape(-1, 9)[pos] = rot.T
    T.reshape(-1, 3)[pos] = t.T
    res.reshape(-1)[pos] = bound
    mask.reshape(-1)[pos] = True
    code[unverifiable] = UNVERIFIABLE


def _pose_and_bound(dist, g):
    """R = Y X⁻¹ (Lambda Twist), t = λ_1 y_1 − R X_1, and an upper bound of :func:`pose_residuals` at
    (R, t), up to the rounding of R X_i + t (of order ε (|X_i| + |t|) / λ_i, :func:`_rounding_bound`).

    With e_1 = λ_1y_1 − λ_2y_2, e_2 = λ_1y_1 − λ_3y_3, d_1 = X_1 − X_2, d_2 = X_1 − X_3: R X_1 + t = λ_1 y_1,
    R X_2 + t − λ_2 y_2 = −(R d_1 − e_1) and R X_3 + t − λ_3 y_3 = −(R d_2 − e_2); with
    |unit(v) − y| ≤ 2|v − λy|/λ for a unit y, the reprojection part is at most
    2√3 max(|R d_1 − e_1|_∞ / λ_2, |R d_2 − e_2|_∞ / λ_3) (which also keeps every point in front when
    < 1). det R > 0 by construction (det R = |e_1 × e_2|² / |d_1 × d_2|²), so ‖RᵀR − I‖_max ≤ ε gives
    |det R − 1| ≤ 4.5ε + O(ε²): the orthogonality part counts 5ε.

    Returns rot (9, M) row-major, t (3, M), bound (M,) (NaN where anything is not finite)."""
    m = dist.shape[1]
    y = g[_Y].reshape(3, 3, m)
    xinv = g[_XINV].reshape(3, 3, m)
    with np.errstate(all="ignore"):
        cam = dist[:, None] * y  # λ_k y_k
        e = np.empty((3, 3, m))  # columns of the camera-side matrix: e1, e2, e1 × e2
        np.subtract(cam[0], cam[1], out=e[0])
        np.subtract(cam[0], cam[2], out=e[1])
        _cross_into(e[0], e[1], e[2])
        rot = e[0][:, None] * xinv[0]  # (3, 3, M): R_ij = Σ_k e_k,i (X⁻¹)_kj
        tmp = np.empty_like(rot)
        for k in (1, 2):
            rot += np.multiply(e[k][:, None], xinv[k], out=tmp)
        col = rot.transpose(1, 0, 2)  # col[j] = column j of R, (3, M)
        x1, d = g[_X1], g[_D].reshape(2, 3, m)
        t = col[0] * x1[0]
        t += col[1] * x1[1]
        t += col[2] * x1[2]
        np.subtract(cam[0], t, out=t)
        worst = np.zeros(m)
        for j in range(2):
            w = col[0] * d[j, 0]
            w += col[1] * d[j, 1]
            w += col[2] * d[j, 2]
            w -= e[j]
            np.abs(w, out=w)
            np.maximum(worst, np.maximum(np.maximum(w[0], w[1]), w[2]) / dist[j + 1], out=worst)
        worst *= 2 * np.sqrt(3.0)
        orth = np.zeros(m)
        for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)):
            gram = col[i] * col[j]
            gram = gram[0] + gram[1] + gram[2] - (i == j)
            np.maximum(orth, np.abs(gram, out=gram), out=orth)  # NaN propagates: it fails the test
        np.maximum(worst, 5 * orth, out=worst)
    return rot.reshape(9, m), t, worst


def _rounding_bound(dist, g, t):
    """The rounding of R X_i + t, which :func:`pose_residuals` evaluates, as a violation (M,).

    Each component of R X_i + t is within 3ε (|X_i|₂ + |t|_∞), so |unit(R X_i + t) − y_i| is within
    2√3 · 3ε (√3 |X_i|_∞ + |t|_∞) / λ_i. It matters only for world points far from their origin
    (|X| ≫ depth), where it can exceed the tolerance: the pose is then as good as float64 holds it but
    cannot be checked to it (found by tests/property/test_p3p.py).
    """
    m = dist.shape[1]
    with np.errstate(all="ignore"):
        size = np.abs(g[_X1]).max(axis=0) + np.abs(g[_D].reshape(2, 3, m)).max(axis=(0, 1))
        size += np.abs(t).max(axis=0)
        size *= ROUNDING_FACTOR * EPS / dist.min(axis=0)
    return size


def _cross_into(u, v, out):
    np.multiply(u[1], v[2], out=out[0])
    out[0] -= u[2] * v[1]
    np.multiply(u[2], v[0], out=out[1])
    out[1] -= u[0] * v[2]
    np.multiply(u[0], v[1], out=out[2])
    out[2] -= u[1] * v[0]


def _retry(dist, g, inst, tol):
    """The full polish for candidates that failed the quick check: three Newton steps kept where they
    lower the residual, the (2.1) residual test, R with a polar step, and the exact constraint check."""
    l1, l2, l3, res = _polish(*dist, *g[_PAR], steps=3)
    with np.errstate(invalid="ignore"):
        keep = (res <= 1e-8) & (l1 > 0) & (l2 > 0) & (l3 > 0)
    g, inst = g[:, keep], inst[keep]
    d, x1 = g[_D].reshape(2, 3, -1), g[_X1]
    X = [tuple(x1), tuple(x1[i] - d[0, i] for i in range(3)), tuple(x1[i] - d[1, i] for i in range(3))]
    Y = [tuple(g[_Y].reshape(3, 3, -1)[k]) for k in range(3)]
    rot, t = _align((l1[keep], l2[keep], l3[keep]), X, Y)
    viol = _violation(rot, t, X, Y, behind_check=not tol < 1)
    with np.errstate(invalid="ignore"):
        good = viol <= tol
    rot = np.array([rot[i][j][good] for i in range(3) for j in range(3)])
    return inst[good], rot, np.array([c[good] for c in t]), viol[good]


def _align(lam, X, Y):
    """R = Y X⁻¹ (Lambda Twist), one Newton step of the polar decomposition, t = mean(λ_i y_i − R X_i).

    Matrices are lists of rows; vectors tuples of components; every component an array (M,)."""
    cam = [tuple(lam[i] * c for c in Y[i]) for i in range(3)]
    d12, d13 = _sub(X[0], X[1]), _sub(X[0], X[2])
    e1, e2 = _sub(cam[0], cam[1]), _sub(cam[0], cam[2])
    cols_x = (d12, d13, _cross(d12, d13))
    cols_y = (e1, e2, _cross(e1, e2))
    # X⁻¹ = cofactor(X)ᵀ / det X; with X given by its columns, the rows of X⁻¹ are the cofactor rows.
    cof = _cofactors(cols_x)
    det_x = _dot(cols_x[0], cof[0])
    with np.errstate(all="ignore"):
        xinv = [tuple(c / det_x for c in row) for row in cof]
        rot = [[sum(cols_y[k][i] * xinv[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
        cof_r = _cofactors(rot)
        det_r = _dot(rot[0], cof_r[0])
        rot = [[0.5 * (rot[i][j] + cof_r[i][j] / det_r) for j in range(3)] for i in range(3)]
    t = [
        sum(cam[k][i] - (rot[i][0] * X[k][0] + rot[i][1] * X[k][1] + rot[i][2] * X[k][2]) for k in range(3))
        / 3
        for i in range(3)
    ]
    return rot, t


def _violation(rot, t, X, Y, behind_check=True):
    """max over the points of |unit(R X_i + t) − y_i|, ‖RᵀR − I‖_max and |det R − 1|; 1 if a point is
    behind the camera. Without `behind_check` a point behind counts |unit(R X_i + t) − y_i| ≥ √2 instead
    (enough for any tolerance < √2)."""
    worst = np.zeros_like(t[0])
    behind = np.zeros(t[0].shape, dtype=bool)
    with np.errstate(all="ignore"):
        for k in range(3):
            cam = [rot[i][0] * X[k][0] + rot[i][1] * X[k][1] + rot[i][2] * X[k][2] + t[i] for i in range(3)]
            inv = 1 / np.sqrt(_dot(cam, cam))
            for i in range(3):
                worst = np.maximum(worst, np.abs(cam[i] * inv - Y[k][i]))
            if behind_check:
                behind |= _dot(cam, Y[k]) <= 0
        for i in range(3):
            for j in range(i, 3):
                g = rot[0][i] * rot[0][j] + rot[1][i] * rot[1][j] + rot[2][i] * rot[2][j]
                worst = np.maximum(worst, np.abs(g - (i == j)))
        worst = np.maximum(worst, np.abs(_dot(rot[0], _cross(rot[1], rot[2])) - 1))
    return np.where(behind | ~np.isfinite(worst), 1.0, worst)


def pose_residuals(R, t, world_points, bearings):
    """Largest violation of the P3P constraints by a pose: |unit(R X_i + t) − y_i|, ‖RᵀR − I‖, det R − 1,
    and a point behind the camera counts as a violation of 1.

    Examples
    --------
    >>> X = np.array([[0.0, 0, 5], [1, 0, 6], [0, 1, 4]])
    >>> float(pose_residuals(np.eye(3), np.zeros(3), X, X / np.linalg.norm(X, axis=1, keepdims=True)))
    0.0
    """
    R, t = np.asarray(R, dtype=float), np.asarray(t, dtype=float)
    world, y = np.asarray(world_points, dtype=float), np.asarray(bearings, dtype=float)
    with np.errstate(all="ignore"):
        y = y / np.linalg.norm(y, axis=-1, keepdims=True)
    rot = [[R[..., i, j] for j in range(3)] for i in range(3)]
    X = [tuple(world[..., k, i] for i in range(3)) for k in range(3)]
    Y = [tuple(y[..., k, i] for i in range(3)) for k in range(3)]
    return _violation(rot, [t[..., i] for i in range(3)], X, Y)


# ---------------------------------------------------------------------------------------------------
# Random instances (Lambda Twist's protocol)


def random_instances(n, rng=None, *, kind="generic"):
    """Random well-posed P3P instances: a random camera, three points in front of it at random depths.

    Following Lambda Twist's protocol: image points uniform in [−1, 1]² on the normalised image plane,
    depths uniform in [0.1, 10], a uniform random rotation and a translation uniform in [−5, 5]³.
    ``kind="coplanar"`` puts the three world points exactly in the plane Z = 0 (all three bearings are
    then rescaled to keep a realisable configuration); ``kind="right-angle"`` makes the angle at X_1 a
    right angle in the world triangle.

    Returns
    -------
    world : (n, 3, 3), bearings : (n, 3, 3), R : (n, 3, 3), t : (n, 3)

    Examples
    --------
    >>> world, y, R, t = random_instances(5, 0)
    >>> float(pose_residuals(R, t, world, y).max()) < 1e-12
    True
    """
    rng = np.random.default_rng(rng)
    R = _random_rotations(n, rng)
    t = rng.uniform(-5, 5, (n, 3))
    if kind == "generic":
        img = np.concatenate([rng.uniform(-1, 1, (n, 3, 2)), np.ones((n, 3, 1))], axis=-1)
        cam = img * rng.uniform(0.1, 10, (n, 3, 1))
        world = np.einsum("nji,nkj->nki", R, cam - t[:, None])  # X = Rᵀ (x − t)
    else:
        world = rng.uniform(-2, 2, (n, 3, 3))
        if kind == "coplanar":
            world[:, :, 2] = 0.0
        elif kind == "right-angle":
            u = world[:, 1] - world[:, 0]
            v = world[:, 2] - world[:, 0]
            world[:, 2] = (
                world[:, 0] + v - (u * v).sum(-1, keepdims=True) / (u * u).sum(-1, keepdims=True) * u
            )
        else:
            raise ValueError(f"unknown kind {kind!r}")
        # a camera looking at the centroid from a random direction at distance 3..10
        centre = world.mean(axis=1)
        view = _random_rotations(n, rng)
        dist = rng.uniform(3, 10, n)
        position = centre - dist[:, None] * view[:, 2]
        R = view
        t = -np.einsum("nij,nj->ni", R, position)
    cam = np.einsum("nij,nkj->nki", R, world) + t[:, None]
    y = cam / np.linalg.norm(cam, axis=-1, keepdims=True)
    return world, y, R, t


def _random_rotations(n, rng):
    q = rng.standard_normal((n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=1,
    )


# ---------------------------------------------------------------------------------------------------
# Régionnement (§2.1.2): boundaries of the real-solution count


def coplanar_rays(alpha, beta, gamma):
    """1 − p² − q² − r² + 2pqr: zero exactly when the three rays are coplanar (α ± β ± γ ≡ 0 mod 2π).

    It is the denominator of M_{x1}: D is singular there (roots at infinity, spec §2.3 step 9).

    Examples
    --------
    >>> bool(abs(coplanar_rays(*np.radians([30, 75, 45]))) < 1e-15)
    True
    """
    p, q, r = np.cos(gamma), np.cos(beta), np.cos(alpha)
    return 1 - p * p - q * q - r * r + 2 * p * q * r


def zero_crossing_angles(a, b, c):
    """Angles (degrees) at which a distance passes through 0 (spec §3.3 [C]).

    x_1 = 0 is a root iff cos α = ±cos∠A, x_2 = 0 iff cos β = ±cos∠B, x_3 = 0 iff cos γ = ±cos∠C.

    Returns
    -------
    dict with keys "alpha", "beta", "gamma": the two angles in degrees (acute, obtuse).

    Examples
    --------
    >>> {k: np.round(v, 3).tolist() for k, v in zero_crossing_angles(150, 140, 170).items()}
    {'alpha': [56.892, 123.108], 'beta': [51.426, 128.574], 'gamma': [71.682, 108.318]}
    """
    cos_a = (b * b + c * c - a * a) / (2 * b * c)
    cos_b = (a * a + c * c - b * b) / (2 * a * c)
    cos_c = (a * a + b * b - c * c) / (2 * a * b)
    return {
        k: np.degrees(np.arccos([abs(v), -abs(v)]))
        for k, v in zip(("alpha", "beta", "gamma"), (cos_a, cos_b, cos_c), strict=True)
    }


def jacobian_det(x, alpha, beta, gamma):
    """det ∂(f1, f2, f3)/∂(x1, x2, x3) of (2.1) at x (Bondyfalat 2000, Prop. 12; spec §3.3 (b)).

    det J = −8[(x1 − p x2)(x3 − q x1)(x2 − r x3) + (x2 − p x1)(x1 − q x3)(x3 − r x2)].

    Examples
    --------
    >>> round(float(jacobian_det(np.array([1.0, 2.0, 3.0]), np.pi / 2, np.pi / 2, np.pi / 2)), 9)
    -96.0
    """
    x = np.asarray(x)
    p, q, r = (np.asarray(np.cos(v))[..., None] for v in (gamma, beta, alpha))
    x1, x2, x3 = x[..., 0], x[..., 1], x[..., 2]
    p, q, r = p[..., 0], q[..., 0], r[..., 0]
    return -8 * (
        (x1 - p * x2) * (x3 - q * x1) * (x2 - r * x3) + (x2 - p * x1) * (x1 - q * x3) * (x3 - r * x2)
    )


def jacobian_det_formula():
    """(symbolic det J of (2.1), the closed form of spec §3.3 (b)) as sympy expressions (check 4).

    Examples
    --------
    >>> det, formula = jacobian_det_formula()
    >>> sp.expand(det - formula)
    0
    """
    system, gens = polys.systems.p3p()
    p, q, r = polys.systems.P3P_PARAMS[:3]
    x1, x2, x3 = gens
    det = sp.Matrix(system).jacobian(gens).det()
    formula = -8 * (
        (x1 - p * x2) * (x3 - q * x1) * (x2 - r * x3) + (x2 - p * x1) * (x1 - q * x3) * (x3 - r * x2)
    )
    return sp.expand(det), sp.expand(formula)


def h_function(a, b, c, alpha, beta, gamma):
    """h = Π over the 4 root representatives of det J (the sign-changing form of det M_{det J}).

    Bondyfalat 2000, Prop. 12, corrected (spec §8 erratum 13): the product over all 8 roots is h² up to
    sign — a perfect square that never changes sign — so the boundary is traced with h. The
    representatives are the Macaulay eigen-solutions (x_1 = principal √(x_1²)).

    Returns
    -------
    h : ndarray (real part), full : ndarray
        h, and Π_8 det J over the 8 roots (±ζ), which is ≥ 0.

    Examples
    --------
    >>> h, full = h_function(150, 140, 170, *np.radians([40, 39, 45]))
    >>> bool(h < 0), bool(full > 0)
    (True, True)
    """
    a2, b2, c2, p, q, r = (v.reshape(-1) for v in _params(a, b, c, alpha, beta, gamma))
    lam, _ = _macaulay(a2, b2, c2, p, q, r)
    par = [v[:, None] for v in (a2, b2, c2, p, q, r)]
    lam = np.stack(_polish(lam[..., 0], lam[..., 1], lam[..., 2], *par)[:3], axis=-1)
    shape = np.broadcast(np.asarray(a), np.asarray(alpha), np.asarray(beta)).shape
    al, be, ga = (np.broadcast_to(v, shape).reshape(-1)[:, None] for v in (alpha, beta, gamma))
    dj = jacobian_det(lam, al, be, ga)
    h = np.prod(dj, axis=-1)
    full = np.prod(dj * jacobian_det(-lam, al, be, ga), axis=-1)
    return h.real.reshape(shape), full.real.reshape(shape)


def phi_jacobian_det(A, B, C):
    """J_φ of φ(P) = (cos²α, cos²β, cos²γ), eq. (2.2), and the corrected closed form of det J_φ.

    Bondyfalat 2000, §2.1.2 (a), corrected (spec §8 erratum 12): the bracket is
    <PB,AB><PC,BC><PA,CA> + <PB,CB><PC,AC><PA,BA> (the thesis prints a minus sign), and
    det J_φ = 8<PB,PC><PC,PA><PA,PB> · bracket · det[P−B; P−C; P−A] / (|PA|²|PB|²|PC|²)³.

    Returns
    -------
    jacobian, formula, bracket, volume : sympy objects in x, y, z (P = (x, y, z))
        The 3×3 Jacobian (its determinant is best evaluated at numbers), the closed form of its
        determinant, the circle bracket and det[P−B; P−C; P−A].

    Examples
    --------
    >>> jac, formula, bracket, volume = phi_jacobian_det((0, 0, 0), (4, 0, 0), (1, 3, 0))
    >>> sp.factor(bracket), volume
    (-144*(x**2 - 4*x + y**2 - 2*y), 12*z)
    >>> point = dict(zip(sp.symbols("x y z"), (0.3, -1.2, 0.7)))
    >>> round(float(jac.subs(point).det() / formula.subs(point)), 10)
    1.0
    """
    x, y, z = sp.symbols("x y z")
    P = sp.Matrix([x, y, z])
    A, B, C = (sp.Matrix(v) for v in (A, B, C))
    PA, PB, PC = A - P, B - P, C - P

    def dot(u, v):
        return (u.T * v)[0]

    phi = sp.Matrix(
        [
            dot(PB, PC) ** 2 / (dot(PB, PB) * dot(PC, PC)),
            dot(PC, PA) ** 2 / (dot(PC, PC) * dot(PA, PA)),
            dot(PA, PB) ** 2 / (dot(PA, PA) * dot(PB, PB)),
        ]
    )
    jac = phi.jacobian([x, y, z])
    bracket = sp.expand(
        dot(PB, B - A) * dot(PC, C - B) * dot(PA, A - C) + dot(PB, B - C) * dot(PC, C - A) * dot(PA, A - B)
    )
    volume = sp.expand(sp.Matrix([(P - B).T, (P - C).T, (P - A).T]).det())
    norms = (dot(PA, PA) * dot(PB, PB) * dot(PC, PC)) ** 3
    formula = 8 * dot(PB, PC) * dot(PC, PA) * dot(PA, PB) * bracket * volume / norms
    return jac, formula, bracket, volume


def complex_roots(a, b, c, alpha, beta, gamma):
    """All 8 complex roots of (2.1) from the Macaulay route: 4 eigen-solutions and their negatives.

    Bondyfalat 2000, Table 2.1 lists 4 of them (one per ± pair); the system is invariant under x ↦ −x.

    Returns
    -------
    ndarray, complex, shape ``batch + (8, 3)``: the 4 representatives (x_1 = principal √(x_1²)), then
    their negatives.

    Examples
    --------
    >>> roots = complex_roots(150, 140, 170, *np.radians([30, 30, 45]))
    >>> z = roots[np.argmax(np.abs(roots[:4, 0].imag))]
    >>> np.round(np.abs(z.imag), 4).tolist()
    [92.8856, 53.8465, 11.4718]
    """
    a2, b2, c2, p, q, r = _params(a, b, c, alpha, beta, gamma)
    shape = a2.shape
    flat = [v.reshape(-1) for v in (a2, b2, c2, p, q, r)]
    lam, _ = _macaulay(*flat)
    par = [v[:, None] for v in flat]
    lam = np.stack(_polish(lam[..., 0], lam[..., 1], lam[..., 2], *par)[:3], axis=-1)
    return np.concatenate([lam, -lam], axis=1).reshape(shape + (8, 3))


def count_grid(a, b, c, gamma, alphas, betas, *, method="fast"):
    """Real positive solution counts on the grid alphas × betas (radians), shape (len(betas), len(alphas)).

    The régionnement of Bondyfalat 2000, §2.1.2 and Fig. 2.2.

    Examples
    --------
    >>> count_grid(150, 140, 170, np.radians(45), np.radians([30, 40]), np.radians([30, 39])).tolist()
    [[2, 2], [2, 4]]
    """
    al, be = np.meshgrid(np.asarray(alphas, dtype=float), np.asarray(betas, dtype=float))
    return solution_count(a, b, c, al, be, gamma, method=method)


def change_points(counts):
    """Grid points whose count differs from the left or lower neighbour (how Fig. 2.2 is drawn).

    Examples
    --------
    >>> change_points([[2, 2, 1], [2, 4, 1]]).astype(int).tolist()
    [[0, 0, 1], [0, 1, 1]]
    """
    counts = np.asarray(counts)
    change = np.zeros(counts.shape, dtype=bool)
    change[:, 1:] |= counts[:, 1:] != counts[:, :-1]
    change[1:, :] |= counts[1:, :] != counts[:-1, :]
    return change


def island_vertices(a, b, c, gamma, window=(30.0, 50.0, 28.0, 48.0), step=0.5):
    """Vertices (degrees) of the 4-solution island of the régionnement: its grid points of smallest α,
    largest β and largest α (spec §3.3 (b): ≈ (35.0, 32.5), (38.5, 44.0), (46.5, 36.0) on a 1° grid).

    The island is a curvilinear triangle with thin cusps, so its extreme grid points move outwards as the
    grid is refined (at step 0.05°: ≈ (34.6, 32.0), (38.6, 45.7), (48.1, 35.7)).

    Examples
    --------
    >>> island_vertices(150, 140, 170, np.radians(45)).tolist()
    [[35.25, 32.75], [38.75, 44.75], [47.25, 35.75]]
    """
    alphas = np.arange(window[0], window[1], step) + step / 2
    betas = np.arange(window[2], window[3], step) + step / 2
    counts = count_grid(a, b, c, gamma, np.radians(alphas), np.radians(betas))
    bi, ai = np.nonzero(counts == 4)
    pts = np.stack([alphas[ai], betas[bi]], axis=-1)
    return np.array([pts[np.argmin(pts[:, 0])], pts[np.argmax(pts[:, 1])], pts[np.argmax(pts[:, 0])]])
