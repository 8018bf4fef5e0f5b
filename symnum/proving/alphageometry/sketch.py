"""The numeric figure of an AlphaGeometry problem, drawn from the definitions' numeric sketches.

Every construction of ``defs.txt`` names, on its fifth line, the sketches that draw it: loci (lines,
rays, circles) whose intersection is the new point, or the points themselves. This module implements
those sketches on complex numbers (points ``x + iy``) with AlphaGeometry's rules (its ``numericals``
semantics, re-implemented here): a free shape in a random similar position; two loci meet in one point,
or in two of which the one not already in the figure is kept, else one at random; a ray keeps the
intersection on its side; one locus gives a point of it near the figure. A draw is rejected when a
precondition fails (``ncoll``, ``diff``, ``npara`` … at a relative margin), when a new point falls too
close to the others or too far away, or when the goal does not hold (AlphaGeometry redraws until it
does: the problem is about the figure where its statement is true) — then the whole figure is drawn
again with the same generator, up to `tries` times.

:func:`residual` measures every predicate of the language (preconditions, facts, goals) on the figure:
a relative, scale-free number that is 0 when the relation holds (:mod:`.figure_checks`); the geometry on
complex numbers is in :mod:`.plane`. Both are importable from here as before.

Examples
--------
>>> from symnum.proving.alphageometry import parse_problem
>>> fig = draw(parse_problem("demo", "a b c = triangle a b c; m = midpoint m a b ? coll a m b"), rng=0)
>>> sorted(fig.points), fig.goal_residual < 1e-9
(['a', 'b', 'c', 'm'], True)
"""

import cmath
import math
from dataclasses import dataclass, field

import numpy as np

from symnum._compat import renamed_keywords

from .figure_checks import MARGIN, holds, residual
from .plane import (
    Ray,
    Round,
    SketchError,
    Unsupported,
    _cross,
    _dot,
    _unit,
    bisect,
    bline,
    circle_circle,
    circumcentre,
    foot,
    line_circle,
    line_line,
)
from .reader import read_defs

#: tolerance of "this point is already in the figure" (relative to the figure's size)
SAME = 1e-9


@dataclass
class Figure:
    """A drawn figure: the points, the goal's residual, and how each clause's point was chosen.

    Attributes
    ----------
    points : dict
        ``name -> complex`` for every point of the problem, in construction order.
    goal_residual : float
        :func:`residual` of the goal on the figure.
    tries : int
        Draws made until this one was accepted.
    choices : dict
        ``point -> text``: how a point with two candidates was chosen (the other one is already in the
        figure, the ray's side, at random).
    seed : int or None
        The integer seed the figure was drawn from (:func:`draw`'s ``rng``), None when it was a Generator
        (a record of the draw, so a corpus report can say how to redraw it).
    """

    points: dict = field(default_factory=dict)
    goal_residual: float = math.nan
    tries: int = 0
    choices: dict = field(default_factory=dict)
    seed: int | None = 0

    @property
    def size(self):
        pts = list(self.points.values())
        return max((abs(p - q) for p in pts for q in pts), default=1.0) or 1.0


# ---------------------------------------------------------------------------------------------------
# the sketches (one per name of the fifth line of a definition)


def _rfss(rng, *points):
    """A random rotation, scale, shift and (one time in two) reflection of a point cloud."""
    mean = sum(points) / len(points)
    rot = cmath.exp(1j * rng.uniform(0, 2 * math.pi)) * rng.uniform(0.5, 2.0)
    shift = complex(rng.uniform(-1, 1), rng.uniform(-1, 1))
    out = [(p - mean) * rot + shift for p in points]
    if rng.random() < 0.5:
        out = [complex(-p.real, p.imag) for p in out]
    return out


def _free(rng):
    return complex(rng.uniform(-1, 1), rng.uniform(-1, 1))


