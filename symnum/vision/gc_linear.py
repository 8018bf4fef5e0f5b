"""The linear (SVD) calibration pipeline of Bondyfalat 2000, Part II ch. 3–4 (spec part2-3 §2.4–2.5), on the
constraint rows of :mod:`symnum.vision.gc_constraints`, and its numerical building blocks.
"""

from dataclasses import dataclass

import numpy as np

from symnum.vision import camera
from symnum.vision import gc_constraints as gc

# ---- numerical building blocks --------------------------------------------------------------------------


def homogeneous_lstsq(rows):
    """Unit x minimising ‖A x‖ (the SVD's last right singular vector) and the ratio σ_min / σ_next.

    Rows are scaled to unit norm first (equilibration). A ratio near 1 means x is not determined.

    Examples
    --------
    >>> x, ratio = homogeneous_lstsq([[1.0, -1.0], [2.0, -2.0]])
    >>> np.round(np.abs(x), 6).tolist(), ratio < 1e-15
    ([0.707107, 0.707107], True)
    """
    A = np.asarray(rows, dtype=float)
    norms = np.linalg.norm(A, axis=1, keepdims=True)
    A = A / np.where(norms > 0, norms, 1.0)
    _, s, vh = np.linalg.svd(A, full_matrices=False)
    if A.shape[0] < A.shape[1] - 1:
        raise ValueError(f"{A.shape[0]} equations cannot determine {A.shape[1]} homogeneous unknowns")
    ratio = float(s[-1] / s[-2]) if A.shape[0] >= A.shape[1] and s[-2] > 0 else 0.0
    return vh[-1], ratio


def fit_line(points):
    """Total-least-squares line (a, b, c), a² + b² = 1, through 2D points (n ≥ 2): a x + b y + c = 0.

    Examples
    --------
    >>> np.round(fit_line([[0.0, 1.0], [2.0, 1.0], [5.0, 1.0]]), 12).tolist()
    [0.0, 1.0, -1.0]
    """
    p = np.asarray(points, dtype=float)
    if len(p) < 2:
        raise ValueError("a line needs at least two points")
    c = p.mean(axis=0)
    normal = np.linalg.svd(p - c)[2][-1]
    if normal[np.argmax(np.abs(normal))] < 0:
        normal = -normal
    return np.array([normal[0], normal[1], -normal @ c])


def _centre_scale(xy):
    """Centroid c of 2D points and the scale s that makes their RMS radius √2 about it."""
    xy = np.asarray(xy, dtype=float)
    c = xy.mean(axis=0)
    return c, np.sqrt(2.0) / np.sqrt(((xy - c) ** 2).sum(axis=1).mean())


def _similarity(xy):
    """3×3 similarity moving the centroid of 2D points to 0 and their RMS radius to √2."""
    c, s = _centre_scale(xy)
    return np.array([[s, 0, -s * c[0]], [0, s, -s * c[1]], [0, 0, 1.0]])


def normalize_camera(P):
    """P / P[..., 2, 3] (the normalisation of Table 5.2).

    Examples
    --------
    >>> normalize_camera(np.full((3, 4), 2.0))[0, 0]
    np.float64(1.0)
    """
    P = np.asarray(P, dtype=float)
    return P / P[..., 2:3, 3:4]


def relative_error(P, truth):
    """‖P − P_true‖_F / ‖P_true‖_F per camera, both normalised to P[3, 4] = 1.

    Examples
    --------
    >>> float(relative_error(2 * np.eye(3, 4) + 1, np.eye(3, 4) + 0.5))
    0.0
    """
    a, b = normalize_camera(P), normalize_camera(truth)
    return np.linalg.norm(a - b, axis=(-2, -1)) / np.linalg.norm(b, axis=(-2, -1))


def camera_intrinsics(P):
    """Intrinsics (α_u, α_v, θ, u_0, v_0) of projection matrices, from K ∝ M Mᵀ (M = P[:, :3]).

    Examples
    --------
    >>> P = camera.synthetic_views(1)[0]
    >>> np.round(camera_intrinsics(P).as_tuple()[0], 4).tolist()
    [1345.7805]
    """
    M = np.asarray(P, dtype=float)[..., :3]
    return camera.intrinsics_from_K(M @ np.swapaxes(M, -1, -2))


# ---- the linear pipeline ---------------------------------------------------------------------------------


@dataclass
class _Frame:
    """Normalised coordinates: per-photograph similarities T_k and the world similarity D (4×4)."""

    T: list
    D: np.ndarray
    scale: float

    def world(self, X, Y, Z):
        return self.D @ np.array([X, Y, Z, 1.0])


