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
>>> bool(cal.mask), np.round([cal.f, cal.u0, cal.v0], 4).tolist()
(True, [1345.7805, 261.3579, 201.1541])
"""

from dataclasses import dataclass

import numpy as np

from symnum._compat import deprecated_attribute, renamed_keywords

from .box_fit import (
    Refinement,
    _linear_stage,
    box_residual,
    linear_box,
    match_vertices,
    refine_box,
)
from .box_model import (
    CODES,
    EDGES,
    TRUE_INTRINSICS,
    box_vertices,
    project_box,
    random_box,
    square_pixel_matrix,
)
from .box_vanishing import (
    focal_from_vanishing,
    intrinsics_from_vanishing,
    orthocentre,
    rotation_from_vanishing,
    vanishing_points,
)
from .camera import add_noise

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


@renamed_keywords(valid="mask")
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
    mask : ndarray of bool
        True where the instance gives a camera (the validity word of every batched symnum result);
        :attr:`residual` is ``r2``. ``valid`` is its deprecated alias (attribute and keyword).
    reason : ndarray of str
        "" where :attr:`mask` is True, else why there is no camera ("vanishing point at infinity",
        "non-positive f²", "collinear vanishing points", "not finite", "no labelling gives a camera").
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
    mask: np.ndarray
    reason: np.ndarray

    valid = deprecated_attribute("mask")

    @property
    def residual(self):
        """r₂, the sum of squared image distances after the refinement (NaN where not valid)."""
        return self.r2

    def matrix(self):
        """K = [[f, 0, u_0], [0, f, v_0], [0, 0, 1]] of the refined camera (NaN where not valid)."""
        return np.where(self.mask[..., None, None], square_pixel_matrix(self.f, self.u0, self.v0), np.nan)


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
    >>> bool(cal.mask and cal.r2 <= cal.r1), bool(abs(cal.f - 1345.7805) < 100)
    (True, True)
    >>> cal = calibrate_box(project_box(K, np.eye(3), [0.0, 0, 10], [1.0, 1, 1]))
    >>> bool(cal.mask), str(cal.reason), float(cal.f)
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
    return BoxCalibration(**linear, **refined, order=order, mask=valid, reason=reason)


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
        "valid": bool(cal.mask),
        "reason": str(cal.reason),
    }
    return row
