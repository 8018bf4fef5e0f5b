"""The figure of a theorem, drawn from a numeric instance of its construction.

What GCLC and JGEX users look at first: the points (labelled), the lines and circles of the
construction, and the objects of the conclusion highlighted (the segments of a ``parallel`` or
``perpendicular``, the line of a ``collinear``, the circle of a ``cocyclic`` …). The instance comes from
the same construction semantics as the provers (:class:`~symnum.proving.model.Builder` on
:class:`~symnum.proving.model.FloatBackend`): given coordinates (a GCLC file's), or a seeded random
instance in general position (the free points in the unit square, positions on lines and circles in
(0.2, 0.8)), retried when a construction degenerates.

Examples
--------
>>> from symnum.proving import corpus_statement
>>> st = corpus_statement("midline")
>>> fig = instance(st, rng=0)
>>> sorted(fig.points), len(fig.highlight_segments)
(['A', 'B', 'C', 'M', 'N'], 2)
>>> svg = draw(st, rng=0)
>>> svg.startswith("<?xml")
True
"""

import io
import math
from dataclasses import dataclass, field

import numpy as np

from symnum._io import atomic_write

from .backends import FloatBackend
from .construction import Builder, Circle, Line
from .errors import DegenerateConstruction

#: predicates whose arguments are pairs of points standing for segments
_SEGMENT_PAIRS = ("parallel", "perpendicular", "equal_length", "equal_angle", "ratio", "equal_products")


@dataclass
class Figure:
    """A drawable numeric instance: named points, construction lines and circles, conclusion objects."""

    points: dict = field(default_factory=dict)  # name -> (x, y); hidden points start with "_"
    lines: list = field(default_factory=list)  # (point, direction) pairs of arrays
    circles: list = field(default_factory=list)  # (centre, radius)
    highlight_points: set = field(default_factory=set)
    highlight_segments: list = field(default_factory=list)  # (name, name)
    highlight_lines: list = field(default_factory=list)  # (name, name): the line through two points
    highlight_circles: list = field(default_factory=list)  # (centre, radius)
    title: str = ""


class _RandomValues(dict):
    """Free coordinates and parameters drawn on first use: a random instance in general position.

    Free points fall in the unit square, positions on lines in (0.2, 0.8), and a position on a circle
    (its rational parameter t = tan(θ/2)) at an angle θ anywhere but near the start point's antipode.
    """

    def __init__(self, rng, given=None, circle_params=()):
        super().__init__(given or {})
        self.rng, self.circle_params = rng, set(circle_params)
        self.drew = False

    def __missing__(self, key):
        self.drew = True
        if key[:2] in ("x_", "y_"):
            value = self.rng.uniform(0.0, 1.0)
        elif key in self.circle_params:
            value = math.tan(self.rng.uniform(-0.42, 0.42) * math.pi)
        else:
            value = self.rng.uniform(0.2, 0.8)
        self[key] = float(value)
        return self[key]


class _Recorder(Builder):
    """The construction semantics, keeping every line and circle it builds (for the drawing)."""

    def __init__(self, statement, backend):
        super().__init__(statement, backend)
        self.shapes = []

    def construct(self, name, call):
        out = super().construct(name, call)
        if isinstance(out, (Line, Circle)):
            self.shapes.append(out)
        return out


def instance(statement, values=None, roots=None, rng=0, tries=30):
    """A :class:`Figure` of `statement` at `values` (``x_A``, ``y_A``, ``t_P`` …) or a random instance.

    Names missing from `values` are drawn at random, `tries` times; the instance kept is the one whose
    named points are best spread (:func:`_spread`). Raises
    :class:`~symnum.proving.model.DegenerateConstruction` when no draw gives an instance.
    """
    rng = np.random.default_rng(rng)
    circles = {f"t_{s.name}" for s in statement.steps if s.call.name == "on_circle"}
    best, last = None, None
    for _ in range(tries):
        drawn = _RandomValues(rng, values, circles)
        try:
            builder = _Recorder(statement, FloatBackend(drawn, roots))
            builder.build()
        except (DegenerateConstruction, ZeroDivisionError, ValueError) as exc:
            last = exc
            if not drawn.drew:
                break  # every value was given: another try would fail the same way
            continue
        fig = _figure(statement, builder)
        score = _spread(fig)
        if best is None or score > best[0]:
            best = (score, fig)
        if not drawn.drew:
            break
    if best is None:
        raise DegenerateConstruction(f"no drawable instance of {statement.name or 'the statement'}: {last}")
    return best[1]


def _spread(fig):
    """How readable an instance is: the smallest distance between two named points over the diameter."""
    pts = np.array([p for n, p in fig.points.items() if not n.startswith("_")])
    if len(pts) < 2 or not np.all(np.isfinite(pts)):
        return -np.inf
    d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
    diameter = d.max()
    np.fill_diagonal(d, np.inf)
    return float(d.min() / diameter) if diameter > 0 else -np.inf


def _figure(statement, builder):
    fig = Figure(title=statement.name)
    for name, obj in builder.objects.items():
        if isinstance(obj, tuple) and len(obj) == 2 and all(isinstance(c, float) for c in obj):
            fig.points[name] = (float(obj[0]), float(obj[1]))
    for shape in builder.shapes:
        if isinstance(shape, Line):
            fig.lines.append((np.asarray(shape.base, float), np.asarray(shape.direction, float)))
        else:
            centre = np.asarray(shape.centre, float)
            fig.circles.append((centre, float(np.hypot(*(np.asarray(shape.through, float) - centre)))))
    for call in statement.conclusions:
        _highlight(fig, call.name, [a for a in call.args if isinstance(a, str)])
    return fig


