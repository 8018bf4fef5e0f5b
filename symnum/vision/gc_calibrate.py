"""Multi-camera calibration from photographs, a map and scene geometry (Bondyfalat 2000, Part II ch. 3–5).

The pipeline of spec part2-3 §2.4–2.5, every linear step a homogeneous least-squares problem solved by SVD
(as the thesis's MAPLE code, §5.1.2), on the constraint rows of :mod:`symnum.vision.gc_constraints`:

1. per photograph, P² (the vertical vanishing point) from the images of vertical segments (§3.1);
2. per photograph, the photo↔map fundamental matrix F = [P²]_× f from photo/map matches and Cor. 3 (§3.2),
   then the base matrix B = (P_0¹, P², P_0³, P_0⁴) (Prop. 43);
3. the 9-unknown (for three cameras) linear system of the photo↔photo matches (Prop. 49, §4.1.3);
4. the two global parameters l_1, l_3 from (4.4) and (4.6) (§4.2.2);
5. l_2, l_4 from two points of known height (§4.2.2);

(with one photograph, steps 1, 2, 4, 5 are the one-photograph method of chapter 3), then a
Levenberg–Marquardt refinement (:func:`scipy.optimize.least_squares`, MINPACK, as the thesis's C++
code) of the cameras and of the unknown heights, with the scene geometry built into the parametrisation
(points of a vertical segment share the map position, points of a horizontal segment share a height), which
reports residuals and a covariance-style standard deviation of every camera entry; optionally with one
intrinsic matrix shared by all photographs (``shared_intrinsics=True``).

Image and world coordinates are normalised internally (a similarity of each photograph, and a similarity
of the world that keeps the vertical axis) — the thesis does not say so; it keeps the SVD steps well
conditioned and changes no constraint (all are similarity invariant).

:func:`mire_scene` builds the synthetic two-face 8×8 "mire" of §5.1 (Table 5.1's records, the map, three
cameras, Gaussian pixel noise) on :func:`symnum.vision.camera.calibration_target`.

Examples
--------
>>> from symnum.vision import gc_calibrate
>>> scene = gc_calibrate.mire_scene(sigma=0.0)
>>> result = gc_calibrate.calibrate(scene, refine=False)
>>> float(gc_calibrate.relative_error(result.P, scene.cameras).max()) < 1e-10
True
"""

from dataclasses import dataclass, field

import numpy as np

from symnum.vision import camera
from symnum.vision import gc_constraints as gc

__all__ = [
    "Scene",
    "Calibration",
    "TABLE_5_2_SIGMAS",
    "mire_scene",
    "homogeneous_lstsq",
    "fit_line",
    "calibrate",
    "calibrate_linear",
    "refine",
    "normalize_camera",
    "relative_error",
    "camera_intrinsics",
]

#: The noise levels (pixels) of Table 5.2 (spec §3.2, §11.1 B).
TABLE_5_2_SIGMAS = (0.0, 1e-4, 5e-4, 1e-3, 5e-3, 0.01, 0.05, 0.1, 0.5, 1.0, 1.5, 2.0)


@dataclass
class Scene:
    """Photographs of a scene, its map and its geometric description (the records of Table 5.1).

    Attributes
    ----------
    images : dict
        ``camera index -> {point id: (x, y) pixels}`` (the ``*.data`` files).
    map_points : dict
        ``id -> (X, Z)`` map coordinates of vertical segments and of points (the map file).
    vertical : dict
        ``V`` records: vertical segment id -> point ids.
    horizontal : dict
        ``S`` records: horizontal segment id -> point ids.
    planes : dict
        ``H`` records: vertical plane id -> vertical segment ids.
    orthogonal_vertical : list of (plane, vertical segment, segment)
        ``o`` records.
    parallel_vertical : list of (plane, segment, segment)
        ``p`` records.
    orthogonal_horizontal : list of (segment, segment)
        ``O`` records (printed "0" in the thesis).
    parallel_horizontal : list of (segment, segment)
        ``P`` records.
    heights : dict
        ``point id -> Y`` for (at least) two points of known height.
    cameras : ndarray (n, 3, 4) or None
        The true projection matrices (synthetic scenes), world (X, Y vertical, Z).
    points : dict or None
        ``point id -> (X, Y, Z)`` true positions (synthetic scenes).
    """

    images: dict
    map_points: dict
    vertical: dict
    horizontal: dict
    planes: dict
    orthogonal_vertical: list = field(default_factory=list)
    parallel_vertical: list = field(default_factory=list)
    orthogonal_horizontal: list = field(default_factory=list)
    parallel_horizontal: list = field(default_factory=list)
    heights: dict = field(default_factory=dict)
    cameras: np.ndarray = None
    points: dict = None

    @property
    def n_cameras(self):
        return len(self.images)

    def map_position(self, point):
        """(X, Z) of a point: its own map entry or that of its vertical segment (None if unknown)."""
        if point in self.map_points and point not in self.vertical:
            return self.map_points[point]
        for seg, members in self.vertical.items():
            if point in members and seg in self.map_points:
                return self.map_points[seg]
        return None

    def plane(self, plane_id):
        """Π = (π_1, 0, π_3, π_4) of a vertical plane, from the map points of its vertical segments."""
        xz = np.array([self.map_points[s] for s in self.planes[plane_id]], dtype=float)
        line = fit_line(xz)
        return np.array([line[0], 0.0, line[1], line[2]])


