"""Kruppa self-calibration: two quadrics per camera pair, three views, K33 = 1 (Bondyfalat 2000, §2.2).

For cameras with the same intrinsics, F K Fᵀ − k [e']_×ᵀ K [e']_× = 0 (eq. (2.13)) with K = A Aᵀ. Since
M e' = 0 for every K, k (2.14), the relation J v = 0 on v = (M11, M22, M33, M12, M13, M23) leaves three
coefficients; their 2×2 minors in (a_s, b_s) (M_s = a_s(K) − k b_s(K)) eliminate k and give two quadratic
forms in K per pair (spec §6.1). Three pairs give 6 quadrics in (K11, K22, K12, K13, K23) once K33 = 1: an
over-determined system solved by the null vector of its degree-6 Macaulay matrix (§1.4, spec §2.8 step 4),
after the coefficient balancing of §6.5, or by local least squares (Table 2.3).
"""

import itertools
from dataclasses import dataclass

import numpy as np
import sympy as sp

from symnum import polys

from .camera import intrinsics_from_K
from .epipolar import epipoles, normalize_f, skew

__all__ = [
    "UNKNOWNS",
    "KruppaSystem",
    "pair_quadrics",
    "three_view_system",
    "balance",
    "solve_macaulay",
    "solve_local",
    "calibrate",
    "refine",
    "starts",
]

# Order of the 6 entries of a symmetric 3×3 matrix (v of §6.1) and of the affine unknowns (Table 2.3).
PAIRS = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]
UNKNOWNS = ("K11", "K22", "K12", "K13", "K23")
_AFFINE = [0, 1, 3, 4, 5]  # positions of the unknowns in (K11, K22, K33, K12, K13, K23); K33 = 1


def _linear_map(G):
    """L (6×6) with v(G K Gᵀ) = L k for symmetric K = k in the PAIRS order."""
    L = np.zeros((6, 6))
    for m, (i, j) in enumerate(PAIRS):
        E = np.zeros((3, 3))
        E[i, j] = E[j, i] = 1.0
        M = G @ E @ G.T
        L[:, m] = [M[a, b] for a, b in PAIRS]
    return L


def pair_quadrics(F):
    """The two Kruppa quadrics of one camera pair, as symmetric 6×6 forms on (K11, K22, K33, K12, K13, K23).

    Bondyfalat 2000, eqs. (2.13)–(2.14), spec §6.1: J is built from e' (Fᵀ e' = 0); its 3×3 minor of
    largest |det| fixes the eliminated coefficients; the other three M_s = a_s − k b_s give
    E_1 = a_1 b_2 − a_2 b_1 and E_2 = a_1 b_3 − a_3 b_1.

    Returns
    -------
    Q : ndarray (2, 6, 6)
    kept : tuple of int
        Indices (in v) of the three coefficients kept.

    Examples
    --------
    >>> from symnum.vision import camera, epipolar
    >>> P, A, _ = camera.synthetic_views(2)
    >>> Q, kept = pair_quadrics(epipolar.fundamental_from_projections(P[0], P[1]))
    >>> K = A @ A.T
    >>> k = np.array([K[i, j] for i, j in PAIRS])
    >>> bool(np.abs(np.einsum("i,nij,j->n", k, Q, k)).max() < 1e-12 * np.abs(Q).max() * (k @ k))
    True
    """
    F = normalize_f(F)
    _, e2 = epipoles(F)
    a_map, b_map = _linear_map(F), _linear_map(skew(e2).T)
    e1, e2_, e3 = e2
    J = np.array([[e1, 0, 0, e2_, e3, 0], [0, e2_, 0, e1, 0, e3], [0, 0, e3, 0, e1, e2_]])
    best = max(itertools.combinations(range(6), 3), key=lambda c: abs(np.linalg.det(J[:, c])))
    kept = tuple(s for s in range(6) if s not in best)
    s1, s2, s3 = kept
    Q = np.array([_minor(a_map, b_map, s1, s2), _minor(a_map, b_map, s1, s3)])
    return Q, kept