def _frame(scene):
    T = [_similarity(np.array(list(scene.images[k].values()))) for k in range(scene.n_cameras)]
    c, s = _centre_scale(list(scene.map_points.values()))
    y0 = float(np.mean(list(scene.heights.values()))) if scene.heights else 0.0
    # Keeps the vertical axis and angles: X' = s(X − c_X), Y' = s(Y − y0), Z' = s(Z − c_Z).
    D = np.array([[s, 0, 0, -s * c[0]], [0, s, 0, -s * y0], [0, 0, s, -s * c[1]], [0, 0, 0, 1.0]])
    return _Frame(T, D, s)


def _image_points(scene, frame, k, ids):
    pix = np.array([scene.images[k][i] for i in ids], dtype=float)
    h = np.concatenate([pix, np.ones((len(ids), 1))], axis=1)
    return h @ frame.T[k].T


def _segment_lines(scene, frame, k):
    """Image line of every vertical and horizontal segment seen (≥ 2 points) in photograph k."""
    lines = {}
    for seg, members in {**scene.vertical, **scene.horizontal}.items():
        seen = [p for p in members if p in scene.images[k]]
        if len(seen) >= 2:
            h = _image_points(scene, frame, k, seen)
            lines[seg] = fit_line(h[:, :2])
    return lines


def _normalized_plane(scene, frame, plane_id):
    # A plane transforms by the inverse transpose of the point map.
    pi = scene.plane(plane_id) @ np.linalg.inv(frame.D)
    return pi / np.linalg.norm(pi)


def _basis_orthogonal(p2):
    """3×2 orthonormal basis of P²⊥: f = basis · g removes the kernel of [P²]_× from the unknowns."""
    return np.linalg.svd(p2[None, :])[2][1:].T


def _camera_base(scene, frame, k, lines, cond):
    """Steps 1–3 for photograph k: P² (unit), F̃ = [P²]_× f and the base matrix B."""
    vert = np.array([lines[s] for s in scene.vertical if s in lines])
    if len(vert) < 2:
        raise ValueError(f"photograph {k}: P² needs the images of at least two vertical segments")
    p2, cond[f"P2[{k}]"] = homogeneous_lstsq(vert)
    # One batched kernel call per constraint type: photo/map matches (3.2), then Cor. 3.
    matched = [p for p in scene.images[k] if scene.map_position(p) is not None]
    xz = np.array([scene.map_position(p) for p in matched], dtype=float).reshape(-1, 2)
    m_c = np.stack([xz[:, 0], np.zeros(len(xz)), xz[:, 1], np.ones(len(xz))], axis=1) @ frame.D.T
    rows = [gc.map_match_rows(p2, _image_points(scene, frame, k, matched), m_c @ gc.MAP_CAMERA.T)]
    par = [(pl, a, b) for pl, a, b in scene.parallel_vertical if a in lines and b in lines]
    if par:
        planes = np.array([_normalized_plane(scene, frame, pl) for pl, _, _ in par])
        u, v = (np.array([lines[r[i]] for r in par]) for i in (1, 2))
        rows.append(gc.vertical_plane_parallelism_rows(p2, planes, u, v))
    rows = np.concatenate(rows)
    basis = _basis_orthogonal(p2)
    # f = basis g (g 2×3): row_g[a, j] = Σ_i row_f[i, j] basis[i, a].
    rows_g = np.einsum("nij,ia->naj", np.array(rows).reshape(-1, 3, 3), basis).reshape(len(rows), 6)
    g, cond[f"f[{k}]"] = homogeneous_lstsq(rows_g)
    F = gc.fundamental_from_f(p2, basis @ g.reshape(2, 3))
    return gc.base_matrix(p2, F)


def _pair_rows(scene, frame, bases, n):
    """Rows of the Prop. 49 system: unknowns (l_{K,2}) then δ_{K,i} = l_{K,i} − l_{K+1,i}, i = 1, 3, 4."""
    rows = []
    for a in range(n):
        for b in range(a + 1, n):
            common = [p for p in scene.images[a] if p in scene.images[b]]
            if not common:
                continue
            mp, mq = _image_points(scene, frame, a, common), _image_points(scene, frame, b, common)
            coeff = np.einsum("nj,kjl,nl->nk", mq, gc.structured_fundamental_basis(bases[a], bases[b]), mp)
            # q = (l_{a,2}, l_{b,2}, l_{b,i} − l_{a,i}) and l_{b,i} − l_{a,i} = −Σ_{a ≤ K < b} δ_{K,i}.
            to_unknowns = np.zeros((5, n + 3 * (n - 1)))
            to_unknowns[0, a] = to_unknowns[1, b] = 1.0
            for i in range(3):
                for K in range(a, b):
                    to_unknowns[2 + i, n + 3 * K + i] = -1.0
            rows.append(coeff @ to_unknowns)
    return np.concatenate(rows)


def _constants(v, n):
    """x_K = (x_1, x_2, x_3, x_4) of the generic camera (4.3) from the normalised solution v (l_{A,2} = 1)."""
    x = np.zeros((n, 4))
    for K in range(n):
        x[K, 1] = v[K]
        for i, col in enumerate((0, 2, 3)):
            x[K, col] = sum(v[n + 3 * J + i] for J in range(K))
    return x


