"""Reader of AlphaGeometry's problem language and of its construction definitions (``defs.txt``).

Our own parser (no eval, nothing imported from AlphaGeometry). A problem is two lines, a name then a
statement::

    a b c = triangle a b c; o = circle o a b c; h = midpoint h c b ? perp o h b c

clauses separated by ``;``, each ``OUTPUT_POINTS = construction args[, construction args]`` (two
constructions of one point: the intersection of their loci), the output points omitted from the
arguments when they come first (``a1 = on_line b c`` is ``on_line a1 b c``), ``name@x_y`` fixed
coordinates, integers as the only numbers (the degrees of ``s_angle``), and after ``" ? "`` one goal.

A definition block of ``defs.txt`` is six lines (Trinh et al. 2024, the construction language)::

    foot x a b c                  name and arguments
    x : a b c                     which points each output depends on
    a b c = ncoll a b c           preconditions on the inputs
    x : perp x a b c, coll x b c  facts the construction asserts, grouped by output points (``;``)
    tline a b c, line b c         numeric sketch: the loci (or points) that draw it
    (blank)

The outputs of a definition are its arguments that its sketch does not use; the others are its
inputs. Every error names the file, the line and what is wrong (:class:`AGSyntaxError`).

Examples
--------
>>> defs = read_defs(corpus_path("ag:defs"))
>>> d = defs["foot"]
>>> d.outputs, d.inputs, [str(c) for c in d.numerics]
(('x',), ('a', 'b', 'c'), ['tline a b c', 'line b c'])
>>> p = parse_problem("demo", "a b c = triangle a b c; h = foot a b c ? perp a h b c", defs)
>>> [str(c) for c in p.clauses[1].constructions], str(p.goal)
(['foot h a b c'], 'perp a h b c')
"""

import re
from dataclasses import dataclass, field
from pathlib import Path

from symnum._text import TextCursor
from symnum.errors import InputError

from ..corpora import corpus_path, is_corpus_name

#: Goal predicates and their number of arguments (``None``: at least the given minimum, see GOAL_MIN).
GOALS = {"coll": None, "para": 4, "perp": 4, "cong": 4, "cyclic": None, "eqangle": 8, "eqratio": 8,
         "midp": 3, "simtri": 6, "contri": 6}  # fmt: skip
GOAL_MIN = {"coll": 3, "cyclic": 4}
_NAME = re.compile(r"[A-Za-z_][A-Za-z_0-9']*\Z")
_CALL = re.compile(
    r"[A-Za-z_0-9]*[A-Za-z_][A-Za-z_0-9]*\Z"
)  # construction names may start with a digit (2l1c)
_NUMBER = re.compile(r"-?\d+\Z")
_FLOAT = re.compile(r"-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?\Z")


class AGSyntaxError(InputError):
    """A malformed problem or definition; the message is ``file:line: what is wrong``."""

    def __init__(self, message, path="<ag>", line=0):
        self.path, self.line, self.reason = str(path), line, message
        super().__init__(f"{path}:{line}: {message}")

    @classmethod
    def at(cls, message, path="<ag>", line=0, column=None):
        """The error at a line (what :class:`symnum._text.TextCursor` raises); its messages name no column."""
        return cls(message, path, line)


@dataclass(frozen=True)
class Construction:
    """One call ``name arg …`` (arguments are point names or integers, as text)."""

    name: str
    args: tuple

    def __str__(self):
        return " ".join((self.name, *self.args))


@dataclass(frozen=True)
class Clause:
    """``points = construction, construction …``; `fixed` maps a point to its ``@x_y`` coordinates."""

    points: tuple
    constructions: tuple
    fixed: dict = field(default_factory=dict, compare=False)

    def __str__(self):
        pts = " ".join(p + (f"@{self.fixed[p][0]}_{self.fixed[p][1]}" if p in self.fixed else "")
                       for p in self.points)  # fmt: skip
        return f"{pts} = " + ", ".join(str(c) for c in self.constructions)


@dataclass(frozen=True)
class Definition:
    """One block of ``defs.txt``.

    Attributes
    ----------
    name : str
    args : tuple of str
        The arguments of the construction, in its order (outputs and inputs mixed, as written).
    outputs, inputs : tuple of str
        Arguments the numeric sketch does not use (the constructed points), and the others.
    rely : dict
        Output point → the points it depends on (second line).
    preconditions : tuple of Construction
        Conditions on the inputs (third line: ``ncoll a b c``, ``diff a b`` …).
    facts : tuple of (tuple of str, tuple of Construction)
        The relations the construction asserts, grouped by the output points they introduce.
    numerics : tuple of Construction
        The numeric sketch: loci or point sketches that draw the outputs.
    line : int
        Line of the block's first line in the file.
    """

    name: str
    args: tuple
    outputs: tuple
    inputs: tuple
    rely: dict
    preconditions: tuple
    facts: tuple
    numerics: tuple
    line: int = 0

    def __str__(self):
        return " ".join((self.name, *self.args))


