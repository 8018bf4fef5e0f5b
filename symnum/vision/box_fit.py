"""The box fitted to its 8 image points (Algorithm 7, Bondyfalat 2000, Part III §4.1): the linear estimate,
the residual, the Levenberg–Marquardt refinement, and the matching of the points with the model's vertices.
"""

import itertools
from typing import NamedTuple

import numpy as np
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from .box_model import CODES, TRUE_INTRINSICS, project_box, square_pixel_matrix
from .box_vanishing import intrinsics_from_vanishing, rotation_from_vanishing, vanishing_points
from .epipolar import skew


def linear_box(points, K, R):
    """Centre and signed edge lengths of the box from known K and R (Alg. 7 step 7), by linear LS.

    Each vertex gives q_l × (centre + M_l dims) = 0 with q_l = K⁻¹ (p_l, 1), M_l = R diag(ε(l) − ½): a
    homogeneous 24 × 6 system whose unit null vector is scaled to the gauge centre_z = 1.

    Returns
    -------
    centre, dims : ndarray (..., 3)

    Examples
    --------
    >>> K = square_pixel_matrix(*TRUE_INTRINSICS)
    >>> centre, dims = linear_box(project_box(K, np.eye(3), [1.0, 2, 10], [1.0, 2, 3]), K, np.eye(3))
    >>> np.round(centre, 10).tolist(), np.round(dims, 10).tolist()
    ([0.1, 0.2, 1.0], [0.1, 0.2, 0.3])
    """
    points = np.asarray(points, dtype=float)
    h = np.concatenate([points, np.ones(points.shape[:-1] + (1,))], -1)
    q = np.linalg.solve(K[..., None, :, :], h[..., None])[..., 0]  # (..., 8, 3)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    cross = skew(q)  # (..., 8, 3, 3)
    M = np.asarray(R)[..., None, :, :] * (CODES - 0.5)[:, None, :]  # (..., 8, 3, 3)
    A = np.concatenate([cross, cross @ M], axis=-1).reshape(points.shape[:-2] + (24, 6))
    z = np.linalg.svd(A)[2][..., -1, :]
    z = z / z[..., 2:3]
    return z[..., :3], z[..., 3:]


def box_residual(points, K, R, centre, dims):
    """Sum of squared distances between the points and the box's vertex images (Table 4.1's r).

    Examples
    --------
    >>> K = square_pixel_matrix(*TRUE_INTRINSICS)
    >>> box = (np.eye(3), [0.0, 0, 10], [1.0, 1, 1])
    >>> float(box_residual(project_box(K, *box) + [0.5, 0.0], K, *box))
    2.0
    """
    return ((np.asarray(points, dtype=float) - project_box(K, R, centre, dims)) ** 2).sum(axis=(-2, -1))


class Refinement(NamedTuple):
    """What :func:`refine_box` returns for one instance."""

    intrinsics: np.ndarray  # (f, u0, v0)
    R: np.ndarray
    centre: np.ndarray  # gauge centre[2] = 1
    dims: np.ndarray
    residual: float  # sum of squared distances
    converged: bool  # stopped on a tolerance, not on the evaluation budget
    std: np.ndarray  # standard errors of (f, u0, v0); NaN when the camera is fixed or not estimable


def refine_box(points, intrinsics, R, centre, dims, fix_camera=False):
    """Levenberg–Marquardt on the camera and the box (Alg. 7 step 8) for one instance.

    Unknowns: (f, u_0, v_0) unless `fix_camera`, a rotation vector ω (R ← R exp[ω]×), centre_x, centre_y
    and dims (centre_z = 1 fixes the scale); residuals: the 16 pixel differences. MINPACK LM through
    ``scipy.optimize.least_squares(method="lm")``.

    Parameters
    ----------
    points : array_like (8, 2)
    intrinsics : (f, u0, v0)
        Starting camera, or the fixed one when `fix_camera` (Table 4.1's r₃).
    R, centre, dims : the starting box (centre_z is rescaled to 1).

    Returns
    -------
    Refinement

    Raises
    ------
    ValueError
        If ``centre[2] <= 0`` (the box must be in front of the camera).

    Examples
    --------
    >>> K = square_pixel_matrix(*TRUE_INTRINSICS)
    >>> R = Rotation.from_rotvec([0.3, 0.5, 0.2]).as_matrix()
    >>> pts = project_box(K, R, [1.0, 2, 10], [1.0, 2, 3])
    >>> out = refine_box(pts, (1300.0, 250.0, 210.0), R, [0.1, 0.2, 1.0], [0.1, 0.2, 0.3])
    >>> np.round(out.intrinsics, 4).tolist(), out.residual < 1e-16, out.converged
    ([1345.7805, 261.3579, 201.1541], True, True)
    """
    points = np.asarray(points, dtype=float)
    R0, centre, dims = (np.asarray(v, dtype=float) for v in (R, centre, dims))
    scale = centre[2]
    if not scale > 0:
        raise ValueError(f"refine_box: centre[2] must be positive (box in front of the camera), got {scale}")
    box0 = np.concatenate([centre[:2] / scale, dims / scale])
    cam0 = np.asarray(intrinsics, dtype=float)

    def unpack(x):  # batched over the leading axes of x
        cam = np.broadcast_to(cam0, x.shape[:-1] + (3,)) if fix_camera else x[..., :3]
        y = x if fix_camera else x[..., 3:]
        Rx = R0 @ Rotation.from_rotvec(y[..., :3].reshape(-1, 3)).as_matrix().reshape(y.shape[:-1] + (3, 3))
        c = np.concatenate([y[..., 3:5], np.ones(y.shape[:-1] + (1,))], -1)
        return cam, Rx, c, y[..., 5:8]

    def residuals(x):
        cam, Rx, c, d = unpack(x)
        pix = project_box(square_pixel_matrix(cam[..., 0], cam[..., 1], cam[..., 2]), Rx, c, d)
        return (pix - points).reshape(x.shape[:-1] + (16,))

    def jac(x):
        # central differences, all 2n evaluations in one batched call (project_box is batched)
        h = np.finfo(float).eps ** (1 / 3) * np.maximum(1.0, np.abs(x))
        steps = np.diag(h)
        r = residuals(np.concatenate([x + steps, x - steps]))
        return ((r[: x.size] - r[x.size :]) / (2 * h[:, None])).T

    x0 = np.concatenate([np.zeros(3), box0]) if fix_camera else np.concatenate([cam0, np.zeros(3), box0])
    sol = least_squares(
        residuals, x0, jac=jac, method="lm", x_scale="jac", xtol=1e-15, ftol=1e-15, gtol=1e-15
    )
    cam, Rx, c, d = unpack(sol.x)
    residual = float(2 * sol.cost)
    std = np.full(3, np.nan)
    if not fix_camera:
        dof = sol.fun.size - sol.x.size
        with np.errstate(all="ignore"):
            cov = np.linalg.pinv(sol.jac.T @ sol.jac) * residual / dof
        std = np.sqrt(np.clip(np.diag(cov)[:3], 0, None))
    return Refinement(np.array(cam, dtype=float), Rx, c, d, residual, bool(sol.status > 0), std)