def _minor(a_map, b_map, s, t):
    q = np.outer(a_map[s], b_map[t]) - np.outer(a_map[t], b_map[s])
    return (q + q.T) / 2


@dataclass
class KruppaSystem:
    """Affine Kruppa system: equation i is yᵀ... = kᵀ Q_i k with k = (y1, y2, 1, y3, y4, y5), K33 = 1.

    Attributes
    ----------
    Q : ndarray (m, 6, 6)
        Quadratic forms on (K11, K22, K33, K12, K13, K23).
    eq_scale : ndarray (m,)
        Equation scaling 10^p_i (§6.5), applied to the values.
    var_scale : ndarray (5,)
        Variable scaling: K_j = 10^q_j y_j (§6.5).

    Examples
    --------
    >>> s = KruppaSystem(np.eye(6)[None])  # K11² + K22² + 1 + ... as one equation
    >>> s.values([1.0, 2.0, 0.0, 0.0, 0.0]).tolist()
    [6.0]
    """

    Q: np.ndarray
    eq_scale: np.ndarray = None
    var_scale: np.ndarray = None

    def __post_init__(self):
        m = len(self.Q)
        self.eq_scale = np.ones(m) if self.eq_scale is None else np.asarray(self.eq_scale, dtype=float)
        self.var_scale = np.ones(5) if self.var_scale is None else np.asarray(self.var_scale, dtype=float)

    def _k(self, y):
        y = np.asarray(y, dtype=float) * self.var_scale
        k = np.insert(y, 2, 1.0, axis=-1)
        return k

    def values(self, y):
        """The m equation values at the (scaled) unknowns y, batched over leading axes."""
        k = self._k(y)
        return self.eq_scale * np.einsum("...i,nij,...j->...n", k, self.Q, k)

    def jacobian(self, y):
        k = self._k(y)
        g = 2 * np.einsum("nij,...j->...ni", self.Q, k)[..., _AFFINE]
        return self.eq_scale[:, None] * g * self.var_scale

    def terms(self):
        """Each equation as a term dict {exponent (5-tuple): coefficient} in the scaled unknowns."""
        out = []
        for n, Q in enumerate(self.Q):
            t = {}
            for i, j in itertools.product(range(6), repeat=2):
                e = [0] * 5
                c = Q[i, j] * self.eq_scale[n]
                for idx in (i, j):
                    if idx != 2:
                        pos = _AFFINE.index(idx)
                        e[pos] += 1
                        c *= self.var_scale[pos]
                t[tuple(e)] = t.get(tuple(e), 0.0) + c
            out.append({e: c for e, c in t.items() if c != 0})
        return out

    def coefficients(self):
        """All non-zero coefficients (the data of Figs 2.6/2.7)."""
        return np.array([c for t in self.terms() for c in t.values()])

    def to_K(self, y):
        """(K11, K22, K12, K13, K23) in the original unknowns."""
        return np.asarray(y, dtype=float) * self.var_scale


def three_view_system(F12, F13, F23):
    """The 6 Kruppa quadrics of three views (§2.2.2, "trois caméras"), each normalised to a largest
    coefficient of 1.

    Examples
    --------
    >>> from symnum.vision import camera, epipolar
    >>> P, A, _ = camera.synthetic_views(3)
    >>> Fs = [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in ((0, 1), (0, 2), (1, 2))]
    >>> system = three_view_system(*Fs)
    >>> K = A @ A.T / (A @ A.T)[2, 2]
    >>> truth = [K[0, 0], K[1, 1], K[0, 1], K[0, 2], K[1, 2]]
    >>> bool(np.abs(system.values(truth)).max() < 1e-9)
    True
    """
    Q = np.concatenate([pair_quadrics(F)[0] for F in (F12, F13, F23)])
    system = KruppaSystem(Q)
    biggest = np.array([max(abs(c) for c in t.values()) for t in system.terms()])
    return KruppaSystem(Q / biggest[:, None, None])


