"""The régionnement of the P3P parameter space (Bondyfalat 2000, §2.1.2, Fig. 2.2): where the number of
real positive solutions of (2.1) changes — coplanar rays, a distance through 0, det J = 0 — and the counts
on a grid of angles.
"""

import numpy as np
import sympy as sp

from symnum import polys

from ._p3p_distances import _params, _polish, solution_count
from ._p3p_macaulay import _macaulay

__all__ = [
    "change_points",
    "complex_roots",
    "coplanar_rays",
    "count_grid",
    "h_function",
    "island_vertices",
    "jacobian_det",
    "jacobian_det_formula",
    "phi_jacobian_det",
    "zero_crossing_angles",
]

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


def _regionnement_params(a, b, c, alpha, beta, gamma):
    """:func:`._p3p_distances._params`, broadcast; a side of length 0 is a boundary of the map and is
    taken, a negative side is not a length: ValueError naming it (its square alone would hide the sign)."""
    for name, value in zip("abc", (a, b, c), strict=True):
        side = np.asarray(value, dtype=float)
        if (side < 0).any():
            raise ValueError(f"side {name} must be a length ≥ 0, got {side[side < 0].flat[0]}")
    return _params(a, b, c, alpha, beta, gamma)


def h_function(a, b, c, alpha, beta, gamma):
    """h = Π over the 4 root representatives of det J (the sign-changing form of det M_{det J}).

    Bondyfalat 2000, Prop. 12, corrected (spec §8 erratum 13): the product over all 8 roots is h² up to
    sign — a perfect square that never changes sign — so the boundary is traced with h. The
    representatives are the Macaulay eigen-solutions (x_1 = principal √(x_1²)).

    Parameters
    ----------
    a, b, c, alpha, beta, gamma : array_like
        The sides and the viewing angles (radians) of (2.1), broadcast together (a batch over any of them).

    Returns
    -------
    h : ndarray (real part), full : ndarray
        h, and Π_8 det J over the 8 roots (±ζ), which is ≥ 0.

    Raises
    ------
    ValueError
        A negative side (a side of length 0 is a boundary of the map and is taken).

    Examples
    --------
    >>> h, full = h_function(150, 140, 170, *np.radians([40, 39, 45]))
    >>> bool(h < 0), bool(full > 0)
    (True, True)
    """
    shape, lam = _polished_roots(a, b, c, alpha, beta, gamma)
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

    Raises
    ------
    ValueError
        A negative side (a side of length 0 is a boundary of the map and is taken).

    Examples
    --------
    >>> roots = complex_roots(150, 140, 170, *np.radians([30, 30, 45]))
    >>> z = roots[np.argmax(np.abs(roots[:4, 0].imag))]
    >>> np.round(np.abs(z.imag), 4).tolist()
    [92.8856, 53.8465, 11.4718]
    """
    shape, lam = _polished_roots(a, b, c, alpha, beta, gamma)
    return np.concatenate([lam, -lam], axis=1).reshape(shape + (8, 3))


def _polished_roots(a, b, c, alpha, beta, gamma):
    """The batch shape of the six parameters (all broadcast: a batch over b, c or γ alone is a batch too)
    and the Macaulay route's 4 representatives (N, 4, 3), unmasked, with three Newton steps."""
    params = _regionnement_params(a, b, c, alpha, beta, gamma)
    flat = [v.reshape(-1) for v in params]
    lam, _ = _macaulay(*flat)
    par = [v[:, None] for v in flat]
    return params[0].shape, np.stack(_polish(lam[..., 0], lam[..., 1], lam[..., 2], *par)[:3], axis=-1)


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
