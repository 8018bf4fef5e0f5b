"""Epipolar geometry: the fundamental matrix from cameras or from matches, and the epipoles.

Bondyfalat 2000, Part I ch. 2 §2.2.1–2.2.2: m'ᵀ F m = 0 for corresponding points (2.11), F e = 0 and
Fᵀ e' = 0. Three estimators of Table 2.2: "Svd" (normalised 8-point linear least squares, then the rank-2
projection), "Bezout" (the minimal route — 7 matches plus det F = 0, a cubic solved by the Bézoutian —
a reconstruction, spec §5 [R]) and "Optim" (symmetric epipolar distance minimised over rank-2 matrices with
``scipy.optimize.least_squares``). F is normalised to F33 = 1 as in the thesis.
"""

import numpy as np
import sympy as sp

from symnum import polys
from symnum.vision.camera import hartley_normaliser

__all__ = [
    "skew",
    "fundamental_from_projections",
    "normalize_f",
    "epipoles",
    "epipolar_distances",
    "eight_point",
    "seven_point",
    "bezout",
    "optimal",
    "estimate",
    "METHODS",
]

METHODS = ("Svd", "Bezout", "Optim")


def skew(v):
    """[v]_×, with [v]_× w = v × w: batched over leading axes for numbers, a SymPy matrix for a symbolic v.

    Examples
    --------
    >>> skew([1.0, 2.0, 3.0]) @ [4.0, 5.0, 6.0]
    array([-3.,  6., -3.])
    >>> a, b, c = sp.symbols("a b c")
    >>> skew(sp.Matrix([a, b, c])) * sp.Matrix([a, b, c])
    Matrix([
    [0],
    [0],
    [0]])
    """
    if isinstance(v, sp.MatrixBase) or (
        isinstance(v, (list, tuple)) and any(isinstance(c, sp.Basic) for c in v)
    ):
        x, y, w = v[0], v[1], v[2]
        return sp.Matrix([[0, -w, y], [w, 0, -x], [-y, x, 0]])
    v = np.asarray(v, dtype=float)
    z = np.zeros(v.shape[:-1])
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([np.stack([z, -w, y], -1), np.stack([w, z, -x], -1), np.stack([-y, x, z], -1)], -2)


def normalize_f(F):
    """F / F33 (the thesis's normalisation, Table 2.2).

    Examples
    --------
    >>> normalize_f(np.full((3, 3), 2.0))[2, 2]
    np.float64(1.0)
    """
    F = np.asarray(F, dtype=float)
    return F / F[..., 2:3, 2:3]


def fundamental_from_projections(P1, P2):
    """F with x2ᵀ F x1 = 0 for the cameras P1, P2: F = [e']_× P2 P1⁺, e' = P2 C1 (F33 = 1).

    Examples
    --------
    >>> from symnum.vision import camera
    >>> P, _, _ = camera.synthetic_views(2)
    >>> X = camera.calibration_target()
    >>> x1, x2 = camera.project(P[0], X), camera.project(P[1], X)
    >>> float(np.abs(epipolar_distances(fundamental_from_projections(P[0], P[1]), x1, x2)).max()) < 1e-8
    True
    """
    P1, P2 = np.asarray(P1, dtype=float), np.asarray(P2, dtype=float)
    centre = np.linalg.svd(P1)[2][..., -1, :]  # P1 C1 = 0
    e2 = np.einsum("...ij,...j->...i", P2, centre)
    return normalize_f(skew(e2) @ P2 @ np.linalg.pinv(P1))


def epipoles(F):
    """(e, e') with F e = 0 and Fᵀ e' = 0, scaled to a last coordinate of 1 (from the SVD of F).

    Examples
    --------
    >>> F = skew([1.0, 2.0, 1.0])  # rank 2, e = e' = (1, 2, 1)
    >>> [v.round(12).tolist() for v in epipoles(F)]
    [[1.0, 2.0, 1.0], [1.0, 2.0, 1.0]]
    """
    u, _, vh = np.linalg.svd(np.asarray(F, dtype=float))
    e, e2 = vh[..., -1, :], u[..., :, -1]
    return e / e[..., 2:3], e2 / e2[..., 2:3]


def _homogeneous(x):
    x = np.asarray(x, dtype=float)
    return np.concatenate([x, np.ones(x.shape[:-1] + (1,))], -1)