def balance(system, integer=True):
    """Coefficient balancing of §6.5: least squares on log10 |c| for equation and variable scalings.

    Minimises Σ_{(i,α)} (log10 |c_{i,α}| + p_i + Σ_j α_j q_j)² over p ∈ R^m, q ∈ R^5 (spec §6.5 [R]);
    `integer` rounds p, q to integers (exact powers of 10).

    Returns
    -------
    KruppaSystem
        The same system in the scaled unknowns y_j = K_j / 10^{q_j}, equations multiplied by 10^{p_i}.

    Examples
    --------
    >>> from symnum.vision import camera, epipolar
    >>> P, A, _ = camera.synthetic_views(3)
    >>> Fs = [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in ((0, 1), (0, 2), (1, 2))]
    >>> raw = three_view_system(*Fs)
    >>> spread = lambda s: np.ptp(np.log10(np.abs(s.coefficients())))
    >>> bool(spread(raw) > 12 and spread(balance(raw)) < 5)
    True
    """
    terms = system.terms()
    m = len(terms)
    rows, rhs = [], []
    for i, t in enumerate(terms):
        for e, c in t.items():
            row = np.zeros(m + 5)
            row[i] = 1.0
            row[m:] = e
            rows.append(row)
            rhs.append(-np.log10(abs(c)))
    sol = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)[0]
    if integer:
        sol = np.round(sol)
    return KruppaSystem(system.Q, system.eq_scale * 10.0 ** sol[:m], system.var_scale * 10.0 ** sol[m:])


@dataclass
class MacaulaySolution:
    """Root of the over-determined system from the Macaulay null vector.

    Attributes
    ----------
    K : ndarray (5,)
        (K11, K22, K12, K13, K23) in the original unknowns.
    null_dim : int
        Numerical dimension of the left null space (1 for exact data, spec §9.2 check 9).
    singular_values : ndarray
        The smallest singular values of the Macaulay matrix, ascending.
    size : tuple
        Shape of the Macaulay matrix (462 × 756 at ν = 6).
    residual : float
        Sum of squares of the equations at the root (Table 2.4 column r).
    """

    K: np.ndarray
    null_dim: int
    singular_values: np.ndarray
    size: tuple
    residual: float


def solve_macaulay(system, nu=6):
    """Solve the over-determined system by the left null vector of its degree-ν Macaulay matrix.

    Bondyfalat 2000, §1.4 (Prop. 9) and spec §2.8 step 4: for a unique root the quotient in degree ν is
    one-dimensional and the null vector of the transposed matrix of multiples is the evaluation vector
    (1, y_1, …, y^α, …); y is read on the degree-1 monomials. Use a balanced system (:func:`balance`).

    Examples
    --------
    >>> from symnum.vision import camera, epipolar
    >>> P, A, _ = camera.synthetic_views(3)
    >>> Fs = [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in ((0, 1), (0, 2), (1, 2))]
    >>> sol = solve_macaulay(balance(three_view_system(*Fs)))
    >>> sol.size, sol.null_dim
    ((462, 756), 1)
    """
    gens = sp.symbols("y1:6")
    mat, rows, _ = polys.multiples_matrix(system.terms(), gens, nu)
    mat = np.asarray(mat, dtype=float)
    mat = mat / np.linalg.norm(mat, axis=0)
    # wᵀ S = 0 ⇔ R w = 0 for Sᵀ = Q R: the SVD of the square R is cheaper than that of S
    r = np.linalg.qr(mat.T, mode="r")
    _, s, vh = np.linalg.svd(r)
    small = s[::-1]
    # Numerical corank: the largest gap between consecutive singular values, over the whole spectrum (a
    # window of the 12 smallest could not see a corank of 12 or more: 16 roots read as null_dim = 1).
    head = small / s[0]
    null_dim = int(np.argmax(head[1:] / np.maximum(head[:-1], 1e-300))) + 1
    w = vh[-1]
    index = {e: k for k, e in enumerate(rows)}
    one = w[index[(0,) * 5]]
    with np.errstate(divide="ignore", invalid="ignore"):  # one = 0: a root at infinity, K not finite
        y = np.array([w[index[tuple(int(j == i) for j in range(5))]] for i in range(5)]) / one
    res = float(np.sum(system.values(y) ** 2))
    return MacaulaySolution(system.to_K(y), null_dim, small[:8], mat.shape, res)


