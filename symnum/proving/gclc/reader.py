"""The commands of a GCLC file: objects, their float values at the file's picture, and the theorems.

:class:`_Reader` turns each supported command into steps of our statement language (with the float
value GCLC draws, and GCLC's order of the two roots of ``intersec2``); :func:`read_gclc_text` reads a
file into a :class:`GclcTheorem` whose conjectures are statements
(:func:`~symnum.proving.gclc.conjectures.conjecture_statement`).

Examples
--------
>>> th = read_gclc_text("point A 0 0\\npoint B 2 0\\ncircle k A B\\ndrawcircle k\\nfoo X", path="x.gcl")
>>> [f"{s.name} = {s.call}" for s in th.steps], [(u.line, u.command) for u in th.unsupported]
(['A = free()', 'B = free()', 'k = circle(A, B)'], [(5, 'foo')])
"""

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from ..corpora import corpus_path, is_corpus_name
from ..statement import Call, Step
from .conjectures import _statement
from .syntax import _NUMBER, GclcError, _conjecture_lines, _words, parse_conjecture, ratio_number

#: Commands that only draw, label or lay out the picture.
IGNORED_PREFIXES = ("draw", "cmark", "mark", "print", "fill", "label", "arrow", "fontsize")
IGNORED = {
    "dim",
    "color",
    "area",
    "prooflevel",
    "prooflimit",
    "theorem_name_off",
    "background",
    "linethickness",
}
SUPPORTED = {"point", "line", "intersec", "intersec2", "online", "oncircle", "midpoint", "med", "perp",
             "parallel", "foot", "bis", "circle", "towards", "translate"}  # fmt: skip
DEFAULT_T = (0.37, 0.61, 0.23, 0.83)


@dataclass
class Unsupported:
    path: str
    line: int
    command: str
    defines: str = ""


@dataclass
class GclcTheorem:
    """One GCLC file: its conjectures and their statements.

    Attributes
    ----------
    path, name : the file and its English name (``% thmnamee``, else the file stem).
    conjectures : list of (line, text) — every conjecture, in file order.
    statements : list of Statement — the translations (same order); ``errors`` lists the failed ones.
    values : dict ``symbol name -> float`` — the numeric instance (file coordinates, parameters).
    unsupported : list of Unsupported.
    """

    path: str
    name: str
    conjectures: list = field(default_factory=list)
    statements: list = field(default_factory=list)
    errors: list = field(default_factory=list)
    trees: list = field(default_factory=list)
    values: dict = field(default_factory=dict)
    unsupported: list = field(default_factory=list)
    steps: list = field(default_factory=list)
    construction_errors: list = field(default_factory=list)
    roots: dict = field(default_factory=dict)
    notes: list = field(default_factory=list)


class _Floats:
    """Float vector operations for :func:`~symnum.proving.model.quantity` (the numeric instance)."""

    @staticmethod
    def sub(u, v):
        return (u[0] - v[0], u[1] - v[1])

    @staticmethod
    def det(u, v):
        return u[0] * v[1] - u[1] * v[0]

    @staticmethod
    def dot(u, v):
        return u[0] * v[0] + u[1] * v[1]


def _bisector(a, b):
    """The picture of the perpendicular bisector of the pictures of points `a` and `b`."""
    (ax, ay), (bx, by) = a[1], b[1]
    return ("l", ((ax + bx) / 2, (ay + by) / 2), (-(by - ay), bx - ax))


