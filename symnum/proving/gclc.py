"""Reader for GCLC theorem files (``*.gcl``): constructions and conjectures → :class:`Statement`.

The supported part of GCLC's language (Janičić's GCLC, as used by its prover samples):

* objects: ``point X x y``, ``line l A B``, ``intersec X l m``, ``intersec2 X Y a b`` (line/circle
  pairs), ``online X A B`` and ``online X l``, ``oncircle X O A``, ``midpoint M A B``, ``med l A B``,
  ``perp l A m``, ``parallel l A m``, ``foot X A l``, ``bis l A B C`` (internal bisector of ∠ABC),
  ``circle k O A``, ``towards X A B r`` (``X = A + r(B − A)``), ``translate X A B P`` (``X = P + B − A``);
* drawing, labelling and layout commands (``draw*``, ``cmark*``, ``printat``, ``dim``, ``color``, …) are
  ignored; any other command is recorded as unsupported (file, line, command) and an error is raised when
  a conjecture uses an object it defines;
* ``% skip`` on a line marks the next line as drawing-only; the construction's own object is then primed
  (``online B' O A``) and the conjecture names it without the prime (``B``);
* conjectures: ``prove { … }`` commands and ``% prove { … }`` comment lines (not ``%% prove``), with
  ``equal``, ``collinear``, ``parallel``, ``perpendicular``, ``harmonic``, ``same_length``,
  ``alg_sum_zero3`` and the quantities ``sratio``, ``segment`` (squared length), ``signed_area3``,
  ``signed_area4``, ``pythagoras_difference3``, ``angle`` (its tangent), ``mult``, ``sum``, ``ratio`` and
  numbers. ``% thmnamee`` gives the English name.

Conventions of GCLC kept by the reader: ``intersec2 X Y`` names the roots in GCLC's order (its
``get_intersec2``: line and circle, the larger y first — larger x for a horizontal line; two circles, the
smaller y first), a root that is an existing point is that point; ``bis`` is the internal bisector of the
picture; a ratio written as a long truncated decimal (``0.333333333``) is the fraction it truncates
(:func:`ratio_number`; ``papers/gclc-corpus/ERRATA.md``).

The text is read by our own tokenizer (words, numbers, braces); nothing is evaluated. Every conjecture
becomes a constructive :class:`Statement`: one of our predicates where there is one (collinear, parallel,
perpendicular, equal segments, equal angles), else ``vanishes(tree)`` — the quantity tree evaluated by
:func:`~symnum.proving.model.quantity` in each method's backend (coordinates for Wu and Gröbner,
area/vector invariants for the area method). Angles are oriented angles of lines (mod π) taken as
tangents ``det/dot`` (GCLC's provers reject them); an equality of tangents holds for the internal and the
external bisector alike, so the bisector's sign ambiguity does not change the statement. Each theorem
also carries a numeric instance — the file's coordinates, its ``% skip`` picture points for points on
lines and circles, GCLC's root of each ``intersec2`` — checked by :func:`numeric_residual`.

Examples
--------
>>> th = read_gclc_text('''
... point A 0 0
... point B 4 0
... point C 1 3
... midpoint M A B
... midpoint N A C
... % prove { parallel M N B C }
... ''', path="demo.gcl")
>>> [str(c) for c in th.statements[0].conclusions], th.statements[0].expect
(['parallel(M, N, B, C)'], True)
"""

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import sympy

from symnum._text import TextCursor
from symnum.errors import InputError

from .corpora import corpus_path, is_corpus_name
from .model import QUANTITIES, RELATIONS, DegenerateConstruction, quantity
from .statement import Call, Statement, Step, _check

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


class GclcError(InputError):
    """A GCLC file we cannot translate; the message is ``file:line: what``."""

    def __init__(self, message, path="<gcl>", line=0):
        self.path, self.line, self.reason = path, line, message
        super().__init__(f"{path}:{line}: {message}")

    @classmethod
    def at(cls, message, path="<gcl>", line=0, column=None):
        """The error at a line (what :class:`symnum._text.TextCursor` raises); GCLC errors name no column."""
        return cls(message, path, line)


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


