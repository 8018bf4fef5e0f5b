"""Chapter 3 of Part II (Bondyfalat 2000): the photo↔map fundamental matrix (3.1), the map matches and
Corollary 3, and the structured projection matrices: base matrix, four- and two-parameter forms, the
generic camera (4.3).
"""

import numpy as np
import sympy

from .epipolar import skew
from .gc_symbols import (
    F_SYM,
    L_PAR,
    MC,
    MP,
    PI,
    X_CONST,
    B,
    P,
    U,
    V,
    _cols,
    _dot,
    _form,
    _matrix,
    _vector,
)

# ---- chapter 3: photo↔map fundamental matrix, structured projection matrices ----------------------------


@_form
def _photo_map_fundamental():
    c = _cols(P)
    F = sympy.Matrix.hstack(c[0].cross(c[1]), c[2].cross(c[1]), c[3].cross(c[1]))
    return F, [("P", P)]


def photo_map_fundamental(P):
    """F = (P¹×P² | P³×P² | P⁴×P²) (3.1), Prop. 41: m_pᵀ F m_c = 0 for photo m_p = PM, map m_c = P_c M.

    P² is a left kernel of F (Remark 23).

    Examples
    --------
    >>> P = np.arange(12.0).reshape(3, 4) ** 1.5
    >>> float(np.abs(P[:, 1] @ photo_map_fundamental(P)).max()) < 1e-9
    True
    """
    return _photo_map_fundamental()(P)


def fundamental_from_f(p2, f):
    """F = [P²]_× f, the thesis's parametrisation of the photo↔map F (§3.2): rank ≤ 2, P²ᵀF = 0.

    Examples
    --------
    >>> F = fundamental_from_f([0.0, 1, 0], np.eye(3))
    >>> F[1].tolist()
    [0.0, 0.0, 0.0]
    """
    return skew(p2) @ np.asarray(f, dtype=float)


@_form
def _map_match_rows():
    p2 = _vector("p2_", 3)
    expr = _dot(MP, skew(p2) * F_SYM * MC)
    return [sympy.diff(expr, s) for s in F_SYM], [("p2", p2), ("m_p", MP), ("m_c", MC)]


def map_match_rows(p2, m_p, m_c):
    """Rows in the 9 entries of f (row-major) of m_pᵀ [P²]_× f m_c = 0 (3.2) for photo/map matches.

    Examples
    --------
    >>> r = map_match_rows([0.0, 1, 0], [1.0, 2, 1], [3.0, 4, 1])
    >>> r.shape
    (9,)
    """
    return _map_match_rows()(p2, m_p, m_c)


def _vertical_plane_parallelism_expr(F, pi):
    """⟨π_1 F² − π_3 F¹, (u×v)⟩ (Cor. 3) for a vertical plane (π_2 = 0)."""
    return _dot(pi[0] * F[:, 1] - pi[2] * F[:, 0], U.cross(V))


@_form
def _vertical_plane_parallelism():
    F = _matrix("F", 3, 3)
    return _vertical_plane_parallelism_expr(F, PI), [("F", F), ("plane", PI), ("u", U), ("v", V)]


def vertical_plane_parallelism(F, plane, u, v):
    """Image lines parallel in a vertical plane, photo↔map F (Bondyfalat 2000, Corollary 3).

    ⟨π_1 F² − π_3 F¹, u × v⟩ = 0 for parallel lines u, v of a vertical plane (linear in F).

    Examples
    --------
    >>> P = np.hstack([np.eye(3), [[0.0], [0], [5]]])
    >>> wall = [0.0, 0, 1, -2]                        # the vertical plane z = 2
    >>> u = np.cross([0.0, 0, 7], [1.0, 0, 7]); v = np.cross([0.0, 1, 7], [1.0, 1, 7])
    >>> float(vertical_plane_parallelism(photo_map_fundamental(P), wall, u, v))
    0.0
    """
    return _vertical_plane_parallelism()(F, plane, u, v)


@_form
def _vertical_plane_parallelism_rows():
    p2 = _vector("p2_", 3)
    expr = _vertical_plane_parallelism_expr(skew(p2) * F_SYM, PI)
    return [sympy.diff(expr, s) for s in F_SYM], [("p2", p2), ("plane", PI), ("u", U), ("v", V)]


def vertical_plane_parallelism_rows(p2, plane, u, v):
    """Rows in the 9 entries of f of parallels in a vertical plane (Bondyfalat 2000, Corollary 3).

    :func:`vertical_plane_parallelism` with F = [P²]_× f, for the §3.2 estimation of the photo↔map F.

    Examples
    --------
    >>> vertical_plane_parallelism_rows([0.0, 1, 0], [1.0, 0, 0, 0], [1.0, 0, 0], [0.0, 1, 0]).shape
    (9,)
    """
    return _vertical_plane_parallelism_rows()(p2, plane, u, v)