class _Reader:
    def __init__(self, text, path):
        self.text, self.path = text, str(path)
        self.steps, self.kinds, self.num = [], {}, {}  # our objects and their float values
        self.values = {}
        self.rename = {}  # GCLC name -> our name
        self.skipped = {}  # skipped name -> (line, words)
        self.unsupported = []
        self.undefined = {}  # name -> Unsupported
        self.hidden = 0
        self.picture = {}  # skipped point -> (x, y)
        self.roots = {}  # quadratic variable -> 0 (the model's + root) or 1 (the - root) at the file instance
        self.scale = None

    # names
    def ref(self, name, line, kind=None):
        ours = self.rename.get(name, name)
        if ours not in self.kinds:
            if name in self.undefined:
                u = self.undefined[name]
                raise GclcError(f"{name} is defined by the unsupported command {u.command!r} (line {u.line})",
                                self.path, line)  # fmt: skip
            raise GclcError(f"undefined object {name!r}", self.path, line)
        if kind and self.kinds[ours] not in kind:
            raise GclcError(
                f"{name} is not a {'point' if kind == 'p' else 'line or circle'}", self.path, line
            )
        return ours

    def new_name(self, name):
        if name.endswith("'") and name[:-1] in self.skipped:
            self.rename[name] = name[:-1]
            self.rename[name[:-1]] = name[:-1]
            return name[:-1]
        self.rename[name] = name
        return name

    def hidden_name(self, base):
        self.hidden += 1
        return f"_{base}{self.hidden}"

    def add(self, name, call, kind, value, line):
        if name in self.kinds:
            raise GclcError(f"{name!r} is defined twice", self.path, line)
        self.steps.append(Step(name, call, line))
        self.kinds[name] = kind
        self.num[name] = value

    # float semantics mirroring symnum.proving.model
    @staticmethod
    def _line_circle(line, circle):
        (bx, by), (dx, dy) = line[1], line[2]
        (cx, cy), (tx, ty) = circle[1], circle[2]
        wx, wy = bx - cx, by - cy
        r2 = (tx - cx) ** 2 + (ty - cy) ** 2
        a2, a1, a0 = dx * dx + dy * dy, 2 * (wx * dx + wy * dy), wx * wx + wy * wy - r2
        disc = a1 * a1 - 4 * a2 * a0
        root = math.sqrt(max(disc, 0.0))
        tp, tm = (-a1 + root) / (2 * a2), (-a1 - root) / (2 * a2)
        return (bx + tp * dx, by + tp * dy), (bx + tm * dx, by + tm * dy), disc

    @staticmethod
    def _radical_axis(c1, c2):
        (ox, oy), (ax, ay) = c1[1], c1[2]
        (px, py), (bx, by) = c2[1], c2[2]
        dx, dy = px - ox, py - oy
        r1, r2 = (ax - ox) ** 2 + (ay - oy) ** 2, (bx - px) ** 2 + (by - py) ** 2
        s = (r1 - r2 + dx * dx + dy * dy) / (2 * (dx * dx + dy * dy))
        return ("l", (ox + s * dx, oy + s * dy), (-dy, dx))

    def two_points(self, a, b):
        x, y = self.num[a], self.num[b]
        if x[0] == "c" and y[0] == "l":
            x, y = y, x
        if x[0] == "l":
            return self._line_circle(x, y)
        return self._line_circle(self._radical_axis(x, y), x)

    def close_point(self, p):
        for name, v in self.num.items():
            if v[0] == "p" and not name.startswith("_") and math.dist(v[1], p) < 1e-7 * self.scale_of():
                return name
        return None

    def scale_of(self):
        pts = [v[1] for v in self.num.values() if v[0] == "p"]
        return max([1.0] + [abs(c) for p in pts for c in p])

    def param(self, name, value):
        self.values[f"t_{name}"] = value

    # commands
    def command(self, words, line, skip):
        cmd, args = words[0], words[1:]
        if skip:
            if words[0] == "point" and len(args) >= 3:
                self.picture[args[0]] = (float(args[1]), float(args[2]))
            if args:
                self.skipped[args[0]] = (line, words)
            return
        if cmd in IGNORED or cmd.startswith(IGNORED_PREFIXES):
            return
        if cmd not in SUPPORTED:
            u = Unsupported(self.path, line, cmd, args[0] if args else "")
            self.unsupported.append(u)
            if args:
                self.undefined[args[0]] = u
            return
        getattr(self, "_" + cmd)(args, line)

    def _arity(self, args, n, line, what):
        if len(args) not in ((n,) if isinstance(n, int) else n):
            raise GclcError(f"{what} takes {n} arguments, {len(args)} given", self.path, line)

    def _point(self, args, line):
        self._arity(args, 3, line, "point")
        name = self.new_name(args[0])
        if not (_NUMBER.match(args[1]) and _NUMBER.match(args[2])):
            raise GclcError("point: coordinates must be numbers", self.path, line)
        x, y = float(args[1]), float(args[2])
        self.add(name, Call("free", ()), "p", ("p", (x, y)), line)
        self.values[f"x_{name}"], self.values[f"y_{name}"] = x, y

    def _line_of(self, a, b, line):
        a, b = self.ref(a, line, "p"), self.ref(b, line, "p")
        (ax, ay), (bx, by) = self.num[a][1], self.num[b][1]
        return Call("line", (a, b)), ("l", (ax, ay), (bx - ax, by - ay))

    def _line(self, args, line):
        self._arity(args, 2 + 1, line, "line")
        call, value = self._line_of(args[1], args[2], line)
        self.add(self.new_name(args[0]), call, "l", value, line)

    def _of_two(self, args, line, command, kinds, construction, kind, value):
        """``command NAME X Y``: NAME is ``construction(X, Y)``, an object of `kind` whose picture is
        ``value(x, y)`` on the pictures of X and Y (of `kinds`, two letters of :meth:`ref`)."""
        self._arity(args, 3, line, command)
        a, b = self.ref(args[1], line, kinds[0]), self.ref(args[2], line, kinds[1])
        picture = value(self.num[a], self.num[b])
        self.add(self.new_name(args[0]), Call(construction, (a, b)), kind, picture, line)

    def _circle(self, args, line):
        self._of_two(args, line, "circle", "pp", "circle", "c", lambda o, a: ("c", o[1], a[1]))

    def _med(self, args, line):
        self._of_two(args, line, "med", "pp", "bisector", "l", _bisector)

    def _perp(self, args, line):
        self._of_two(
            args, line, "perp", "pl", "perpendicular", "l", lambda p, m: ("l", p[1], (-m[2][1], m[2][0]))
        )

    def _parallel(self, args, line):
        self._of_two(args, line, "parallel", "pl", "parallel", "l", lambda p, m: ("l", p[1], m[2]))

    def _intersec(self, args, line):
        def meet(m, n):
            (_, p, u), (_, q, v) = m, n
            den = _Floats.det(u, v)
            if abs(den) < 1e-12:
                raise GclcError(
                    f"intersec {args[1]} {args[2]}: parallel lines in the picture", self.path, line
                )
            t = _Floats.det((q[0] - p[0], q[1] - p[1]), v) / den
            return ("p", (p[0] + t * u[0], p[1] + t * u[1]))

        self._of_two(args, line, "intersec", "ll", "intersection", "p", meet)

    def gclc_order(self, a, b, plus, minus):
        """``(first, second)`` roots in GCLC's order (its ``get_intersec2``).

        Line and circle: the point with the larger y first (larger x for a horizontal line); two
        circles: the smaller y first (smaller x when the centres are on a vertical line).
        """
        x, y = self.num[a], self.num[b]
        if x[0] == "l" or y[0] == "l":
            d = (x if x[0] == "l" else y)[2]
            key = 1 if abs(d[1]) > 1e-9 * math.hypot(*d) else 0  # GCLC: |a| > EPS, a = normal's x
            return (plus, minus) if plus[key] >= minus[key] else (minus, plus)
        key = 0 if abs(x[1][0] - y[1][0]) < 1e-9 * self.scale_of() else 1
        return (plus, minus) if plus[key] <= minus[key] else (minus, plus)

    def _intersec2(self, args, line):
        self._arity(args, 4, line, "intersec2")
        a, b = self.ref(args[2], line, "lc"), self.ref(args[3], line, "lc")
        if self.kinds[a] == "l" and self.kinds[b] == "l":
            raise GclcError("intersec2 needs a circle", self.path, line)
        plus, minus, disc = self.two_points(a, b)
        if disc < 0:
            raise GclcError(f"intersec2: {args[2]} and {args[3]} do not meet in the picture", self.path, line)
        roots = self.gclc_order(a, b, plus, minus)
        names = [self.new_name(args[0]), self.new_name(args[1])]
        known = [self.close_point(r) for r in roots]
        # a root equal to an existing point is that point; the other one is the other intersection
        if known[0] or known[1]:
            k = 0 if known[0] else 1
            self.rename[args[k]] = known[k]
            self.add(
                names[1 - k], Call("other_intersection", (a, b, known[k])), "p", ("p", roots[1 - k]), line
            )
            return
        self.add(names[0], Call("intersection", (a, b)), "p", ("p", roots[0]), line)
        # which root of the model's quadratic GCLC's first point is (used by numeric_residual)
        self.roots[f"t_{names[0]}"] = 0 if roots[0] is plus else 1
        self.add(names[1], Call("other_intersection", (a, b, names[0])), "p", ("p", roots[1]), line)

    def _online(self, args, line):
        self._arity(args, (2, 3), line, "online")
        name = self.new_name(args[0])
        if len(args) == 3:
            lcall, value = self._line_of(args[1], args[2], line)
        else:
            lname = self.ref(args[1], line, "l")
            lcall, value = lname, self.num[lname]
        _, base, d = value
        pic = self.picture.get(name)
        if pic is not None:
            t = _Floats.dot((pic[0] - base[0], pic[1] - base[1]), d) / _Floats.dot(d, d)
        else:
            t = DEFAULT_T[len(self.values) % len(DEFAULT_T)]
        self.param(name, t)
        self.add(name, Call("on_line", (lcall,)), "p", ("p", (base[0] + t * d[0], base[1] + t * d[1])), line)

    def _oncircle(self, args, line):
        self._arity(args, 3, line, "oncircle")
        name = self.new_name(args[0])
        o, a = self.ref(args[1], line, "p"), self.ref(args[2], line, "p")
        (cx, cy), (ax, ay) = self.num[o][1], self.num[a][1]
        rx, ry = ax - cx, ay - cy
        pic = self.picture.get(name)
        if pic is not None:
            theta = math.atan2(pic[1] - cy, pic[0] - cx) - math.atan2(ry, rx)
            theta = (theta + math.pi) % (2 * math.pi) - math.pi
            t = math.tan(theta / 2) if abs(abs(theta) - math.pi) > 1e-6 else 1e6
        else:
            t = DEFAULT_T[len(self.values) % len(DEFAULT_T)]
        self.param(name, t)
        cos, sin = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
        value = ("p", (cx + rx * cos - ry * sin, cy + ry * cos + rx * sin))
        self.add(name, Call("on_circle", (Call("circle", (o, a)),)), "p", value, line)

    def _midpoint(self, args, line):
        self._arity(args, 3, line, "midpoint")
        a, b = self.ref(args[1], line, "p"), self.ref(args[2], line, "p")
        (ax, ay), (bx, by) = self.num[a][1], self.num[b][1]
        self.add(
            self.new_name(args[0]), Call("midpoint", (a, b)), "p", ("p", ((ax + bx) / 2, (ay + by) / 2)), line
        )

    def _foot(self, args, line):
        self._arity(args, 3, line, "foot")
        p, m = self.ref(args[1], line, "p"), self.ref(args[2], line, "l")
        (px, py), (_, (bx, by), d) = self.num[p][1], self.num[m]
        t = _Floats.dot((px - bx, py - by), d) / _Floats.dot(d, d)
        self.add(
            self.new_name(args[0]), Call("foot", (p, m)), "p", ("p", (bx + t * d[0], by + t * d[1])), line
        )

    def _towards(self, args, line):
        self._arity(args, 4, line, "towards")
        a, b = self.ref(args[1], line, "p"), self.ref(args[2], line, "p")
        if not _NUMBER.match(args[3]):
            raise GclcError("towards: the ratio must be a number", self.path, line)
        r = ratio_number(args[3])
        (ax, ay), (bx, by) = self.num[a][1], self.num[b][1]
        value = ("p", (ax + float(r) * (bx - ax), ay + float(r) * (by - ay)))
        self.add(self.new_name(args[0]), Call("ratio", (a, b, r)), "p", value, line)

    def _translate(self, args, line):
        self._arity(args, 4, line, "translate")
        a, b, p = (self.ref(x, line, "p") for x in args[1:])
        (ax, ay), (bx, by), (px, py) = self.num[a][1], self.num[b][1], self.num[p][1]
        self.add(
            self.new_name(args[0]),
            Call("translate", (p, a, b)),
            "p",
            ("p", (px + bx - ax, py + by - ay)),
            line,
        )

    def _bis(self, args, line):
        """Internal bisector of ∠ABC: B and the midpoint of A and the point of ray BC at distance BA."""
        self._arity(args, 4, line, "bis")
        a, b, c = (self.ref(x, line, "p") for x in args[1:])
        lbc = self.hidden_name("l")
        k = self.hidden_name("k")
        _, lval = self._line_of(b, c, line)
        self.add(lbc, Call("line", (b, c)), "l", lval, line)
        self.add(k, Call("circle", (b, a)), "c", ("c", self.num[b][1], self.num[a][1]), line)
        plus, minus, _ = self.two_points(lbc, k)
        p1 = self.hidden_name("P")
        self.add(p1, Call("intersection", (lbc, k)), "p", ("p", plus), line)
        (bx, by), (cx, cy) = self.num[b][1], self.num[c][1]
        on_ray = (plus[0] - bx) * (cx - bx) + (plus[1] - by) * (cy - by) > 0
        target = p1
        if not on_ray:
            target = self.hidden_name("P")
            self.add(target, Call("other_intersection", (lbc, k, p1)), "p", ("p", minus), line)
        m = self.hidden_name("M")
        (ax, ay), (tx, ty) = self.num[a][1], self.num[target][1]
        self.add(m, Call("midpoint", (a, target)), "p", ("p", ((ax + tx) / 2, (ay + ty) / 2)), line)
        (mx, my) = self.num[m][1]
        self.add(self.new_name(args[0]), Call("line", (b, m)), "l", ("l", (bx, by), (mx - bx, my - by)), line)


