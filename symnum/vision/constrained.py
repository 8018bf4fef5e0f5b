"""Constrained 3-D models driven by a triangular set (Bondyfalat 2000, III §4.2, §2.2; spec part 2-3 §8).

A scene description (:mod:`symnum.vision.scene_model`) is turned once into a symbolic model by
Algorithm 5 (:func:`symnum.proving.constructive_order`, :func:`symnum.proving.reducing_set`): a
constructive order and a triangular set, one polynomial per dependent coordinate, linear in it. Each
object's dependent coordinates are compiled into a batched kernel of the free parameters and of the
objects built before it (:mod:`symnum.kernels`: symbolic once, numeric many times). So the free
parameters **p** give every coordinate M(**p**), and the model satisfies every constraint exactly for
any **p**.

:func:`fit` is the constrained bundle adjustment of §4.2.1 (TOTALCALIB's "parametrisation" route),

    min_{p, P_2..P_N}  Σ_i Σ_j d(m_i^j, P_i(M^j(p)))²,

by Levenberg–Marquardt (``scipy.optimize.least_squares(method="lm")``, MINPACK, as the thesis's C++ code),
started from free parameters read off an approximate (triangulated) model (§8 step 4).

Charts (spec §7.3 [REC]): point ``(p[1], p[2], p[3])``; plane ``H[1]x + H[2]y + H[3]z + 1 = 0``; line
``x = l[1] + l[3] z, y = l[2] + l[4] z``.

Examples
--------
>>> from symnum.vision.scene_model import parse_model
>>> m = parse_model("seq(point(p.i), i=1..3), plane(H): op(map(OnObject, [p1, p2, p3], H)):")
>>> par = Parametrisation.build(m)
>>> len(par.free), len(par.polynomials)      # 3 points free in space, the plane through them
(9, 3)
"""

from dataclasses import dataclass, field

import numpy as np
import sympy
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from symnum import kernels
from symnum._compat import renamed_keywords
from symnum.proving import constructive_order, reducing_set

__all__ = [
    "Parametrisation",
    "FitResult",
    "chart_values",
    "constraint_residuals",
    "triangulate",
    "approximate_model",
    "fit",
    "arcades_scene",
    "arcades_views",
    "ring_views",
    "arcades_frame",
    "draw_model",
]

SIZES = {"point": 3, "plane": 3, "line": 4}


def _symbols(name, kind):
    # the thesis's output names, p6[1] ... (same symbols as symnum.proving.order's charts)
    return sympy.symbols(f"{name}[1:{SIZES[kind] + 1}]")


@dataclass
class _Step:
    name: str
    pivots: tuple  # dependent coordinates of this object, solved by its triangular-set members
    args: tuple  # symbols the rules depend on
    kernel: object