def _shapes(name, rng):
    """The free shapes: new points in a random position."""
    u = rng.uniform
    if name == "free":
        return [_free(rng)]
    if name == "segment":
        return [_free(rng), _free(rng)]
    if name == "triangle":
        return [0j, 1 + 0j, cmath.rect(u(0.5, 2.0), u(0.2, 0.8) * math.pi)]
    if name == "quadrangle" or name == "eqdia_quadrangle":
        m, n = u(0.3, 0.7), u(0.3, 0.7)
        a, c = complex(-m, 0), complex(1 - m, 0)
        if name == "quadrangle":
            b, d = complex(0, -u(0.25, 0.75)), complex(0, u(0.25, 0.75))
        else:
            b, d = complex(0, -n), complex(0, 1 - n)
        rot = cmath.exp(1j * u(-0.25 * math.pi, 0.25 * math.pi))
        return _rfss(rng, a, b * rot, c, d * rot)
    if name == "pentagon":
        pts, ang = [1 + 0j], 0.0
        for i in range(4):
            ang += (2 * math.pi - ang) / (5 - i) * u(0.5, 1.5)
            pts.append(cmath.exp(1j * ang))
        return _rfss(rng, *pts)
    if name == "isos":  # apex first
        base, height = u(0.5, 1.5), u(0.5, 1.5)
        return _rfss(rng, complex(0, height), complex(-base / 2, 0), complex(base / 2, 0))
    if name == "risos":
        return _rfss(rng, 0j, 1j, 1 + 0j)
    if name == "r_triangle":
        return _rfss(rng, 0j, complex(0, u(0.5, 2.0)), complex(u(0.5, 2.0), 0))
    if name == "triangle12":
        b, c = 0j, complex(u(1.5, 2.5), 0)
        a = circle_circle(Round(b, 1.0), Round(c, 2.0))[0]
        return _rfss(rng, a, b, c)
    if name == "ieq_triangle":
        return [0j, 1 + 0j, cmath.exp(1j * math.pi / 3)]
    if name == "eq_quadrangle":
        length, ang = u(0.5, 2.0), u(math.pi / 3, 2 * math.pi / 3)
        d = cmath.rect(length, ang)
        ang = cmath.phase(d - 1) % (2 * math.pi)
        c = 1 + cmath.rect(length, u(ang / 10, ang / 9))
        return _rfss(rng, 0j, 1 + 0j, c, d)
    if name == "eq_trapezoid":
        length, height = u(0.5, 2.0), u(0.5, 2.0)
        return _rfss(rng, 0j, 1 + 0j, complex(0.5 + length / 2, height), complex(0.5 - length / 2, height))
    if name == "r_trapezoid":
        return _rfss(rng, 1j, complex(u(0.5, 1.5), 1), complex(u(0.5, 1.5), 0), 0j)
    if name == "rectangle":
        length = u(0.5, 2.0)
        return _rfss(rng, 0j, 1j, complex(length, 1), complex(length, 0))
    if name == "isquare":
        return _rfss(rng, 0j, 1 + 0j, 1 + 1j, 1j)
    if name == "trapezoid":
        base, height = u(0.5, 2.0), u(0.5, 2.0)
        a = complex(u(0.2, 0.5), height)
        return _rfss(rng, a, a + base, 1 + 0j, 0j)
    return None


def _aline(a, b, c, d, e):
    """The ray from E at the angle ang(D − E) + ang(C − B) − ang(A − B) (AlphaGeometry's ``aline``)."""
    return Ray(e, _unit(d - e) * _unit(c - b) / _unit(a - b), True)


def _sketch(name, args, rng):
    """The objects (Ray, Round) or points (complex) that sketch `name` draws from its arguments."""
    shape = _shapes(name, rng)
    if shape is not None:
        return shape
    p = args
    if name == "line":
        return [Ray(p[0], p[1] - p[0])]
    if name == "pline":
        return [Ray(p[0], p[2] - p[1])]
    if name == "tline":
        return [Ray(p[0], 1j * (p[2] - p[1]))]
    if name == "bline":
        return [bline(p[0], p[1])]
    if name == "bisect":
        return [bisect(*p)]
    if name == "exbisect":
        ln = bisect(*p)
        return [Ray(ln.p, 1j * ln.d)]
    if name == "amirror":
        a, b, c = p
        return [Ray(b, _unit(c - b) ** 2 / _unit(a - b), True)]
    if name == "aline":
        return [_aline(*p)]
    if name == "aline2":  # x with ∠(xa, xb) = ∠(dc, de); arguments e d c b a
        e, d, c, b, a = p
        return [_circle_angle(a, b, _unit(e - d) / _unit(c - d))]
    if name == "eqangle3":  # x with ∠(xa, xb) = ∠(de, df)
        a, b, d, e, f = p
        return [_circle_angle(a, b, _unit(f - d) / _unit(e - d))]
    if name == "circle":
        return [Round(p[0], abs(p[2] - p[1]))]
    if name == "cyclic":
        c = circumcentre(*p)
        return [Round(c, abs(p[0] - c))]
    if name == "dia":
        return [Round((p[0] + p[1]) / 2, abs(p[0] - p[1]) / 2)]
    if name == "on_opline":
        return [Ray(p[0], p[0] - p[1], True)]
    if name == "s_angle":
        a, b, y = p
        return [Ray(b, (a - b) * cmath.exp(1j * math.radians(y)), True)]
    return _point_sketch(name, p, rng)


