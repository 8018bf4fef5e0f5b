"""The MAPLE-like scene description of Bondyfalat 2000, III §4.2.2 (Place des Arcades), by our own parser.

The thesis gives the objects and constraints of a 3-D model as a MAPLE file ("the format understood by
our program", footnote 7). We read the subset it uses — nothing is passed to MAPLE, Python or SymPy:

* statements are expression sequences ``e1, e2, ...`` ended by ``:`` or ``;``; ``#`` starts a comment;
* declarations ``point(p1)``, ``line(l1)``, ``plane(H1)``;
* ``seq(body, i=a..b)`` repeats ``body`` with ``i`` bound to a..b, and ``p.i`` concatenates (``p3``);
* ``map(f, [x1, x2, ...], extra...)`` is the list ``[f(x1, extra...), ...]``, ``f`` a function name or
  ``x -> body``; ``op(list)`` spreads a list into the sequence;
* constraints ``OnObject(x, y)`` (incidence: point on line or plane, line in plane),
  ``ParallelConstraint(x, y)`` and ``PerpendicularConstraint(x, y)`` (two lines, two planes, a line and a
  plane).

Errors (:class:`SceneModelError`) give the file, line and column. :meth:`SceneModel.description` converts
to the :class:`symnum.proving.Description` of Algorithm 5.

Examples
--------
>>> m = parse_model('''
... seq(point(p.i), i=1..3), plane(H):
... op(map(OnObject, [p1, p2, p3], H)):
... ''')
>>> m.objects, [str(s) for s in m.statements]
({'p1': 'point', 'p2': 'point', 'p3': 'point', 'H': 'plane'}, ['on p1 H', 'on p2 H', 'on p3 H'])
"""

import re
from dataclasses import dataclass, field
from pathlib import Path

from symnum._text import TextCursor
from symnum.errors import InputError

__all__ = ["SceneModelError", "Statement", "SceneModel", "parse_model", "read_model", "format_model"]

KINDS = ("point", "line", "plane")
CONSTRAINTS = {"OnObject": "on", "ParallelConstraint": "parallel", "PerpendicularConstraint": "perpendicular"}
NAMES = {v: k for k, v in CONSTRAINTS.items()}
# Pairs of kinds each relation accepts (either order), as in symnum.proving.order.
ALLOWED = {
    "on": {("point", "line"), ("point", "plane"), ("line", "plane")},
    "parallel": {("line", "line"), ("plane", "plane"), ("line", "plane")},
    "perpendicular": {("line", "line"), ("plane", "plane"), ("line", "plane")},
}
_TOKEN = re.compile(
    r"(?P<space>[ \t\r]+)|(?P<newline>\n)|(?P<comment>#[^\n]*)|(?P<name>[A-Za-z_][A-Za-z0-9_]*)"
    r"|(?P<int>[0-9]+)|(?P<op>->|\.\.|[()\[\],:;=.])"
)


class SceneModelError(InputError):
    """A syntax or meaning error in a scene description, at ``file:line:column``."""

    def __init__(self, file, line, column, message):
        self.file, self.line, self.column = file, line, column
        super().__init__(f"{file}:{line}:{column}: {message}")

    @classmethod
    def at(cls, message, path=None, line=None, column=None):
        """The error at a place of a description (what :class:`symnum._text.TextCursor` raises)."""
        return cls(path, line, column, message)


@dataclass(frozen=True)
class Token:
    kind: str
    text: str
    line: int
    column: int


def tokenize(text, name="<text>"):
    """Tokens of the description (names, integers, operators), with their line and column."""
    cur = TextCursor(text, name, SceneModelError)
    tokens = []
    while not cur.at_end():
        match = cur.match(_TOKEN)
        if match is None:
            cur.error(f"unexpected character {cur.peek()!r}")
        if match.lastgroup not in ("space", "newline", "comment"):
            tokens.append(Token(match.lastgroup, match.group(), *cur.line_column(match.start())))
    tokens.append(Token("end", "", *cur.line_column()))
    return tokens


