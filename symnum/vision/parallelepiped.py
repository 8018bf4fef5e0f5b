"""Internal calibration from the image of a rectangular parallelepiped (Bondyfalat 2000, Part III ch. 4 §4.1).

Assumptions of the thesis: zero skew (θ = π/2) and square pixels (α_u = α_v = f), so the unknowns are the
focal length f and the principal point p = (u_0, v_0), with K = [[f, 0, u_0], [0, f, v_0], [0, 0, 1]].

* **Prop. 55.** The optical centre lies on the three spheres whose diameters join the vanishing points
  i, j, k of three orthogonal directions; equivalently (spec §7.1 [REC]) p is the orthocentre of the
  triangle ijk and f² = −(i − p)·(j − p) (the same for the three pairs).
* **Algorithm 7.** From the images p_l of the 8 vertices: an articulated box (centre, rotation, signed edge
  lengths), linear vanishing points, Prop. 55, the matching of the 8 points with the model's vertices, a
  linear estimate of the box, then a joint Levenberg–Marquardt refinement of f, u_0, v_0 and the box.
* **Table 4.1's residuals** (sum of squared image distances between the points and the vertex images):
  r₁ after the linear estimate, r₂ after the refinement, r₃ of the best box with the camera fixed at the
  true intrinsics.

Vertex ``l`` of the model has the binary code ε(l) = (l & 1, l >> 1 & 1, l >> 2 & 1): it is
``centre + Σ_i (ε_i − ½) dims_i R[:, i]``. The edges of direction i join l and l + 2^i (bit i of l zero).
Edge lengths are signed, so any labelling of the input (right- or left-handed) is a box of the model.

Examples
--------
>>> box = random_box(np.random.default_rng(1))
>>> pts = project_box(square_pixel_matrix(*TRUE_INTRINSICS), *box)
>>> cal = calibrate_box(pts)
>>> bool(cal.valid), np.round([cal.f, cal.u0, cal.v0], 4).tolist()
(True, [1345.7805, 261.3579, 201.1541])
"""

import itertools
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from .camera import add_noise, hartley_normaliser

__all__ = [
    "TRUE_INTRINSICS",
    "CODES",
    "EDGES",
    "BoxCalibration",
    "Refinement",
    "square_pixel_matrix",
    "box_vertices",
    "project_box",
    "vanishing_points",
    "orthocentre",
    "focal_from_vanishing",
    "intrinsics_from_vanishing",
    "rotation_from_vanishing",
    "linear_box",
    "box_residual",
    "refine_box",
    "match_vertices",
    "calibrate_box",
    "fixed_camera_residual",
    "random_box",
    "box_trial",
]

# Table 4.1, σ = 0 row: the true f, u_0, v_0 of the simulation (the α_u, u_0, v_0 of Table 2.3's camera).
TRUE_INTRINSICS = (1345.7805, 261.3579, 201.1541)

CODES = np.array([[(v >> i) & 1 for i in range(3)] for v in range(8)])  # ε(l), shape (8, 3)
EDGES = np.array([[(v, v + (1 << i)) for v in range(8) if not (v >> i) & 1] for i in range(3)])  # (3, 4, 2)

# A vanishing point (x, y, w) in pixels with |w| <= this × ‖(x, y)‖ is at infinity.
_INFINITY = 1e-12


