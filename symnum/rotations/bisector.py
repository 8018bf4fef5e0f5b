"""The simplified generalized perpendicular bisector of two pixels and the generalized symmetry
(Richard 2011 ch. 3 §6, [RLSR+11]; spec §10), and the error of Fontijne's 2D reconstruction with it.

Pixels are unit squares centred at integer points. ``MGS(P1, P2) = {X : d(X, C2) ≤ d(X, F1) and
d(X, C1) ≤ d(X, F2)}`` (3.2), where ``C_i`` / ``F_i`` are the corners of ``P_i`` nearest to / farthest
from ``X`` (spec §10 [R]): the maximal distance to a square is at a corner, and the nearest-corner distance
replaces the minimal one, which removes the parabolic pieces of the generalized bisector.
"""

from dataclasses import dataclass

import numpy as np

CORNERS = np.array([[-0.5, -0.5], [-0.5, 0.5], [0.5, -0.5], [0.5, 0.5]])


def corner_distances(points, pixel):
    """Distances from ``points`` (``… + (2,)``) to the nearest and the farthest corner of ``pixel``."""
    corners = np.asarray(pixel, float) + CORNERS
    d = np.linalg.norm(np.asarray(points, float)[..., None, :] - corners, axis=-1)
    return d.min(axis=-1), d.max(axis=-1)


def in_mgs(points, p1, p2):
    """Membership in the simplified generalized perpendicular bisector (3.2).

    Examples
    --------
    >>> bool(in_mgs([1.5, 2.0], [0, 0], [3, 4])), bool(in_mgs([0.0, 0.0], [0, 0], [3, 4]))
    (True, False)
    """
    c1, f1 = corner_distances(points, p1)
    c2, f2 = corner_distances(points, p2)
    return (c2 <= f1) & (c1 <= f2)


def reflect_in_line(points, a, b, c):
    """Reflection of points in the line ``a x + b y + c = 0`` (Prop. 13)."""
    p = np.asarray(points, float)
    x, y = p[..., 0], p[..., 1]
    s = a * a + b * b
    return np.stack([(-2 * a * c - a * a * x + b * b * x - 2 * a * b * y) / s,
                     (-2 * b * c - 2 * a * b * x + a * a * y - b * b * y) / s], -1)  # fmt: skip


def mgs_lines(p1, p2, count, rng):
    """Random lines ``(a, b, c)`` of the MGS: lines through two random MGS points near the pixels' bisector
    whose sample points along the segment between the pixels all lie in the MGS (the membership test
    of spec §10 [R])."""
    p1, p2 = np.asarray(p1, float), np.asarray(p2, float)
    mid, d = (p1 + p2) / 2, p2 - p1
    normal = np.array([-d[1], d[0]]) / np.linalg.norm(d)
    lines = []
    while len(lines) < count:
        x = mid + rng.uniform(-1, 1, size=2)
        ang = np.arctan2(normal[1], normal[0]) + rng.uniform(-0.5, 0.5)
        direction = np.array([np.cos(ang), np.sin(ang)])
        t = np.linspace(-2 * np.linalg.norm(d), 2 * np.linalg.norm(d), 9)
        if in_mgs(x + t[:, None] * direction, p1, p2).all():
            a, b = -direction[1], direction[0]
            lines.append((a, b, -(a * x[0] + b * x[1])))
    return np.array(lines)


def generalized_symmetry(p1, p2, p3, count=200, samples=50, rng=None):
    """Sample of ``SG_{(P1,P2)}(P3) = {sym(x, Δ) : x ∈ P3, Δ ∈ MGS(P1, P2)}`` (spec §10), shape ``(m, 2)``."""
    rng = np.random.default_rng(0) if rng is None else rng
    lines = mgs_lines(p1, p2, count, rng)
    x = np.asarray(p3, float) + rng.uniform(-0.5, 0.5, size=(samples, 2))
    return np.concatenate([reflect_in_line(x, *line) for line in lines])


def angular_length(beta, theta, r1, r2):
    """Angular length ``l(SG) = (β + 2θ)(R1 + R2)/2`` of a generalized symmetry (spec §10, §8.13).

    Examples
    --------
    >>> round(float(angular_length(2 * np.sqrt(2) / (10 + np.sqrt(2)), np.pi / 4, 5, 5 + np.sqrt(2))), 3)
    10.379
    """
    return (beta + 2 * theta) * (r1 + r2) / 2