@dataclass
class Parametrisation:
    """The symbolic model of a description: constructive order, triangular set, compiled rules.

    Attributes
    ----------
    objects : dict
        ``name -> kind``.
    order : list
        Constructive order of Algorithm 5.
    free : list of sympy.Symbol
        Free parameters (independent variables), in construction order.
    dependent : list of sympy.Symbol
        The other coordinates, in the order they are solved.
    polynomials : list of sympy.Expr
        The triangular set (one member per dependent coordinate).
    order_result : OrderResult
        Algorithm 5's full output (trace, dof at build time).
    """

    objects: dict
    statements: list
    order: list
    free: list
    dependent: list
    polynomials: list
    order_result: object
    steps: list = field(default_factory=list, repr=False)

    @classmethod
    @renamed_keywords(seed="rng")
    def build(cls, model, rng=0, approximate=None):
        """Run Algorithm 5 on a :class:`~symnum.vision.scene_model.SceneModel` and compile its rules.

        ``rng`` (a seed or a numpy Generator; ``seed=`` is its deprecated alias) draws the random instances of
        the constructive order.
        """
        result = constructive_order(model.description(), rng=rng, approximate=approximate)
        if not result.success:
            raise ValueError(f"{model.name}: Algorithm 5 found no generic construction")
        rs = reducing_set(result)
        free, dependent, polys, steps = [], [], [], []
        for entry in rs:
            free += entry["free"]
            pivots = tuple(entry["rules"])
            dependent += pivots
            polys += entry["polynomials"]
            exprs = [entry["rules"][s] for s in pivots]
            args = tuple(sorted(set().union(*(e.free_symbols for e in exprs)) if exprs else set(), key=str))
            kernel = kernels.compile(exprs, list(args)) if exprs else None
            steps.append(_Step(entry["name"], pivots, args, kernel))
        return cls(
            dict(model.objects), list(model.constraints), result.order, free, dependent, polys, result, steps
        )

    @property
    def points(self):
        return [n for n, k in self.objects.items() if k == "point"]

    def symbols(self, name):
        return _symbols(name, self.objects[name])

    def coordinates(self, free):
        """Every object's chart coordinates from the free parameters (batched over leading axes).

        Parameters
        ----------
        free : array_like (..., len(self.free))

        Returns
        -------
        dict
            ``name -> (..., size)`` chart coordinates.
        """
        free = np.asarray(free, dtype=float)
        values = {s: free[..., k] for k, s in enumerate(self.free)}
        for step in self.steps:
            if step.kernel is not None:
                out = step.kernel(*(values[s] for s in step.args))
                values.update((s, out[..., k]) for k, s in enumerate(step.pivots))
        return {n: np.stack([values[s] for s in self.symbols(n)], axis=-1) for n in self.objects}

    def free_from(self, charts):
        """Read the free parameters off a model given in charts (``name -> coordinates``), §8 step 4."""
        index = {s: (n, k) for n in self.objects for k, s in enumerate(self.symbols(n))}
        return np.stack(
            [np.asarray(charts[index[s][0]], dtype=float)[..., index[s][1]] for s in self.free], -1
        )

    def free_near(self, charts, iterations=5):
        """Free parameters of the exactly constrained model closest to an approximate one (§8 step 4).

        Reading the free coordinates straight off a noisy model (:meth:`free_from`) can put the dependent
        objects far away when a free coordinate is a poor handle on its object (e.g. one chart coordinate
        of a plane). So, in construction order, each object's own free coordinates are chosen by
        Gauss–Newton so that its chart is as close as possible to the approximate one, the objects before
        it being fixed — the approximate-model instantiation of Bondyfalat 2000, III §2.2.2.

        Parameters
        ----------
        charts : dict
            ``name -> chart coordinates`` of the approximate model (``None`` where unknown: the naive
            value 0 is then used for that object's free coordinates).
        """
        values = {}
        for step in self.steps:
            syms = self.symbols(step.name)
            own = [s for s in syms if s not in step.pivots]
            target = charts.get(step.name)
            target = np.zeros(len(syms)) if target is None else np.asarray(target, dtype=float)
            x = np.array([target[syms.index(s)] for s in own])
            for _ in range(iterations if own and step.kernel is not None else 0):
                h = 1e-7 * np.maximum(1.0, np.abs(x))
                trial = np.vstack([x, x + np.diag(h)])
                chart = self._chart(step, own, trial, values)
                J = ((chart[1:] - chart[0]) / h[:, None]).T
                dx = np.linalg.lstsq(J, target - chart[0], rcond=None)[0]
                x = x + dx
                if np.linalg.norm(dx) <= 1e-12 * max(1.0, np.linalg.norm(x)):
                    break
            chart = self._chart(step, own, x[None], values)[0]
            values.update(zip(syms, chart, strict=True))
        return np.array([values[s] for s in self.free])

    def _chart(self, step, own, trial, values):
        """Chart of ``step``'s object for a batch of its own free coordinates (earlier objects fixed)."""
        local = {**{s: np.full(len(trial), v) for s, v in values.items()}}
        local.update((s, trial[:, k]) for k, s in enumerate(own))
        if step.kernel is not None:
            out = step.kernel(*(local[s] for s in step.args))
            local.update((s, out[..., k]) for k, s in enumerate(step.pivots))
        return np.stack([local[s] for s in self.symbols(step.name)], -1)

    def point_array(self, coords, names=None):
        """Points ``(..., n_points, 3)`` in the order of ``names`` (default: declaration order)."""
        return np.stack([coords[n] for n in (names or self.points)], axis=-2)


