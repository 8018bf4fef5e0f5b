"""The calibration scene of Bondyfalat 2000, Part II ch. 5: photographs, map and geometry (:class:`Scene`),
the result (:class:`Calibration`), the synthetic two-face mire of §5.1, and the Table 5.1 files ↔ Scene.
"""

from dataclasses import dataclass, field

import numpy as np

from symnum.vision import camera

from .gc_linear import fit_line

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

    def image_line(self, k, a, b):
        """The exact image in camera `k` of the line through the true points `a` and `b` (synthetic scenes).

        u = P_k A × P_k B, so ⟨u, m⟩ = |P_k A, P_k B, m| (spec part2-3 §2): the noiseless line, for checking
        the calibration equations on exact data.

        Examples
        --------
        >>> s = mire_scene()
        >>> u = s.image_line(0, 1, 2)
        >>> P, A = s.cameras[0], [*s.points[1], 1.0]
        >>> bool(abs(u @ (P @ A)) < 1e-9 * np.linalg.norm(u) * np.linalg.norm(P @ A))
        True
        """
        if self.cameras is None or self.points is None:
            raise ValueError("image_line: the scene has no true cameras and points (only synthetic ones do)")
        P = self.cameras[k]
        return np.cross(P @ [*self.points[a], 1], P @ [*self.points[b], 1])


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
    >>> from symnum.vision.gc_calibrate import calibrate, relative_error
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