@dataclass
class Calibration:
    """Result of :func:`calibrate`.

    Attributes
    ----------
    P : ndarray (n, 3, 4)
        Projection matrices in pixels, normalised to P[3, 4] = 1 (Table 5.2's normalisation).
    P_linear : ndarray (n, 3, 4)
        The SVD-only estimate (the thesis's MAPLE implementation), same normalisation.
    std_P : ndarray (n, 3, 4) or None
        Covariance-style standard deviations of the entries of P (NaN for the fixed P[3, 4]).
    heights : dict
        Estimated height of every point (id -> Y).
    residuals : dict
        ``"reprojection_rms"`` (pixels per coordinate, after refinement; points at their map position and
        fitted heights), ``"reprojection_rms_linear"`` (the same for the SVD estimate, heights
        triangulated), ``"epipolar_rms"`` (pixels, photo↔photo, from F_{P,Q} (4.2); NaN for one
        photograph) and the singular-value ratios ``"conditioning"`` of each SVD step (smallest / next:
        near 1 means the solution is not determined).
    refined : bool
    """

    P: np.ndarray
    P_linear: np.ndarray
    std_P: np.ndarray = None
    heights: dict = field(default_factory=dict)
    residuals: dict = field(default_factory=dict)
    refined: bool = False


# ---- the synthetic mire ---------------------------------------------------------------------------------


def mire_scene(
    sigma=0.0,
    rng=None,
    intrinsics=camera.THESIS_INTRINSICS,
    n_views=3,
    n=8,
    spacing=10.0,
    points=None,
    cameras=None,
):
    """The synthetic calibration target of §5.1 ("mire"): two orthogonal vertical n×n grids, map, cameras.

    By default the 3D points are :func:`symnum.vision.camera.calibration_target` (ids 1…2n², row-major per
    face as in the spec's [REC] of Table 5.1), written in the thesis's frame (X, Y vertical, Z): face 1 is the
    plane X = 0 and face 2 the plane Z = 0, and the cameras are :func:`~symnum.vision.camera.synthetic_views`.
    Records: vertical segments 200… (columns), horizontal segments 300… (rows), planes 400, 401, the ``o``
    records 500…/600…, ``p`` 700…, ``O`` 800…; the heights of the first and last points are known. Noise is
    centred Gaussian of std `sigma` pixels.

    Parameters
    ----------
    points : array_like (2n², 3), optional
        Other 3D points in the thesis frame (face 1 then face 2, row-major; rows are horizontal, columns
        vertical, each face a vertical plane); then `cameras` (``(k, 3, 4)``, same frame) is required.

    Returns
    -------
    Scene

    Examples
    --------
    >>> s = mire_scene()
    >>> len(s.images), len(s.images[0]), len(s.vertical), len(s.horizontal), len(s.orthogonal_vertical)
    (3, 128, 16, 16, 128)
    >>> s.heights
    {1: 0.0, 128: 70.0}
    """
    if points is None:
        xyz = camera.calibration_target(n, spacing)
        world = xyz[:, [0, 2, 1]]  # thesis frame: (X, Y vertical, Z) = (x, z, y)
        P_cam, _, _ = camera.synthetic_views(n_views, intrinsics)
        cameras = P_cam[:, :, [0, 2, 1, 3]]
    else:
        world, cameras = np.asarray(points, dtype=float), np.asarray(cameras, dtype=float)
        if world.shape != (2 * n * n, 3) or cameras.ndim != 3 or cameras.shape[1:] != (3, 4):
            raise ValueError(
                f"points must be ({2 * n * n}, 3) and cameras (k, 3, 4), got {world.shape}, {cameras.shape}"
            )
    rng = np.random.default_rng(rng)
    ids = np.arange(1, 2 * n * n + 1)
    homogeneous = np.concatenate([world, np.ones((len(world), 1))], axis=1)
    images = {}
    for k in range(len(cameras)):
        h = homogeneous @ cameras[k].T
        pix = camera.add_noise(h[:, :2] / h[:, 2:3], sigma, rng)
        images[k] = {int(i): tuple(p) for i, p in zip(ids, pix, strict=True)}
    face = lambda f, r, c: int(1 + f * n * n + n * r + c)  # noqa: E731
    vertical = {200 + f * n + c: [face(f, r, c) for r in range(n)] for f in (0, 1) for c in range(n)}
    horizontal = {300 + f * n + r: [face(f, r, c) for c in range(n)] for f in (0, 1) for r in range(n)}
    map_points = {s: (world[m[0] - 1, 0], world[m[0] - 1, 2]) for s, m in vertical.items()}
    planes = {400 + f: [200 + f * n + c for c in range(n)] for f in (0, 1)}
    ortho_v = [
        (400 + f, 200 + f * n + c, 300 + f * n + r) for f in (0, 1) for c in range(n) for r in range(n)
    ]
    par_v = [(400 + f, 300 + f * n, 300 + f * n + r) for f in (0, 1) for r in range(1, n)]
    ortho_h = [(300 + r, 300 + n + r) for r in range(n)]
    last = int(ids[-1])
    heights = {1: float(world[0, 1]), last: float(world[last - 1, 1])}
    points = {int(i): tuple(w) for i, w in zip(ids, world, strict=True)}
    return Scene(
        images,
        map_points,
        vertical,
        horizontal,
        planes,
        ortho_v,
        par_v,
        ortho_h,
        [],
        heights,
        cameras,
        points,
    )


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
        rows.append(gc.corollary3_rows(p2, planes, u, v))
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
            rows.append(gc.eq44_rows(bases[k], pis, np.array([lines[seg] for _, seg in ortho]), x[k]))
        par = [(a, b) for a, b in scene.parallel_horizontal if a in lines and b in lines]
        if par:
            u, v = (np.array([lines[r[i]] for r in par]) for i in (0, 1))
            rows.append(gc.eq46_rows(bases[k], u, v, x[k]))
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