# ---------------------------------------------------------------------------------------------------
# tokens and conjectures

_WORD = re.compile(r"\s*(\{|\}|[^\s{}]+)")
_NUMBER = re.compile(r"^[-+]?(\d+(\.\d*)?|\.\d+)$")


def _words(text):
    cur, words = TextCursor(text), []
    while (m := cur.match(_WORD)) is not None:
        words.append(m.group(1))
    return words


def _number(text):
    sign = -1 if text.startswith("-") else 1
    body = text.lstrip("+-")
    whole, _, frac = body.partition(".")
    value = sympy.Rational(int((whole or "0") + frac), 10 ** len(frac))
    return sign * value


def ratio_number(text, max_den=1000):
    """A ratio as written: exact, or the fraction a long decimal truncates (``0.333333333`` → 1/3).

    A decimal with at least 6 digits after the point is read as the fraction of smallest denominator
    (at most `max_den`) within half a unit of its last digit — the files write 1/3 that way (Examples 57
    and 58 of the collection state the ratio 1/3 in their text; read literally, the theorems are false
    by about 1e-9). See ``papers/gclc-corpus/ERRATA.md``.

    Examples
    --------
    >>> ratio_number("0.333333333"), ratio_number("1.5"), ratio_number("0.1234567")
    (1/3, 3/2, 1234567/10000000)
    """
    exact = _number(text)
    digits = len(text.partition(".")[2])
    if digits < 6:
        return exact
    half = sympy.Rational(1, 2 * 10**digits)
    for den in range(1, max_den + 1):
        near = sympy.Rational(round(exact * den), den)
        if abs(near - exact) <= half:
            return near
    return exact


def parse_conjecture(text, path="<gcl>", line=0):
    """Tree of a conjecture ``{ rel args }``: tuples ``(op, *args)``, point names (str), numbers (sympy)."""
    cur = TextCursor(text, path, GclcError, line=line)

    def err(msg):
        cur.error(f"conjecture {text.strip()!r}: {msg}")

    def peek():
        m = cur.peek(_WORD)
        return None if m is None else m.group(1)

    def take():
        return cur.match(_WORD).group(1)

    def item():
        if peek() is None:
            err("unexpected end")
        tok = take()
        if tok == "{":
            out = body()
            if peek() != "}":
                err("missing '}'")
            take()
            return out
        if tok == "}":
            err("unexpected '}'")
        return _number(tok) if _NUMBER.match(tok) else tok

    def body():
        tok = peek()
        if tok is None:
            err("empty braces")
        if _NUMBER.match(tok):
            take()
            return _number(tok)
        if tok == "{":
            return item()
        op = take()
        if op in QUANTITIES or op in RELATIONS:
            arity = QUANTITIES.get(op, RELATIONS.get(op))
            n = arity if arity is not None else (3 if op == "alg_sum_zero3" else 2)
            args = [item() for _ in range(n)]
            if arity is not None and not all(isinstance(a, str) for a in args):
                err(f"{op} takes {arity} point names")
            return (op, *args)
        if peek() == "}" and re.fullmatch(r"[A-Za-z_]\w*", op):
            err(f"symbolic number {{ {op} }} (a free scalar of GCLC's algebra) is not supported")
        err(f"unknown operator {op!r}")

    tree = item()
    if peek() is not None:
        err(f"unexpected {peek()!r}")
    if not (isinstance(tree, tuple) and tree[0] in RELATIONS):
        err("a conjecture is a relation (equal, collinear, parallel, ...)")
    return tree


def tree_points(tree):
    """Point names a conjecture uses."""
    if isinstance(tree, str):
        return {tree}
    if isinstance(tree, tuple):
        return set().union(*(tree_points(a) for a in tree[1:]))
    return set()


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


