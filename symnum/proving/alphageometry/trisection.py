"""Angle trisectors of an AlphaGeometry problem: Morley's angle frame, else the figure's root of a cubic.

A triangle whose angles are trisected later is drawn from the thirds of its angles (:class:`_AngleFrame`):
its trisectors are then rational lines. Any other ``trisect`` takes the root of the trisection cubic
(:meth:`~symnum.proving.construction.Builder._trisection`) whose line meets the figure's point.

Examples
--------
>>> from symnum.proving.alphageometry.reader import parse_problem, read_defs
>>> defs = read_defs()
>>> text = "a b c = triangle a b c; x y = trisect x y a b c; z t = trisect z t b c a ? coll a x c"
>>> at, frame = _angle_frame(parse_problem("demo", text, defs))
>>> at, frame.points
(0, ['a', 'b', 'c'])
"""

import cmath
import math

from ..statement import Call
from . import sketch as S
from .emitter import _line


def _trisect(e, m, outs):
    """The trisectors of angle ABC meeting AC.

    At a vertex of a triangle drawn in the angle frame (:func:`_angle_frame`) they are rational lines of
    the frame; otherwise the root of the cubic (:meth:`Builder._trisection`) whose line meets AC at the
    figure's X (or Y), the other trisector by turning its direction once more (``(1 + is)²u``).
    """
    a, b, c = m["a"], m["b"], m["c"]
    frame = e.frame
    if frame is not None and {a, b, c} == set(frame.points):
        first, second = frame.trisectors(e, b, a)
    else:
        name, call = e.new_hidden(), Call("trisection", (a, b, c))
        ac = S.Ray(e.at(a), e.at(c) - e.at(a))
        meets = [S.line_line(S.Ray(e.at(b), z - e.at(b)), ac) for z in e._candidates(name, call, 3)]
        k = min(range(3), key=lambda k: min(abs(meets[k] - e.target(m[p])) for p in ("x", "y")))
        e.roots[f"t_{name}"] = k
        e._add(name, call)
        e.choices.append(f"{name}: the trisector of the figure (root {k + 1} of 3)")
        first, second = name, e.point(e.new_hidden(), Call("similar", (b, name, b, a, name)))
    meet = [
        S.line_line(S.Ray(e.at(b), e.at(z) - e.at(b)), S.Ray(e.at(a), e.at(c) - e.at(a)))
        for z in (first, second)
    ]
    swap = abs(meet[0] - e.target(m["y"])) + abs(meet[1] - e.target(m["x"])) < abs(
        meet[0] - e.target(m["x"])
    ) + abs(meet[1] - e.target(m["y"]))
    for out, z in zip(("y", "x") if swap else ("x", "y"), (first, second), strict=True):
        e.fixed_point(m[out], Call("intersection", (_line(b, z), _line(a, c))))


class _AngleFrame:
    """A triangle P0 P1 P2 drawn from the thirds of its angles (Morley's parametrisation).

    P0 and P1 are free; A1 is P1 turned about P0 by α (a point of the circle, parameter tan(α/2)), B1 is
    P0 turned about P1 by β; A2, A3 and B2, B3 turn twice and three times (spiral similarities, rational);
    P2 is where the rays P0A3 and P1B3 meet. The trisectors at P0 and P1 are the lines P0A1, P0A2, P1B1,
    P1B2; at P2 the direction turns by the third of its angle, ``±α ± β`` and ±60° (the only square root,
    √3 by its minimal polynomial, with the figure's sign) — so no cubic is left.
    """

    def __init__(self, points):
        self.points = points
        self.turns = {}
        self.at_p2 = None

    def emit(self, e):
        p0, p1, p2 = self.points
        e.free(p0)
        e.free(p1)
        z2 = e.target(p2)
        for vertex, other, name in ((p0, p1, "a"), (p1, p0, "b")):
            base = e.at(vertex)
            third = cmath.phase((z2 - base) / (e.at(other) - base)) / 3
            one = e.new_hidden(f"{name}1_")
            e.values[f"t_{one}"] = math.tan(third / 2)
            e._add(one, Call("on_circle", (Call("circle", (vertex, other)),)))
            two = e.point(e.new_hidden(f"{name}2_"), Call("similar", (vertex, one, vertex, other, one)))
            three = e.point(e.new_hidden(f"{name}3_"), Call("similar", (vertex, two, vertex, other, one)))
            self.turns[vertex] = (other, one, two, three, third)
        a3, b3 = self.turns[p0][3], self.turns[p1][3]
        e.fixed_point(p2, Call("intersection", (_line(p0, a3), _line(p1, b3))))
        e.choices.append(f"{p2}: drawn from the thirds of the angles at {p0} and {p1}")

    def trisectors(self, e, vertex, arm):
        """Two points whose lines from `vertex` are its trisectors (the first next to `arm`, or the other)."""
        if vertex in self.turns:
            other, one, two, _, _ = self.turns[vertex]
            return (one, two) if arm == other else (two, one)
        return self._at_p2(e, arm)

    def _at_p2(self, e, arm):
        p0, p1, p2 = self.points
        if self.at_p2 is None:
            self.at_p2 = self._p2_lines(e)
        first, second = self.at_p2
        return (first, second) if arm == p0 else (second, first)

    def _p2_lines(self, e):
        p0, p1, p2 = self.points
        z2 = e.at(p2)
        gamma = cmath.exp(1j * cmath.phase((e.at(p1) - z2) / (e.at(p0) - z2)) / 3)
        alpha, beta = (cmath.exp(1j * self.turns[v][4]) for v in (p0, p1))

        # the third of the angle at P2: ε1·α + ε2·β + k·60° (as lines, mod 180°)
        def error(c):
            turn = alpha ** c[0] * beta ** c[1] * cmath.exp(1j * math.pi * c[2] / 3)
            return abs((gamma / turn) ** 2 - 1)

        s1, s2, k = min(((s1, s2, k) for s1 in (1, -1) for s2 in (1, -1) for k in range(3)), key=error)
        _, a1, _, _, _ = self.turns[p0]
        _, b1, _, _, _ = self.turns[p1]
        x = p0
        turn_a = (p0, p1, a1) if s1 > 0 else (p0, a1, p1)
        x = e.point(e.new_hidden(), Call("similar", (p2, x, *turn_a)))
        turn_b = (p1, p0, b1) if s2 > 0 else (p1, b1, p0)
        x = e.point(e.new_hidden(), Call("similar", (p2, x, *turn_b)))
        if k:  # ±60°: tan = ±√3, the root of t² − 3 the figure takes
            target = e.at(p2) + math.tan(math.pi * k / 3) * (e.at(x) - e.at(p2))
            t = e.point(e.new_hidden(), Call("quadratic_point", (p2, x, 1, 0, -3)), target, why="tan ±60°")
            r = e.point(e.new_hidden(), Call("rotate90", (t, p2)))
            x = e.point(e.new_hidden(), Call("translate", (r, p2, x)))
        second = e.point(e.new_hidden(), Call("similar", (p2, x, p2, p0, x)))
        return x, second


def _angle_frame(problem):
    """The triangle clause to draw in the angle frame: three free points whose angles are trisected later."""
    for k, clause in enumerate(problem.clauses):
        if len(clause.constructions) == 1 and clause.constructions[0].name == "triangle":
            pts = set(clause.points)
            later = problem.clauses[k + 1 :]
            if any(c.name == "trisect" and set(c.args[2:]) == pts for cl in later for c in cl.constructions):
                return k, _AngleFrame(list(clause.points))
    return None, None
