"""P3P by the thesis's route: the symbolic multiplication matrix M_{f0} of (2.1), compiled once, and its
eigenvectors for a batch (Bondyfalat 2000, §2.1, Prop. 3, Algs. 1 and 2).
"""

import functools

import numpy as np
import sympy as sp

from symnum import kernels, polys

EVEN = [0, 4, 5, 6]  # basis positions of 1, x2x3, x1x3, x1x2 (Macaulay E_0 order)
ODD = [1, 2, 3, 7]  # x3, x2, x1, x1x2x3
# |x_1|² at most this fraction of |x2x3| on one root: the roots are read without dividing by x_1
X1_SQUARED_ZERO = 1e-8
X1_SQUARED_NOISE = 1e4 * np.finfo(float).eps  # |x_1|² at most this fraction of the largest |x_1|²: noise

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


def _in_squares(matrix):
    """A matrix in (p, q, r, a, b, c) as a kernel in (p, q, r, a², b², c²): (2.1) reads the squares only."""
    p, q, r, a, b, c = polys.systems.P3P_PARAMS
    a2, b2, c2 = sp.symbols("a2 b2 c2")
    t = matrix.subs({a: sp.sqrt(a2), b: sp.sqrt(b2), c: sp.sqrt(c2)})
    return kernels.compile(t.applyfunc(sp.expand), [p, q, r, a2, b2, c2])


@functools.lru_cache(maxsize=2)
def _even_kernel(form):
    """Kernel of (M_{f0}ᵀ)² restricted to the even monomials, in (p, q, r, a², b², c²), f_0 = form·x."""
    mt = multiplication_matrix(form)[0].T
    return _in_squares(mt[EVEN, ODD] * mt[ODD, EVEN])


@functools.lru_cache(maxsize=2)
def _odd_kernel(form):
    """Kernel of the block (M_{f0}ᵀ)[ODD, EVEN]: it maps an even eigenvector w = (1, x2x3, x1x3, x1x2) of
    (M_{f0}ᵀ)² to f_0(ζ)·(x3, x2, x1, x1x2x3), since M_{f0}ᵀ v(ζ) = f_0(ζ) v(ζ) (Alg. 1) and f_0 is odd."""
    mt = multiplication_matrix(form)[0].T
    return _in_squares(mt[ODD, EVEN])


# ---------------------------------------------------------------------------------------------------
# Numeric many times: the two solvers on flat batches of (a², b², c², p, q, r)


def _macaulay(a2, b2, c2, p, q, r):
    """Roots from the eigenvectors of (M_{f0}ᵀ)² on the even monomials (Alg. 1 on M_{f0}²).

    f_0 = x_1 as in the thesis; where two eigenvalues x_1² nearly coincide (their eigenvectors would mix,
    e.g. α = β = γ = 90°) the instance is solved again with the generic odd form f_0 = FORM·x.
    An eigenvector normalised on the monomial 1 reads w = (1, x2x3, x1x3, x1x2), so
    x1 = √(x1x2 · x1x3 / x2x3), x2 = x1x2 / x1, x3 = x1x3 / x1 (the representative with Re x1 ≥ 0).
    Where a root has x_1 ≈ 0 (the camera on A) that division fails: the instance is solved with A and B,
    or A and C, swapped (:func:`_camera_on_a`).
    """
    lam, ok, w, v = _eigen_route(_even_kernel((1, 0, 0)), a2, b2, c2, p, q, r, x1_from_eigenvalue=True)
    close = _close(w)
    if close.any():
        sub = [u[close] for u in (a2, b2, c2, p, q, r)]
        lam2, ok2, _, _ = _eigen_route(_even_kernel(FORM), *sub, x1_from_eigenvalue=False)
        lam[close], ok[close] = lam2, ok2
    nearness = _x1_nearness(w, v[:, 1])
    # or x_1² at the eigenproblem's rounding level: a far root (nearly coplanar rays) blurs a zero x_1²
    # beyond X1_SQUARED_ZERO |x2x3|, and x_1 then reads as noise
    noise = (np.abs(w) <= X1_SQUARED_NOISE * np.abs(w).max(axis=1, keepdims=True)).any(axis=1)
    on_a = (nearness <= X1_SQUARED_ZERO) | noise
    if on_a.any():
        sub = [u[on_a] for u in (a2, b2, c2, p, q, r)]
        lam[on_a], ok[on_a] = _camera_on_a(lam[on_a], ok[on_a], nearness[on_a], *sub)
    return lam, ok


def _close(w):
    """Instances (N,) with two eigenvalues (N, 4) equal to 1e-7 relative: their eigenvectors may mix."""
    close = np.zeros(len(w), dtype=bool)
    for i, j in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)):
        close |= np.abs(w[:, i] - w[:, j]) <= 1e-7 * (np.abs(w[:, i]) + np.abs(w[:, j]))
    return close


# (2.1) is (2.1) again with two vertices swapped: A ↔ B is x1 ↔ x2, a ↔ b, q ↔ r; A ↔ C is x1 ↔ x3, a ↔ c,
# p ↔ r. Per swap: the order of (a², b², c², p, q, r) given to the route, and of its roots' coordinates.
SWAPS = (((1, 0, 2, 3, 5, 4), [1, 0, 2]), ((2, 1, 0, 5, 4, 3), [2, 1, 0]))