@dataclass(frozen=True)
class BoxCalibration:
    """The result of :func:`calibrate_box`, batched over the leading axes of the points.

    Attributes
    ----------
    f, u0, v0 : ndarray
        Intrinsics after the joint refinement (step 8 of Algorithm 7); NaN where not valid.
    f_linear, u0_linear, v0_linear : ndarray
        The linear estimate (steps 4–5: vanishing points and Prop. 55).
    r1, r2 : ndarray
        Sums of squared image distances after the linear estimate and after the refinement (Table 4.1).
    std : ndarray (..., 3)
        Standard errors of (f, u_0, v_0): the Gauss–Newton covariance r₂/(16 − 11) (JᵀJ)⁻¹ at the solution
        (not in the thesis; what a photogrammetry user reads next to the estimate).
    R, centre, dims : ndarray
        The refined box: rotation ``(..., 3, 3)`` (camera frame), centre ``(..., 3)``, signed edge lengths
        ``(..., 3)``, in the gauge ``centre[..., 2] = 1`` (the images fix the box only up to scale).
    order : ndarray of int, shape ``(..., 8)``
        ``points[..., order[l], :]`` is the image of model vertex l.
    converged : ndarray of bool
        The refinement stopped on a tolerance (not on the evaluation budget).
    valid : ndarray of bool
        Also :attr:`mask` (the name every batched symnum result uses); :attr:`residual` is ``r2``.
    reason : ndarray of str
        "" when valid, else why there is no camera ("vanishing point at infinity", "non-positive f²",
        "collinear vanishing points", "not finite", "no labelling gives a camera").
    """

    f: np.ndarray
    u0: np.ndarray
    v0: np.ndarray
    f_linear: np.ndarray
    u0_linear: np.ndarray
    v0_linear: np.ndarray
    r1: np.ndarray
    r2: np.ndarray
    std: np.ndarray
    R: np.ndarray
    centre: np.ndarray
    dims: np.ndarray
    order: np.ndarray
    converged: np.ndarray
    valid: np.ndarray
    reason: np.ndarray

    @property
    def mask(self):
        """True where the instance gives a camera (:attr:`valid`)."""
        return self.valid

    @property
    def residual(self):
        """r₂, the sum of squared image distances after the refinement (NaN where not valid)."""
        return self.r2

    def matrix(self):
        """K = [[f, 0, u_0], [0, f, v_0], [0, 0, 1]] of the refined camera (NaN where not valid)."""
        return np.where(self.valid[..., None, None], square_pixel_matrix(self.f, self.u0, self.v0), np.nan)


def square_pixel_matrix(f, u0, v0):
    """K(f, u_0, v_0) with zero skew and square pixels (§4.1's assumptions), shape ``batch + (3, 3)``.

    Examples
    --------
    >>> square_pixel_matrix(1000.0, 250.0, 200.0)
    array([[1000.,    0.,  250.],
           [   0., 1000.,  200.],
           [   0.,    0.,    1.]])
    """
    f, u0, v0 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (f, u0, v0)))
    K = np.zeros(f.shape + (3, 3))
    K[..., 0, 0] = K[..., 1, 1] = f
    K[..., 0, 2], K[..., 1, 2], K[..., 2, 2] = u0, v0, 1.0
    return K


def box_vertices(R, centre, dims):
    """The 8 vertices ``centre + Σ_i (ε_i − ½) dims_i R[:, i]`` of the articulated box (Alg. 7 step 1).

    Parameters
    ----------
    R : array_like (..., 3, 3)
        Columns: the three orthogonal edge directions.
    centre, dims : array_like (..., 3)

    Returns
    -------
    ndarray (..., 8, 3), vertex l with code :data:`CODES` [l].

    Examples
    --------
    >>> box_vertices(np.eye(3), np.zeros(3), [2.0, 4.0, 6.0])[[0, 7]]
    array([[-1., -2., -3.],
           [ 1.,  2.,  3.]])
    """
    R, centre, dims = (np.asarray(v, dtype=float) for v in (R, centre, dims))
    offsets = (CODES - 0.5) * dims[..., None, :]  # (..., 8, 3)
    return centre[..., None, :] + np.einsum("...ij,...lj->...li", R, offsets)


def project_box(K, R, centre, dims):
    """Pixels ``(..., 8, 2)`` of the box's vertices through the camera K [I | 0] (Alg. 7 step 3).

    Examples
    --------
    >>> project_box(square_pixel_matrix(100.0, 0, 0), np.eye(3), [0.0, 0, 10], [2.0, 2, 2])[0]
    array([-11.11111111, -11.11111111])
    """
    h = np.einsum("...ij,...lj->...li", np.asarray(K, dtype=float), box_vertices(R, centre, dims))
    return h[..., :2] / h[..., 2:3]