# --- geometry from charts --------------------------------------------------------------------------------
def chart_values(kind, geometry):
    """Chart coordinates of a point ``(3,)``, a plane ``(normal n, offset d)`` with ``n·x = d``, or a line
    ``(point a, direction v)`` (batched).

    Examples
    --------
    >>> chart_values("plane", (np.array([1.0, 2, 2]), 4.0))     # x + 2y + 2z = 4
    array([-0.25, -0.5 , -0.5 ])
    >>> chart_values("line", (np.array([1.0, 2, 3]), np.array([0.0, 1, 1])))
    array([ 1., -1.,  0.,  1.])
    """
    if kind == "point":
        return np.asarray(geometry, dtype=float)
    if kind == "plane":
        n, d = geometry
        return -np.asarray(n, dtype=float) / np.asarray(d, dtype=float)[..., None]
    a, v = (np.asarray(g, dtype=float) for g in geometry)
    a0 = a - v * (a[..., 2:3] / v[..., 2:3])
    return np.concatenate([a0[..., :2], v[..., :2] / v[..., 2:3]], axis=-1)


def _geometry(kind, c):
    """(point) | (normal, h with n·x + 1 = 0) | (point at z = 0, direction) from chart coordinates."""
    if kind == "point":
        return c
    if kind == "plane":
        return c
    a = np.stack([c[..., 0], c[..., 1], np.zeros_like(c[..., 0])], -1)
    v = np.stack([c[..., 2], c[..., 3], np.ones_like(c[..., 0])], -1)
    return a, v


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def constraint_residuals(objects, statements, coords, scale=None):
    """Geometric residual of every constraint statement, scale-free (batched).

    Distances (point–plane, point–line, a line's points to a plane) are divided by ``scale`` (default: the
    diameter of the points); parallelism is |sin| of the angle, orthogonality |cos|.

    Returns
    -------
    ndarray (..., len(statements))
    """
    if scale is None:
        pts = np.stack([coords[n] for n, k in objects.items() if k == "point"], -2)
        scale = np.linalg.norm(pts.max(-2) - pts.min(-2), axis=-1)
    out = [_residual(objects, s, coords) for s in statements]
    out = np.stack(out, -1)
    distance = np.array([s.relation == "on" for s in statements])
    return np.where(distance, out / np.asarray(scale)[..., None], out)


def _direction(kind, c):
    return _unit(_geometry(kind, c)[1]) if kind == "line" else _unit(c)


def _residual(objects, s, coords):
    ka, kb = objects[s.a], objects[s.b]
    a, b = coords[s.a], coords[s.b]
    if s.relation == "on":
        (ka, a), (kb, b) = sorted([(ka, a), (kb, b)], key=lambda t: ("point", "line", "plane").index(t[0]))
        if kb == "plane":
            norm = np.linalg.norm(b, axis=-1)
            if ka == "point":
                return np.abs(np.sum(a * b, -1) + 1) / norm
            p0, v = _geometry("line", a)
            return np.maximum(np.abs(np.sum(p0 * b, -1) + 1) / norm, np.abs(np.sum(_unit(v) * b, -1)) / norm)
        p0, v = _geometry("line", b)
        return np.linalg.norm(np.cross(a - p0, _unit(v)), axis=-1)
    u, w = _direction(ka, a), _direction(kb, b)
    along = (s.relation == "parallel") == (ka == kb)
    if along:
        return np.linalg.norm(np.cross(u, w), axis=-1)
    return np.abs(np.sum(u * w, -1))


# --- cameras and images ----------------------------------------------------------------------------------
def _project(A, R, t, X):
    """Pixels of points X (..., n, 3) by the cameras A [R | t] (R (..., 3, 3), t (..., 3))."""
    x = np.einsum("...ij,...nj->...ni", R, X) + t[..., None, :]
    h = np.einsum("ij,...nj->...ni", A, x)
    return h[..., :2] / h[..., 2:3]


