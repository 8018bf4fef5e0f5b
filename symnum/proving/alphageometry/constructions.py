"""The 68 constructions of AlphaGeometry's ``defs.txt`` in our statement language.

Each handler takes the emitter (:mod:`~symnum.proving.alphageometry.emitter`) and the construction's
arguments and returns, for each output point, the point (``_Point``) or a locus through it (``_Locus``),
or emits its own steps (:data:`EMITTERS`: free shapes, incentres, tangents, trisectors …). Rational forms
are used where there is one (see :mod:`~symnum.proving.alphageometry.translate`).

Examples
--------
>>> sorted(EMITTERS)[:4], _points("midpoint")({"a": "A", "b": "B"})
(['2l1c', '3peq', 'cc_tangent', 'cc_tangent0'], Call(name='midpoint', args=('A', 'B'), column=0, line=0))
"""

import cmath
import functools
import math
from dataclasses import dataclass

import sympy

from ..statement import Call
from . import sketch as S
from .emitter import Untranslatable, _line, _Locus, _on_ray, _Point
from .trisection import _trisect


def _bisector_point(e, a, b, c):
    """A point M ≠ B of the internal bisector of angle ABC: the midpoint of A and the point of ray BC at
    distance BA (the + square root on the ray; a known point when the triangle is isosceles)."""
    p = e.point(
        e.new_hidden(),
        Call("intersection", (_line(b, c), Call("circle", (b, a)))),
        pick=_on_ray(e.at(b), e.at(c) - e.at(b)),
        why="the internal bisector",
    )
    return e.point(e.new_hidden(), Call("midpoint", (a, p)))


def _bisector(e, a, b, c):
    return _line(b, _bisector_point(e, a, b, c))


def _exbisector(e, a, b, c):
    return Call("perpendicular", (b, _bisector(e, a, b, c)))


def _angle_circle(e, a, b, u1, u2, v1, v2):
    """The circle through a, b of the points X with ∠(XA, XB) = ∠(u1u2, v1v2): through the point where the
    parallel to u1u2 through A meets the parallel to v1v2 through B."""
    x0 = e.point(
        e.new_hidden(),
        Call("intersection", (Call("parallel", (a, _line(u1, u2))), Call("parallel", (b, _line(v1, v2))))),
    )
    return Call("circle3", (a, b, x0))


def _tan_degrees(y):
    """tan y° as an exact number: a rational, the minimal polynomial's coefficients, or None (90°)."""
    y = sympy.Rational(int(y)) % 180
    if y == 90:
        return None
    t = sympy.tan(sympy.pi * y / 180)
    if t.is_Rational:
        return t
    poly = sympy.Poly(sympy.minimal_polynomial(t, sympy.Symbol("t")), sympy.Symbol("t"))
    return poly


def _s_angle(e, m):
    a, b, x, y = m["a"], m["b"], m["x"], int(m["y"])
    ray = (e.at(b), (e.at(a) - e.at(b)) * cmath.exp(1j * math.radians(y)))
    tan = _tan_degrees(y)
    if tan is None:
        return {x: _Locus(Call("perpendicular", (b, _line(b, a))), ray)}
    if isinstance(tan, sympy.Poly):
        if tan.degree() != 2:
            raise Untranslatable(f"s_angle {y}: tan {y}° has degree {tan.degree()} (only quadratic numbers)")
        k2, k1, k0 = tan.all_coeffs()
        target = e.at(b) + math.tan(math.radians(y)) * (e.at(a) - e.at(b))
        t = e.point(e.new_hidden(), Call("quadratic_point", (b, a, k2, k1, k0)), target, why=f"tan {y}°")
    else:
        t = e.point(e.new_hidden(), Call("ratio", (b, a, tan)))
    r = e.point(e.new_hidden(), Call("rotate90", (t, b)))
    q = e.point(e.new_hidden(), Call("translate", (r, b, a)))
    return {x: _Locus(_line(b, q), ray)}