def _x1_nearness(w, x23):
    """min over the roots of |x_1²| / |x2x3| (N,): x_1² the eigenvalue w (f_0 = x_1), x2x3 its
    eigenvector's coordinate, so x_1 ≈ 0 is measured on the scale of that root itself (neither the sides
    nor a far root of nearly coplanar rays set it). NaN where no root tells (a masked instance: w = 0 on
    the eigenvector of 1, x2x3 = 0)."""
    with np.errstate(all="ignore"):
        return np.fmin.reduce(np.abs(w) / np.abs(x23), axis=1)


def _camera_on_a(lam, ok, nearness, a2, b2, c2, p, q, r):
    """The roots of instances where one has x_1 ≈ 0, the camera near A (α the triangle's angle at A, spec
    §3.3 [C]; the root (0, c, b)). Its even eigenvector (1, x2x3, 0, 0) gives x2x3 alone and
    x2 = x1x2 / x1 is 0/0 (the root was lost, or NaN). With two vertices swapped (:data:`SWAPS`) the route's
    f_0 = x_1 is another distance: each instance takes the order whose first coordinate is farthest from 0
    (:func:`_x1_nearness`; `nearness`, `lam`, `ok`: the given order's, kept where it is the best), so the
    route does not divide by a coordinate near 0. Where the chosen order has a repeated eigenvalue, the odd
    block of f_0 = FORM·x is read instead (:func:`_odd_readout`). The representatives are then set to
    x_1 = principal √(x_1²), as elsewhere."""
    params = (a2, b2, c2, p, q, r)
    best = nearness
    lam, ok = lam.copy(), ok.copy()
    for order, coords in SWAPS:
        swapped = (params[k] for k in order)
        lam_s, ok_s, w_s, v_s = _eigen_route(_even_kernel((1, 0, 0)), *swapped, x1_from_eigenvalue=True)
        nearness = _x1_nearness(w_s, v_s[:, 1])
        better = nearness > best
        best = np.where(better, nearness, best)
        lam[better], ok[better] = _principal(lam_s[better][..., coords]), ok_s[better]
        close = better & _close(w_s)
        if close.any():
            odd = _odd_kernel(FORM)
            sub = (v[close] for v in params)
            lam_f, ok[close], _, _ = _eigen_route(_even_kernel(FORM), *sub, x1_from_eigenvalue=False, odd=odd)
            lam[close] = _principal(lam_f)
    return lam, ok


def _principal(lam):
    """The root or its negative (N, 4, 3), whichever has x_1 = principal √(x_1²) (ties: as given)."""
    x1 = lam[..., 0]
    root = np.sqrt(x1 * x1)
    return np.where((np.abs(x1 + root) < np.abs(x1 - root))[..., None], -lam, lam)


def _eigen_route(kernel, a2, b2, c2, p, q, r, x1_from_eigenvalue, odd=None):
    with np.errstate(all="ignore"):  # coplanar rays: the kernel's denominator is 0, rows masked below
        t = kernel(p, q, r, a2, b2, c2)
        if odd is not None:
            t_odd = odd(p, q, r, a2, b2, c2)
    good = np.isfinite(t).all(axis=(-2, -1))
    if odd is not None:
        good &= np.isfinite(t_odd).all(axis=(-2, -1))
    t = np.where(good[:, None, None], t, 0.0)
    w, v = np.linalg.eig(t)
    # complex always: eig returns real arrays when every eigenvalue of the batch is real, and complex
    # division of real values is not real division to the last bit, so an instance would depend on its batch
    w, v = w.astype(complex), v.astype(complex)
    with np.errstate(all="ignore"):
        v = v / v[:, 0:1, :]  # normalise on the monomial 1
        if odd is not None:
            lam = _odd_readout(np.where(good[:, None, None], t_odd, 0.0), v, w)
        else:
            x23, x13, x12 = v[:, 1], v[:, 2], v[:, 3]
            # with f_0 = x_1 the eigenvalue is x_1² itself, more accurate than the ratio of coordinates
            x1 = np.sqrt(w.astype(complex) if x1_from_eigenvalue else x12 * x13 / x23)
            lam = np.stack([x1, x12 / x1, x13 / x1], axis=-1)  # (N, 4, 3)
        # loose: a real root blurred by an ill-conditioned eigenproblem is recovered by the polish, and
        # the residual check after it rejects whatever is not a root
        real = np.abs(lam.imag).max(axis=-1) <= 1e-2 * np.abs(lam).max(axis=-1)
    return lam, good[:, None] & real, w, v


def _odd_readout(t_odd, v, w):
    """(x1, x2, x3) (N, 4, 3) from the even eigenvectors v (N, 4, 4), normalised on 1, and the eigenvalues
    w = f_0(ζ)² of (M_{f0}ᵀ)²: the odd coordinates (x3, x2, x1, x1x2x3) = (M_{f0}ᵀ)[ODD, EVEN] v / f_0(ζ),
    f_0(ζ) = √w, so the root or its negative."""
    odd = np.einsum("nij,njk->nik", t_odd, v) / np.sqrt(w.astype(complex))[:, None, :]
    return np.stack([odd[:, 2], odd[:, 1], odd[:, 0]], axis=-1)  # (N, 4, 3), ζ or −ζ