def reconstruct_2d(p1, p1_image, count=200, rng=None):
    """Fontijne's 2D reconstruction with pixel data (spec §10, §6.2): the rotation about the origin is the
    product of the reflections in a line ``Δ_1 ∈ MGS(P1, P1')`` and in the line ``Δ_2`` through the origin
    and the point where ``Δ_1`` meets it (2D: ``R = refl_{Δ2} ∘ refl_{Δ1}``, angle ``2∠(Δ1, Δ2)``).

    Returns the admissible rotation angles (one per sampled MGS line through the origin) — a set, as in
    the thesis; its spread is the error of the reconstruction.

    Examples
    --------
    >>> ang = reconstruct_2d([10, 0], [0, 10], count=50)
    >>> bool(abs(np.median(ang) - np.pi / 2) < 0.1), bool(np.ptp(ang) < 0.3)
    (True, True)
    """
    rng = np.random.default_rng(0) if rng is None else rng
    p1, q1 = np.asarray(p1, float), np.asarray(p1_image, float)
    out = []
    # Δ1: a line through the origin (the centre) inside MGS(P1, P1'), of direction φ; Δ2: the line through
    # the origin and the centre of P1'. The rotation refl_Δ2 ∘ refl_Δ1 has the angle 2(arg P1' − φ).
    target = np.arctan2(q1[1], q1[0])
    while len(out) < count:
        phi = np.arctan2(p1[1] + q1[1], p1[0] + q1[0]) + rng.normal(0, 0.05)
        t = np.linspace(0.0, 1.5 * np.linalg.norm(p1), 9)
        if in_mgs(t[:, None] * [np.cos(phi), np.sin(phi)], p1, q1).all():
            theta = 2 * (target - phi)
            out.append((theta + np.pi) % (2 * np.pi) - np.pi)
    return np.array(out)


# --- Pencils and bands (ch. 3 §6.1.1, Property 10–12, Lemma 2) -----------------------------------------
def _convex_side(p1, p2):
    """Half-planes ``A X ≤ h`` of ``C_1 = {X : max_f d(X, f) ≤ min_c d(X, c)}`` (f: corners of ``P1``,
    c: corners of ``P2``), the convex region next to ``P1`` that (3.2) removes from the plane:
    ``d(X, f)² ≤ d(X, c)² ⇔ 2 (c − f)·X ≤ |c|² − |f|²``."""
    f = np.asarray(p1, float) + CORNERS
    c = np.asarray(p2, float) + CORNERS
    a = 2 * (c[None, :, :] - f[:, None, :]).reshape(-1, 2)
    h = (np.sum(c * c, -1)[None, :] - np.sum(f * f, -1)[:, None]).reshape(-1)
    keep = np.any(a != 0, axis=-1)  # a corner shared by touching pixels gives the empty condition 0 ≤ 0
    return a[keep], h[keep]


def _vertices(a, h, order):
    """Vertices of ``{X : A X ≤ h}`` sorted by ``order · X``, with the indices of their active rows."""
    pts = []
    for i in range(len(a)):
        for j in range(i + 1, len(a)):
            m = np.array([a[i], a[j]])
            if abs(np.linalg.det(m)) < 1e-12:
                continue
            x = np.linalg.solve(m, [h[i], h[j]])
            if np.all(a @ x <= h + 1e-9) and not any(np.allclose(x, q, atol=1e-9) for q in pts):
                pts.append(x)
    pts = sorted(pts, key=lambda x: float(order @ x))
    return np.array(pts).reshape(-1, 2)


def _end_direction(a, h, vertex, away):
    """Direction of the boundary half-line leaving ``vertex`` on the side of ``away``."""
    best = None
    for ai, hi in zip(a, h, strict=True):
        if abs(ai @ vertex - hi) > 1e-9 * (1 + abs(hi)):
            continue
        d = np.array([-ai[1], ai[0]]) / np.linalg.norm(ai)
        d = d if d @ away > 0 else -d
        far = vertex + 1e3 * d
        if np.all(a @ far <= h + 1e-6 * (1 + np.abs(h))) and (best is None or d @ away > best @ away):
            best = d
    return best


@dataclass
class Pencil:
    """Pencil ``F_i``: the lines through ``point`` whose direction turns from ``start`` by up to ``turn``
    radians (Richard 2011 ch. 3 §6.1.1: slopes between those of the two boundary pieces at ``P_i``).

    Directions are angles of lines (mod π); ``start`` is the direction of ``D_i`` (``D_{i+1}`` for
    ``i ≥ 5``) and ``start + turn`` that of the next piece.
    """

    index: int
    point: np.ndarray
    start: float
    turn: float

    def directions(self, count):
        """``count`` line directions (radians) spread over the pencil."""
        return self.start + np.linspace(0.0, 1.0, count) * self.turn

    def lines(self, count):
        """``count`` lines ``(a, b, c)`` of the pencil (``a x + b y + c = 0``, ``(a, b)`` a unit normal)."""
        return _lines(self.point, self.directions(count))

    def contains(self, line, atol=1e-9):
        """Whether the line ``(a, b, c)`` goes through ``P_i`` with a direction in the pencil."""
        a, b, c = _normalise(line)
        on = abs(a * self.point[0] + b * self.point[1] + c) <= atol
        return bool(on and _in_arc(np.arctan2(a, -b), self.start, self.turn, atol))

    def image_radii(self, pixel):
        """Inner and outer radii ``d_min(P_i, P), d_max(P_i, P)`` of the annulus (sector) centred at ``P_i``
        that holds the images of ``pixel`` by the pencil's reflections (Fig. 3.9a)."""
        return _pixel_distance_range(self.point, pixel)