def _loci(name):
    """Handlers of the one-locus constructions: arguments → the locus (and its ray)."""
    table = {
        "on_line": lambda e, m: _Locus(_line(m["a"], m["b"])),
        "on_pline": lambda e, m: _Locus(Call("parallel", (m["a"], _line(m["b"], m["c"])))),
        "on_tline": lambda e, m: _Locus(Call("perpendicular", (m["a"], _line(m["b"], m["c"])))),
        "lc_tangent": lambda e, m: _Locus(Call("perpendicular", (m["a"], _line(m["a"], m["o"])))),
        "on_bline": lambda e, m: _Locus(Call("bisector", (m["a"], m["b"]))),
        "on_circle": lambda e, m: _Locus(Call("circle", (m["o"], m["a"]))),
        "on_circum": lambda e, m: _Locus(Call("circle3", (m["a"], m["b"], m["c"]))),
        "on_dia": lambda e, m: _Locus(
            Call("circle", (e.point(e.new_hidden(), Call("midpoint", (m["a"], m["b"]))), m["a"]))
        ),
        "on_opline": lambda e, m: _Locus(_line(m["a"], m["b"]), (e.at(m["a"]), e.at(m["a"]) - e.at(m["b"]))),
        "eqdistance": lambda e, m: _Locus(
            Call("circle", (m["a"], e.point(e.new_hidden(), Call("translate", (m["a"], m["b"], m["c"])))))
        ),
        "angle_bisector": lambda e, m: _Locus(_bisector(e, m["a"], m["b"], m["c"])),
        "angle_mirror": lambda e, m: _amirror(e, m),
        "on_aline": lambda e, m: _aline(e, m),
        "on_aline2": lambda e, m: _Locus(_angle_circle(e, m["a"], m["b"], m["d"], m["c"], m["d"], m["e"])),
        "eqangle3": lambda e, m: _Locus(_angle_circle(e, m["a"], m["b"], m["d"], m["e"], m["d"], m["f"])),
    }
    return table.get(name)


def _amirror(e, m):
    r = e.point(e.new_hidden(), Call("mirror", (m["a"], _line(m["b"], m["c"]))))
    return _Locus(_line(m["b"], r), (e.at(m["b"]), e.at(r) - e.at(m["b"])))


def _aline(e, m):
    a, b, c, d, x = m["a"], m["b"], m["c"], m["d"], m["e"]
    q = e.point(e.new_hidden(), Call("similar", (a, b, d, x, c)))
    return _Locus(_line(a, q), (e.at(a), e.at(q) - e.at(a)))


def _points(name):
    """Handlers of the constructions that give the point itself: arguments → the call."""
    table = {
        "foot": lambda m: Call("foot", (m["a"], _line(m["b"], m["c"]))),
        "midpoint": lambda m: Call("midpoint", (m["a"], m["b"])),
        "mirror": lambda m: Call("reflect_point", (m["a"], m["b"])),
        "circle": lambda m: Call("circumcentre", (m["a"], m["b"], m["c"])),
        "circumcenter": lambda m: Call("circumcentre", (m["a"], m["b"], m["c"])),
        "orthocenter": lambda m: Call("orthocentre", (m["a"], m["b"], m["c"])),
        "reflect": lambda m: Call("mirror", (m["a"], _line(m["b"], m["c"]))),
        "nsquare": lambda m: Call("rotate270", (m["b"], m["a"])),
        "psquare": lambda m: Call("rotate90", (m["b"], m["a"])),
        "shift": lambda m: Call("translate", (m["b"], m["d"], m["c"])),
        "parallelogram": lambda m: Call("translate", (m["c"], m["b"], m["a"])),
        "intersection_ll": lambda m: Call("intersection", (_line(m["a"], m["b"]), _line(m["c"], m["d"]))),
        "intersection_lp": lambda m: Call(
            "intersection", (_line(m["a"], m["b"]), Call("parallel", (m["c"], _line(m["m"], m["n"]))))
        ),
        "intersection_lt": lambda m: Call(
            "intersection", (_line(m["a"], m["b"]), Call("perpendicular", (m["c"], _line(m["d"], m["e"]))))
        ),
        "intersection_pp": lambda m: Call(
            "intersection",
            (
                Call("parallel", (m["a"], _line(m["b"], m["c"]))),
                Call("parallel", (m["d"], _line(m["e"], m["f"]))),
            ),
        ),
        "intersection_tt": lambda m: Call(
            "intersection",
            (
                Call("perpendicular", (m["a"], _line(m["b"], m["c"]))),
                Call("perpendicular", (m["d"], _line(m["e"], m["f"]))),
            ),
        ),
        "intersection_lc": lambda m: Call(
            "other_intersection", (_line(m["b"], m["a"]), Call("circle", (m["o"], m["b"])), m["b"])
        ),
        "intersection_cc": lambda m: Call(
            "other_intersection", (Call("circle", (m["o"], m["a"])), Call("circle", (m["w"], m["a"])), m["a"])
        ),
    }
    return table.get(name)


