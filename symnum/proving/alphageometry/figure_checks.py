"""Predicates measured on a drawn figure: a relative, scale-free residual that is 0 when a relation holds.

:func:`residual` covers every predicate of the language (preconditions, facts, goals); the negative
preconditions (``ncoll``, ``npara``, ``nperp``, ``diff``) hold at the relative margin :data:`MARGIN`.

Examples
--------
>>> residual("perp", [0j, 1 + 0j, 0j, 2j]), residual("coll", [0j, 1 + 1j, 3 + 3j]) < 1e-15
(0.0, True)
>>> residual("ncoll", [0j, 1 + 0j, 2 + 0j]), holds("cong", [0j, 1 + 0j, 0j, 1j])
(1.0, True)
"""

import cmath
import math

from .plane import Unsupported, _cross, _dot, circumcentre

#: relative margin of the negative preconditions (ncoll, npara, nperp, diff): a draw closer than this
#: to the degenerate case is rejected, so that every check on the figure is well conditioned
MARGIN = 1e-3


def _angle(u, v):
    """The directed angle from line u to line v (mod π) as a unit complex squared (a point of the circle)."""
    z = (v / u) if u != 0 else 0j
    return (z / abs(z)) ** 2 if z != 0 else 0j


def _sine(u, v):
    return abs(_cross(u, v)) / (abs(u) * abs(v)) if u and v else math.nan


def _rel(x, y):
    return abs(x - y) / max(abs(x), abs(y), 1e-300)


def residual(name, pts):
    """How far a predicate is from holding on the figure: 0 when it holds, scale-free.

    `pts` are complex points (and numbers for ``s_angle``/``rconst``). Goals and facts (coll, para,
    perp, cong, cyclic, eqangle, eqratio, midp, simtri, contri, s_angle, rconst) give a residual; the
    negative preconditions (ncoll, npara, nperp, diff) give 0 when they hold at the relative margin
    :data:`MARGIN` and 1 otherwise. Raises :class:`Unsupported` for an unknown name.
    """
    p = pts
    if name == "coll":
        distinct = list(dict.fromkeys(p))
        if len(distinct) < 3:
            return 0.0
        a, b = distinct[:2]
        return max(_sine(b - a, q - a) for q in distinct[2:])
    if name == "para":
        return _sine(p[1] - p[0], p[3] - p[2])
    if name == "perp":
        u, v = p[1] - p[0], p[3] - p[2]
        return abs(_dot(u, v)) / (abs(u) * abs(v)) if u and v else math.nan
    if name == "cong":
        return _rel(abs(p[1] - p[0]), abs(p[3] - p[2]))
    if name == "cyclic":
        distinct = list(dict.fromkeys(p))
        o = circumcentre(*distinct[:3])
        r = abs(distinct[0] - o)
        return max((_rel(abs(q - o), r) for q in distinct[3:]), default=0.0)
    if name == "eqangle":
        u, v, w, z = (p[2 * i + 1] - p[2 * i] for i in range(4))
        if not (u and v and w and z):
            return math.nan  # a segment of two equal points: no angle
        return abs(_angle(u, v) - _angle(w, z)) / 2
    if name == "eqratio":
        ab, cd, ef, gh = (abs(p[2 * i + 1] - p[2 * i]) for i in range(4))
        return _rel(ab * gh, cd * ef)
    if name == "midp":
        return max(residual("coll", p), _rel(abs(p[1] - p[0]), abs(p[2] - p[0])))
    if name in ("simtri", "contri"):
        a, b, c, x, y, z = p
        s1 = (abs(a - b), abs(b - c), abs(c - a))
        s2 = (abs(x - y), abs(y - z), abs(z - x))
        if name == "contri":
            return max(_rel(s, t) for s, t in zip(s1, s2, strict=True))
        return max(_rel(s1[0] * s2[1], s1[1] * s2[0]), _rel(s1[1] * s2[2], s1[2] * s2[1]))
    if name == "s_angle":  # ∠(ba → bx) = y degrees, as lines
        a, b, x, y = p
        return abs(_angle(a - b, x - b) - cmath.exp(2j * math.radians(y))) / 2
    if name == "rconst":  # |ab| / |cd| = m / n
        a, b, c, d, m, n = p
        return _rel(abs(b - a) * n, abs(d - c) * m)
    if name == "circle":  # o is the centre of the circle through the others
        return max(_rel(abs(q - p[0]), abs(p[1] - p[0])) for q in p[2:])
    if name in ("ncoll", "npara", "nperp", "diff"):
        return 0.0 if _nondegenerate(name, p) else 1.0
    raise Unsupported(f"no numeric check for {name!r}")


def _nondegenerate(name, p):
    if name == "diff":
        return abs(p[0] - p[1]) > MARGIN * max(abs(p[0]), abs(p[1]), 1.0)
    if name == "ncoll":
        pts = list(p)
        if any(abs(a - b) <= MARGIN for i, a in enumerate(pts) for b in pts[i + 1 :]):
            return False
        return residual("coll", pts) > MARGIN
    u, v = p[1] - p[0], p[3] - p[2]
    if abs(u) <= MARGIN or abs(v) <= MARGIN:
        return False
    if name == "npara":
        return _sine(u, v) > MARGIN
    return abs(_dot(u, v)) / (abs(u) * abs(v)) > MARGIN


def holds(name, pts, tol=1e-9):
    """True when predicate `name` holds on the figure at relative tolerance `tol`."""
    return residual(name, pts) <= tol


__all__ = ["MARGIN", "holds", "residual"]