def solve_local(system, start, method="lm"):
    """Local least squares on the equations from `start` (K11, K22, K12, K13, K23): the Table 2.3
    analogue (the thesis used an unnamed MATLAB routine).

    Parameters
    ----------
    method : {"lm", "trf", "bfgs"}
        ``scipy.optimize.least_squares`` (Levenberg–Marquardt or trust region, tight tolerances), or
        ``scipy.optimize.minimize`` (BFGS with its default tolerances) on the sum of squares, the closest
        stand-in for a general-purpose optimiser.

    Returns
    -------
    K : ndarray (5,), sumsq : float (of the equations of `system` at K)

    Examples
    --------
    >>> from symnum.vision import camera, epipolar
    >>> P, _, _ = camera.synthetic_views(3)
    >>> Fs = [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in ((0, 1), (0, 2), (1, 2))]
    >>> K, sumsq = solve_local(three_view_system(*Fs), [0, 0, 0, 0, 0], method="bfgs")
    >>> bool(camera.intrinsics_from_K(K).mask)  # Table 2.3, first row: no camera from (0, …, 0)
    False
    """
    from scipy.optimize import least_squares, minimize

    y0 = np.asarray(start, dtype=float) / system.var_scale
    if method == "bfgs":

        def cost(y):
            f = system.values(y)
            return float(f @ f), 2 * system.jacobian(y).T @ f

        y = minimize(cost, y0, jac=True, method="BFGS").x
    else:
        tight = {"xtol": 1e-15, "ftol": 1e-15, "gtol": 1e-15, "max_nfev": 2000}
        y = least_squares(system.values, y0, jac=system.jacobian, method=method, **tight).x
    f = system.values(y)
    return system.to_K(y), float(f @ f)


# Weights making the Euclidean norm of v (PAIRS order) the Frobenius norm of the symmetric matrix.
_FROBENIUS = np.array([1.0, 1.0, 1.0, np.sqrt(2), np.sqrt(2), np.sqrt(2)])
# Multi-start of calibrate: the Macaulay root, then either square-pixel cameras at the image centre with
# focal lengths FOCAL_FACTORS × the image width (given the image size), or the root with α_u, α_v scaled
# by START_FACTORS and zero skew. A solution with aspect ratio beyond ASPECT (K near rank 2) is
# degenerate, never chosen.
FOCAL_FACTORS = (0.5, 1.0, 2.0, 4.0, 8.0)
START_FACTORS = (0.5, 1.0, 2.0)
ASPECT = 1e3


def _k6_from_a(x):
    """(K11, K22, K33, K12, K13, K23) of K = A Aᵀ and its Jacobian (6×5), A = [[a, s, u], [0, b, v],
    [0, 0, 1]] with x = (a, s, u, b, v): positive definite for any a, b ≠ 0 (K33 = 1)."""
    a, s, u, b, v = x
    k6 = np.array([a * a + s * s + u * u, b * b + v * v, 1.0, s * b + u * v, u, v])
    jac = np.array(
        [
            [2 * a, 2 * s, 2 * u, 0, 0],
            [0, 0, 0, 2 * b, 2 * v],
            [0, 0, 0, 0, 0],
            [0, b, v, s, u],
            [0, 0, 1, 0, 0],
            [0, 0, 0, 0, 1],
        ]
    )
    return k6, jac