def _highlight(fig, name, args):
    """The objects a conclusion speaks of: its points, and its segments, line or circle."""
    pts = [a for a in args if a in fig.points]
    fig.highlight_points |= set(pts)
    if name in _SEGMENT_PAIRS:
        fig.highlight_segments += [(pts[i], pts[i + 1]) for i in range(0, len(pts) - 1, 2)]
    elif name == "collinear" and len(pts) >= 2:
        fig.highlight_lines.append((pts[0], pts[-1]))
    elif name == "midpoint" and len(pts) == 3:
        fig.highlight_segments.append((pts[1], pts[2]))
    elif name == "concurrent" and len(pts) == 6:
        fig.highlight_lines += [(pts[0], pts[1]), (pts[2], pts[3]), (pts[4], pts[5])]
    elif name == "cocyclic" and len(pts) >= 3:
        circle = _circle_through(*(np.asarray(fig.points[p]) for p in pts[:3]))
        if circle is not None:
            fig.highlight_circles.append(circle)
    elif name == "on_circle" and len(pts) == 3:
        o, a = np.asarray(fig.points[pts[1]]), np.asarray(fig.points[pts[2]])
        fig.highlight_circles.append((o, float(np.hypot(*(a - o)))))


def _circle_through(a, b, c):
    d = 2 * ((b - a)[0] * (c - a)[1] - (b - a)[1] * (c - a)[0])
    if abs(d) < 1e-12:
        return None
    ba, ca = b - a, c - a
    ux = (ca[1] * ba.dot(ba) - ba[1] * ca.dot(ca)) / d
    uy = (ba[0] * ca.dot(ca) - ca[0] * ba.dot(ba)) / d
    return a + np.array([ux, uy]), float(math.hypot(ux, uy))


def _box(fig):
    pts = [p for n, p in fig.points.items()] or [(0.0, 0.0), (1.0, 1.0)]
    for centre, radius in fig.highlight_circles:  # the conclusion's circle is shown whole
        pts += [tuple(centre - radius), tuple(centre + radius)]
    pts = np.array(pts)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.15 * max(float((hi - lo).max()), 1e-9)
    return lo - pad, hi + pad


def _clip_line(base, direction, lo, hi):
    """The segment of the line inside the box [lo, hi] (None when it misses the box)."""
    t0, t1 = -np.inf, np.inf
    for k in range(2):
        if abs(direction[k]) < 1e-15:
            if not lo[k] <= base[k] <= hi[k]:
                return None
            continue
        a, b = (lo[k] - base[k]) / direction[k], (hi[k] - base[k]) / direction[k]
        t0, t1 = max(t0, min(a, b)), min(t1, max(a, b))
    if t0 > t1:
        return None
    return base + t0 * direction, base + t1 * direction


def render(fig, ax=None):
    """Draw a :class:`Figure` on a matplotlib axes (a new figure when `ax` is None); returns the axes."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(5, 5))
    lo, hi = _box(fig)
    for base, direction in fig.lines:
        seg = _clip_line(base, direction, lo, hi)
        if seg is not None:
            ax.plot(*np.array(seg).T, color="0.6", lw=0.8, zorder=1)
    for centre, radius in fig.circles:
        ax.add_patch(plt.Circle(centre, radius, fill=False, color="0.6", lw=0.8, zorder=1))
    for p, q in fig.highlight_segments:
        ax.plot(*np.array([fig.points[p], fig.points[q]]).T, color="tab:red", lw=2.2, zorder=3)
    for p, q in fig.highlight_lines:
        a, b = np.asarray(fig.points[p]), np.asarray(fig.points[q])
        seg = _clip_line(a, b - a, lo, hi)
        if seg is not None:
            ax.plot(*np.array(seg).T, color="tab:red", lw=2.2, zorder=3)
    for centre, radius in fig.highlight_circles:
        ax.add_patch(plt.Circle(centre, radius, fill=False, color="tab:red", lw=2.2, zorder=3))
    for name, (x, y) in fig.points.items():
        hidden = name.startswith("_")
        colour = "tab:red" if name in fig.highlight_points else ("0.5" if hidden else "black")
        ax.plot([x], [y], "o", color=colour, ms=3 if hidden else 5, zorder=4)
        if not hidden:
            ax.annotate(name, (x, y), textcoords="offset points", xytext=(4, 4), fontsize=10, zorder=5)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if fig.title:
        ax.set_title(fig.title, fontsize=10)
    return ax


def draw(statement, path=None, *, values=None, roots=None, rng=0, format=None):
    """The figure of `statement` as SVG text, written atomically to `path` when given.

    `format` is ``"svg"`` or ``"png"`` (default: from the suffix of `path`, else SVG); PNG returns bytes.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fmt = format or (str(path).rsplit(".", 1)[-1].lower() if path and "." in str(path) else "svg")
    if fmt not in ("svg", "png"):
        raise ValueError(f"figure format {fmt!r}: use .svg or .png")
    ax = render(instance(statement, values, roots, rng))
    buf = io.BytesIO()
    ax.figure.savefig(buf, format=fmt, bbox_inches="tight")
    plt.close(ax.figure)
    data = buf.getvalue()
    out = data.decode() if fmt == "svg" else data
    if path is not None:
        atomic_write(path, out)
    return out


__all__ = ["Figure", "draw", "instance", "render"]