def calibrate(scene, refine=True, shared_intrinsics=False):
    """Calibrate every camera of `scene`: the SVD pipeline, then (``refine=True``) LM refinement.

    Parameters
    ----------
    scene : Scene
    refine : bool
        Run :func:`refine` after the SVD steps.
    shared_intrinsics : bool
        Refine with one intrinsic matrix for all photographs (one physical camera).

    Returns
    -------
    Calibration

    Examples
    --------
    >>> scene = mire_scene(sigma=0.5, rng=0)
    >>> result = calibrate(scene)
    >>> 0.3 < result.residuals["reprojection_rms"] < 0.7
    True
    """
    P_lin, cond, _ = _linear(scene)
    residuals = {"conditioning": cond, "reprojection_rms_linear": _reprojection_rms(scene, P_lin)}
    if not refine:
        residuals["reprojection_rms"] = residuals["reprojection_rms_linear"]
        return Calibration(P_lin, P_lin, None, {}, residuals, False)
    P, std, heights, rms = _refine(scene, P_lin, shared_intrinsics)
    residuals["reprojection_rms"] = rms
    residuals["epipolar_rms"] = _epipolar_rms(scene, P)
    return Calibration(P, P_lin, std, heights, residuals, True)


_refine = refine


def _reprojection_rms(scene, P):
    """RMS reprojection error (pixels) with points at their map position and heights triangulated."""
    group_of = {p: g for p, g in _height_groups(scene).items() if scene.map_position(p) is not None}
    groups = sorted(set(group_of.values()), key=repr)
    ys = dict(zip(groups, _initial_heights(scene, P, group_of, groups), strict=True))
    err = []
    for k in range(scene.n_cameras):
        for p, g in group_of.items():
            if p in scene.images[k]:
                X, Z = scene.map_position(p)
                err.append(camera.project(P[k], [[X, ys[g], Z]])[0] - scene.images[k][p])
    return float(np.sqrt(np.mean(np.square(err))))


def _epipolar_rms(scene, P):
    """RMS distance (pixels) of matched points to their epipolar lines, F_{P,Q} of (4.2)."""
    d = []
    for a in range(scene.n_cameras):
        for b in range(a + 1, scene.n_cameras):
            common = [p for p in scene.images[a] if p in scene.images[b]]
            F = gc.fundamental_pq(P[a], P[b])
            ma = np.array([(*scene.images[a][p], 1.0) for p in common])
            mb = np.array([(*scene.images[b][p], 1.0) for p in common])
            lines = ma @ F.T
            d.append(np.einsum("ni,ni->n", mb, lines) / np.hypot(lines[:, 0], lines[:, 1]))
    return float(np.sqrt(np.mean(np.concatenate(d) ** 2))) if d else float("nan")