# constructions that emit their own steps ----------------------------------------------------------


def _free_all(e, m, outs):
    for p in outs:
        e.free(m[p])


def _shape(free, rules):
    """A free shape: `free` points free, then each rule ``(point, handler(e, m) -> item)`` in order."""

    def emit(e, m, outs):
        for p in free:
            e.free(m[p])
        for p, rule in rules:
            _emit_item(e, m[p], [rule(e, m)])

    return emit


def _rotation(p, centre):
    """The point p turned a quarter turn about `centre`, the way the figure turned it."""

    def rule(e, m):
        return _Choice([Call("rotate90", (m[p], m[centre])), Call("rotate270", (m[p], m[centre]))])

    return rule


@dataclass
class _Choice:
    """Points of which the figure's is one (the orientation of a free shape, which the figure drew)."""

    calls: list


def _incenter(e, m, outs, ex=False, feet=False):
    a, b, c = m["a"], m["b"], m["c"]
    i = m["i"] if feet else m["x"]
    l1 = _bisector(e, b, a, c)
    l2 = _exbisector(e, b, c, a) if ex else _bisector(e, a, b, c)
    e.fixed_point(i, Call("intersection", (l1, l2)))
    if feet:
        for out, (p, q) in (("x", (b, c)), ("y", (c, a)), ("z", (a, b))):
            e.fixed_point(m[out], Call("foot", (i, _line(p, q))))


def _excenter2(e, m, outs):
    a, b, c, i = m["a"], m["b"], m["c"], m["i"]
    e.fixed_point(i, Call("intersection", (_bisector(e, b, a, c), _exbisector(e, a, b, c))))
    for out, (p, q) in (("x", (b, c)), ("y", (c, a)), ("z", (a, b))):
        e.fixed_point(m[out], Call("foot", (i, _line(p, q))))


def _centroid(e, m, outs, nine=False):
    a, b, c = m["a"], m["b"], m["c"]
    for out, (p, q) in (("x", (b, c)), ("y", (c, a)), ("z", (a, b))):
        e.fixed_point(m[out], Call("midpoint", (p, q)))
    last = Call("circumcentre", (m["x"], m["y"], m["z"])) if nine else Call("centroid", (a, b, c))
    e.fixed_point(m["i"], last)


def _eqangle2(e, m, outs):
    a, b, c, x = m["a"], m["b"], m["c"], m["x"]
    # E on BC and Y on BA with BY·BA = BE·BC (A, C, E, Y concyclic): X = CY ∩ AE (the figure's X fixes E)
    ex = S.line_line(S.Ray(e.at(a), e.target(x) - e.at(a)), S.Ray(e.at(b), e.at(c) - e.at(b)))
    en = e.new_hidden()
    e.values[f"t_{en}"] = S._dot(ex - e.at(b), e.at(c) - e.at(b)) / abs(e.at(c) - e.at(b)) ** 2
    e._add(en, Call("on_line", (_line(b, c),)))
    y = e.point(e.new_hidden(), Call("other_intersection", (_line(b, a), Call("circle3", (a, c, en)), a)))
    e.fixed_point(x, Call("intersection", (_line(c, y), _line(a, en))))


