"""The perspective-three-point problem: every real positive solution of system (2.1), batched.

Bondyfalat 2000, Part I ch. 2 §2.1. With P the optical centre, A, B, C three known points, a = |BC|,
b = |AC|, c = |AB| and the viewing angles α = ∠BPC, β = ∠APC, γ = ∠APB, the unknowns x_1 = PA, x_2 = PB,
x_3 = PC satisfy (p = cos γ, q = cos β, r = cos α)::

    f1 = x1² + x2² − 2p x1x2 − c²,  f2 = x1² + x3² − 2q x1x3 − b²,  f3 = x2² + x3² − 2r x2x3 − a².

Two solvers behind one interface:

``method="macaulay"``
    The thesis's route (Alg. 2 with f_0 = x_1): the 35×35 Macaulay matrix of (x_1, f_1, f_2, f_3) and the
    Schur complement M_{x1} = A − B D⁻¹ C (8×8, basis 1, x3, x2, x1, x2x3, x1x3, x1x2, x1x2x3). Symbolic
    once: M_{x1} is computed a single time with rational-function coefficients (its only denominator is
    1 − p² − q² − r² + 2pqr, zero exactly for coplanar rays), compiled into a batched kernel; numeric many
    times: the kernel fills M for a batch and the roots come from eigenvectors. Because x ↦ −x maps roots
    to roots, M_{x1} swaps the even and odd monomials and (M_{x1}ᵀ)² restricted to the even ones
    (1, x2x3, x1x3, x1x2) is a 4×4 matrix with eigenvalues x_1² and eigenvectors (1, x2x3, x1x3, x1x2).
``method="fast"``
    Lambda Twist (Persson & Nordberg, ECCV 2018): one real root of a cubic makes a pencil of the
    quadrics degenerate; its two lines give up to four solutions in closed form, elementwise over the
    batch.

Both end with a Gauss–Newton polish of (2.1) and a check of the constraints; a solution that fails the
check is masked, never returned as valid. :func:`poses` with ``method="fast"`` runs one Newton step, the
pose R = Y X⁻¹ and a cheap upper bound of the constraint violation on every candidate (X⁻¹ and the other
per-instance quantities computed once and gathered); the few candidates above the tolerance get the full
polish (three kept steps, a polar step on R, the exact check) before being accepted or masked.

This module is the front door; the pieces live beside it, one concern each: ``_p3p_common`` (reasons,
result tuples, 3-vectors), ``_p3p_macaulay`` (M_{f0} from :mod:`symnum.polys`, the eigen route),
``_p3p_lambda_twist``, ``_p3p_distances`` (the polish by :func:`symnum.polys.newton.newton` and
:func:`distances`), ``_p3p_poses`` (batched :func:`poses`), ``_p3p_single`` (:func:`poses` on one instance
in plain Python floats, the batched results to the last bit) and :mod:`symnum.vision.p3p_regions` (the
régionnement, §2.1.2).
"""

import numpy as np

from ._p3p_common import (  # noqa: F401  (codes and constants: part of the module's interface)
    CHUNK,
    COLLINEAR,
    ILL_POSED,
    METHODS,
    NO_MORE,
    NOT_FINITE,
    REASONS,
    UNVERIFIABLE,
    VALID,
    Distances,
    Poses,
)
from ._p3p_distances import distances, residuals, solution_count
from ._p3p_macaulay import FORM, multiplication_matrix  # noqa: F401
from ._p3p_poses import pose_residuals, poses
from .p3p_regions import (
    change_points,
    complex_roots,
    coplanar_rays,
    count_grid,
    h_function,
    island_vertices,
    jacobian_det,
    jacobian_det_formula,
    phi_jacobian_det,
    zero_crossing_angles,
)

__all__ = [
    "Distances",
    "Poses",
    "REASONS",
    "distances",
    "poses",
    "solution_count",
    "residuals",
    "pose_residuals",
    "coplanar_rays",
    "zero_crossing_angles",
    "jacobian_det",
    "jacobian_det_formula",
    "h_function",
    "phi_jacobian_det",
    "multiplication_matrix",
    "random_instances",
    "complex_roots",
    "count_grid",
    "change_points",
    "island_vertices",
]


# ---------------------------------------------------------------------------------------------------
# Random instances (Lambda Twist's protocol)


def random_instances(n, rng=None, *, kind="generic"):
    """Random well-posed P3P instances: a random camera, three points in front of it at random depths.

    ``kind="generic"`` follows Lambda Twist's protocol: image points uniform in [−1, 1]² on the normalised
    image plane, depths uniform in [0.1, 10], a uniform random rotation and a translation uniform in
    [−5, 5]³. The two special kinds draw the world points instead, uniform in the cube [−2, 2]³:
    ``kind="coplanar"`` then sets their Z to 0 (the three points exactly in the plane Z = 0),
    ``kind="right-angle"`` moves X_3 along X_1X_2 to make the angle at X_1 a right angle; the camera
    looks at their centroid from a uniform random direction, at a distance uniform in [3, 10].

    Returns
    -------
    world : (n, 3, 3), bearings : (n, 3, 3), R : (n, 3, 3), t : (n, 3)

    Examples
    --------
    >>> world, y, R, t = random_instances(5, 0)
    >>> float(pose_residuals(R, t, world, y).max()) < 1e-12
    True
    """
    rng = np.random.default_rng(rng)
    R = _random_rotations(n, rng)
    t = rng.uniform(-5, 5, (n, 3))
    if kind == "generic":
        img = np.concatenate([rng.uniform(-1, 1, (n, 3, 2)), np.ones((n, 3, 1))], axis=-1)
        cam = img * rng.uniform(0.1, 10, (n, 3, 1))
        world = np.einsum("nji,nkj->nki", R, cam - t[:, None])  # X = Rᵀ (x − t)
    else:
        world = rng.uniform(-2, 2, (n, 3, 3))
        if kind == "coplanar":
            world[:, :, 2] = 0.0
        elif kind == "right-angle":
            u = world[:, 1] - world[:, 0]
            v = world[:, 2] - world[:, 0]
            world[:, 2] = (
                world[:, 0] + v - (u * v).sum(-1, keepdims=True) / (u * u).sum(-1, keepdims=True) * u
            )
        else:
            raise ValueError(f"unknown kind {kind!r}")
        # a camera looking at the centroid from a random direction at distance 3..10
        centre = world.mean(axis=1)
        view = _random_rotations(n, rng)
        dist = rng.uniform(3, 10, n)
        position = centre - dist[:, None] * view[:, 2]
        R = view
        t = -np.einsum("nij,nj->ni", R, position)
    cam = np.einsum("nij,nkj->nki", R, world) + t[:, None]
    y = cam / np.linalg.norm(cam, axis=-1, keepdims=True)
    return world, y, R, t


def _random_rotations(n, rng):
    q = rng.standard_normal((n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=1,
    )