@dataclass
class Problem:
    """One problem: its name, clauses (arguments completed with the omitted outputs) and goal."""

    name: str
    clauses: list
    goal: Construction
    text: str = ""
    path: str = "<ag>"
    line: int = 0

    @property
    def points(self):
        """Every point the clauses construct, in order."""
        return [p for c in self.clauses for p in c.points]

    def __str__(self):
        return "; ".join(str(c) for c in self.clauses) + f" ? {self.goal}"


# ---------------------------------------------------------------------------------------------------
# defs.txt


def _at(path, line, text=""):
    """A cursor over `text`, read at `line` of `path`; it raises :class:`AGSyntaxError` there."""
    return TextCursor(text, path, AGSyntaxError, line=line)


def _calls(text, cur, sep=","):
    """The constructions ``name arg …`` of `text`, separated by `sep`; errors at `cur`'s line."""
    out = []
    for part in text.split(sep):
        words = part.split()
        if not words:
            continue
        if not _CALL.match(words[0]):
            cur.error(f"bad construction name {words[0]!r} in {part.strip()!r}")
        for w in words[1:]:
            if not (_NAME.match(w) or _NUMBER.match(w)):
                cur.error(f"bad word {w!r} in {part.strip()!r}")
        out.append(Construction(words[0], tuple(words[1:])))
    return tuple(out)


def _rely(text, cur):
    rely = {}
    for part in text.split(","):
        if not part.strip():
            continue
        if ":" not in part:
            cur.error(f"expected 'points : points', found {part.strip()!r}")
        outs, deps = part.split(":", 1)
        for p in outs.split():
            rely[p] = tuple(deps.split())
    return rely


def _facts(text, cur):
    groups = []
    for part in text.split(";"):
        if not part.strip():
            continue
        if ":" in part:
            pts, body = part.split(":", 1)
            pts = tuple(pts.split())
        else:
            pts, body = (), part
        groups.append((pts, _calls(body, cur)))
    return tuple(groups)


def parse_defs(text, path="<defs>"):
    """``{name: Definition}`` of the text of a ``defs.txt`` (six-line blocks, see the module docstring)."""
    lines = text.split("\n")
    while lines and not lines[-1].strip():
        lines.pop()
    defs = {}
    for start in range(0, len(lines), 6):
        block = (lines[start : start + 6] + [""] * 6)[:6]
        n = start + 1
        if block[5].strip():
            _at(path, n + 5).error(f"a definition block has 5 lines then a blank one, found {block[5]!r}")
        head = block[0].split()
        if not head or not _CALL.match(head[0]):
            _at(path, n).error(f"expected 'name args', found {block[0]!r}")
        name, args = head[0], tuple(head[1:])
        if name in defs:
            _at(path, n).error(f"{name!r} is defined twice (first at line {defs[name].line})")
        if "=" not in block[2]:
            _at(path, n + 2).error(f"expected 'points = preconditions', found {block[2]!r}")
        pre = _calls(block[2].split("=", 1)[1], _at(path, n + 2, block[2]))
        numerics = _calls(block[4], _at(path, n + 4, block[4]))
        used = {a for c in numerics for a in c.args}
        unknown = sorted(used - set(args) - {a for a in used if _NUMBER.match(a)})
        if unknown:
            _at(path, n + 4).error(f"{name}: the sketch uses {unknown}, not arguments of {name}")
        defs[name] = Definition(
            name=name,
            args=args,
            outputs=tuple(a for a in args if a not in used),
            inputs=tuple(a for a in args if a in used),
            rely=_rely(block[1], _at(path, n + 1, block[1])),
            preconditions=pre,
            facts=_facts(block[3], _at(path, n + 3, block[3])),
            numerics=numerics,
            line=n,
        )
    return defs


def read_defs(path=None):
    """The definitions of a ``defs.txt`` file (default: the shipped ``ag:defs``)."""
    path = corpus_path("ag:defs") if path is None else corpus_path(path) if is_corpus_name(path) else path
    return parse_defs(_read_text(path), path)


def _read_text(path):
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise _at(path, 0).exception(f"cannot read: {exc.strerror or exc}") from None
    if b"\0" in data:
        _at(path, 0).error("not a text file (binary data)")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = _at(path, 1, data[: exc.start].decode("utf-8"))
        raise before.exception("not UTF-8 text", offset=len(before.text)) from None


# ---------------------------------------------------------------------------------------------------
# problems


def _point(word, cur):
    """A point name, possibly ``name@x_y``: ``(name, (x, y) or None)``."""
    if "@" not in word:
        if not _NAME.match(word):
            cur.error(f"bad point name {word!r}")
        return word, None
    name, _, coords = word.partition("@")
    parts = coords.split("_")
    if not _NAME.match(name) or len(parts) != 2 or not all(_FLOAT.match(p) for p in parts):
        cur.error(f"bad fixed point {word!r} (expected name@x_y)")
    return name, (float(parts[0]), float(parts[1]))


