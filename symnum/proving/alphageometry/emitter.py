"""The emitter of a translation: steps of the statement, built and fitted to the figure as they are added.

Each step is built at once on floats (the model's :class:`~symnum.proving.model.Builder` on a
:class:`~symnum.proving.model.FloatBackend`) and compared with the figure's point: a parameter takes the
figure's value, a two-valued construction the root the figure drew (or the other intersection, rational,
when one root is a point the figure already has). The constructions
(:mod:`~symnum.proving.alphageometry.constructions`) give each output point either the point (``_Point``)
or a locus through it (``_Locus``).

Examples
--------
>>> from symnum.proving.alphageometry import sketch as S
>>> from symnum.proving.alphageometry.reader import parse_problem, read_defs
>>> defs = read_defs()
>>> fig = S.draw(parse_problem("demo", "a b = segment a b; m = midpoint m a b ? coll a b m", defs), defs)
>>> e = _Emitter(fig, {})
>>> e.free("a"), e.free("b"), e.fixed_point("m", Call("midpoint", ("a", "b")))
(None, None, None)
>>> [str(s.call) for s in e.steps], e.mismatch < 1e-12
(['free()', 'free()', 'midpoint(a, b)'], True)
"""

import cmath
import math
from dataclasses import dataclass

from symnum.errors import SymnumError

from ..backends import FloatBackend
from ..construction import Builder, Line
from ..errors import DegenerateConstruction
from ..statement import Call, Statement, Step
from . import sketch as S


class Untranslatable(SymnumError, ValueError):
    """A construction or goal of the problem that has no translation (the message names it)."""


@dataclass
class _Point:
    call: Call


@dataclass
class _Locus:
    call: Call
    ray: tuple = None  # (tail, direction) as complex numbers: the figure's point is on this side


def _line(a, b):
    return Call("line", (a, b))


class _Emitter:
    def __init__(self, figure, names):
        self.fig, self.names = figure, names
        self.steps, self.values, self.roots, self.choices = [], {}, {}, []
        self.backend = FloatBackend(self.values, self.roots)
        self.backend.roots = self.roots  # (FloatBackend takes `roots or {}`: an empty dict would be replaced)
        self.builder = Builder(Statement(), self.backend)
        self.alias = {}
        self.hidden = 0
        self.frame = None  # the angle frame of a triangle whose angles are trisected (_AngleFrame)
        self.mismatch = 0.0
        self.size = figure.size

    # numbers of the figure
    def target(self, ag_name):
        return self.fig.points[ag_name]

    def at(self, name):
        x, y = self.builder.objects[self.ref(name)]
        return complex(x, y)

    def ref(self, name):
        name = self.names.get(name, name)
        return self.alias.get(name, name)

    def obj(self, call):
        return self.builder.value(self._refs(call))

    def _refs(self, call):
        if isinstance(call, str):
            return self.ref(call)
        if isinstance(call, Call):
            return Call(call.name, tuple(self._refs(a) for a in call.args))
        return call

    # steps
    def _add(self, name, call):
        call = self._refs(call)
        self.steps.append(Step(name, call))
        self.builder.objects[name] = self.builder.construct(name, call)
        return name

    def free(self, ag_name):
        name = self.ref(ag_name)
        z = self.target(ag_name)
        self.values[f"x_{name}"], self.values[f"y_{name}"] = z.real, z.imag
        self._add(name, Call("free", ()))
        self._fit(ag_name)

    def _fit(self, ag_name):
        err = abs(self.at(ag_name) - self.target(ag_name)) / self.size
        self.mismatch = max(self.mismatch, err)
        return err

    def new_hidden(self, tag="h"):
        self.hidden += 1
        return f"_{tag}{self.hidden}"

    def known_point(self, z, exclude=()):
        """A point of the statement at `z` (relative 1e-9), or None."""
        tol = S.SAME * max(self.size, 1.0) * 10
        for name, value in self.builder.objects.items():
            if name in exclude or not (isinstance(value, tuple) and len(value) == 2):
                continue
            if isinstance(value[0], float) and abs(complex(*value) - z) < tol:
                return name
        return None

    def point(self, name, call, target=None, pick=None, why=""):
        """Step `name` = `call`; a two-valued call takes the root nearest `target` (or chosen by `pick`)."""
        call = self._refs(call)
        if call.name == "quadratic_point" or (call.name == "intersection" and not self._lines(call)):
            return self._two_valued(name, call, target, pick, why)
        self._add(name, call)
        return name

    def _lines(self, call):
        return all(isinstance(self.obj(a), Line) for a in call.args)

    def _candidates(self, name, call, count=2):
        out = []
        for root in range(count):
            self.roots[f"t_{name}"] = root
            try:
                x, y = self.builder.construct(name, call)
            except DegenerateConstruction as exc:
                raise S.SketchError(f"{name}: {exc}") from None
            out.append(complex(x, y))
        del self.roots[f"t_{name}"]
        return out

    def _two_valued(self, name, call, target, pick, why):
        cands = self._candidates(name, call)
        if target is not None:
            k = min((0, 1), key=lambda i: abs(cands[i] - target))
        else:
            k = pick(cands)
        known = [self.known_point(z, exclude=(name,)) for z in cands]
        if known[k] is not None and name.startswith("_"):  # a hidden point the figure already has
            self.alias[name] = known[k]
            return known[k]
        if known[1 - k] is not None:  # the other root is a known point: one rational branch
            self._add(name, Call("other_intersection", (*call.args, known[1 - k])))
            return name
        self.roots[f"t_{name}"] = k
        self._add(name, call)
        self.choices.append(f"{name}: {why or 'the root of the figure'}")
        return name

    def locus_point(self, ag_name, loci):
        """The clause's point `ag_name` from one or two loci (their intersection)."""
        name = self.ref(ag_name)
        z = self.target(ag_name)
        if len(loci) == 1:
            locus = loci[0].call
            shape = self.obj(locus)
            if isinstance(shape, Line):
                self.values[f"t_{name}"] = _line_param(shape, z)
                self._add(name, Call("on_line", (self._refs(locus),)))
            else:
                self.values[f"t_{name}"] = _circle_param(shape, z)
                self._add(name, Call("on_circle", (self._refs(locus),)))
        elif len(loci) == 2:
            why = _ray_reason(loci) or self.fig.choices.get(ag_name, "")
            self.point(name, Call("intersection", (loci[0].call, loci[1].call)), z, why=why)
        else:
            raise Untranslatable(f"{ag_name}: {len(loci)} loci")
        self._fit(ag_name)

    def fixed_point(self, ag_name, call):
        name = self.ref(ag_name)
        self.point(name, call, self.target(ag_name))
        self._fit(ag_name)


def _line_param(line, z):
    base, d = complex(*line.base), complex(*line.direction)
    return S._dot(z - base, d) / abs(d) ** 2


def _circle_param(circle, z):
    """t = tan(θ/2), θ the angle from the radius through `through` to z (model._on_circle)."""
    c, r = complex(*circle.centre), complex(*circle.through)
    w = (z - c) / (r - c)
    theta = cmath.phase(w)
    return math.tan(theta / 2)


def _ray_reason(loci):
    return "the intersection on the ray" if any(lc.ray for lc in loci) else ""


def _on_ray(tail, direction):
    def pick(cands):
        return max((0, 1), key=lambda k: S._dot(cands[k] - tail, direction))

    return pick
