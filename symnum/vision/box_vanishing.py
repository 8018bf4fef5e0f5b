"""Prop. 55 (Bondyfalat 2000, Part III §4.1): the vanishing points of the box's three edge directions, the
principal point as the orthocentre of their triangle, the focal length, and the rotation they give.
"""

from typing import NamedTuple

import numpy as np

from symnum._compat import deprecated_attribute

from .box_model import CODES, EDGES
from .camera import hartley_normaliser

# A vanishing point (x, y, w) in pixels with |w| <= this × ‖(x, y)‖ is at infinity.
_INFINITY = 1e-12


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
    >>> from symnum.vision.parallelepiped import project_box
    >>> from scipy.spatial.transform import Rotation
    >>> from symnum.vision.parallelepiped import TRUE_INTRINSICS, square_pixel_matrix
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


class VanishingIntrinsics(NamedTuple):
    """What :func:`intrinsics_from_vanishing` returns: ``f, u0, v0, mask, reason`` (a tuple, as before),
    ``mask`` True where f, u_0, v_0 are valid (DESIGN.md: ``mask`` in every batched result); ``valid`` is
    its deprecated alias."""

    f: np.ndarray
    u0: np.ndarray
    v0: np.ndarray
    mask: np.ndarray
    reason: np.ndarray

    valid = deprecated_attribute("mask")


def intrinsics_from_vanishing(v):
    """f, u_0, v_0 from three homogeneous vanishing points ``(..., 3, 3)`` (Alg. 7 step 5, Prop. 55).

    Returns
    -------
    VanishingIntrinsics
        The tuple ``(f, u0, v0, mask, reason)``, also by name:
    f, u0, v0 : ndarray
        NaN where not valid.
    mask : ndarray of bool
        True where f, u_0, v_0 are valid.
    reason : ndarray of str
        "vanishing point at infinity" (Prop. 55 needs three finite ones: a direction parallel to the
        image plane leaves p undetermined), "collinear vanishing points", "non-positive f²" (the triangle
        is not acute: no real focal length), "not finite", or "".

    Examples
    --------
    >>> from scipy.spatial.transform import Rotation
    >>> from symnum.vision.parallelepiped import TRUE_INTRINSICS, square_pixel_matrix
    >>> K = square_pixel_matrix(*TRUE_INTRINSICS)
    >>> R = Rotation.from_rotvec([0.3, 0.5, 0.2]).as_matrix()
    >>> f, u0, v0, ok, why = intrinsics_from_vanishing((K @ R).T)  # row i: K R[:, i]
    >>> np.round([f, u0, v0], 4).tolist(), bool(ok)
    ([1345.7805, 261.3579, 201.1541], True)
    >>> f, u0, v0, ok, why = intrinsics_from_vanishing(np.array([[1.0, 0, 0], [0, 1, 1], [1, 1, 1]]))
    >>> bool(ok), str(why), float(f)
    (False, 'vanishing point at infinity', nan)
    >>> bool(intrinsics_from_vanishing((K @ R).T).mask)
    True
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
    return VanishingIntrinsics(
        *(np.where(valid, w, np.nan) for w in (f, p[..., 0], p[..., 1])), valid, reason
    )


def rotation_from_vanishing(K, v):
    """The rotation nearest to the directions K⁻¹ v_i (Alg. 7 step 6), ``(..., 3, 3)``.

    The vanishing points fix each direction up to sign; the signs are chosen with det = +1 and the
    remaining ones absorbed by the signed edge lengths of :func:`linear_box` (the "consistent matching"
    of the model's vertices with the points).

    Examples
    --------
    >>> from scipy.spatial.transform import Rotation
    >>> K = np.array([[800.0, 0, 320], [0, 800, 240], [0, 0, 1]])
    >>> R = Rotation.from_euler("xyz", [0.1, -0.4, 0.7]).as_matrix()
    >>> bool(np.allclose(np.abs(rotation_from_vanishing(K, -(K @ R).T)), np.abs(R)))
    True
    """
    d = np.linalg.solve(K[..., None, :, :], np.asarray(v, dtype=float)[..., None])[..., 0]  # (..., 3, 3)
    D = np.swapaxes(d / np.linalg.norm(d, axis=-1, keepdims=True), -1, -2)
    D[..., :, 2] *= np.sign(np.linalg.det(D))[..., None]
    U, _, Vt = np.linalg.svd(D)
    return U @ Vt