def _canonical_orders():
    """The 840 labellings of 8 points by the box's vertices, one per class of the box's 48 symmetries.

    Point 0 is vertex 0 (vertex transitivity) and the points at vertices 1, 2, 4 (the neighbours of 0)
    are in increasing order (the stabiliser of vertex 0 permutes the three axes).
    """
    rows = []
    for perm in itertools.permutations(range(1, 8)):
        order = (0, *perm)
        if order[1] < order[2] < order[4]:
            rows.append(order)
    return np.array(rows)


_ORDERS = _canonical_orders()


def match_vertices(points):
    """Label 8 unordered vertex images by the box's vertices (Alg. 7 step 6 for unordered input).

    Every labelling up to the box's symmetries (840) goes through steps 4–7 at once (batched); the valid
    one with the smallest linear residual r₁ wins. With exact data the true labelling has r₁ = 0. (The
    thesis's convex-hull route — a hexagon whose opposite sides share a direction, or a quadrilateral —
    needs exact data; this search also works with noise.)

    Parameters
    ----------
    points : array_like (..., 8, 2)

    Returns
    -------
    order : ndarray of int (..., 8)
        ``points[..., order, :]`` is in model order; −1 everywhere where no labelling gives a camera.

    Examples
    --------
    >>> from symnum.vision.parallelepiped import calibrate_box, random_box
    >>> K = square_pixel_matrix(*TRUE_INTRINSICS)
    >>> pts = project_box(K, *random_box(np.random.default_rng(3)))
    >>> shuffled = pts[[5, 2, 7, 0, 3, 6, 1, 4]]
    >>> order = match_vertices(shuffled)
    >>> bool(calibrate_box(shuffled[order]).r1 < 1e-16)
    True
    """
    points = np.asarray(points, dtype=float)
    candidates = points[..., None, :, :][..., _ORDERS, :].reshape(points.shape[:-2] + (len(_ORDERS), 8, 2))
    r1 = _linear_stage(candidates)[-1]
    r1 = np.where(np.isfinite(r1), r1, np.inf)
    best = np.argmin(r1, axis=-1)
    order = _ORDERS[best]
    return np.where(np.isfinite(np.min(r1, axis=-1))[..., None], order, -1)


def _linear_stage(points):
    """Steps 4–7 of Algorithm 7, batched: (f, u0, v0, valid, reason, R, centre, dims, r1)."""
    finite = np.isfinite(points).all(axis=(-2, -1))[..., None, None]
    # Invalid instances run on a stand-in box (LAPACK fails on NaN); their outputs are masked below.
    safe = np.where(finite, points, _STAND_IN)
    v = vanishing_points(safe)
    f, u0, v0, valid, reason = intrinsics_from_vanishing(np.where(finite, v, np.nan))
    K = square_pixel_matrix(*(np.where(valid, w, 1.0) for w in (f, u0, v0)))
    R = rotation_from_vanishing(K, np.where(valid[..., None, None], v, vanishing_points(_STAND_IN)))
    with np.errstate(all="ignore"):
        centre, dims = linear_box(safe, K, R)
        r1 = np.where(valid, box_residual(points, K, R, centre, dims), np.nan)
    return f, u0, v0, valid, reason, R, centre, dims, r1


# A well-conditioned box image standing in for invalid instances inside batched linear algebra.
_STAND_IN = project_box(
    square_pixel_matrix(*TRUE_INTRINSICS),
    Rotation.from_rotvec([0.3, 0.5, 0.2]).as_matrix(),
    [0, 0, 20],
    [1, 1, 1],
)