def parse_clause(text, defs, path="<ag>", line=0, known=()):
    """One clause ``points = construction args, …`` with its arguments completed and checked."""
    cur = _at(path, line, text)
    if "=" not in text:
        cur.error(f"a clause is 'points = constructions', found {text.strip()!r}")
    left, right = text.split("=", 1)
    points, fixed = [], {}
    for word in left.split():
        name, xy = _point(word, cur)
        if name in points:
            cur.error(f"{name!r} appears twice in {left.strip()!r}")
        points.append(name)
        if xy is not None:
            fixed[name] = xy
    if not points:
        cur.error(f"no point before '=' in {text.strip()!r}")
    constructions = []
    for call in _calls(right, cur):
        if call.name not in defs:
            cur.error(f"unknown construction {call.name!r}")
        d = defs[call.name]
        args = call.args
        if len(args) != len(d.args):
            if len(d.args) - len(args) != len(points):
                cur.error(f"{call.name} takes {len(d.args)} arguments ({d}), {len(args)} given in {call}")
            args = tuple(points) + args
        for want, got in zip(d.args, args, strict=True):
            if want in d.outputs and got not in points:
                cur.error(f"{call.name}: output {got!r} is not a point of this clause")
            if want in d.inputs and not _NUMBER.match(got) and got not in known:
                read = (
                    f" (read as {Construction(call.name, args)}; the definition is {d})"
                    if args != call.args
                    else ""
                )
                cur.error(f"{call.name}: {got!r} is not defined before{read}")
        constructions.append(Construction(call.name, args))
    if not constructions:
        cur.error(f"no construction after '=' in {text.strip()!r}")
    return Clause(tuple(points), tuple(constructions), fixed)


def parse_goal(text, known, path="<ag>", line=0):
    cur = _at(path, line, text)
    calls = _calls(text, cur)
    if len(calls) != 1:
        cur.error(f"one goal after ' ? ', found {text.strip()!r}")
    goal = calls[0]
    if goal.name not in GOALS:
        cur.error(f"unknown goal {goal.name!r}; known: {', '.join(GOALS)}")
    arity = GOALS[goal.name]
    if arity is not None and len(goal.args) != arity:
        cur.error(f"{goal.name} takes {arity} points, {len(goal.args)} given")
    if arity is None and len(goal.args) < GOAL_MIN[goal.name]:
        cur.error(f"{goal.name} takes at least {GOAL_MIN[goal.name]} points")
    for a in goal.args:
        if a not in known:
            cur.error(f"goal {goal.name}: {a!r} is not a point of the problem")
    return goal


def parse_problem(name, text, defs=None, path="<ag>", line=0):
    """A :class:`Problem` from its statement line (`line`: its line number, for errors), its constructions
    read with `defs` (default: the shipped ``ag:defs``, :func:`read_defs`)."""
    defs = read_defs() if defs is None else defs
    cur = _at(path, line, text)
    body, sep, goal = text.strip().partition(" ? ")
    if not sep:
        cur.error("no goal (' ? goal' at the end of the statement)")
    clauses, known = [], []
    for part in body.split(";"):
        if not part.strip():
            continue
        clause = parse_clause(part, defs, path, line, known)
        again = sorted(set(clause.points) & set(known))
        if again:
            cur.error(f"point(s) {again} defined twice")
        clauses.append(clause)
        known += list(clause.points)
    return Problem(name, clauses, parse_goal(goal, set(known), path, line), text.strip(), str(path), line)


def parse_problems(text, defs, path="<ag>"):
    """Every problem of a problem file: lines in pairs (name, statement); blank lines skipped."""
    numbered = [(k, ln) for k, ln in enumerate(text.split("\n"), start=1) if ln.strip()]
    if len(numbered) % 2:
        _at(path, numbered[-1][0]).error(
            "lines come in pairs (name, statement); the last statement is missing"
        )
    problems, names = [], set()
    for (k, name), (j, statement) in zip(numbered[::2], numbered[1::2], strict=True):
        if " ? " in name:
            _at(path, k).error(f"expected a problem name, found a statement {name[:40]!r}")
        name = name.strip()
        if name in names:
            _at(path, k).error(f"problem {name!r} appears twice")
        names.add(name)
        problems.append(parse_problem(name, statement, defs, path, j))
    return problems


def read_problems(path=None, defs=None):
    """The problems of a file (default: the shipped ``ag:jgex``), read with `defs` (default ``ag:defs``)."""
    path = corpus_path("ag:jgex") if path is None else corpus_path(path) if is_corpus_name(path) else path
    defs = read_defs() if defs is None else defs
    return parse_problems(_read_text(path), defs, path)


def short_name(problem):
    """A short name for tables: the ``.gex`` file stem of a JGEX name, else the name itself."""
    return Path(problem.name).stem if problem.name.endswith(".gex") else problem.name


__all__ = ["AGSyntaxError", "Clause", "Construction", "Definition", "GOALS", "Problem", "parse_clause",
           "parse_defs", "parse_goal", "parse_problem", "parse_problems", "read_defs", "read_problems",
           "short_name"]  # fmt: skip