def base_matrix(p2, F):
    """B = (P_0¹, P², P_0³, P_0⁴) with P_0^i = P² × F^{l(i)}, l(1, 3, 4) = (1, 2, 3) (§3.3, Prop. 43).

    The practical recipe of the spec (equivalent to the thesis's construction when ‖P²‖ = 1 and
    F = [P²]_× f): then P^i = λ P_0^i + ⟨P^i, P²⟩ P².

    Examples
    --------
    >>> P = np.arange(12.0).reshape(3, 4) ** 1.5
    >>> P = P / np.linalg.norm(P[:, 1])
    >>> Bm = base_matrix(P[:, 1], photo_map_fundamental(P))
    >>> i = 2; bool(np.allclose(Bm[:, i] + (P[:, i] @ P[:, 1]) * P[:, 1], P[:, i]))
    True
    """
    p2, F = np.asarray(p2, dtype=float), np.asarray(F, dtype=float)
    p0 = np.cross(p2[..., None, :], np.swapaxes(F, -1, -2))  # row k: P² × F^k
    return np.stack([p0[..., 0, :], p2, p0[..., 1, :], p0[..., 2, :]], axis=-1)


def four_parameter_decomposition(P):
    """B and (λ, μ_1, μ_3, μ_4) of a known camera: P / ‖P²‖ = (λP_0¹ + μ_1P², P², …) (Prop. 43).

    With F = (3.1) of P scaled to ‖P²‖ = 1, :func:`base_matrix` gives λ = 1 and μ_i = ⟨P^i, P²⟩; used to
    test the structured equations on exact data.

    Examples
    --------
    >>> P = np.arange(12.0).reshape(3, 4) ** 1.5
    >>> B, params = four_parameter_decomposition(P)
    >>> Pn = P / np.linalg.norm(P[:, 1])
    >>> bool(np.allclose(four_parameter_matrix(B, *params), Pn * np.sign(Pn[:, 1] @ B[:, 1])))
    True
    """
    P = np.asarray(P, dtype=float)
    P = P / np.linalg.norm(P[..., :, 1], axis=-1)[..., None, None]
    p2 = P[..., :, 1]
    B = base_matrix(p2, photo_map_fundamental(P))
    mu = [np.einsum("...i,...i->...", P[..., :, i], p2) for i in (0, 2, 3)]
    return B, (np.ones_like(mu[0]), mu[0], mu[1], mu[2])


def four_parameter_matrix(B, lam, mu1, mu3, mu4):
    """P = (λP_0¹ + μ_1P², P², λP_0³ + μ_3P², λP_0⁴ + μ_4P²) (Prop. 43), batched over the parameters.

    Examples
    --------
    >>> four_parameter_matrix(np.eye(3, 4), 2.0, 0.0, 0.0, 0.0)[:, 1].tolist()
    [0.0, 1.0, 0.0]
    """
    B = np.asarray(B, dtype=float)
    lam, mu1, mu3, mu4 = (np.asarray(v, dtype=float)[..., None] for v in (lam, mu1, mu3, mu4))
    p2 = B[..., :, 1]
    cols = [
        lam * B[..., :, 0] + mu1 * p2,
        p2 + 0 * lam,
        lam * B[..., :, 2] + mu3 * p2,
        lam * B[..., :, 3] + mu4 * p2,
    ]
    return np.stack(np.broadcast_arrays(*cols), axis=-1)


def two_parameter_matrix(B, mu1, mu3, lam, mu4):
    """(3.8): P = (λP_0¹ + λμ_1P², P², λP_0³ + λμ_3P², λP_0⁴ + μ_4P²), μ_1, μ_3 the ratios of §3.4.

    Examples
    --------
    >>> two_parameter_matrix(np.eye(3, 4), 1.0, 0.0, 2.0, 0.0)[:, 0].tolist()
    [2.0, 2.0, 0.0]
    """
    lam = np.asarray(lam, dtype=float)
    return four_parameter_matrix(B, lam, lam * mu1, lam * mu3, mu4)


def _generic_sym(Bm=B, x=X_CONST, l_=L_PAR, l2=None):
    """The generic camera (4.3) in SymPy (see :func:`generic_matrix`)."""
    c = _cols(Bm)
    l2 = l_[1] if l2 is None else l2
    return sympy.Matrix.hstack(
        x[1] * l2 * c[0] + l2 * (l_[0] - x[0]) * c[1],
        c[1],
        x[1] * l2 * c[2] + l2 * (l_[2] - x[2]) * c[1],
        x[1] * l2 * c[3] + l2 * (l_[3] - x[3]) * c[1],
    )


@_form
def _generic_matrix():
    return _generic_sym(), [("B", B), ("x", X_CONST), ("l", L_PAR)]


def generic_matrix(B, x, l):  # noqa: E741 (the thesis's l)
    """The generic camera with constants (4.3), §4.2.1; x = (0, 1, 0, 0) gives camera A (= (3.8)).

    l = (l_1, l_2, l_3, l_4) are the four global parameters.

    Examples
    --------
    >>> generic_matrix(np.eye(3, 4), [0.0, 1, 0, 0], [0.0, 2, 0, 0])[:, 0].tolist()
    [2.0, 0.0, 0.0]
    """
    return _generic_matrix()(B, x, l)