def triangulate(P, m):
    """Linear (DLT) triangulation of points seen in several views, batched.

    Parameters
    ----------
    P : (n_views, 3, 4)
    m : (n_views, n_points, 2), NaN where a point is not seen

    Returns
    -------
    ndarray (n_points, 3)

    Examples
    --------
    >>> P = np.array([np.hstack([np.eye(3), [[0.0], [0], [5]]]), np.hstack([np.eye(3), [[-1.0], [0], [5]]])])
    >>> X = np.array([[0.5, 0.2, 1.0]])
    >>> h = np.einsum("vij,nj->vni", P, np.c_[X, np.ones(1)])
    >>> np.round(triangulate(P, h[..., :2] / h[..., 2:]), 12).tolist()
    [[0.5, 0.2, 1.0]]
    """
    P, m = np.asarray(P, dtype=float), np.asarray(m, dtype=float)
    rows = np.stack(
        [m[..., 0:1] * P[:, None, 2] - P[:, None, 0], m[..., 1:2] * P[:, None, 2] - P[:, None, 1]], 1
    )
    rows = np.where(np.isnan(rows), 0.0, rows)  # an unseen point contributes no equation
    rows = np.moveaxis(rows.reshape(-1, m.shape[1], 4), 1, 0)  # (n_points, 2 n_views, 4)
    vt = np.linalg.svd(rows)[2]
    X = vt[:, -1]
    return X[:, :3] / X[:, 3:]


def _fit_plane(X):
    c = X.mean(0)
    n = np.linalg.svd(X - c)[2][-1]
    return n, n @ c


def _fit_line(X):
    c = X.mean(0)
    return c, np.linalg.svd(X - c)[2][0]


def approximate_model(objects, statements, points):
    """Charts of an approximate model: the given points, planes and lines fitted to their incident points.

    Objects without two (line) or three (plane) incident points get ``None``: their coordinates must then
    be dependent in the parametrisation.
    """
    members = {n: [] for n in objects}
    for s in statements:
        if s.relation == "on" and objects[s.a] == "point":
            members[s.b].append(s.a)
        elif s.relation == "on" and objects[s.b] == "point":
            members[s.a].append(s.b)
    charts = {}
    for name, kind in objects.items():
        if kind == "point":
            charts[name] = np.asarray(points[name], dtype=float)
            continue
        X = np.array([points[p] for p in dict.fromkeys(members[name])])
        need = 3 if kind == "plane" else 2
        if len(X) < need:
            charts[name] = None
            continue
        charts[name] = chart_values(kind, _fit_plane(X) if kind == "plane" else _fit_line(X))
    return charts


@dataclass
class FitResult:
    """Output of :func:`fit`: free parameters, all coordinates, cameras, residuals."""

    free: np.ndarray
    coordinates: dict
    poses: list
    residuals: np.ndarray
    rms: float
    constraint_max: float
    nfev: int
    success: bool
    message: str


def _centre(R, t):
    return -R.T @ t