def vanishing_points(points):
    """Linear estimate of the three vanishing points of the box's edge directions (Alg. 7 step 4).

    For direction i, the 4 edge lines (cross products of their end points, normalised to unit normal) are
    stacked and the point minimising the sum of their squared algebraic distances (unit-norm homogeneous
    vector, smallest right singular vector) is taken, in Hartley-normalised image coordinates. With exact
    data it is the common point of the 4 lines.

    Parameters
    ----------
    points : array_like (..., 8, 2)
        Images of the vertices in model order (vertex l has code :data:`CODES` [l]).

    Returns
    -------
    ndarray (..., 3, 3)
        Row i: homogeneous pixel coordinates of the vanishing point of direction i, scaled to unit norm.

    Examples
    --------
    >>> K = square_pixel_matrix(*TRUE_INTRINSICS)
    >>> R = Rotation.from_rotvec([0.3, 0.5, 0.2]).as_matrix()
    >>> v = vanishing_points(project_box(K, R, [0.1, 0.2, 5.0], [1.0, 2.0, 1.5]))
    >>> exact = (K @ R).T  # row i: K R[:, i], the image of the point at infinity of direction i
    >>> bool(np.allclose(np.cross(v, exact), 0, atol=1e-12))
    True
    """
    points = np.asarray(points, dtype=float)
    finite = np.isfinite(points).all(axis=(-2, -1))
    # LAPACK's SVD fails on NaN: compute on stand-in points, then mark those instances NaN.
    points = np.where(finite[..., None, None], points, CODES[:, :2] + 0.3 * CODES[:, 2:])
    T = hartley_normaliser(points)
    h = np.einsum("...ij,...lj->...li", T, np.concatenate([points, np.ones(points.shape[:-1] + (1,))], -1))
    lines = np.cross(h[..., EDGES[..., 0], :], h[..., EDGES[..., 1], :])  # (..., 3, 4, 3)
    lines = lines / np.linalg.norm(lines[..., :2], axis=-1, keepdims=True)
    v = np.linalg.svd(lines)[2][..., -1, :]  # (..., 3, 3)
    v = np.einsum("...ij,...kj->...ki", np.linalg.inv(T), v)
    return np.where(finite[..., None, None], v / np.linalg.norm(v, axis=-1, keepdims=True), np.nan)


def orthocentre(i, j, k):
    """Orthocentre of the triangle ijk (finite points ``(..., 2)``), by Cramer's rule.

    Solves (p − i)·(j − k) = 0 and (p − j)·(i − k) = 0. Plain arithmetic only, so it works on floats and
    on exact numbers (``Fraction``, SymPy rationals in object arrays) alike.

    Examples
    --------
    >>> from fractions import Fraction as Fr
    >>> orthocentre(np.array([Fr(0), Fr(0)]), np.array([Fr(4), Fr(0)]), np.array([Fr(1), Fr(3)])).tolist()
    [Fraction(1, 1), Fraction(1, 1)]
    """
    i, j, k = (np.asarray(v) for v in (i, j, k))
    a, b = j - k, i - k  # normals of the altitudes through i and j
    # np.asarray: a sum over the last axis of an object array of one point is a bare number.
    ca, cb = np.asarray((a * i).sum(axis=-1)), np.asarray((b * j).sum(axis=-1))
    det = np.asarray(a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0])
    return (
        np.stack([ca * b[..., 1] - cb * a[..., 1], a[..., 0] * cb - b[..., 0] * ca], axis=-1) / det[..., None]
    )


def focal_from_vanishing(i, j, k):
    """Prop. 55: the principal point p is the orthocentre of ijk and f² = −(i − p)·(j − p).

    i, j, k are finite points ``(..., 2)``.

    Exact in, exact out (see :func:`orthocentre`); f² is returned, not f, so that exact data stays exact
    and a non-positive f² (obtuse triangle: no real camera) can be reported by the caller.

    Returns
    -------
    f2 : array (...)
    p : array (..., 2)

    Examples
    --------
    Exact vanishing points K r_i of a rational rotation (Cayley transform) and K with f = 3, p = (1, 2):

    >>> import sympy
    >>> S = sympy.Matrix([[0, -1, 2], [1, 0, -3], [-2, 3, 0]]) / 2
    >>> R = (sympy.eye(3) - S).inv() * (sympy.eye(3) + S)
    >>> V = sympy.Matrix([[3, 0, 1], [0, 3, 2], [0, 0, 1]]) * R
    >>> ijk = [np.array([V[0, c] / V[2, c], V[1, c] / V[2, c]], dtype=object) for c in range(3)]
    >>> f2, p = focal_from_vanishing(*ijk)
    >>> f2, p.tolist()
    (9, [1, 2])
    """
    p = orthocentre(i, j, k)
    return -((np.asarray(i) - p) * (np.asarray(j) - p)).sum(axis=-1), p


