"""The pinhole camera: intrinsic matrix, projection matrices, a synthetic calibration target, pixel noise.

Bondyfalat 2000, Part I ch. 2 §2.2.1: P = A [R | t] with (Prop. 14, eq. (2.7))
A = [[α_u, −α_u cot θ, u_0], [0, α_v / sin θ, v_0], [0, 0, 1]], and the dual image of the absolute conic
K = A Aᵀ (Prop. 15). Arrays are batched over leading axes.
"""

from dataclasses import dataclass

import numpy as np

from symnum._compat import deprecated_attribute, renamed_keywords

__all__ = [
    "THESIS_K",
    "THESIS_INTRINSICS",
    "Intrinsics",
    "intrinsic_matrix",
    "intrinsics_from_K",
    "K_from_vector",
    "projection_matrix",
    "project",
    "look_at",
    "calibration_target",
    "add_noise",
    "hartley_normaliser",
    "synthetic_views",
]

# Table 2.3's "solution théorique" (K11, K22, K12, K13, K23) with K33 = 1 (spec §6.3).
THESIS_K = (1.879433704406167e6, 3.974966933796428e6, 51059.70192167550, 261.3578754202898, 201.1541099294620)


@renamed_keywords(valid="mask")
@dataclass(frozen=True)
class Intrinsics:
    """Intrinsic parameters decoded from K, batched; `mask` is False where K is not a camera.

    Attributes
    ----------
    alpha_u, alpha_v, theta, u0, v0 : ndarray
        NaN where not valid.
    mask : ndarray of bool
        True where K is a camera (the validity word of every batched symnum result). ``valid`` is its
        deprecated alias (attribute and keyword).
    reason : ndarray of str
        "" when valid, else why not ("not positive definite" — the "*" of Table 2.3 —, "not finite").
    residual : ndarray or None
        ``‖A Aᵀ − K‖_F / ‖K‖_F`` of the decoding (K scaled to K33 = 1); NaN where not valid.

    Examples
    --------
    >>> cam = intrinsics_from_K(intrinsic_matrix(800.0, 900.0, np.pi / 2, 256.0, 250.0) @ np.eye(3))
    >>> bool(cam.mask), cam.reason.item()
    (False, 'not positive definite')
    """

    alpha_u: np.ndarray
    alpha_v: np.ndarray
    theta: np.ndarray
    u0: np.ndarray
    v0: np.ndarray
    mask: np.ndarray
    reason: np.ndarray
    residual: np.ndarray = None

    valid = deprecated_attribute("mask")

    def as_tuple(self):
        return self.alpha_u, self.alpha_v, self.theta, self.u0, self.v0

    def matrix(self):
        """The intrinsic matrix A (NaN where not valid)."""
        return intrinsic_matrix(*self.as_tuple())


def intrinsic_matrix(alpha_u, alpha_v, theta, u0, v0):
    """A(α_u, α_v, θ, u_0, v_0) (Bondyfalat 2000, Prop. 14, eq. (2.7)), shape ``batch + (3, 3)``.

    Examples
    --------
    >>> intrinsic_matrix(800.0, 900.0, np.pi / 2, 256.0, 256.0).round(6)
    array([[800.,  -0., 256.],
           [  0., 900., 256.],
           [  0.,   0.,   1.]])
    """
    alpha_u, alpha_v, theta, u0, v0 = np.broadcast_arrays(
        *(np.asarray(v, dtype=float) for v in (alpha_u, alpha_v, theta, u0, v0))
    )
    a = np.zeros(alpha_u.shape + (3, 3))
    a[..., 0, 0] = alpha_u
    a[..., 0, 1] = -alpha_u / np.tan(theta)
    a[..., 0, 2] = u0
    a[..., 1, 1] = alpha_v / np.sin(theta)
    a[..., 1, 2] = v0
    a[..., 2, 2] = 1.0
    return a


def K_from_vector(k):
    """K (3×3) from (K11, K22, K12, K13, K23) with K33 = 1, the unknown order of Table 2.3.

    Examples
    --------
    >>> K_from_vector([4.0, 9.0, 1.0, 1.0, 2.0])
    array([[4., 1., 1.],
           [1., 9., 2.],
           [1., 2., 1.]])
    """
    k = np.asarray(k, dtype=float)
    k11, k22, k12, k13, k23 = np.moveaxis(k, -1, 0)
    one = np.ones_like(k11)
    return np.stack(
        [np.stack([k11, k12, k13], -1), np.stack([k12, k22, k23], -1), np.stack([k13, k23, one], -1)], -2
    )


