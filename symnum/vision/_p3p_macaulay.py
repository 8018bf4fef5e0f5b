"""P3P by the thesis's route: the symbolic multiplication matrix M_{f0} of (2.1), compiled once, and its
eigenvectors for a batch (Bondyfalat 2000, §2.1, Prop. 3, Algs. 1 and 2).
"""

import functools

import numpy as np
import sympy as sp

from symnum import kernels, polys

EVEN = [0, 4, 5, 6]  # basis positions of 1, x2x3, x1x3, x1x2 (Macaulay E_0 order)
ODD = [1, 2, 3, 7]  # x3, x2, x1, x1x2x3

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