def evaluate(tree, point):
    """Float value of a quantity tree (``lhs − rhs`` for ``equal``) with coordinates ``point(name)``.

    Examples
    --------
    >>> evaluate(("sratio", "A", "M", "M", "B"), {"A": (0, 0), "M": (1, 1), "B": (2, 2)}.get)
    1.0
    """
    return float(quantity(_Floats, tree, point))


# ---------------------------------------------------------------------------------------------------
# constructions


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

    def _circle(self, args, line):
        self._arity(args, 3, line, "circle")
        o, a = self.ref(args[1], line, "p"), self.ref(args[2], line, "p")
        self.add(
            self.new_name(args[0]), Call("circle", (o, a)), "c", ("c", self.num[o][1], self.num[a][1]), line
        )

    def _med(self, args, line):
        self._arity(args, 3, line, "med")
        a, b = self.ref(args[1], line, "p"), self.ref(args[2], line, "p")
        (ax, ay), (bx, by) = self.num[a][1], self.num[b][1]
        value = ("l", ((ax + bx) / 2, (ay + by) / 2), (-(by - ay), bx - ax))
        self.add(self.new_name(args[0]), Call("bisector", (a, b)), "l", value, line)

    def _perp(self, args, line):
        self._arity(args, 3, line, "perp")
        p, m = self.ref(args[1], line, "p"), self.ref(args[2], line, "l")
        d = self.num[m][2]
        self.add(
            self.new_name(args[0]),
            Call("perpendicular", (p, m)),
            "l",
            ("l", self.num[p][1], (-d[1], d[0])),
            line,
        )

    def _parallel(self, args, line):
        self._arity(args, 3, line, "parallel")
        p, m = self.ref(args[1], line, "p"), self.ref(args[2], line, "l")
        self.add(
            self.new_name(args[0]), Call("parallel", (p, m)), "l", ("l", self.num[p][1], self.num[m][2]), line
        )

    def _intersec(self, args, line):
        self._arity(args, 3, line, "intersec")
        a, b = self.ref(args[1], line, "l"), self.ref(args[2], line, "l")
        (_, p, u), (_, q, v) = self.num[a], self.num[b]
        den = _Floats.det(u, v)
        if abs(den) < 1e-12:
            raise GclcError(f"intersec {args[1]} {args[2]}: parallel lines in the picture", self.path, line)
        t = _Floats.det((q[0] - p[0], q[1] - p[1]), v) / den
        self.add(
            self.new_name(args[0]),
            Call("intersection", (a, b)),
            "p",
            ("p", (p[0] + t * u[0], p[1] + t * u[1])),
            line,
        )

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


def _conjecture_lines(lines):
    """``(line number, text)`` of the conjectures: ``prove { … }`` commands and ``% prove { … }`` comments."""
    out, i = [], 0
    while i < len(lines):
        raw = lines[i]
        m = re.match(r"^\s*(%?)\s*prove\s*(\{.*)?$", raw)
        if m and not raw.lstrip().startswith("%%"):
            text, start = m.group(2) or "", i + 1  # the braces may start on the next line
            while (not text or text.count("{") > text.count("}")) and i + 1 < len(lines):
                i += 1
                nxt = lines[i]
                if m.group(1):
                    if not nxt.lstrip().startswith("%") or nxt.lstrip().startswith("%%"):
                        break
                    nxt = nxt.lstrip()[1:]
                elif nxt.lstrip().startswith("%"):
                    continue
                text += " " + nxt
            out.append((start, text.strip()))
        i += 1
    return out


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


def _needed(steps, names):
    """The steps the objects `names` depend on (drawing-only objects are left out)."""
    by_name = {s.name: s for s in steps}
    need = set()

    def visit(obj):
        if isinstance(obj, Call):
            for a in obj.args:
                visit(a)
        elif isinstance(obj, str) and obj in by_name and obj not in need:
            need.add(obj)
            visit(by_name[obj].call)

    for n in names:
        visit(n)
    # free points stay, in order, so that the normalisation (first two free points) is stable
    return [s for s in steps if s.name in need]


_DIRECT = {"collinear", "parallel", "perpendicular"}