def intrinsics_from_vanishing(v):
    """f, u_0, v_0 from three homogeneous vanishing points ``(..., 3, 3)`` (Alg. 7 step 5, Prop. 55).

    Returns
    -------
    f, u0, v0 : ndarray
        NaN where not valid.
    valid : ndarray of bool
    reason : ndarray of str
        "vanishing point at infinity" (Prop. 55 needs three finite ones: a direction parallel to the
        image plane leaves p undetermined), "collinear vanishing points", "non-positive f²" (the triangle
        is not acute: no real focal length), "not finite", or "".

    Examples
    --------
    >>> K = square_pixel_matrix(*TRUE_INTRINSICS)
    >>> R = Rotation.from_rotvec([0.3, 0.5, 0.2]).as_matrix()
    >>> f, u0, v0, ok, why = intrinsics_from_vanishing((K @ R).T)  # row i: K R[:, i]
    >>> np.round([f, u0, v0], 4).tolist(), bool(ok)
    ([1345.7805, 261.3579, 201.1541], True)
    >>> f, u0, v0, ok, why = intrinsics_from_vanishing(np.array([[1.0, 0, 0], [0, 1, 1], [1, 1, 1]]))
    >>> bool(ok), str(why), float(f)
    (False, 'vanishing point at infinity', nan)
    """
    v = np.asarray(v, dtype=float)
    scale = np.linalg.norm(v[..., :2], axis=-1)
    finite_input = np.isfinite(v).all(axis=(-2, -1))
    at_infinity = (np.abs(v[..., 2]) <= _INFINITY * scale).any(axis=-1)
    with np.errstate(all="ignore"):
        x = v[..., :2] / v[..., 2:3]
        f2, p = focal_from_vanishing(x[..., 0, :], x[..., 1, :], x[..., 2, :])
        f = np.sqrt(f2)
    reason = np.select(
        [~finite_input, at_infinity, ~np.isfinite(f2) | ~np.isfinite(p).all(axis=-1), ~(f2 > 0)],
        ["not finite", "vanishing point at infinity", "collinear vanishing points", "non-positive f²"],
        "",
    )
    valid = reason == ""
    return (*(np.where(valid, w, np.nan) for w in (f, p[..., 0], p[..., 1])), valid, reason)


def rotation_from_vanishing(K, v):
    """The rotation nearest to the directions K⁻¹ v_i (Alg. 7 step 6), ``(..., 3, 3)``.

    The vanishing points fix each direction up to sign; the signs are chosen with det = +1 and the
    remaining ones absorbed by the signed edge lengths of :func:`linear_box` (the "consistent matching"
    of the model's vertices with the points).

    Examples
    --------
    >>> K = square_pixel_matrix(*TRUE_INTRINSICS)
    >>> R = Rotation.from_rotvec([0.3, 0.5, 0.2]).as_matrix()
    >>> bool(np.allclose(np.abs(rotation_from_vanishing(K, -(K @ R).T)), np.abs(R)))
    True
    """
    d = np.linalg.solve(K[..., None, :, :], np.asarray(v, dtype=float)[..., None])[..., 0]  # (..., 3, 3)
    D = np.swapaxes(d / np.linalg.norm(d, axis=-1, keepdims=True), -1, -2)
    D[..., :, 2] *= np.sign(np.linalg.det(D))[..., None]
    U, _, Vt = np.linalg.svd(D)
    return U @ Vt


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
    cross = _skew(q)  # (..., 8, 3, 3)
    M = np.asarray(R)[..., None, :, :] * (CODES - 0.5)[:, None, :]  # (..., 8, 3, 3)
    A = np.concatenate([cross, cross @ M], axis=-1).reshape(points.shape[:-2] + (24, 6))
    z = np.linalg.svd(A)[2][..., -1, :]
    z = z / z[..., 2:3]
    return z[..., :3], z[..., 3:]