# --- syntax tree ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Node:
    kind: str  # name, int, concat, call, list, lambda, equation, range
    value: object
    children: tuple
    token: Token


class _Parser:
    def __init__(self, tokens, name):
        self.tokens, self.name, self.k = tokens, name, 0

    def peek(self):
        return self.tokens[self.k]

    def next(self):
        token = self.tokens[self.k]
        self.k += 1
        return token

    def fail(self, token, message):
        raise SceneModelError(self.name, token.line, token.column, message)

    def expect(self, text):
        token = self.next()
        if token.text != text:
            found = "the end of the file" if token.kind == "end" else repr(token.text)
            self.fail(token, f"expected {text!r}, found {found}")
        return token

    def statements(self):
        out = []
        while self.peek().kind != "end":
            out.append(self.sequence())
            token = self.peek()
            if token.text in (":", ";"):
                self.next()
            elif token.kind != "end":
                self.fail(token, f"expected ',' or a statement end ':' / ';', found {token.text!r}")
        return out

    def sequence(self):
        items = [self.expr()]
        while self.peek().text == ",":
            self.next()
            items.append(self.expr())
        return items

    def expr(self):
        left = self.primary()
        token = self.peek()
        if token.text == "->":
            if left.kind != "name":
                self.fail(token, "'->' needs a parameter name on its left")
            self.next()
            return Node("lambda", left.value, (self.expr(),), token)
        if token.text == "..":
            self.next()
            return Node("range", None, (left, self.primary()), token)
        if token.text == "=":
            self.next()
            return Node("equation", None, (left, self.expr()), token)
        return left

    def primary(self):
        token = self.next()
        if token.kind == "int":
            return Node("int", int(token.text), (), token)
        if token.text == "[":
            items = [] if self.peek().text == "]" else self.sequence()
            self.expect("]")
            return Node("list", None, tuple(items), token)
        if token.kind != "name":
            found = "the end of the file" if token.kind == "end" else repr(token.text)
            self.fail(token, f"expected a name, a number or '[', found {found}")
        node = Node("name", token.text, (), token)
        while self.peek().text == ".":
            self.next()
            part = self.next()
            if part.kind not in ("name", "int"):
                self.fail(part, "expected a name or a number after '.'")
            node = Node("concat", None, (node, Node(part.kind, part.text, (), part)), token)
        if self.peek().text == "(":
            self.next()
            args = [] if self.peek().text == ")" else self.sequence()
            self.expect(")")
            node = Node("call", None, (node, *args), token)
        return node


# --- evaluation of the syntax tree (our own rules; no host-language evaluation) -----------------------
@dataclass(frozen=True)
class Statement:
    """A constraint ``relation a b`` as written, with its position in the file."""

    relation: str
    a: str
    b: str
    line: int = 0
    column: int = 0

    @property
    def key(self):
        return (self.relation, self.a, self.b)

    def __str__(self):
        return f"{self.relation} {self.a} {self.b}"


@dataclass(frozen=True)
class _Ref:
    name: str
    token: Token


@dataclass(frozen=True)
class _Declare:
    kind: str
    ref: _Ref


@dataclass(frozen=True)
class _Constrain:
    relation: str
    a: _Ref
    b: _Ref
    token: Token


@dataclass(frozen=True)
class _Lambda:
    param: str
    body: Node
    env: dict