def read_gclc_text(text, path="<gcl>"):
    """Read one GCLC file's text into a :class:`GclcTheorem` (errors per conjecture in ``errors``)."""
    path = str(path)
    lines = text.splitlines()
    name = Path(path).stem
    reader = _Reader(text, path)
    skip = False
    # drawing-only lines first: a primed object may come before the skipped picture point it replaces
    for number, raw in enumerate(lines, start=1):
        if skip and raw.strip() and not raw.strip().startswith("%"):
            reader.command(_words(raw.split("%", 1)[0]), number, True)
            skip = False
        elif re.fullmatch(r"%+\s*skip\b.*", raw.strip()):
            skip = True
    skip, errors, depth = False, [], 0
    for number, raw in enumerate(lines, start=1):
        stripped = raw.strip()
        if stripped.startswith("%"):
            body = stripped.lstrip("%").strip()
            if stripped.startswith("%") and not stripped.startswith("%%") and body.startswith("thmnamee "):
                name = body[len("thmnamee ") :].strip()
            if re.fullmatch(r"skip\b.*", body):
                skip = True
            continue
        if not stripped:
            continue
        words = _words(raw.split("%", 1)[0])
        if not words:
            continue
        if words[0] == "prove" or depth > 0:  # conjectures are read below (they may span lines)
            depth = max(0, depth + words.count("{") - words.count("}"))
            continue
        if not skip:
            try:
                reader.command(words, number, False)
            except GclcError as exc:  # the object stays undefined; conjectures using it fail with this
                errors.append(exc)
                if len(words) > 1:
                    reader.undefined[words[1]] = Unsupported(
                        path, number, f"{words[0]} ({exc.reason})", words[1]
                    )
        skip = False
    th = GclcTheorem(path, name, values=reader.values, unsupported=reader.unsupported, steps=reader.steps,
                     roots=reader.roots)  # fmt: skip
    th.construction_errors = errors
    th.conjectures = _conjecture_lines(lines)
    for k, (line, ctext) in enumerate(th.conjectures):
        label = name if len(th.conjectures) == 1 else f"{name} #{k + 1}"
        try:
            tree = parse_conjecture(ctext, path, line)
            tree = _rename(tree, reader, line)
            st = _statement(reader, tree, label, path, ctext)
        except GclcError as exc:
            th.errors.append(exc)
            th.trees.append(None)
            th.statements.append(None)
            continue
        th.trees.append(tree)
        th.statements.append(st)
    th.notes = _notes(th)
    return th