def _skew(q):
    zero = np.zeros_like(q[..., 0])
    x, y, w = q[..., 0], q[..., 1], q[..., 2]
    return np.stack(
        [np.stack([zero, -w, y], -1), np.stack([w, zero, -x], -1), np.stack([-y, x, zero], -1)], -2
    )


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


def calibrate_box(points, order="given"):
    """Algorithm 7 (Bondyfalat 2000, §4.1.1): f, u_0, v_0 from the images of a rectangular box's 8 vertices.

    Parameters
    ----------
    points : array_like (..., 8, 2)
        Noisy vertex images, in model order (vertex l has code :data:`CODES` [l]) when ``order="given"``.
    order : "given", "match" or array_like of int (..., 8)
        "match" labels the points with :func:`match_vertices`; an array is used as that labelling.

    Returns
    -------
    BoxCalibration
        Linear and refined intrinsics, residuals r₁ and r₂, the refined box; an instance whose vanishing
        points give no camera (one at infinity, f² ≤ 0, …) is not valid and carries the reason.

    Raises
    ------
    ValueError
        If `points` is not ``(..., 8, 2)`` or `order` is not a labelling of 8 points.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> K = square_pixel_matrix(*TRUE_INTRINSICS)
    >>> noisy = add_noise(project_box(K, *random_box(rng)), 0.01, rng)
    >>> cal = calibrate_box(noisy)
    >>> bool(cal.valid and cal.r2 <= cal.r1), bool(abs(cal.f - 1345.7805) < 100)
    (True, True)
    >>> cal = calibrate_box(project_box(K, np.eye(3), [0.0, 0, 10], [1.0, 1, 1]))
    >>> bool(cal.valid), str(cal.reason), float(cal.f)
    (False, 'vanishing point at infinity', nan)
    """
    points = np.asarray(points, dtype=float)
    if points.ndim < 2 or points.shape[-2:] != (8, 2):
        raise ValueError(f"calibrate_box: points must have shape (..., 8, 2), got {points.shape}")
    order = _resolve_order(points, order)
    points = np.take_along_axis(points, np.where(order < 0, 0, order)[..., None], axis=-2)
    f, u0, v0, valid, reason, R, centre, dims, r1 = _linear_stage(points)
    reason = np.where((order < 0).any(axis=-1), "no labelling gives a camera", reason)
    valid = reason == ""
    nan = np.where(valid, 0.0, np.nan)
    linear = {"f_linear": f + nan, "u0_linear": u0 + nan, "v0_linear": v0 + nan, "r1": r1 + nan}
    refined = _refine_all(points, valid, (f, u0, v0), R, centre, dims)
    return BoxCalibration(**linear, **refined, order=order, valid=valid, reason=reason)


def _refine_all(points, valid, cam, R, centre, dims):
    """Step 8 on every valid instance: the refined fields of :class:`BoxCalibration`, NaN elsewhere."""
    batch = points.shape[:-2]
    shapes = {"f": (), "u0": (), "v0": (), "r2": (), "std": (3,), "R": (3, 3), "centre": (3,), "dims": (3,)}
    out = {k: np.full(batch + s, np.nan) for k, s in shapes.items()}
    converged = np.zeros(batch, dtype=bool)
    for idx in np.ndindex(batch):
        if valid[idx]:
            fit = refine_box(points[idx], [c[idx] for c in cam], R[idx], centre[idx], dims[idx])
            # f and −f give the same images (with the box turned by π about the optical axis)
            out["f"][idx], out["u0"][idx], out["v0"][idx] = abs(fit.intrinsics[0]), *fit.intrinsics[1:]
            out["r2"][idx], out["std"][idx], converged[idx] = fit.residual, fit.std, fit.converged
            out["R"][idx], out["centre"][idx], out["dims"][idx] = fit.R, fit.centre, fit.dims
    return {**out, "converged": converged}


def _resolve_order(points, order):
    batch = points.shape[:-2]
    if isinstance(order, str):
        if order == "given":
            return np.broadcast_to(np.arange(8), batch + (8,)).copy()
        if order == "match":
            return match_vertices(points)
        raise ValueError(f"calibrate_box: order must be 'given', 'match' or an array, got {order!r}")
    try:
        order = np.broadcast_to(np.asarray(order), batch + (8,))
    except ValueError:
        raise ValueError(f"calibrate_box: order must have shape (..., 8) like the points {batch}") from None
    if not np.issubdtype(order.dtype, np.integer) or not (np.sort(order, axis=-1) == np.arange(8)).all():
        raise ValueError("calibrate_box: order must be a permutation of 0..7 for each instance")
    return order.copy()