def _e5128(e, m, outs):
    a, b, c, d = m["a"], m["b"], m["c"], m["d"]
    e.fixed_point(m["y"], Call("midpoint", (a, b)))
    e.fixed_point(m["x"], Call("other_intersection", (_line(d, m["y"]), Call("circle", (c, b)), d)))


def _3peq(e, m, outs):
    a, b, c, x, y, z = m["a"], m["b"], m["c"], m["x"], m["y"], m["z"]
    e.locus_point(z, [_Locus(_line(b, c))])
    z2 = e.point(e.new_hidden(), Call("reflect_point", (c, z)))
    e.fixed_point(x, Call("intersection", (Call("parallel", (z2, _line(c, a))), _line(a, b))))
    e.fixed_point(y, Call("reflect_point", (x, z)))


def _trisegment(e, m, outs):
    a, b = m["a"], m["b"]
    e.fixed_point(m["x"], Call("ratio", (a, b, sympy.Rational(1, 3))))
    e.fixed_point(m["y"], Call("ratio", (a, b, sympy.Rational(2, 3))))


def _tangent(e, m, outs):
    a, o, b, x, y = m["a"], m["o"], m["b"], m["x"], m["y"]
    mid = e.point(e.new_hidden(), Call("midpoint", (a, o)))
    circles = (Call("circle", (o, b)), Call("circle", (mid, a)))
    e.fixed_point(x, Call("intersection", circles))
    e.fixed_point(y, Call("other_intersection", (*circles, x)))


def _cc_tangent(e, m, outs):
    o, a, w, b = m["o"], m["a"], m["w"], m["b"]
    pairs = [(m["x"], m["y"])] + ([(m["z"], m["i"])] if "z" in m else [])
    ra, rb = abs(e.at(a) - e.at(o)), abs(e.at(b) - e.at(w))
    if abs(ra - rb) <= 1e-9 * max(ra, rb):  # equal radii: the tangents are parallel to OW
        circles = (Call("perpendicular", (o, _line(o, w))), Call("circle", (o, a)))
        e.fixed_point(pairs[0][0], Call("intersection", circles))
        e.fixed_point(pairs[0][1], Call("translate", (pairs[0][0], o, w)))
        if len(pairs) > 1:
            e.fixed_point(pairs[1][0], Call("other_intersection", (*circles, pairs[0][0])))
            e.fixed_point(pairs[1][1], Call("translate", (pairs[1][0], o, w)))
        return
    # the external centre of similitude Q: on OW and on the line through A and its parallel image on ow
    rw = e.point(e.new_hidden(), Call("translate", (o, w, b)))
    k = e.point(
        e.new_hidden(),
        Call("intersection", (_line(o, a), Call("circle", (o, rw)))),
        pick=_on_ray(e.at(o), e.at(a) - e.at(o)),
        why="the point of ray OA at distance WB",
    )
    a2 = e.point(e.new_hidden(), Call("translate", (w, o, k)))
    q = e.point(e.new_hidden(), Call("intersection", (_line(a, a2), _line(o, w))))
    mid = e.point(e.new_hidden(), Call("midpoint", (o, q)))
    circles = (Call("circle", (mid, o)), Call("circle", (o, a)))
    x, y = pairs[0]
    e.fixed_point(x, Call("intersection", circles))
    e.fixed_point(y, Call("foot", (w, _line(x, q))))
    if len(pairs) > 1:
        z, i = pairs[1]
        e.fixed_point(z, Call("other_intersection", (*circles, x)))
        e.fixed_point(i, Call("foot", (w, _line(z, q))))