class _Evaluator:
    def __init__(self, name):
        self.name = name

    def fail(self, token, message):
        raise SceneModelError(self.name, token.line, token.column, message)

    def values(self, nodes, env):
        """Evaluate a sequence; nested expression sequences are flattened, as in MAPLE."""
        out = []
        for node in nodes:
            value = self.value(node, env)
            out.extend(value if isinstance(value, tuple) else [value])
        return out

    def value(self, node, env):
        if node.kind == "int":
            return node.value
        if node.kind == "name":
            return env[node.value] if node.value in env else _Ref(node.value, node.token)
        if node.kind == "concat":
            base, part = node.children
            head = self.value(base, env)
            if not isinstance(head, _Ref):
                self.fail(node.token, "the left side of '.' must be a name")
            tail = env.get(part.value, part.value) if part.kind == "name" else part.value
            if isinstance(tail, _Ref):
                tail = tail.name
            if not isinstance(tail, (int, str)) or isinstance(tail, bool):
                self.fail(part.token, "'.' joins a name with a name or a number")
            return _Ref(f"{head.name}{tail}", node.token)
        if node.kind == "list":
            return list(self.values(node.children, env))
        if node.kind == "lambda":
            return _Lambda(node.value, node.children[0], dict(env))
        if node.kind in ("range", "equation"):
            self.fail(node.token, f"a {node.kind} is only allowed as the last argument of seq")
        return self.call(node, env)

    def call(self, node, env):
        head, *args = node.children
        if head.kind != "name":
            self.fail(node.token, "only named functions can be called")
        fn = head.value
        if fn == "seq":
            return self.seq(node, args, env)
        values = self.values(args, env)
        return self.apply(fn, values, node.token)

    def apply(self, fn, values, token):
        if isinstance(fn, _Lambda):
            if len(values) != 1:
                self.fail(token, f"'{fn.param} -> ...' takes 1 argument, got {len(values)}")
            return self.value(fn.body, {**fn.env, fn.param: values[0]})
        if isinstance(fn, _Ref):
            fn = fn.name
        if fn in KINDS:
            if len(values) != 1 or not isinstance(values[0], _Ref):
                self.fail(token, f"{fn}(...) declares one object by its name")
            return _Declare(fn, values[0])
        if fn in CONSTRAINTS:
            if len(values) != 2 or not all(isinstance(v, _Ref) for v in values):
                self.fail(token, f"{fn} takes two object names, got {len(values)} argument(s)")
            return _Constrain(CONSTRAINTS[fn], values[0], values[1], token)
        if fn == "map":
            if len(values) < 2 or not isinstance(values[1], list):
                self.fail(token, "map takes a function, a list and optional extra arguments")
            f, items, extra = values[0], values[1], values[2:]
            return [self.apply(f, [x, *extra], token) for x in items]
        if fn == "op":
            if len(values) != 1 or not isinstance(values[0], list):
                self.fail(token, "op takes one list")
            return tuple(values[0])
        known = ", ".join(["seq", "map", "op", *KINDS, *CONSTRAINTS])
        self.fail(token, f"unknown function {fn!r} (known: {known})")

    def seq(self, node, args, env):
        if len(args) != 2 or args[1].kind != "equation":
            self.fail(node.token, "seq takes a body and 'name = a..b'")
        var, span = args[1].children
        if var.kind != "name" or span.kind != "range":
            self.fail(args[1].token, "seq's second argument must be 'name = a..b'")
        lo, hi = (self.value(n, env) for n in span.children)
        if not (isinstance(lo, int) and isinstance(hi, int)):
            self.fail(span.token, "seq's bounds must be integers")
        if hi - lo > 100000:
            self.fail(span.token, "seq range too long")
        out = []
        for i in range(lo, hi + 1):
            out.extend(self.values([args[0]], {**env, var.value: i}))
        return tuple(out)


# --- the model -----------------------------------------------------------------------------------------
@dataclass
class SceneModel:
    """Objects ``{name: kind}`` in declaration order and the constraint statements as written."""

    objects: dict
    statements: list
    name: str = "<text>"
    comments: list = field(default_factory=list)

    @property
    def constraints(self):
        """The distinct constraints (first occurrence order)."""
        seen, out = set(), []
        for s in self.statements:
            if s.key not in seen:
                seen.add(s.key)
                out.append(s)
        return out

    def of_kind(self, kind):
        return [n for n, k in self.objects.items() if k == kind]

    def counts(self):
        """Object and statement counts (spec part 2-3 §7.3: 23 points, 8 planes, 17 lines, 114, 108)."""
        out = {f"{k}s": len(self.of_kind(k)) for k in KINDS}
        out["objects"] = len(self.objects)
        out["statements"] = len(self.statements)
        out["distinct"] = len(self.constraints)
        for s in self.statements:
            pair = "-".join(sorted((self.objects[s.a], self.objects[s.b])))
            key = f"{s.relation} {pair}"
            out[key] = out.get(key, 0) + 1
        return out

    def description_text(self, distinct=True):
        """The description in the line format of :meth:`symnum.proving.Description.parse`."""
        lines = [f"{k} {n}" for n, k in self.objects.items()]  # declaration order breaks Alg. 5's ties
        statements = self.constraints if distinct else self.statements
        return "\n".join(lines + [str(s) for s in statements])

    def description(self, distinct=True):
        """The :class:`symnum.proving.Description` of Algorithm 5 (distinct constraints by default)."""
        from symnum.proving import Description

        return Description.parse(self.description_text(distinct))