def intrinsics_from_K(K):
    """Decode K = A Aᵀ into (α_u, α_v, θ, u_0, v_0) (spec §6.2 [C]); K is scaled to K33 = 1.

    u_0 = K13, v_0 = K23, a = K11 − u_0², b = K22 − v_0², c = K12 − u_0 v_0, cos θ = −c/√(ab),
    α_u = sin θ √a, α_v = sin θ √b. A K that is not positive definite (a ≤ 0, b ≤ 0, |cos θ| ≥ 1 — the
    "*" complex entries of Table 2.3) is reported in `reason` and never returned as a camera.

    Parameters
    ----------
    K : array_like, shape ``batch + (3, 3)``, or ``batch + (5,)`` as (K11, K22, K12, K13, K23)

    Returns
    -------
    Intrinsics

    Examples
    --------
    The theoretical camera of Table 2.3 (Bondyfalat 2000, §2.2.2):

    >>> cam = intrinsics_from_K(K_from_vector(THESIS_K))
    >>> np.round(cam.as_tuple(), 7).tolist()
    [1345.7805108, 1983.5580892, 1.5702293, 261.3578754, 201.1541099]
    >>> intrinsics_from_K(K_from_vector([0.0, 0, 0, 0, 0])).reason.item()
    'not positive definite'
    """
    K = np.asarray(K, dtype=float)
    if K.shape[-1] == 5:
        K = K_from_vector(K)
    with np.errstate(all="ignore"):
        K = K / K[..., 2:3, 2:3]
        u0, v0 = K[..., 0, 2], K[..., 1, 2]
        a, b = K[..., 0, 0] - u0 * u0, K[..., 1, 1] - v0 * v0
        c = K[..., 0, 1] - u0 * v0
        cos = -c / np.sqrt(a * b)
        theta = np.arccos(cos)
        alpha_u, alpha_v = np.sin(theta) * np.sqrt(a), np.sin(theta) * np.sqrt(b)
    finite = np.isfinite(K).all(axis=(-2, -1))
    positive = (a > 0) & (b > 0) & (np.abs(cos) < 1)
    reason = np.where(~finite, "not finite", np.where(~positive, "not positive definite", ""))
    valid = finite & positive
    out = [np.where(valid, v, np.nan) for v in (alpha_u, alpha_v, theta, u0, v0)]
    with np.errstate(all="ignore"):
        A = intrinsic_matrix(*out)
        residual = np.linalg.norm(A @ np.swapaxes(A, -1, -2) - K, axis=(-2, -1)) / np.linalg.norm(
            K, axis=(-2, -1)
        )
    return Intrinsics(*out, valid, reason, np.where(valid, residual, np.nan))


THESIS_INTRINSICS = tuple(float(v) for v in intrinsics_from_K(K_from_vector(THESIS_K)).as_tuple())


def projection_matrix(A, R, t):
    """P = A [R | t] (Bondyfalat 2000, Prop. 16), shape ``batch + (3, 4)``.

    Examples
    --------
    >>> projection_matrix(np.eye(3), np.eye(3), np.array([1.0, 2, 3]))[:, 3]
    array([1., 2., 3.])
    """
    R, t = np.asarray(R, dtype=float), np.asarray(t, dtype=float)
    return np.asarray(A, dtype=float) @ np.concatenate([R, t[..., None]], axis=-1)


def project(P, X):
    """Pixels of the 3D points X (``(..., n, 3)``) through P (``(..., 3, 4)``): shape ``(..., n, 2)``.

    Examples
    --------
    >>> project(np.hstack([np.eye(3), np.zeros((3, 1))]), np.array([[2.0, 4.0, 2.0]]))
    array([[1., 2.]])
    """
    X = np.asarray(X, dtype=float)
    h = np.einsum("...ij,...nj->...ni", P, np.concatenate([X, np.ones(X.shape[:-1] + (1,))], -1))
    return h[..., :2] / h[..., 2:3]


def look_at(centre, target, up=(0.0, 0.0, 1.0)):
    """(R, t) of a camera at `centre` looking at `target` (x_cam = R X + t, image y axis down).

    Examples
    --------
    >>> R, t = look_at([0.0, -10, 0], [0.0, 0, 0])
    >>> bool(np.allclose(R @ [0.0, 0, 0] + t, [0, 0, 10]))
    True
    """
    centre, target, up = (np.asarray(v, dtype=float) for v in (centre, target, up))
    z = target - centre
    z = z / np.linalg.norm(z, axis=-1, keepdims=True)
    x = np.cross(z, up)
    x = x / np.linalg.norm(x, axis=-1, keepdims=True)
    y = np.cross(z, x)
    R = np.stack([x, y, z], axis=-2)
    return R, -np.einsum("...ij,...j->...i", R, centre)