# ---- scene files (Table 5.1) <-> Scene -------------------------------------------------------------------


def scene_from_files(files, heights):
    """The :class:`Scene` of files read by :func:`symnum.vision.scene_files.read_scene` (Table 5.1).

    Parameters
    ----------
    files : symnum.vision.scene_files.Scene
        The photographs (camera k = k-th file), the map and the geometry records.
    heights : dict
        ``point id -> Y`` for (at least) two points of known height: the files do not hold them (§5.1.1).

    Returns
    -------
    Scene

    Examples
    --------
    >>> import tempfile
    >>> from symnum.vision import scene_files
    >>> truth = mire_scene(sigma=0.0, rng=0)
    >>> with tempfile.TemporaryDirectory() as d:
    ...     paths = write_scene(truth, d)
    ...     read = scene_files.read_scene(paths["geometry"], paths["photos"], paths["map"], strict=True)
    >>> scene = scene_from_files(read, truth.heights)
    >>> float(relative_error(calibrate(scene, refine=False).P, truth.cameras).max()) < 1e-10
    True
    """
    if files.map is None:
        raise ValueError("files: the scene has no map file (the calibration needs the map, §5.1.1)")
    if len(heights) < 2:
        raise ValueError(f"heights: at least two points of known height are needed, got {dict(heights)}")
    geometry = files.geometry
    args = {kind: [r.args for r in geometry.of_kind(kind)] for kind in "VSHopOP"}
    ids = {kind: [r.id for r in geometry.of_kind(kind)] for kind in "VSH"}
    return Scene(
        images={k: photo.as_dict() for k, photo in enumerate(files.photos)},
        map_points=files.map.as_dict(),
        vertical={n: list(a) for n, a in zip(ids["V"], args["V"], strict=True)},
        horizontal={n: list(a) for n, a in zip(ids["S"], args["S"], strict=True)},
        planes={n: list(a) for n, a in zip(ids["H"], args["H"], strict=True)},
        orthogonal_vertical=[tuple(a) for a in args["o"]],
        parallel_vertical=[tuple(a) for a in args["p"]],
        orthogonal_horizontal=[tuple(a) for a in args["O"]],
        parallel_horizontal=[tuple(a) for a in args["P"]],
        heights={int(n): float(y) for n, y in heights.items()},
    )


def write_scene(scene, directory, stem="mire"):
    """Write `scene` as the files of Table 5.1 (atomically): ``<stem>.<k>.data`` per photograph (k from 1),
    ``<stem>.map.data`` and ``Geom.data``; record ids ``o`` 500…, ``p`` 700…, ``O`` 800…, ``P`` 900….

    Returns
    -------
    dict
        ``{"photos": [paths], "map": path, "geometry": path}``, ready for
        :func:`symnum.vision.scene_files.read_scene`.
    """
    from pathlib import Path

    from symnum.vision import scene_files as sf

    directory = Path(directory)

    def points(name, mapping):
        keys = sorted(mapping)
        xy = np.array([mapping[n] for n in keys], dtype=float).reshape(-1, 2)
        return sf.PointFile(name, np.array(keys, dtype=int), xy, np.arange(1, len(keys) + 1))

    photos = [
        sf.write_points(directory / f"{stem}.{k + 1}.data", points(f"{stem}.{k + 1}.data", scene.images[k]))
        for k in sorted(scene.images)
    ]
    plan = sf.write_points(directory / f"{stem}.map.data", points(f"{stem}.map.data", scene.map_points))
    records = {}
    for kind, table in (("V", scene.vertical), ("S", scene.horizontal), ("H", scene.planes)):
        records.update({n: sf.Record(n, kind, tuple(members)) for n, members in table.items()})
    lists = (
        ("o", 500, scene.orthogonal_vertical),
        ("p", 700, scene.parallel_vertical),
        ("O", 800, scene.orthogonal_horizontal),
        ("P", 900, scene.parallel_horizontal),
    )
    for kind, first, rows in lists:
        records.update({first + i: sf.Record(first + i, kind, tuple(r)) for i, r in enumerate(rows)})
    geometry = sf.write_geometry(directory / "Geom.data", sf.Geometry("Geom.data", records))
    return {"photos": photos, "map": plan, "geometry": geometry}