@dataclass
class Band:
    """``Band(P_i, P_j)``: the lines parallel to ``Δ_i ∋ P_i`` and ``Δ_j ∋ P_j`` between them, for the
    directions ``Δ_i ∥ Δ_j`` that both pencils ``F_i`` and ``F_j`` hold (Richard 2011 ch. 3 §6.1.1).

    ``arcs`` lists the common direction intervals ``(start, length)`` (radians, mod π).
    """

    i: int
    j: int
    p_i: np.ndarray
    p_j: np.ndarray
    arcs: list

    def lines(self, count, rng):
        """``count`` random lines of the band: a common direction, then an offset between ``P_i``, ``P_j``."""
        k = rng.integers(len(self.arcs), size=count)
        starts, lengths = np.array(self.arcs).T
        phi = starts[k] + rng.uniform(0, 1, count) * lengths[k]
        t = rng.uniform(0, 1, count)[:, None]
        return _lines(self.p_i + t * (self.p_j - self.p_i), phi)

    def contains(self, line, atol=1e-9):
        """Whether ``(a, b, c)`` has a common direction and lies between the parallels through the points."""
        a, b, c = _normalise(line)
        if not any(_in_arc(np.arctan2(a, -b), s, t, atol) for s, t in self.arcs):
            return False
        lo, hi = sorted((a * self.p_i[0] + b * self.p_i[1], a * self.p_j[0] + b * self.p_j[1]))
        return bool(lo - atol <= -c <= hi + atol)