def _circle_angle(a, b, rot):
    """The circle through a, b of the points x with ∠(xa → xb) = arg(rot) (mod π)."""
    # inscribed angle θ: the centre sees ab under 2θ; from the midpoint, along the normal by cot θ · |ab|/2
    cot = rot.real / rot.imag if abs(rot.imag) > 1e-15 else math.inf
    if not math.isfinite(cot):
        raise SketchError("a zero angle: the locus is the line ab")
    centre = (a + b) / 2 + 1j * (b - a) / 2 * cot
    return Round(centre, abs(a - centre))


def _point_sketch(name, p, rng):
    u = rng.uniform
    if name == "midp":
        return [(p[0] + p[1]) / 2]
    if name == "pmirror":
        return [2 * p[1] - p[0]]
    if name == "rotaten90":
        return [p[0] - 1j * (p[1] - p[0])]
    if name == "rotatep90":
        return [p[0] + 1j * (p[1] - p[0])]
    if name == "reflect":
        a, b, c = p
        return [2 * foot(a, Ray(b, c - b)) - a]
    if name == "shift":
        return [p[2] + p[1] - p[0]]
    if name == "square":
        a, b = p
        return [b - 1j * (a - b), a + 1j * (b - a)]
    if name == "trisegment":
        a, b = p
        return [a + (b - a) / 3, a + 2 * (b - a) / 3]
    if name == "centroid":
        a, b, c = p
        return [(b + c) / 2, (c + a) / 2, (a + b) / 2, (a + b + c) / 3]
    if name == "ninepoints":
        a, b, c = p
        x, y, z = (b + c) / 2, (c + a) / 2, (a + b) / 2
        return [x, y, z, circumcentre(x, y, z)]
    if name in ("incenter2", "excenter2"):
        a, b, c = p
        l1 = bisect(b, a, c)
        l2 = bisect(a, b, c)
        if name == "excenter2":
            l2 = Ray(l2.p, 1j * l2.d)
        i = line_line(l1, l2)
        return [foot(i, Ray(b, c - b)), foot(i, Ray(c, a - c)), foot(i, Ray(a, b - a)), i]
    if name == "eqangle2":
        a, b, c = p
        ba, bc = abs(b - a), abs(b - c)
        length = ba * ba / bc
        if u(0.0, 1.0) < 0.5:
            be = u(0.1, 0.9) * min(length, bc)
        else:
            be = u(1.1, 1.5) * max(length, bc)
        e = b + (c - b) * (be / bc)
        y = b + (a - b) * (be / length)
        return [line_line(Ray(c, y - c), Ray(a, e - a))]
    if name == "e5128":
        a, b, c, d = p
        g = (a + b) / 2
        e, f = line_circle(Ray(d, g - d), Round(c, abs(b - c)))
        return [e if abs(e - d) > abs(f - d) else f, g]
    if name == "3peq":
        a, b, c = p
        z = b + (c - b) * u(-0.5, 1.5)
        x = line_line(Ray(2 * z - c, a - c), Ray(a, b - a))
        return [x, 2 * z - x, z]
    if name == "trisect":
        a, b, c = p
        x, y = _trisect(a, b, c)
        return [x, y]
    if name == "tangent":
        a, o, b = p
        return circle_circle(Round(o, abs(b - o)), Round((a + o) / 2, abs(a - o) / 2))
    if name in ("cc_tangent", "cc_tangent0"):
        out = _cc_tangent(*p)
        return out[:2] if name == "cc_tangent0" else out
    if name == "2l1c":
        return _2l1c(*p)
    raise Unsupported(f"no numeric sketch {name!r}")


def _trisect(a, b, c):
    """The two trisectors of angle abc meeting ac (the one nearer ba first, as AlphaGeometry)."""
    ang1, ang2 = cmath.phase(a - b) % (2 * math.pi), cmath.phase(c - b) % (2 * math.pi)
    swap = 0
    if ang1 > ang2:
        ang1, ang2 = ang2, ang1
        swap += 1
    if ang2 - ang1 > math.pi:
        ang1, ang2 = ang2, ang1 + 2 * math.pi
        swap += 1
    angx, angy = ang1 + (ang2 - ang1) / 3, ang2 - (ang2 - ang1) / 3
    ac = Ray(a, c - a)
    x, y = line_line(Ray(b, cmath.exp(1j * angx)), ac), line_line(Ray(b, cmath.exp(1j * angy)), ac)
    return (y, x) if swap == 1 else (x, y)