def _a_from_k(k):
    """x = (a, s, u, b, v) of the upper-triangular A with A Aᵀ = K (K33 = 1), K given as (K11, K22,
    K12, K13, K23); a non-positive-definite K is moved onto the cone (a², b² clipped at 1e-6 of K11,
    K22)."""
    k11, k22, k12, u, v = np.asarray(k, dtype=float)
    b = np.sqrt(max(k22 - v * v, 1e-6 * abs(k22)))
    s = (k12 - u * v) / b
    a = np.sqrt(max(k11 - u * u - s * s, 1e-6 * abs(k11)))
    return np.array([a, s, u, b, v])


def _pair_maps(F):
    """(L1, L2) with v(F K Fᵀ) = L1 k6 and v([e']×ᵀ K [e']×) = L2 k6 (eq. (2.13))."""
    F = normalize_f(F)
    _, e2 = epipoles(F)
    return _linear_map(F), _linear_map(skew(e2).T)


def _scale_free_residuals(maps, x):
    """Kruppa's equations (2.13) in scale-free form, and their Jacobian in x = (a, s, u, b, v).

    For each pair, F K Fᵀ / ‖F K Fᵀ‖ − [e']×ᵀ K [e']× / ‖[e']×ᵀ K [e']×‖ (Frobenius norms; both are
    positive semi-definite for a positive definite K, so k of (2.13) is positive): 6 entries per pair,
    each pair weighing the same whatever the scale of F, unlike the quadrics of :func:`pair_quadrics`.

    Parameters
    ----------
    maps : list of (L1, L2) pairs, see :func:`_pair_maps`
    x : array_like (5,)

    Returns
    -------
    r : ndarray (6·pairs,), J : ndarray (6·pairs, 5)

    Examples
    --------
    >>> from symnum.vision import camera, epipolar
    >>> P, A, _ = camera.synthetic_views(3)
    >>> maps = [_pair_maps(epipolar.fundamental_from_projections(P[i], P[j])) for i, j in ((0, 1), (0, 2))]
    >>> K = A @ A.T / (A @ A.T)[2, 2]
    >>> r, J = _scale_free_residuals(maps, _a_from_k([K[0, 0], K[1, 1], K[0, 1], K[0, 2], K[1, 2]]))
    >>> bool(np.abs(r).max() < 1e-9), J.shape
    (True, (12, 5))
    """
    k6, dk = _k6_from_a(x)
    res, jac = [], []
    for maps_pair in maps:
        unit = []
        for L in maps_pair:
            m = _FROBENIUS * (L @ k6)
            dm = _FROBENIUS[:, None] * (L @ dk)
            norm = np.linalg.norm(m)
            m = m / norm
            unit.append((m, (dm - np.outer(m, m @ dm)) / norm))
        res.append(unit[0][0] - unit[1][0])
        jac.append(unit[0][1] - unit[1][1])
    return np.concatenate(res), np.concatenate(jac)


def refine(F12, F13, F23, starts):
    """Least squares on :func:`_scale_free_residuals` over positive definite K = A Aᵀ, from each start;
    the solution of smallest residual among the non-degenerate ones.

    Parameters
    ----------
    starts : iterable of (K11, K22, K12, K13, K23)
        Moved onto the positive definite cone first (:func:`_a_from_k`).

    Returns
    -------
    K : ndarray (5,) (NaN if every start ends degenerate), sumsq : float

    Examples
    --------
    >>> from symnum.vision import camera, epipolar
    >>> P, A, _ = camera.synthetic_views(3)
    >>> Fs = [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in ((0, 1), (0, 2), (1, 2))]
    >>> K, sumsq = refine(*Fs, [[1.5e6, 3e6, 0.0, 250.0, 250.0]])
    >>> round(float(camera.intrinsics_from_K(K).alpha_u), 4), sumsq < 1e-20
    (1345.7805, True)
    """
    from scipy.optimize import least_squares

    maps = [_pair_maps(F) for F in (F12, F13, F23)]
    best, best_cost = np.full(5, np.nan), np.inf
    for start in starts:
        x0 = _a_from_k(start)
        scale = np.maximum(np.abs(x0), 1.0)  # unknowns of order 1 for the optimiser

        def fun(z, scale=scale):
            return _scale_free_residuals(maps, z * scale)[0]

        def jac(z, scale=scale):
            return _scale_free_residuals(maps, z * scale)[1] * scale

        fit = least_squares(fun, x0 / scale, jac=jac, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15)
        a, _, _, b, _ = x = fit.x * scale
        cost = float(fit.fun @ fit.fun)
        degenerate = not np.all(np.isfinite(x)) or min(abs(a), abs(b)) * ASPECT < max(abs(a), abs(b))
        if not degenerate and cost < best_cost:
            k6, _ = _k6_from_a(x)
            best, best_cost = k6[_AFFINE], cost
    return best, best_cost


