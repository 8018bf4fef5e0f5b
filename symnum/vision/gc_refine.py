"""Levenberg–Marquardt refinement of the cameras and unknown heights (Bondyfalat 2000, Part II §5.1.2), the
scene geometry built into the parametrisation; optionally one intrinsic matrix for all photographs.
"""

import numpy as np

from .gc_linear import _frame, normalize_camera

# ---- Levenberg–Marquardt refinement --------------------------------------------------------------------


def _height_groups(scene):
    """Union of the points sharing a height: horizontal segments, and the O / P horizontal-plane records."""
    parent = {}

    def find(a):
        parent.setdefault(a, a)
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    def union(a, b):
        parent[find(a)] = find(b)

    for seg, members in scene.horizontal.items():
        for p in members:
            union(("p", p), ("s", seg))
    for s1, s2 in list(scene.orthogonal_horizontal) + list(scene.parallel_horizontal):
        union(("s", s1), ("s", s2))
    points = sorted({p for k in scene.images for p in scene.images[k]})
    return {p: find(("p", p)) for p in points}


class _FreeCameras:
    """Each camera its own 11 entries (P[3, 4] = 1 in the normalised frames of :func:`_frame`)."""

    def __init__(self, P0, frame):
        n = len(P0)
        self.n, self.frame = n, frame
        self.Tinv = np.array([np.linalg.inv(t) for t in frame.T])
        Pn = np.array([frame.T[k] @ P0[k] @ np.linalg.inv(frame.D) for k in range(n)])
        self.start = (Pn / Pn[:, 2:3, 3:4]).reshape(n, 12)[:, :11].ravel()

    def cameras(self, theta):
        P = np.concatenate([theta.reshape(self.n, 11), np.ones((self.n, 1))], axis=1).reshape(self.n, 3, 4)
        return self.Tinv @ P @ self.frame.D


class _SharedCameras:
    """One intrinsic matrix A (α, skew, u_0, β, v_0) and a pose per camera: P_k = A [Rot(δ_k) Q_k | t_k].

    Q_k is the orthogonal factor of the starting camera (a reflection when the thesis frame, y vertical, is
    one of the camera's) and δ_k a rotation vector starting at 0 (no singularity near π).
    """

    def __init__(self, P0):
        from scipy.linalg import rq

        self.n = len(P0)
        A_all = []
        for P in P0:
            A, _ = rq(P[:, :3])
            A = A @ np.diag(np.sign(np.diag(A)))
            A_all.append(A / A[2, 2])
        A = np.median(A_all, axis=0)
        poses, self.R0 = [], []
        for P in P0:
            # the pose nearest to A⁻¹ P for the shared A: polar factor (a reflection in the thesis frame)
            M = np.linalg.solve(A, P)
            u, sv, vh = np.linalg.svd(M[:, :3])
            c = sv.mean() * (1.0 if M[2, 3] > 0 else -1.0)  # in front of the camera
            self.R0.append(np.sign(c) * (u @ vh))
            poses.append(np.concatenate([np.zeros(3), M[:, 3] / c]))
        self.R0 = np.array(self.R0)
        self.start = np.concatenate([[A[0, 0], A[0, 1], A[0, 2], A[1, 1], A[1, 2]], np.ravel(poses)])

    def cameras(self, theta):
        from scipy.spatial.transform import Rotation

        au, skew, u0, av, v0 = theta[:5]
        A = np.array([[au, skew, u0], [0.0, av, v0], [0.0, 0.0, 1.0]])
        poses = theta[5:].reshape(self.n, 6)
        R = Rotation.from_rotvec(poses[:, :3]).as_matrix() @ self.R0
        return A @ np.concatenate([R, poses[:, 3:, None]], axis=2)