@dataclass
class SimplifiedBisector:
    """The boundary of ``MGS(P1, P2)`` (3.2) as pieces ``D_1..D_10``, characteristic points ``P_1..P_8``,
    pencils ``F_1..F_8`` and bands (Richard 2011 ch. 3 §6.1, Property 10, Lemma 2, Properties 11–12).

    The MGS is the plane minus two convex regions, ``C_1`` next to ``P1`` (points nearer every corner of
    ``P1`` than any corner of ``P2``) and ``C_2`` next to ``P2``; each is an intersection of 16 half-planes
    bounded by corner bisectors (:func:`_convex_side`). Their boundaries are ``D_1..D_5`` (vertices
    ``P_1..P_4``, ``P_i = D_i ∩ D_{i+1}``) and ``D_6..D_10`` (``P_5..P_8``, ``P_i = D_{i+1} ∩ D_{i+2}``),
    numbered so that ``D_1, D_10`` and ``D_5, D_6`` are the collinear half-lines (Lemma 2).

    Examples
    --------
    >>> m = SimplifiedBisector.of([0, 0], [5, 2])
    >>> len(m.points), len(m.pencils()), m.pieces()
    (8, 8, (6, 4))
    """

    p1: np.ndarray
    p2: np.ndarray
    points: np.ndarray  # (8, 2): P_1..P_8 (fewer in degenerate positions)
    split: int  # number of characteristic points on the boundary of C_1
    ends: np.ndarray  # (4, 2): directions of the half-lines D_1, D_5, D_6, D_10 (away from their point)

    @classmethod
    def of(cls, p1, p2):
        p1, p2 = np.asarray(p1, float), np.asarray(p2, float)
        d = p2 - p1
        t = np.array([-d[1], d[0]])
        a1, h1 = _convex_side(p1, p2)
        a2, h2 = _convex_side(p2, p1)
        # both boundaries run along +t: the half-line of C_1 at one end is collinear with the half-line of
        # C_2 at the other (a corner bisector crossing between the pixels), so D_1 ~ D_10 and D_5 ~ D_6
        v1 = _vertices(a1, h1, t)  # P_1..P_4
        v2 = _vertices(a2, h2, t)  # P_5..P_8
        ends = np.array([_end_direction(a1, h1, v1[0], -t), _end_direction(a1, h1, v1[-1], t),
                         _end_direction(a2, h2, v2[0], -t), _end_direction(a2, h2, v2[-1], t)])  # fmt: skip
        return cls(p1, p2, np.concatenate([v1, v2]), len(v1), ends)

    def pieces(self):
        """``(segments, half-lines)`` of the boundary: ``(6, 4)`` in general position (Property 10)."""
        return len(self.points) - 2, 4

    def support_lines(self):
        """The half-lines ``D_1, D_5, D_6, D_10`` as lines ``(a, b, c)``."""
        ends = [self.points[0], self.points[self.split - 1], self.points[self.split], self.points[-1]]
        return np.array([_lines(p, np.arctan2(d[1], d[0])) for p, d in zip(ends, self.ends, strict=True)])

    def pencils(self):
        """``F_1..F_8``: at each characteristic point, the directions swept from one boundary piece to
        the next (the lines through ``P_i`` that do not enter ``C_1`` or ``C_2`` near ``P_i``)."""
        out = []
        for side, (lo, hi) in enumerate([(0, self.split), (self.split, len(self.points))]):
            pts = self.points[lo:hi]
            first, last = self.ends[2 * side], self.ends[2 * side + 1]
            for k, p in enumerate(pts):
                incoming = -first if k == 0 else p - pts[k - 1]
                outgoing = last if k == len(pts) - 1 else pts[k + 1] - p
                start = np.arctan2(incoming[1], incoming[0])
                cross = incoming[0] * outgoing[1] - incoming[1] * outgoing[0]
                turn = np.arctan2(cross, incoming @ outgoing)
                out.append(Pencil(lo + k + 1, p, float(start), float(turn)))
        return out

    def bands(self):
        """The non-empty ``Band(P_i, P_j)``, ``i`` on ``C_1``'s boundary, ``j`` on ``C_2``'s."""
        f = self.pencils()
        out = []
        for fi in f[: self.split]:
            for fj in f[self.split :]:
                arcs = _arc_intersection(_arc(fi), _arc(fj))
                if arcs:
                    out.append(Band(fi.index, fj.index, fi.point, fj.point, arcs))
        return out

    def contains_line(self, line):
        """Whether the whole line ``(a, b, c)`` lies in the MGS: each convex region ``C_k`` lies on one side
        (its vertices strictly, its half-lines not crossing)."""
        a, b, c = _normalise(line)
        for lo, hi, e in ((0, self.split, self.ends[:2]), (self.split, len(self.points), self.ends[2:])):
            side = self.points[lo:hi] @ [a, b] + c
            slope = e @ [a, b]
            if not ((np.all(side > -1e-12) and np.all(slope >= -1e-12)) or
                    (np.all(side < 1e-12) and np.all(slope <= 1e-12))):  # fmt: skip
                return False
        return True

    def contains_point(self, points):
        """Membership of points in the MGS, from (3.2) (:func:`in_mgs`)."""
        return in_mgs(points, self.p1, self.p2)


def _normalise(line):
    a, b, c = (float(v) for v in line)
    s = np.hypot(a, b)
    return a / s, b / s, c / s


def _lines(points, phi):
    """Lines through ``points`` with direction angles ``phi``, as unit-normal ``(a, b, c)``."""
    points, phi = np.broadcast_arrays(np.asarray(points, float), np.asarray(phi, float)[..., None])
    phi = phi[..., 0]
    a, b = -np.sin(phi), np.cos(phi)
    return np.stack([a, b, -(a * points[..., 0] + b * points[..., 1])], -1)


def _arc(pencil):
    """A pencil's directions as ``(start, length)`` mod π with a non-negative length."""
    start, turn = pencil.start, pencil.turn
    return ((start + turn) % np.pi, -turn) if turn < 0 else (start % np.pi, turn)


def _in_arc(phi, start, turn, atol):
    start, length = _arc(Pencil(0, None, start, turn))
    return (phi - start + atol) % np.pi <= length + 2 * atol


def _arc_intersection(x, y):
    """Intersection of two arcs ``(start, length)`` of the circle of line directions (circumference π)."""
    (s1, l1), (s2, l2) = x, y
    rel = (s2 - s1) % np.pi
    out = []
    lo, hi = rel, min(l1, rel + l2)
    if hi > lo:
        out.append((s1 + lo, hi - lo))
    if rel + l2 > np.pi:  # y wraps past s1
        hi = min(l1, rel + l2 - np.pi)
        if hi > 0:
            out.append((s1, hi))
    return out


def _pixel_distance_range(point, pixel):
    """``d_min`` and ``d_max`` from ``point`` to the unit square ``pixel``."""
    p, q = np.asarray(point, float), np.asarray(pixel, float)
    gap = np.maximum(np.abs(p - q) - 0.5, 0.0)
    far = np.abs(p - q) + 0.5
    return float(np.hypot(*gap)), float(np.hypot(*far))