def _statement(reader, tree, label, path, text):
    """A constructive statement: our predicate where there is one, else ``vanishes(tree)``."""
    op = tree[0]
    steps = _needed(reader.steps, tree_points(tree))
    st = Statement(
        name=label, expect=True, source=f"GCLC {Path(path).name}: prove {text}", path=path, steps=steps
    )
    if op in _DIRECT:
        st.conclusions = [Call(op, tuple(tree[1:]))]
    elif op == "same_length":
        st.conclusions = [Call("equal_length", tuple(tree[1:]))]
    elif op == "equal" and all(isinstance(a, tuple) and a[0] == "segment" for a in tree[1:]):
        st.conclusions = [Call("equal_length", (*tree[1][1:], *tree[2][1:]))]
    elif op == "equal" and all(isinstance(a, tuple) and a[0] == "angle" for a in tree[1:]):
        (a, b, c), (d, e, f) = tree[1][1:], tree[2][1:]
        st.conclusions = [Call("equal_angle", (b, a, b, c, e, d, e, f))]
    else:
        st.conclusions = [Call("vanishes", (tree,))]
    st.gclc_tree = tree
    _check(st)
    return st


# ---------------------------------------------------------------------------------------------------
# numeric instance


def numeric_residual(theorem, k=0):
    """Residual of conjecture `k` at the file's own coordinates, through our construction semantics.

    The construction is rebuilt by the model's :class:`~symnum.proving.model.Builder` on floats
    (:class:`~symnum.proving.model.FloatBackend`): free points and parameters from the file (divided
    by the largest coordinate, so that the picture has size 1), each ``intersec2`` point the root GCLC
    draws. The residual is relative: ``|lhs − rhs| / max(1, |lhs|, |rhs|)`` for ``equal``, the value of
    the relation's polynomial (at picture size 1) otherwise.
    """
    from .model import Builder, FloatBackend

    st, tree = theorem.statements[k], theorem.trees[k]
    try:
        objects = Builder(st, FloatBackend(_file_values(theorem), theorem.roots)).build().objects
    except DegenerateConstruction as exc:
        raise GclcError(f"no numeric instance at the file's coordinates: {exc}", theorem.path) from exc
    if tree[0] == "equal":
        lhs, rhs = evaluate(tree[1], objects.__getitem__), evaluate(tree[2], objects.__getitem__)
        return abs(lhs - rhs) / max(1.0, abs(lhs), abs(rhs))
    return abs(evaluate(tree, objects.__getitem__))


def _file_values(theorem):
    """The file's free coordinates (divided by the largest one: a picture of size 1) and parameters."""
    scale = max([1.0] + [abs(v) for n, v in theorem.values.items() if n[:2] in ("x_", "y_")])
    return {n: v / scale if n[:2] in ("x_", "y_") else v for n, v in theorem.values.items()}


def model_instance(theorem, statement, model):
    """The file's numeric instance in the variables of a coordinate model of `statement` (a conjecture
    over the construction of `theorem`): ``{name: value}`` of every parameter and variable.

    The construction is run on floats at the file's coordinates (as :func:`numeric_residual`); the
    model's frame (the first free point at the origin, the second on the x-axis) is reached by the
    similarity that maps the file's first two free points there — every predicate is invariant under
    it, and so are the positions ``t`` on lines and circles. The chain is then solved at 50 digits
    (:func:`~symnum.proving.methods.chain_values`), each quadratic taking the root GCLC draws.
    """
    from .methods import chain_values
    from .model import Builder, FloatBackend

    values = _file_values(theorem)
    floats = FloatBackend(values, theorem.roots)
    objects = Builder(statement, floats).build().objects
    free = [s.name for s in statement.steps if s.call.name == "free"]
    (ax, ay), (c, s) = (0.0, 0.0), (1.0, 0.0)
    if statement.normalize and free:
        ax, ay = objects[free[0]]
        if len(free) > 1:
            dx, dy = objects[free[1]][0] - ax, objects[free[1]][1] - ay
            c, s = dx / math.hypot(dx, dy), dy / math.hypot(dx, dy)
    params = {}
    for sym in model.params:
        name = str(sym)
        if name[:2] in ("x_", "y_") and name[2:] in objects:
            px, py = objects[name[2:]][0] - ax, objects[name[2:]][1] - ay
            params[name] = c * px + s * py if name[0] == "x" else -s * px + c * py
        else:
            params[name] = values[name]
    return chain_values(model, params, near=floats.t)