def epipolar_distances(F, x1, x2):
    """Signed distances of x2 to the lines F x1 and of x1 to the lines Fᵀ x2, stacked: (..., 2n).

    The residual of "Optim" (Table 2.2, footnote 9: "la somme des distances entre les points et les
    droites épipolaires").

    Examples
    --------
    >>> F = skew([0.0, 0.0, 1.0])  # epipolar lines through the origin
    >>> epipolar_distances(F, [[1.0, 1.0]], [[1.0, -1.0]]).round(6).tolist()
    [-1.414214, -1.414214]
    """
    h1, h2 = _homogeneous(x1), _homogeneous(x2)
    l2 = np.einsum("...ij,...nj->...ni", F, h1)
    l1 = np.einsum("...ji,...nj->...ni", F, h2)
    alg = (h2 * l2).sum(-1)
    d2 = alg / np.hypot(l2[..., 0], l2[..., 1])
    d1 = alg / np.hypot(l1[..., 0], l1[..., 1])
    return np.concatenate([d2, d1], axis=-1)


def _design(h1, h2):
    """Rows of the linear system m'ᵀ F m = 0 in the 9 entries of F (row-major)."""
    return np.einsum("...ni,...nj->...nij", h2, h1).reshape(h1.shape[:-1] + (9,))


def _normalised_solutions(x1, x2):
    """Hartley's normalisers T1, T2 of the matches and the right singular vectors of the design matrix in the
    normalised pixels (rows of vh, the least-squares solutions f last): F = T2ᵀ f T1."""
    x1, x2 = np.asarray(x1, dtype=float), np.asarray(x2, dtype=float)
    T1, T2 = hartley_normaliser(x1), hartley_normaliser(x2)
    h1 = np.einsum("...ij,...nj->...ni", T1, _homogeneous(x1))
    h2 = np.einsum("...ij,...nj->...ni", T2, _homogeneous(x2))
    return T1, T2, np.linalg.svd(_design(h1, h2))[2]


def eight_point(x1, x2):
    """ "Svd" of Table 2.2: normalised linear least squares, then the nearest rank-2 matrix.

    Parameters
    ----------
    x1, x2 : array_like (..., n, 2), n ≥ 8
        Matching pixels in images 1 and 2.

    Returns
    -------
    F : (..., 3, 3), F33 = 1

    Examples
    --------
    >>> from symnum.vision import camera
    >>> P, _, _ = camera.synthetic_views(2)
    >>> X = camera.calibration_target()
    >>> F = eight_point(camera.project(P[0], X), camera.project(P[1], X))
    >>> bool(np.allclose(F, fundamental_from_projections(P[0], P[1]), rtol=1e-8, atol=1e-14))
    True
    """
    T1, T2, vh = _normalised_solutions(x1, x2)
    f = vh[..., -1, :].reshape(vh.shape[:-2] + (3, 3))
    u, s, vh = np.linalg.svd(f)
    s[..., 2] = 0
    f = u @ (s[..., :, None] * vh)
    return normalize_f(np.swapaxes(T2, -1, -2) @ f @ T1)


def seven_point(x1, x2, solver="bezout"):
    """All real F = F_1 + λ F_2 with det F = 0 from exactly 7 matches (the minimal problem).

    The cubic det(F_1 + λ F_2) is solved through the compressed Bézoutian pencil
    (:func:`symnum.polys.bezoutian_eigenvalues`, Bondyfalat 2000, §1.2.3 "Autres formes matricielles") or
    with ``numpy.roots`` (``solver="roots"``).

    Returns
    -------
    list of (3, 3) arrays, F33 = 1

    Examples
    --------
    >>> from symnum.vision import camera
    >>> P, _, _ = camera.synthetic_views(2)
    >>> X = camera.calibration_target()[[0, 9, 30, 63, 70, 100, 127]]
    >>> Fs = seven_point(camera.project(P[0], X), camera.project(P[1], X))
    >>> F0 = fundamental_from_projections(P[0], P[1])
    >>> any(np.allclose(F, F0, rtol=1e-6, atol=1e-12) for F in Fs)
    True
    """
    T1, T2, vh = _normalised_solutions(x1, x2)
    f1, f2 = vh[-1].reshape(3, 3), vh[-2].reshape(3, 3)
    # det(f1 + λ f2) is a cubic: fit it exactly from four values.
    lams = np.array([-1.0, 0.0, 1.0, 2.0])
    coeffs = np.polyfit(lams, [np.linalg.det(f1 + v * f2) for v in lams], 3)
    if solver == "bezout":
        lam = sp.Symbol("lam")
        cubic = {(3 - k,): float(c) for k, c in enumerate(coeffs)}
        roots = polys.bezoutian_eigenvalues([cubic], [lam], f0={(1,): 1.0})
    else:
        roots = np.roots(coeffs)
    real = [float(r.real) for r in np.atleast_1d(roots) if abs(r.imag) <= 1e-8 * max(1.0, abs(r))]
    return [normalize_f(T2.T @ (f1 + v * f2) @ T1) for v in real]