def starts(K, image_size=None):
    """Starts for :func:`refine`: the root K (K11, K22, K12, K13, K23), then square-pixel cameras at the
    centre of an image of `image_size` = (width, height) with α = FOCAL_FACTORS × width, or without an
    image size the root with α_u, α_v scaled by START_FACTORS and zero skew.

    Examples
    --------
    >>> [k.round(1).tolist() for k in starts([1e6, 2e6, 0.0, 250.0, 250.0], (512, 512))[:2]]
    [[1000000.0, 2000000.0, 0.0, 250.0, 250.0], [131072.0, 131072.0, 65536.0, 256.0, 256.0]]
    """
    out = [np.asarray(K, dtype=float)]
    if image_size is not None:
        w, h = image_size
        for f in FOCAL_FACTORS:
            k6, _ = _k6_from_a([f * w, 0.0, w / 2, f * w, h / 2])
            out.append(k6[_AFFINE])
        return out
    a, _, u, b, v = _a_from_k(K)
    for fa, fb in itertools.product(START_FACTORS, repeat=2):
        k6, _ = _k6_from_a([a * fa, 0.0, u, b * fb, v])
        out.append(k6[_AFFINE])
    return out


def calibrate(F12, F13, F23, *, refine=True, image_size=None):
    """Intrinsics from three fundamental matrices: Kruppa system, balancing, Macaulay null vector, then
    (`refine`) a multi-start least-squares refinement over positive definite K.

    The refinement (:func:`refine`) minimises the scale-free Kruppa residuals of
    :func:`_scale_free_residuals` in K = A Aᵀ (A upper triangular: positive definite by construction) from
    the null-vector root moved onto the positive definite cone and from the :func:`starts` (cameras at
    the image centre when `image_size` is given, else the root's neighbours), and keeps the smallest
    residual among non-degenerate solutions. Under pixel noise the image-centre starts find the local
    minimum next to the true K (the best any solver of these equations can return) where the root's
    neighbours often miss it.

    Parameters
    ----------
    image_size : (width, height), optional

    Returns
    -------
    intrinsics : :class:`symnum.vision.Intrinsics`
        `valid` is False (and the values NaN) when K is complex or not positive definite.
    solution : MacaulaySolution

    Examples
    --------
    >>> from symnum.vision import camera, epipolar
    >>> P, _, _ = camera.synthetic_views(3)
    >>> Fs = [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in ((0, 1), (0, 2), (1, 2))]
    >>> cam, _ = calibrate(*Fs)
    >>> round(float(cam.alpha_u), 4), round(float(cam.v0), 4)
    (1345.7805, 201.1541)
    """
    system = balance(three_view_system(F12, F13, F23))
    sol = solve_macaulay(system)
    K = sol.K
    if refine:
        start = K if np.all(np.isfinite(K)) else np.array([1.0, 1.0, 0.0, 0.0, 0.0])
        K, _ = _refine(F12, F13, F23, starts(start, image_size))
    return intrinsics_from_K(K), sol


_refine = refine  # calibrate's keyword `refine` shadows the function