def _cc_tangent(o, a, w, b):
    ra, rb = abs(o - a), abs(w - b)
    if abs(ra - rb) < 1e-12:
        x, z = line_circle(Ray(o, 1j * (w - o)), Round(o, ra))
        return [x, x + w - o, z, z + w - o]
    swap = rb > ra
    if swap:
        o, a, w, b, ra, rb = w, b, o, a, rb, ra
    q = o + (w - o) * ra / (ra - rb)
    x, z = circle_circle(Round((o + q) / 2, abs(q - o) / 2), Round(o, ra))
    y, t = foot(w, Ray(x, q - x)), foot(w, Ray(z, q - z))
    return [y, x, t, z] if swap else [x, y, z, t]


def _2l1c(a, b, c, p):
    """A circle touching lines ca, cb and (inside) the circle of centre p through a (AlphaGeometry's)."""
    bc, ac = Ray(b, c - b), Ray(a, c - a)
    r = abs(a - p)
    d, d2 = line_circle(Ray(p, 1j * bc.d), Round(p, r))
    if _side(bc, d2) * _side(bc, a) < 0:
        d = d2
    e, e2 = line_circle(Ray(p, 1j * ac.d), Round(p, r))
    if _side(ac, e2) * _side(ac, b) < 0:
        e = e2
    f = line_line(Ray(d, 1j * (d - p)), Ray(e, 1j * (e - p)))
    g, g2 = line_circle(Ray(c, f - c), Round(p, r))
    if _side(bc, g2) * _side(bc, a) > 0:
        g = g2
    m = (c + _unit(b - c) + c + _unit(a - c)) / 2
    x = line_line(Ray(c, m - c), Ray(p, g - p))
    return [foot(x, ac), foot(x, bc), g, x]


def _side(line, z):
    return _cross(line.d, z - line.p)


# ---------------------------------------------------------------------------------------------------
# intersections and choices (AlphaGeometry's reduce)


def _meet(x, y):
    """Candidates for the point on both loci."""
    if isinstance(x, Ray) and isinstance(y, Ray):
        return [line_line(x, y)]
    if isinstance(x, Round) and isinstance(y, Round):
        return circle_circle(x, y)
    line, circle = (x, y) if isinstance(x, Ray) else (y, x)
    return line_circle(line, circle)


def _on_ray(loci, z):
    """False when `z` is on the wrong side of a ray among `loci` (or at its tail)."""
    for lc in loci:
        if isinstance(lc, Ray) and lc.ray:
            s = _dot(z - lc.p, lc.d)
            if s <= 1e-12 * abs(lc.d) * max(1.0, abs(z - lc.p)):
                return False
    return True


def _sample(locus, existing, rng):
    """A point of one locus near the figure (AlphaGeometry's ``sample_within``: best of 5)."""
    centre = sum(existing) / len(existing) if existing else 0j
    radius = max((abs(p - centre) for p in existing), default=1.0) or 1.0
    if isinstance(locus, Round):
        cands = [locus.c + locus.r * cmath.exp(1j * rng.uniform(0, 2 * math.pi)) for _ in range(5)]
    else:
        f = foot(centre, locus)
        ends = line_circle(locus, Round(f, radius))
        if locus.ray:
            far = ends[0] if _dot(ends[0] - locus.p, locus.d) > 0 else ends[1]
            ends = [locus.p, far]
        cands = [ends[0] + (ends[1] - ends[0]) * rng.uniform(0, 1) for _ in range(5)]
    if not existing:
        return cands[0]
    return max(cands, key=lambda z: min(abs(z - q) for q in existing))


def reduce(objs, existing, rng, size=1.0):
    """``(points, how)``: the points that sketch objects `objs` draw (see the module docstring)."""
    if all(isinstance(o, complex) for o in objs):
        return list(objs), ""
    if len(objs) == 1:
        return [_sample(objs[0], existing, rng)], ""
    if len(objs) != 2:
        raise Unsupported(f"cannot intersect {len(objs)} loci")
    cands = _meet(*objs)
    if len(cands) == 1:
        return cands, ""
    rays = [o for o in objs if isinstance(o, Ray) and o.ray]
    if rays:
        keep = [z for z in cands if _on_ray(rays, z)]
        if len(keep) == 1:
            return keep, "the side of the ray"
        if not keep:
            raise SketchError("no intersection on the ray")
    tol = SAME * max(size, 1.0)
    known = [any(abs(z - q) < tol for q in existing) for z in cands]
    if known[0] != known[1]:
        return [cands[1] if known[0] else cands[0]], "the other one is already in the figure"
    return [cands[int(rng.integers(2))]], "at random"