def parse_model(text, name="<text>"):
    """Parse a MAPLE-like scene description (Bondyfalat 2000, III §4.2.2) from text.

    Parameters
    ----------
    text : str
    name : str
        File name used in error messages.

    Returns
    -------
    SceneModel

    Raises
    ------
    SceneModelError
        Syntax errors, unknown functions or objects, an object declared twice, a constraint between
        kinds it does not relate (e.g. a point on a point), or a statement that is neither a declaration
        nor a constraint — each at ``file:line:column``.

    Examples
    --------
    >>> parse_model("point(p1), line(l1):\\nOnObject(p1, l2):", "a.mpl")
    Traceback (most recent call last):
    ...
    symnum.vision.scene_model.SceneModelError: a.mpl:2:14: l2 is not a declared object
    """
    tree = _Parser(tokenize(text, name), name).statements()
    ev = _Evaluator(name)
    items = [v for statement in tree for v in ev.values(statement, {})]
    items = [w for v in items for w in (v if isinstance(v, list) else [v])]
    objects, pending = {}, []
    for v in items:
        if isinstance(v, _Declare):
            if v.ref.name in objects:
                ev.fail(v.ref.token, f"{v.ref.name} is declared twice")
            objects[v.ref.name] = v.kind
        elif isinstance(v, _Constrain):
            pending.append(v)
        else:
            token = v.token if isinstance(v, _Ref) else None
            what = v.name if isinstance(v, _Ref) else repr(v)
            if token is None:
                raise SceneModelError(name, 0, 0, f"{what} is neither a declaration nor a constraint")
            ev.fail(token, f"{what} is neither a declaration nor a constraint")
    statements = [_statement(ev, c, objects) for c in pending]
    comments = [line.strip() for line in text.splitlines() if line.strip().startswith("#")]
    return SceneModel(objects, statements, name, comments)


def _statement(ev, c, objects):
    for ref in (c.a, c.b):
        if ref.name not in objects:
            ev.fail(ref.token, f"{ref.name} is not a declared object")
    kinds = (objects[c.a.name], objects[c.b.name])
    if kinds not in ALLOWED[c.relation] and kinds[::-1] not in ALLOWED[c.relation]:
        ev.fail(
            c.token,
            f"{NAMES[c.relation]} cannot relate a {kinds[0]} ({c.a.name}) and a {kinds[1]} ({c.b.name})",
        )
    return Statement(c.relation, c.a.name, c.b.name, c.token.line, c.token.column)


def read_model(path):
    """Read a scene description file; see :func:`parse_model`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise SceneModelError(str(path), 0, 0, f"not a UTF-8 text file ({exc.reason})") from None
    return parse_model(text, str(path))


def format_model(model):
    """The description in the same format, one declaration or constraint per line (reads back equal).

    Examples
    --------
    >>> m = parse_model("point(p1), plane(H): OnObject(p1, H):")
    >>> print(format_model(m))
    point(p1),
    plane(H):
    OnObject(p1,H):
    >>> [s.key for s in parse_model(format_model(m)).statements] == [s.key for s in m.statements]
    True
    """
    declarations = [f"{k}({n})" for n, k in model.objects.items()]
    constraints = [f"{NAMES[s.relation]}({s.a},{s.b})" for s in model.statements]
    blocks = [",\n".join(b) + ":" for b in (declarations, constraints) if b]
    return "\n".join(blocks)