def read_collection(directory):
    """Every GCLC file under `directory`: a list of :class:`GclcTheorem`."""
    return [read_gclc(p) for p in gclc_paths(directory)]


def statements(theorems):
    """The translated statements of `theorems` (one per conjecture that could be read)."""
    return [s for th in theorems for s in th.statements if s is not None]


def conjecture_statement(theorem, tree, label):
    """The statement of conjecture `tree` (point names already ours) over the construction of `theorem`."""

    class _Steps:
        steps = theorem.steps

    return _statement(_Steps, tree, label, theorem.path, "(built)")


def _leaves(tree, path=()):
    """Positions ``(path, name)`` of the point names of a conjecture tree."""
    if isinstance(tree, str):
        return [(path, tree)]
    if isinstance(tree, tuple):
        return [leaf for i, a in enumerate(tree[1:], 1) for leaf in _leaves(a, path + (i,))]
    return []


def _replace(tree, path, name):
    if not path:
        return name
    i = path[0]
    return tree[:i] + (_replace(tree[i], path[1:], name),) + tree[i + 1 :]


def swapped_conjecture(theorem, k=0, tol=1e-6):
    """A false variant of conjecture `k`: two of its points swapped, false at the file's coordinates.

    The first pair of positions (in reading order) holding different points whose swap makes the
    residual at the file's coordinates exceed `tol` (and keeps every quantity defined). Returns
    ``(tree, statement, residual)``, or None when no swap is false there.

    Examples
    --------
    >>> th = read_gclc_text('''
    ... point A 0 0
    ... point B 4 0
    ... point C 1 3
    ... midpoint M A B
    ... midpoint N A C
    ... % prove { parallel M N B C }
    ... ''', path="midline.gcl")
    >>> tree, st, r = swapped_conjecture(th)  # M, N swapped is still true; M, B is not
    >>> tree, st.expect, r > 0.1
    (('parallel', 'B', 'N', 'M', 'C'), False, True)
    """
    tree = theorem.trees[k]
    leaves = _leaves(tree)
    pairs = [(leaves[i], leaves[j]) for i in range(len(leaves)) for j in range(i + 1, len(leaves))]
    # a symmetric relation (collinear A B C) stays true under every swap of its points: then one point
    # is swapped with a point of the construction outside the conclusion
    others = [s.name for s in theorem.steps if s.name not in tree_points(tree) and _is_point(s)]
    pairs += [(leaf, ((), name)) for leaf in leaves for name in others]
    for (pi, a), (pj, b) in pairs:
        if a != b:
            new = _replace(_replace(tree, pi, b), pj, a) if pj else _replace(tree, pi, b)
            st = conjecture_statement(theorem, new, f"{theorem.statements[k].name} (swapped {a}, {b})")
            st.expect = False
            probe = GclcTheorem(theorem.path, st.name, statements=[st], trees=[new], values=theorem.values,
                                roots=theorem.roots)  # fmt: skip
            try:
                r = numeric_residual(probe)
            except (ZeroDivisionError, GclcError):
                continue
            if r > tol and math.isfinite(r):
                return new, st, r
    return None


def _is_point(step):
    from .statement import CIRCLE_MAKERS, LINE_MAKERS

    return step.call.name not in LINE_MAKERS | CIRCLE_MAKERS and not step.name.startswith("_")


__all__ = ["GclcError", "GclcTheorem", "Unsupported", "conjecture_statement", "evaluate", "gclc_paths",
           "model_instance", "numeric_residual", "parse_conjecture", "ratio_number", "read_collection",
           "read_gclc", "read_gclc_text", "statements", "swapped_conjecture"]  # fmt: skip