ANGLE_NOTE = ("angles are oriented angles between lines, mod π, taken as their tangents det/dot "
              "(an angle of 90° is a zero denominator: a non-degeneracy condition)")  # fmt: skip
BISECTOR_NOTE = ("bis is the internal bisector in the picture; algebraically the hidden point at distance BA "
                 "on line BC has two roots (internal and external bisector): a proof over the unsplit "
                 "component holds for both; true for one only: unknown, never disproved")  # fmt: skip


def _notes(th):
    """What a reader of the proofs should know about the encoding of this theorem."""
    notes = []
    if any(t is not None and "angle" in repr(t) for t in th.trees):
        notes.append(ANGLE_NOTE)
    if any(
        s.name.startswith("_P") and s.call.name in ("intersection", "other_intersection") for s in th.steps
    ):
        notes.append(BISECTOR_NOTE)
    return notes


def read_gclc(path):
    """Read the GCLC file at `path` (see :func:`read_gclc_text`)."""
    path = Path(path)
    return read_gclc_text(path.read_text(encoding="utf-8", errors="replace"), path)


def gclc_paths(directory):
    """The ``*.gcl`` files under `directory` (recursively), sorted.

    `directory` is a folder or the name of a shipped corpus (``gclc:GoranPredovicCollection``, see
    :mod:`symnum.proving.corpora`).
    """
    if is_corpus_name(directory):
        directory = corpus_path(directory)
    return sorted(Path(directory).rglob("*.gcl"))


def _rename(tree, reader, line):
    if isinstance(tree, str):
        return reader.ref(tree, line, "p")
    if isinstance(tree, tuple):
        return (tree[0], *(_rename(a, reader, line) for a in tree[1:]))
    return tree


def read_collection(directory):
    """Every GCLC file under `directory`: a list of :class:`GclcTheorem`."""
    return [read_gclc(p) for p in gclc_paths(directory)]


def statements(theorems):
    """The translated statements of `theorems` (one per conjecture that could be read)."""
    return [s for th in theorems for s in th.statements if s is not None]