def _global_l13(scene, frame, bases, x, lines_all, cond):
    rows = []
    planes = {pl: _normalized_plane(scene, frame, pl) for pl, _, _ in scene.orthogonal_vertical}
    for k, lines in enumerate(lines_all):
        ortho = [(pl, seg) for pl, _vseg, seg in scene.orthogonal_vertical if seg in lines]
        if ortho:
            pis = np.array([planes[pl] for pl, _ in ortho])
            rows.append(
                gc.generic_vertical_plane_orthogonality_rows(
                    bases[k], pis, np.array([lines[seg] for _, seg in ortho]), x[k]
                )
            )
        par = [(a, b) for a, b in scene.parallel_horizontal if a in lines and b in lines]
        if par:
            u, v = (np.array([lines[r[i]] for r in par]) for i in (0, 1))
            rows.append(gc.generic_horizontal_plane_parallelism_rows(bases[k], u, v, x[k]))
    if not rows:
        raise ValueError("l_1, l_3 need 'o' (orthogonality in a vertical plane) or 'P' records")
    rows = np.concatenate(rows)
    if np.linalg.matrix_rank(rows[:, 1:] / np.abs(rows).max(), tol=1e-9) < 2:
        # e.g. every 'o' record in planes X = const: (4.4) then carries no l_1 (its coefficient is π_3)
        raise ValueError("l_1, l_3 are not determined: the 'o' / 'P' records constrain only one of them")
    h, cond["l1_l3"] = homogeneous_lstsq(rows)  # (1, l_1, l_3) up to scale: normalise the first to 1
    return h[1] / h[0], h[2] / h[0]


def _global_l24(scene, frame, bases, x, l1, l3):
    """l_2 and t = l_2 l_4 from m × (l_2 a + t P² + Y P²) = 0 at the points of known height (§4.2.2)."""
    A, rhs = [], []
    for point, y in scene.heights.items():
        xz = scene.map_position(point)
        if xz is None:
            raise ValueError(f"point {point} of known height has no map position")
        M = frame.world(xz[0], y, xz[1])
        for k in range(scene.n_cameras):
            if point not in scene.images[k]:
                continue
            m = _image_points(scene, frame, k, [point])[0]
            Pk0 = gc.generic_matrix(bases[k], x[k], [l1, 1.0, l3, 0.0])  # l_2 = 1, l_4 = 0: Pk0 M = a + Y P²
            p2 = bases[k][:, 1]
            a = Pk0 @ M - M[1] * p2
            A.append(np.stack([np.cross(m, a), np.cross(m, p2)], axis=1))
            rhs.append(-M[1] * np.cross(m, p2))
    if len(A) < 2:
        raise ValueError("l_2, l_4 need two image observations of points of known height")
    sol = np.linalg.lstsq(np.concatenate(A), np.concatenate(rhs), rcond=None)[0]
    return sol[0], sol[1] / sol[0]


def calibrate_linear(scene):
    """The SVD-only multi-camera method (§4.1.3 and §4.2.2; the thesis's MAPLE code, Table 5.2).

    With a single photograph it is the one-photograph method of chapter 3 (§3.1–3.4: P², F, P_0, then
    (λ, μ_1, μ_3) and the two heights).

    Returns
    -------
    P : ndarray (n, 3, 4)
        Pixel projection matrices, P[3, 4] = 1.
    conditioning : dict
        σ_min/σ_next of each SVD step.

    Examples
    --------
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> scene = mire_scene(sigma=0.0)
    >>> P, cond = calibrate_linear(scene)
    >>> float(relative_error(P, scene.cameras).max()) < 1e-10
    True
    """
    P, cond, _ = _linear(scene)
    return P, cond


def _linear(scene):
    n = scene.n_cameras
    if n < 1:
        raise ValueError("the scene has no photograph")
    frame, cond = _frame(scene), {}
    lines_all = [_segment_lines(scene, frame, k) for k in range(n)]
    bases = [_camera_base(scene, frame, k, lines_all[k], cond) for k in range(n)]
    if n == 1:  # chapter 3: one photograph + the map, (3.4)/(3.7) are (4.4)/(4.6) with x = (0, 1, 0, 0)
        v = np.ones(1)
    else:
        v, cond["cameras"] = homogeneous_lstsq(_pair_rows(scene, frame, bases, n))
    x = _constants(v / v[0], n)
    l1, l3 = _global_l13(scene, frame, bases, x, lines_all, cond)
    l2, l4 = _global_l24(scene, frame, bases, x, l1, l3)
    P_norm = np.array([gc.generic_matrix(bases[k], x[k], [l1, l2, l3, l4]) for k in range(n)])
    P = np.array([np.linalg.inv(frame.T[k]) @ P_norm[k] @ frame.D for k in range(n)])
    return normalize_camera(P), cond, lines_all