def fit(par, observations, A, poses, free0, names=None, refine_cameras=False, max_nfev=2000, tol=1e-12):
    """Constrained bundle adjustment over the free parameters (and camera poses) — Bondyfalat 2000,
    III §4.2.1 "par paramétrisation", spec §8 steps 3–7.

    Parameters
    ----------
    par : Parametrisation
    observations : (n_views, n_points, 2)
        Pixels of the points ``names`` (default ``par.points``); NaN where unseen.
    A : (3, 3)
        Intrinsic matrix (known: a classical calibration initialises the cameras).
    poses : list of (R, t)
        Initial camera poses (x_cam = R X + t).
    free0 : (n_free,)
        Initial free parameters (from an approximate model by :meth:`Parametrisation.free_near`).
    refine_cameras : bool
        Also refine the poses; the gauge (a similarity) is fixed by holding camera 1 and the distance
        between the centres of cameras 1 and 2.
    max_nfev, tol : int, float
        Levenberg–Marquardt budget and its ``ftol = xtol`` (MINPACK's relative tolerances).

    Returns
    -------
    FitResult
    """
    names = names or par.points
    m = np.asarray(observations, dtype=float)
    seen = ~np.isnan(m[..., 0])
    poses = [(np.asarray(R, dtype=float), np.asarray(t, dtype=float)) for R, t in poses]
    n_free = len(par.free)
    c0 = _centre(*poses[0])
    baseline = np.linalg.norm(_centre(*poses[1]) - c0) if len(poses) > 1 else 1.0

    def unpack(x):
        """Free parameters and camera poses from a batch of parameter vectors ``(B, n)``."""
        B = x.shape[0]
        free = x[:, :n_free]
        fixed = [(np.broadcast_to(R, (B, 3, 3)), np.broadcast_to(t, (B, 3))) for R, t in poses]
        if not refine_cameras:
            return free, fixed
        out, k = fixed[:1], n_free
        for i in range(1, len(poses)):
            R = Rotation.from_rotvec(x[:, k : k + 3]).as_matrix()
            if i == 1:  # centre on the sphere of radius `baseline` around camera 1's centre: fixes the scale
                theta, phi = x[:, k + 3], x[:, k + 4]
                u = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], -1)
                out.append((R, -np.einsum("bij,bj->bi", R, c0 + baseline * u)))
                k += 5
            else:
                out.append((R, x[:, k + 3 : k + 6]))
                k += 6
        return free, out

    def batch(x):
        free, cams = unpack(np.atleast_2d(x))
        X = par.point_array(par.coordinates(free), names)  # (B, n_points, 3)
        pix = np.stack([_project(A, R, t, X) for R, t in cams], 1)  # (B, n_views, n_points, 2)
        return (pix - m)[:, seen].reshape(len(X), -1)

    def jac(x):
        # every forward difference in one batched evaluation of the triangular set (array-first)
        h = np.sqrt(np.finfo(float).eps) * np.maximum(1.0, np.abs(x))
        values = batch(np.vstack([x, x + np.diag(h)]))
        return ((values[1:] - values[0]) / h[:, None]).T

    x0 = [np.asarray(free0, dtype=float)]
    if refine_cameras:
        for i, (R, t) in enumerate(poses[1:], 1):
            rv = Rotation.from_matrix(R).as_rotvec()
            if i == 1:
                d = (_centre(R, t) - c0) / baseline
                x0.append(np.r_[rv, np.arccos(np.clip(d[2], -1, 1)), np.arctan2(d[1], d[0])])
            else:
                x0.append(np.r_[rv, t])
    x0 = np.concatenate(x0)
    sol = least_squares(
        lambda x: batch(x)[0], x0, jac=jac, method="lm", x_scale="jac", max_nfev=max_nfev, ftol=tol, xtol=tol
    )
    free, cams = unpack(sol.x[None])
    free, cams = free[0], [(R[0], t[0]) for R, t in cams]
    coords = par.coordinates(free)
    r = sol.fun
    cmax = float(constraint_residuals(par.objects, par.statements, coords).max())
    return FitResult(
        free, coords, cams, r, float(np.sqrt(np.mean(r**2))), cmax, sol.nfev, sol.success, sol.message
    )


# --- a consistent synthetic Place des Arcades ------------------------------------------------------------
def _arcades_points():
    """A hand-built configuration satisfying every constraint of the Arcades description (metres, z up).

    Frame: façade H3 is y = 0, wall H11 is x = 0, H2 (z = 10) ∥ H5 (z = 0), H1 is y = 7; H4, H6, H10 are
    vertical planes of direction d; rectangles p6 p8 p9 p10 (in H4), p11 p13 p15 p16 (H6), p20 p21 p22
    p23 (H10).
    """
    d = np.array([np.cos(2.2), np.sin(2.2), 0.0])
    p = {
        "p6": [0, 0, 10],
        "p4": [0, 7, 10],
        "p3": [-8, 7, 10],
        "p1": [-5, 7, 3],
        "p2": [0, 7, 2],
        "p5": [-4, 3, 10],
        "p7": [12, 0, 10],
        "p10": [0, 0, 0],
        "p11": [15, 0, 0],
        "p12": [9, 0, 0],
        "p14": [0, 4, 0],
        "p16": [15, 0, 6],
        "p20": [24, 0, 3],
        "p23": [24, 0, 8],
        "p18": [18, 0, 1.5],
    }
    p = {k: np.array(v, dtype=float) for k, v in p.items()}
    p["p8"], p["p9"] = p["p6"] + 5 * d, p["p10"] + 5 * d
    p["p13"], p["p15"] = p["p11"] + 4 * d, p["p16"] + 4 * d
    p["p21"], p["p22"] = p["p20"] + 3 * d, p["p23"] + 3 * d
    p["p17"] = p["p16"] + 0.4 * (p["p23"] - p["p16"])
    p["p19"] = p["p20"] + 0.5 * (p["p18"] - p["p20"])
    return p