def _2l1c(e, m, outs):
    """AlphaGeometry's 2l1c: the circle touching lines CA, CB and the circle of centre O through A."""
    a, b, c, o = m["a"], m["b"], m["c"], m["o"]
    side = S._side

    def opposite(line_pts, other):
        p, q = (e.at(n) for n in line_pts)
        ray = S.Ray(p, q - p)
        return lambda cands: 0 if side(ray, cands[0]) * side(ray, e.at(other)) < 0 else 1

    d = e.point(
        e.new_hidden(),
        Call("intersection", (Call("perpendicular", (o, _line(b, c))), Call("circle", (o, a)))),
        pick=opposite((b, c), a),
        why="the point of the circle beyond BC",
    )
    f = e.point(
        e.new_hidden(),
        Call("intersection", (Call("perpendicular", (o, _line(a, c))), Call("circle", (o, a)))),
        pick=opposite((a, c), b),
        why="the point of the circle beyond AC",
    )
    g0 = e.point(
        e.new_hidden(),
        Call(
            "intersection", (Call("perpendicular", (d, _line(o, d))), Call("perpendicular", (f, _line(o, f))))
        ),
    )
    e.fixed_point(m["z"], Call("intersection", (_line(c, g0), Call("circle", (o, a)))))
    e.fixed_point(m["i"], Call("intersection", (_bisector(e, a, c, b), _line(o, m["z"]))))
    e.fixed_point(m["x"], Call("foot", (m["i"], _line(a, c))))
    e.fixed_point(m["y"], Call("foot", (m["i"], _line(b, c))))


def _cc_tangent0(e, m, outs):
    _cc_tangent(e, m, outs)


EMITTERS = {
    "free": _free_all,
    "segment": _free_all,
    "triangle": _free_all,
    "quadrangle": _free_all,
    "pentagon": _free_all,
    "iso_triangle": _shape("ab", [("c", lambda e, m: _Locus(Call("circle", (m["a"], m["b"]))))]),
    "r_triangle": _shape(
        "ab", [("c", lambda e, m: _Locus(Call("perpendicular", (m["a"], _line(m["a"], m["b"])))))]
    ),
    "risos": _shape("ab", [("c", _rotation("b", "a"))]),
    "ieq_triangle": _shape(
        "ab", [("c", lambda e, m: _Two(Call("circle", (m["a"], m["b"])), Call("circle", (m["b"], m["a"]))))]
    ),
    "triangle12": _shape(
        "ab",
        [
            (
                "c",
                lambda e, m: _Locus(
                    Call("circle", (m["a"], e.point(e.new_hidden(), Call("ratio", (m["a"], m["b"], 2)))))
                ),
            )
        ],
    ),
    "eq_quadrangle": _shape(
        "abc",
        [
            (
                "d",
                lambda e, m: _Locus(
                    Call(
                        "circle",
                        (m["a"], e.point(e.new_hidden(), Call("translate", (m["a"], m["b"], m["c"])))),
                    )
                ),
            )
        ],
    ),
    "eqdia_quadrangle": _shape(
        "abc",
        [
            (
                "d",
                lambda e, m: _Locus(
                    Call(
                        "circle",
                        (m["b"], e.point(e.new_hidden(), Call("translate", (m["b"], m["a"], m["c"])))),
                    )
                ),
            )
        ],
    ),
    "eq_trapezoid": _shape(
        "abc", [("d", lambda e, m: _Point(Call("mirror", (m["c"], Call("bisector", (m["a"], m["b"]))))))]
    ),
    "r_trapezoid": _shape(
        "abc",
        [
            (
                "d",
                lambda e, m: _Point(
                    Call(
                        "intersection",
                        (
                            Call("perpendicular", (m["a"], _line(m["a"], m["b"]))),
                            Call("parallel", (m["c"], _line(m["a"], m["b"]))),
                        ),
                    )
                ),
            )
        ],
    ),
    "trapezoid": _shape(
        "abc", [("d", lambda e, m: _Locus(Call("parallel", (m["c"], _line(m["a"], m["b"])))))]
    ),
    "rectangle": _shape(
        "ab",
        [
            ("c", lambda e, m: _Locus(Call("perpendicular", (m["b"], _line(m["a"], m["b"]))))),
            ("d", lambda e, m: _Point(Call("translate", (m["a"], m["b"], m["c"])))),
        ],
    ),
    "isquare": _shape(
        "ab",
        [("c", _rotation("a", "b")), ("d", lambda e, m: _Point(Call("translate", (m["a"], m["b"], m["c"]))))],
    ),
    "square": _shape(
        "",
        [
            ("x", lambda e, m: _Point(Call("rotate270", (m["a"], m["b"])))),
            ("y", lambda e, m: _Point(Call("rotate90", (m["b"], m["a"])))),
        ],
    ),
    "incenter": functools.partial(_incenter),
    "excenter": functools.partial(_incenter, ex=True),
    "incenter2": functools.partial(_incenter, feet=True),
    "excenter2": _excenter2,
    "centroid": _centroid,
    "ninepoints": functools.partial(_centroid, nine=True),
    "eqangle2": _eqangle2,
    "e5128": _e5128,
    "3peq": _3peq,
    "trisegment": _trisegment,
    "trisect": _trisect,
    "tangent": _tangent,
    "cc_tangent": _cc_tangent,
    "cc_tangent0": _cc_tangent0,
    "2l1c": _2l1c,
    "eq_triangle": None,  # two loci (see _clause_items)
    "s_angle": None,
}