def calibration_target(n=8, spacing=10.0):
    """The synthetic "mire": two orthogonal planar n×n grids (Bondyfalat 2000, intro footnote 2).

    Grid 1 lies in the plane X = 0 and grid 2 in the plane Y = 0; they share the vertical Z axis.

    Returns
    -------
    ndarray (2 n², 3)

    Examples
    --------
    >>> calibration_target().shape
    (128, 3)
    """
    s = spacing * np.arange(1, n + 1)
    u, v = (g.ravel() for g in np.meshgrid(s, s - spacing))
    zero = np.zeros_like(u)
    return np.concatenate([np.stack([zero, u, v], -1), np.stack([u, zero, v], -1)])


def add_noise(points, sigma, rng=None):
    """Centred Gaussian pixel noise of standard deviation `sigma` (Table 2.2's err).

    Examples
    --------
    >>> add_noise(np.zeros((3, 2)), 0.0).tolist()
    [[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]
    """
    rng = np.random.default_rng(rng)
    points = np.asarray(points, dtype=float)
    return points + sigma * rng.standard_normal(points.shape) if sigma else points.copy()


def hartley_normaliser(points):
    """Hartley's normalising similarity of each batch of 2D points: centroid to 0, mean distance √2.

    Returns ``(..., 3, 3)`` for points ``(..., n, 2)``; used before every linear estimate from pixels
    (the 8-point method, vanishing points) so that the design matrices are well conditioned.

    Examples
    --------
    >>> x = np.array([[0.0, 0.0], [2.0, 0.0], [5.0, 3.0]])
    >>> y = (hartley_normaliser(x) @ np.c_[x, np.ones(3)].T).T[:, :2]
    >>> bool(np.allclose(y.mean(axis=0), 0)), bool(np.isclose(np.linalg.norm(y, axis=1).mean(), np.sqrt(2)))
    (True, True)
    """
    points = np.asarray(points, dtype=float)
    mean = points.mean(axis=-2)
    scale = np.sqrt(2) / np.linalg.norm(points - mean[..., None, :], axis=-1).mean(axis=-1)
    T = np.zeros(points.shape[:-2] + (3, 3))
    T[..., 0, 0] = T[..., 1, 1] = scale
    T[..., :2, 2] = -scale[..., None] * mean
    T[..., 2, 2] = 1.0
    return T


def synthetic_views(n_views=3, intrinsics=THESIS_INTRINSICS, rng=None, distance=600.0, spread=0.35):
    """Projection matrices of `n_views` cameras with the same intrinsics looking at the target.

    The centres lie around the target's corner on the side of both grids, at `distance`, with directions
    jittered by `spread` radians; rng=None gives a fixed generic configuration.

    Returns
    -------
    P : (n_views, 3, 4), A : (3, 3), poses : list of (R, t)

    Examples
    --------
    >>> P, A, _ = synthetic_views(3)
    >>> pix = project(P, calibration_target())
    >>> pix.shape, bool((pix > 0).all() and (pix < 512).all())
    ((3, 128, 2), True)
    """
    rng = np.random.default_rng(12345 if rng is None else rng)
    A = intrinsic_matrix(*intrinsics)
    target = np.array([40.0, 40.0, 35.0])
    P, poses = [], []
    for k in range(n_views):
        # Directions far apart in azimuth and elevation, and a roll: rotations about parallel axes are
        # critical motions for Kruppa's equations.
        phase = 2 * np.pi * k / n_views
        azimuth = np.pi / 4 + 0.45 * np.cos(phase) + spread * rng.uniform(-0.5, 0.5)
        elevation = 0.45 + 0.35 * np.sin(phase) + spread * rng.uniform(-0.5, 0.5)
        direction = np.array(
            [np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)]
        )
        roll = 0.4 * np.sin(phase + 1.0) + spread * rng.uniform(-0.5, 0.5)
        up = np.array([np.sin(roll), 0.0, np.cos(roll)])
        R, t = look_at(target + distance * direction, target + rng.uniform(-5, 5, 3), up)
        P.append(projection_matrix(A, R, t))
        poses.append((R, t))
    return np.array(P), A, poses