# A generic rigid motion: no plane through the origin, no line parallel to z = 0, so every chart is valid.
_MOTION = (Rotation.from_euler("xyz", [0.35, -0.5, 0.8]).as_matrix(), np.array([6.0, -4.0, 9.0]))


def arcades_scene(model):
    """Charts of every object of a consistent synthetic Place des Arcades (in a generic world frame).

    Planes and lines are the exact ones through their points, so all 114 constraints hold to rounding.
    """
    R0, t0 = _MOTION
    natural = _arcades_points()
    points = {k: R0 @ v + t0 for k, v in natural.items()}
    charts = approximate_model(model.objects, model.statements, points)
    missing = [n for n, c in charts.items() if c is None]
    if missing:
        raise ValueError(f"objects with too few points to be placed: {missing}")
    return charts


def ring_views(target, distance=45.0, n_views=3, f=800.0, span=1.8, motion=None):
    """Intrinsics A and poses (R, t) of cameras on an arc in front of ``target`` (the −y side, z up).

    ``motion = (R0, t0)`` maps the frame where the arc is defined to the world frame (X' = R0 X + t0).
    """
    from symnum.vision.camera import intrinsic_matrix, look_at

    R0, t0 = motion if motion is not None else (np.eye(3), np.zeros(3))
    A = intrinsic_matrix(f, f, np.pi / 2, 320.0, 240.0)
    target = np.asarray(target, dtype=float)
    poses = []
    for k in range(n_views):
        azimuth = -np.pi / 2 + span * (k / max(n_views - 1, 1) - 0.5)
        elevation = 0.25 + 0.15 * (k % 2)
        c = target + distance * np.array(
            [np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)]
        )
        R, t = look_at(c, target)
        # world' = R0 X + t0  =>  x_cam = R R0ᵀ X' + (t - R R0ᵀ t0)
        poses.append((R @ R0.T, t - R @ R0.T @ t0))
    return A, poses


def arcades_views(n_views=3, distance=45.0, f=800.0):
    """Cameras in front of the synthetic façade H3 of :func:`arcades_scene` (world frame)."""
    return ring_views([8.0, 2.0, 4.0], distance, n_views, f, motion=_MOTION)


def arcades_frame(X):
    """World points (..., 3) of :func:`arcades_scene` back in the scene's own frame (z up, façade y = 0)."""
    R0, t0 = _MOTION
    return (np.asarray(X, dtype=float) - t0) @ R0


def draw_model(par, coords, ax=None, names=True, segments=None, frame=None):
    """Draw a fitted model in 3-D with matplotlib: its points and, for every line, the segment between its
    extreme incident points (the model's "wire frame", Fig. 4.8). ``frame`` maps world points (n, 3) to
    the drawing frame (e.g. :func:`arcades_frame`).

    Returns
    -------
    matplotlib Axes3D
    """
    import matplotlib.pyplot as plt

    if ax is None:
        ax = plt.figure(figsize=(6, 5)).add_subplot(projection="3d")
    frame = frame or (lambda X: X)
    coords = {n: frame(c) if par.objects[n] == "point" else c for n, c in coords.items()}
    X = par.point_array(coords)
    ax.scatter(*X.T, s=12, c="k")
    on_line = {}
    for s in par.statements:
        if s.relation == "on" and par.objects[s.a] == "point" and par.objects[s.b] == "line":
            on_line.setdefault(s.b, []).append(s.a)
    for pts in (segments or on_line).values():
        P = np.array([coords[p] for p in pts])
        c, v = P.mean(0), _unit(P[-1] - P[0]) if len(P) > 1 else np.zeros(3)
        s = (P - c) @ v
        ends = np.array([c + s.min() * v, c + s.max() * v])
        ax.plot(*ends.T, lw=1.5)
    if names:
        for n, x in zip(par.points, X, strict=True):
            ax.text(*x, n, fontsize=7)
    ax.set_box_aspect(np.ptp(X, axis=0) + 1e-9)
    return ax
