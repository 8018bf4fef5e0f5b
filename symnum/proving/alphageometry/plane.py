"""Plane geometry on complex numbers (points ``x + iy``) for the figures of AlphaGeometry's problems.

Lines (:class:`Ray`, a ray when it keeps one side), circles (:class:`Round`), their intersections and
the classical points; a construction with no point (parallel lines, a line missing a circle) raises
:class:`SketchError`, and the figure is drawn again.

Examples
--------
>>> line_line(Ray(0j, 1 + 0j), Ray(1 + 1j, 1j)), circumcentre(0j, 2 + 0j, 2j)
((1+0j), (1+1j))
>>> [round(abs(z - 1), 12) for z in line_circle(Ray(0j, 1 + 0j), Round(1 + 0j, 1.0))]
[1.0, 1.0]
"""

import math
from dataclasses import dataclass

from symnum.errors import SymnumError


class SketchError(SymnumError, ValueError):
    """A draw that failed (no intersection, a precondition, too close or too far): draw again."""


class Unsupported(SymnumError, ValueError):
    """A construction or predicate without a numeric meaning here."""


@dataclass
class Ray:
    """The line through `p` with direction `d`; a ray (points ``p + s d``, s > 0) when `ray`."""

    p: complex
    d: complex
    ray: bool = False


@dataclass
class Round:
    """The circle of centre `c` and radius `r`."""

    c: complex
    r: float


def _unit(z):
    return z / abs(z)


def _cross(u, v):
    return (u.conjugate() * v).imag


def _dot(u, v):
    return (u.conjugate() * v).real


def line_line(l1, l2):
    den = _cross(l1.d, l2.d)
    if abs(den) < 1e-14 * abs(l1.d) * abs(l2.d):
        raise SketchError("parallel lines")
    s = _cross(l2.p - l1.p, l2.d) / den
    return l1.p + s * l1.d


def line_circle(line, circle):
    w = line.p - circle.c
    a, b, c = abs(line.d) ** 2, 2 * _dot(w, line.d), abs(w) ** 2 - circle.r**2
    disc = b * b - 4 * a * c
    if disc < 0:
        raise SketchError("the line misses the circle")
    root = math.sqrt(disc)
    return [line.p + line.d * (-b + sign * root) / (2 * a) for sign in (1, -1)]


def circle_circle(c1, c2):
    d = abs(c2.c - c1.c)
    if d == 0:
        raise SketchError("concentric circles")
    a = (c1.r**2 - c2.r**2 + d * d) / (2 * d)
    h2 = c1.r**2 - a * a
    if h2 < 0:
        raise SketchError("the circles do not meet")
    u = (c2.c - c1.c) / d
    base = c1.c + a * u
    h = math.sqrt(h2)
    return [base - 1j * h * u, base + 1j * h * u]


def circumcentre(a, b, c):
    return line_line(bline(a, b), bline(a, c))


def foot(p, line):
    return line.p + line.d * _dot(p - line.p, line.d) / abs(line.d) ** 2


def bline(a, b):
    return Ray((a + b) / 2, 1j * (b - a))


def bisect(a, b, c):
    x = b + (c - b) * abs(a - b) / abs(c - b)
    return Ray(b, (a + x) / 2 - b)