@dataclass
class _Two:
    """Two loci of one point of a free shape (their intersection)."""

    a: Call
    b: Call


def _emit_item(e, ag_name, items):
    points = [it for it in items if isinstance(it, _Point)]
    choices = [it for it in items if isinstance(it, _Choice)]
    twos = [it for it in items if isinstance(it, _Two)]
    loci = [it for it in items if isinstance(it, _Locus)] + [
        lc for t in twos for lc in (_Locus(t.a), _Locus(t.b))
    ]
    if points:
        e.fixed_point(ag_name, points[0].call)
    elif choices:
        name = e.ref(ag_name)
        z = e.target(ag_name)
        dists = []
        for call in choices[0].calls:
            x, y = e.builder.construct(name, e._refs(call))
            dists.append(abs(complex(x, y) - z))
        best = choices[0].calls[dists.index(min(dists))]
        e._add(name, best)
        e._fit(ag_name)
        e.choices.append(f"{name}: {best.name} (the figure's orientation)")
    else:
        e.locus_point(ag_name, loci[:2])


def _clause(e, clause, defs):
    """Emit the steps of one clause."""
    items = {p: [] for p in clause.points}
    for c in clause.constructions:
        d = defs[c.name]
        m = dict(zip(d.args, c.args, strict=True))
        if c.name == "s_angle":
            for p, it in _s_angle(e, m).items():
                items[p].append(it)
            continue
        if c.name == "eq_triangle":
            items[m["x"]] += [
                _Locus(Call("circle", (m["b"], m["c"]))),
                _Locus(Call("circle", (m["c"], m["b"]))),
            ]
            continue
        locus, point = _loci(c.name), _points(c.name)
        if locus is not None:
            items[m[d.outputs[0]]].append(locus(e, m))
        elif point is not None:
            items[m[d.outputs[0]]].append(_Point(point(m)))
        elif c.name in EMITTERS and EMITTERS[c.name] is not None:
            if len(clause.constructions) > 1:
                raise Untranslatable(f"{c.name} together with another construction in one clause")
            EMITTERS[c.name](e, m, d.outputs)
            return
        else:
            raise Untranslatable(f"construction {c.name!r}")
    for p in clause.points:
        _emit_item(e, p, items[p])