def bezout(x1, x2, rng=None):
    """ "Bezout" of Table 2.2 (a reconstruction, spec §5 [R] option (a)): 7 well-spread matches,
    det F = 0 by the Bézoutian, and the real root with the smallest epipolar residual on all matches.

    Examples
    --------
    >>> from symnum.vision import camera
    >>> P, _, _ = camera.synthetic_views(2)
    >>> X = camera.calibration_target()
    >>> F = bezout(camera.project(P[0], X), camera.project(P[1], X))
    >>> bool(np.allclose(F, fundamental_from_projections(P[0], P[1]), rtol=1e-6, atol=1e-12))
    True
    """
    x1, x2 = np.asarray(x1, dtype=float), np.asarray(x2, dtype=float)
    chosen = _spread(x1, 7)
    candidates = seven_point(x1[chosen], x2[chosen])
    if not candidates:
        raise ValueError("no real solution of the 7-point problem")
    cost = [np.sum(epipolar_distances(F, x1, x2) ** 2) for F in candidates]
    return candidates[int(np.argmin(cost))]


def _spread(x, k):
    """k well-spread point indices (farthest-point sampling from the one nearest the centroid)."""
    chosen = [int(np.argmin(np.linalg.norm(x - x.mean(0), axis=1)))]
    dist = np.linalg.norm(x - x[chosen[0]], axis=1)
    while len(chosen) < k:
        chosen.append(int(np.argmax(dist)))
        dist = np.minimum(dist, np.linalg.norm(x - x[chosen[-1]], axis=1))
    return chosen


def _rank2(params, u0, v0):
    """Rank-2 F = U0 R(ω_u) diag(1, s, 0) R(ω_v)ᵀ V0ᵀ from 7 parameters (ω_u, ω_v, s)."""
    from scipy.spatial.transform import Rotation

    U = u0 @ Rotation.from_rotvec(params[:3]).as_matrix()
    V = v0 @ Rotation.from_rotvec(params[3:6]).as_matrix()
    return U @ np.diag([1.0, params[6], 0.0]) @ V.T


def optimal(x1, x2, F0=None):
    """ "Optim" of Table 2.2: minimise the symmetric epipolar distance over rank-2 matrices, from "Svd".

    Examples
    --------
    >>> from symnum.vision import camera
    >>> P, _, _ = camera.synthetic_views(2)
    >>> X = camera.calibration_target()
    >>> F = optimal(camera.project(P[0], X), camera.project(P[1], X))
    >>> bool(np.allclose(F, fundamental_from_projections(P[0], P[1]), rtol=1e-7, atol=1e-13))
    True
    """
    from scipy.optimize import least_squares

    x1, x2 = np.asarray(x1, dtype=float), np.asarray(x2, dtype=float)
    F0 = eight_point(x1, x2) if F0 is None else np.asarray(F0, dtype=float)
    u, s, vh = np.linalg.svd(F0)
    start = np.array([0, 0, 0, 0, 0, 0, s[1] / s[0]])

    def residual(params):
        return epipolar_distances(_rank2(params, u, vh.T), x1, x2)

    fit = least_squares(residual, start, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15)
    return normalize_f(_rank2(fit.x, u, vh.T))


def estimate(x1, x2, method="Svd"):
    """F by one of the Table 2.2 methods: "Svd", "Bezout" or "Optim" (Bondyfalat 2000, §2.2.2).

    Examples
    --------
    >>> from symnum.vision import camera
    >>> P, _, _ = camera.synthetic_views(2)
    >>> X = camera.calibration_target()
    >>> float(estimate(camera.project(P[0], X), camera.project(P[1], X), "Svd")[2, 2])
    1.0
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    return {"Svd": eight_point, "Bezout": bezout, "Optim": optimal}[method](x1, x2)