def _too_close(new, existing):
    if not existing:
        return False
    mean = sum(existing) / len(existing)
    mind = min(abs(p - mean) for p in existing)
    return any(abs(a - b) < 0.1 * mind for a in new for b in existing)


def _too_far(new, existing):
    if len(existing) < 2:
        return False
    mean = sum(existing) / len(existing)
    maxd = max(abs(p - mean) for p in existing)
    return any(abs(p - mean) > 4 * maxd for p in new)


# ---------------------------------------------------------------------------------------------------
# the figure


def _args(values, names):
    return [int(a) if a.lstrip("-").isdigit() else values[a] for a in names]


def _draw_clause(clause, defs, points, rng):
    """The new points of one clause, and how a point with two candidates was chosen."""
    existing = list(points.values())
    size = max((abs(p - q) for p in existing for q in existing), default=1.0) or 1.0
    objs = []
    for c in clause.constructions:
        d = defs[c.name]
        mapping = dict(zip(d.args, c.args, strict=True))
        for pre in d.preconditions:
            if residual(pre.name, _args(points, [mapping[a] for a in pre.args])) > 1e-9:
                raise SketchError(f"precondition {pre} fails")
        for n in d.numerics:
            objs += _sketch(n.name, _args(points, [mapping.get(a, a) for a in n.args]), rng)
    new, how = reduce(objs, existing, rng, size)
    new = [complex(z) for z in new]
    if len(new) != len(clause.points):
        raise Unsupported(f"{clause}: the sketch draws {len(new)} points for {len(clause.points)}")
    for k, name in enumerate(clause.points):
        if name in clause.fixed:  # fixed coordinates: free points take them, loci the nearest point
            new[k] = _fix(complex(*clause.fixed[name]), objs)
    if _too_close(new, existing):
        raise SketchError("a new point is too close to the figure")
    if _too_far(new, existing):
        raise SketchError("a new point is too far from the figure")
    return dict(zip(clause.points, new, strict=True)), how


def _fix(z, objs):
    """The point of the loci `objs` nearest the fixed coordinates `z` (`z` itself for a free point)."""
    if all(isinstance(o, complex) for o in objs):
        return z
    if len(objs) == 1:
        o = objs[0]
        return foot(z, o) if isinstance(o, Ray) else o.c + o.r * _unit(z - o.c)
    cands = _meet(*objs)
    return min(cands, key=lambda c: abs(c - z))


@renamed_keywords(seed="rng")
def draw(problem, defs=None, rng=0, tries=200, goal=True):
    """The :class:`Figure` of `problem`: drawn with ``numpy.random.default_rng(rng)`` (a seed or a Generator;
    ``seed=`` is its deprecated alias), again until every precondition holds and (``goal=True``) the goal
    holds at 1e-9, at most `tries` times; the sketches are those of `defs` (default: the shipped
    ``ag:defs``, :func:`~.reader.read_defs`).

    Raises
    ------
    SketchError
        When no draw was accepted (the last reason in the message).
    """
    defs = read_defs() if defs is None else defs
    seed = None if isinstance(rng, np.random.Generator) else rng  # what the figure can say it was drawn with
    rng = np.random.default_rng(rng)
    last = ""
    for k in range(1, tries + 1):
        points, choices = {}, {}
        try:
            for clause in problem.clauses:
                new, how = _draw_clause(clause, defs, points, rng)
                points.update(new)
                if how:
                    choices.update({p: how for p in clause.points})
        except (SketchError, ZeroDivisionError, ValueError) as exc:
            if isinstance(exc, Unsupported):
                raise
            last = str(exc)
            continue
        fig = Figure(points, tries=k, choices=choices, seed=seed)
        fig.goal_residual = residual(problem.goal.name, [points[a] for a in problem.goal.args])
        if not goal or fig.goal_residual <= 1e-9:
            return fig
        last = f"the goal does not hold (residual {fig.goal_residual:.2e})"
    raise SketchError(f"{problem.name}: no figure in {tries} draws: {last}")


__all__ = ["Figure", "MARGIN", "Ray", "Round", "SketchError", "Unsupported", "draw", "holds", "reduce",
           "residual"]  # fmt: skip