def fixed_camera_residual(points, intrinsics=TRUE_INTRINSICS):
    """Table 4.1's r₃: residual of the best box for the camera fixed at `intrinsics` (points in model order).

    Starts from steps 6–7 with the given K, then refines the box only (:func:`refine_box` with
    ``fix_camera=True``). Batched over the leading axes of `points`.

    Examples
    --------
    >>> K = square_pixel_matrix(*TRUE_INTRINSICS)
    >>> pts = project_box(K, *random_box(np.random.default_rng(2)))
    >>> bool(fixed_camera_residual(pts) < 1e-16)
    True
    """
    points = np.asarray(points, dtype=float)
    K = np.broadcast_to(square_pixel_matrix(*intrinsics), points.shape[:-2] + (3, 3))
    R = rotation_from_vanishing(K, vanishing_points(points))
    centre, dims = linear_box(points, K, R)
    r3 = np.empty(points.shape[:-2])
    for idx in np.ndindex(r3.shape):
        r3[idx] = refine_box(
            points[idx], intrinsics, R[idx], centre[idx], dims[idx], fix_camera=True
        ).residual
    return r3


def random_box(rng=None, distance=20.0, size=(0.6, 1.4)):
    """A random rectangular box seen by the camera K [I | 0]: ``(R, centre, dims)``.

    Uniform random orientation (redrawn until every edge direction makes at least 15° with the image
    plane, so the three vanishing points are finite and the triangle acute), edge lengths uniform in
    `size`, centre at `distance` on a direction within 0.05 rad of the optical axis. With the Table 4.1
    camera the default image is about 110 px wide, the thesis's "coordinates of the order of 100 pixels"
    (§4.1.1, footnote 4); the closer the box, the stronger the perspective and the better conditioned f.

    Examples
    --------
    >>> R, centre, dims = random_box(np.random.default_rng(0))
    >>> bool(np.allclose(R.T @ R, np.eye(3))), bool(centre[2] > 19)
    (True, True)
    """
    rng = np.random.default_rng(rng)
    while True:
        R = Rotation.random(random_state=rng).as_matrix()
        if (np.abs(R[2]) > np.sin(np.radians(15))).all():
            break
    dims = rng.uniform(*size, 3)
    direction = np.append(rng.uniform(-0.05, 0.05, 2), 1.0)
    return R, distance * direction / np.linalg.norm(direction), dims


def box_trial(rng, sigma, distance=20.0, intrinsics=TRUE_INTRINSICS):
    """One Table 4.1 row draw: a random box (:func:`random_box` at `distance`), its 8 vertex images with
    Gaussian noise σ, Algorithm 7 and r₃.

    Returns a flat dict: linear and refined f, u0, v0, r1, r2, r3, the relative focal errors and `valid`.

    Examples
    --------
    >>> row = box_trial(np.random.default_rng(0), 0.0)
    >>> round(row["f"], 4), row["r2"] < 1e-16, row["r3"] < 1e-16
    (1345.7805, True, True)
    """
    box = random_box(rng, distance)
    points = add_noise(project_box(square_pixel_matrix(*intrinsics), *box), sigma, rng)
    cal = calibrate_box(points)
    f0 = intrinsics[0]
    row = {
        "f_linear": float(cal.f_linear),
        "u0_linear": float(cal.u0_linear),
        "v0_linear": float(cal.v0_linear),
        "r1": float(cal.r1),
        "f": float(cal.f),
        "u0": float(cal.u0),
        "v0": float(cal.v0),
        "r2": float(cal.r2),
        "r3": float(fixed_camera_residual(points, intrinsics)),
        "err_f_linear": float(abs(cal.f_linear - f0) / f0),
        "err_f": float(abs(cal.f - f0) / f0),
        "std_f": float(cal.std[..., 0]),
        "valid": bool(cal.valid),
        "reason": str(cal.reason),
    }
    return row