def refine(scene, P0, shared_intrinsics=False):
    """LM refinement of the cameras and of the unknown heights (scipy ``least_squares``, method "lm").

    Unknowns: the 11 entries of each P (P[3, 4] = 1, normalised frames) — or, with
    ``shared_intrinsics=True``, one intrinsic matrix for all photographs and a pose each — and one height
    per group of points sharing a height (:func:`_height_groups`), except the groups of known height;
    points sit at their map position (X, Z). Residuals: reprojection errors in pixels. The covariance is
    σ̂² (JᵀJ)⁺ with σ̂² = RSS / (m − n), propagated linearly to the entries of P.

    Returns
    -------
    P : (n, 3, 4), std_P : (n, 3, 4), heights : dict, rms : float (pixels, per coordinate)

    Examples
    --------
    >>> from symnum.vision.gc_calibrate import relative_error, calibrate_linear, mire_scene
    >>> scene = mire_scene(sigma=0.1, rng=1)
    >>> P0, _ = calibrate_linear(scene)
    >>> P, std, heights, rms = refine(scene, P0, shared_intrinsics=True)
    >>> bool(0.07 < rms < 0.12), bool(np.all(relative_error(P, scene.cameras) < 1e-3))
    (True, True)
    """
    from scipy.optimize import least_squares

    n = scene.n_cameras
    frame = _frame(scene)
    group_of = {p: g for p, g in _height_groups(scene).items() if scene.map_position(p) is not None}
    known = {group_of[p]: y for p, y in scene.heights.items() if p in group_of}
    free = sorted({g for g in group_of.values() if g not in known}, key=repr)
    col = {g: i for i, g in enumerate(free)}
    obs = [(k, p) for k in range(n) for p in scene.images[k] if p in group_of]
    cams = np.array([k for k, _ in obs])
    xz = np.array([scene.map_position(p) for _, p in obs], dtype=float)
    pix = np.array([scene.images[k][p] for k, p in obs], dtype=float)
    gidx = np.array([col.get(group_of[p], -1) for _, p in obs])
    ybase = np.array([known.get(group_of[p], 0.0) for _, p in obs])
    if shared_intrinsics:
        # Start from the free refinement: the per-camera intrinsics are then close to each other.
        P0 = refine(scene, P0)[0]
    model = _SharedCameras(P0) if shared_intrinsics else _FreeCameras(P0, frame)
    size = len(model.start)
    start = np.concatenate([model.start, _initial_heights(scene, P0, group_of, free)])

    def residual(theta):
        P = model.cameras(theta[:size])
        ys = theta[size:]
        y = np.where(gidx >= 0, ys[np.maximum(gidx, 0)] if len(ys) else 0.0, ybase)
        W = np.stack([xz[:, 0], y, xz[:, 1], np.ones(len(y))], axis=1)
        h = np.einsum("nij,nj->ni", P[cams], W)
        return (h[:, :2] / h[:, 2:3] - pix).ravel()

    fit = least_squares(residual, start, method="lm", x_scale="jac", xtol=1e-12, ftol=1e-12, gtol=1e-12)
    dof = max(fit.fun.size - fit.x.size, 1)
    cov = (2 * fit.cost / dof) * np.linalg.pinv(fit.jac.T @ fit.jac)
    P = normalize_camera(model.cameras(fit.x[:size]))
    std = _std_of_cameras(lambda th: normalize_camera(model.cameras(th)), fit.x[:size], cov[:size, :size])
    ys = fit.x[size:]
    heights = {p: (known[g] if g in known else float(ys[col[g]])) for p, g in group_of.items()}
    return P, std, heights, float(np.sqrt(np.mean(fit.fun**2)))


def _std_of_cameras(cameras, theta, cov):
    """Standard deviations of the entries of cameras(θ) by linear propagation of cov (central differences)."""
    J = np.empty((cameras(theta).size, theta.size))
    for j in range(theta.size):
        h = 1e-6 * max(abs(theta[j]), 1e-3)
        d = np.zeros_like(theta)
        d[j] = h
        J[:, j] = (cameras(theta + d) - cameras(theta - d)).ravel() / (2 * h)
    std = np.sqrt(np.maximum(np.einsum("ij,jk,ik->i", J, cov, J), 0)).reshape(cameras(theta).shape)
    std[..., 2, 3] = np.nan  # fixed by the normalisation
    return std


def _initial_heights(scene, P, group_of, free):
    """Linear triangulation of each free height group from the linear cameras (Y only: X, Z are known)."""
    out = np.zeros(len(free))
    for i, g in enumerate(free):
        A, b = [], []
        for k in range(scene.n_cameras):
            for p, gp in group_of.items():
                if gp != g or p not in scene.images[k]:
                    continue
                X, Z = scene.map_position(p)
                x, y = scene.images[k][p]
                for row in (P[k][0] - x * P[k][2], P[k][1] - y * P[k][2]):
                    A.append(row[1])
                    b.append(-(row[0] * X + row[2] * Z + row[3]))
        out[i] = np.dot(A, b) / np.dot(A, A)
    return out
