"""Geometry statements: a small text format and its own tokenizer and parser (no eval of input).

One statement per file. A line is a header (``key: value``), a declaration or a comment (``#`` to the end
of the line). Constructive statements (Bondyfalat 2000, III §1.1: "free" parameters u and constructed
variables x, in construction order)::

    theorem: medians
    expect: true
    points A B C                       # free points
    A1 = midpoint(B, C)
    B1 = midpoint(A, C)
    G = intersection(line(A, A1), line(B, B1))
    C1 = midpoint(A, B)
    show collinear(C, C1, G)

Algebraic statements give the polynomials themselves (the thesis's coordinate examples)::

    theorem: parallelogram-coordinates
    expect: true
    param x1 x2 x3 x4 x5 x6
    var x7 x8 x9 x10
    hyp h1: (x3-x1)*(x8-x6) - (x4-x2)*(x7-x5)
    ndg s1: (x5-x1)*(x8-x4) - (x6-x2)*(x7-x3)
    concl c: (x9-x1)^2 + (x10-x2)^2 - (x5-x9)^2 - (x6-x10)^2

Polynomials are parsed by our grammar into sympy objects built with ``Symbol``, ``Integer``,
``Rational``, ``Add``, ``Mul`` and ``Pow``; a syntax error names the line and the column.

Examples
--------
>>> s = parse_statement('''
... theorem: demo
... expect: true
... points A B
... M = midpoint(A, B)   # a comment
... show equal_length(M, A, M, B)
... ''')
>>> s.name, s.expect, [step.name for step in s.steps], s.conclusions[0].name
('demo', True, ['A', 'B', 'M'], 'equal_length')
>>> parse_statement("theorem: x\\nexpect: maybe\\n")
Traceback (most recent call last):
...
symnum.proving.statement.StatementSyntaxError: <text>:2:9: expect must be 'true' or 'false', not 'maybe'
"""

import dataclasses
import re
from dataclasses import dataclass, field
from pathlib import Path

import sympy

from symnum._text import TextCursor
from symnum.errors import InputError

#: Constructions of points, lines and circles, with their argument kinds (p point, l line, c circle,
#: n number or parameter name). ``...`` marks optional trailing arguments.
CONSTRUCTIONS = {
    "free": "",
    "midpoint": "pp",
    "centroid": "ppp",
    "circumcentre": "ppp",
    "orthocentre": "ppp",
    "foot": "pl",
    "mirror": "pl",
    "reflect_point": "pp",
    "on_line": "l",
    "on_circle": "c",
    "ratio": "ppn",
    "translate": "ppp",
    "rotate90": "pp",
    "rotate270": "pp",
    "similar": "ppppp",  # Q with ABQ directly similar to CDE: A + (B − A)(E − C)/(D − C), complex numbers
    "quadratic_point": "ppnnn",  # A + t(B − A) with a t² + b t + c = 0 (numbers a, b, c)
    "trisection": "ppp",  # the point of the perpendicular to BA at A whose line from B trisects ABC
    "intersection": "xx",
    "other_intersection": "xxp",
    "centre": "c",
    # lines
    "line": "pp",
    "parallel": "pl",
    "perpendicular": "pl",
    "bisector": "pp",
    "tangent": "cp",
    # circles
    "circle": "pp",
    "circle3": "ppp",
}
LINE_MAKERS = {"line", "parallel", "perpendicular", "bisector", "tangent"}
CIRCLE_MAKERS = {"circle", "circle3"}

#: Predicates of hypotheses (``assume``) and conclusions (``show``), with their arities.
PREDICATES = {
    "collinear": 3,
    "parallel": 4,
    "perpendicular": 4,
    "equal_length": 4,
    "cocyclic": 4,
    "concurrent": 6,
    "midpoint": 3,
    "ratio": 5,
    "equal_angle": 8,
    "on_circle": 3,
    "equal_point": 2,
    "equal_products": -4,  # a multiple of 4 points: |P1P2|²…|Pk-1Pk|² (first half) = (second half)
    "ptolemy": 4,
    "equal_ratio": 8,  # |AB|·|GH| = |CD|·|EF| (AB/CD = EF/GH, unsigned lengths: squared)
    "similar_triangles": 6,  # ABC ~ DEF: the sides in proportion (unsigned, squared)
    "congruent_triangles": 6,  # ABC ≅ DEF: equal sides
    "pythagoras": 3,
    "vanishes": 1,  # a quantity tree (model.quantity) that vanishes; built by the GCLC reader, not parsed
}
HEADERS = ("theorem", "expect", "source", "note", "normalize", "figure")
_FIGURE_PAIR = re.compile(r"\s*([A-Za-z_][A-Za-z_0-9']*)\s*=\s*([-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)\s*,?")

_SPACE = re.compile(r"\s*")
_TOKEN = re.compile(
    r"\s*(?:(?P<number>\d+(?:\.\d+)?)|(?P<name>[A-Za-z_][A-Za-z_0-9']*)|(?P<op>\*\*|[-+*/^(),=:])|(?P<end>\Z))"
)


class StatementSyntaxError(InputError):
    """A malformed statement; the message is ``file:line:column: what is wrong``."""

    def __init__(self, message, line=0, column=0, path="<text>"):
        self.line, self.column, self.path, self.reason = line, column, path, message
        super().__init__(f"{path}:{line}:{column}: {message}")


@dataclass(frozen=True)
class Call:
    """A parsed call ``name(arg, ...)``; arguments are names (str), numbers (sympy) or nested calls."""

    name: str
    args: tuple
    column: int = 0
    line: int = 0

    def __str__(self):
        return f"{self.name}({', '.join(str(a) for a in self.args)})"


@dataclass(frozen=True)
class Step:
    """One construction step ``name = call`` (``call.name == 'free'`` for a free point)."""

    name: str
    call: Call
    line: int = 0


@dataclass
class Statement:
    """A parsed statement: header, constructions, hypotheses and conclusions.

    Attributes
    ----------
    name, expect, source, note : header values (``expect`` is True for a theorem, False for a false one,
        None when the file does not say).
    steps : list of Step
        Constructive part, in construction order.
    assumptions, conclusions : list of Call
        Predicates (``assume``/``show``) of a constructive statement.
    params, variables : list of sympy.Symbol
        Algebraic part: parameters u and variables x (in the declared order, x_1 < x_2 < ...).
    hypotheses, nondegenerate, polynomial_conclusions : list of (label, sympy.Expr)
    """

    name: str = ""
    expect: bool | None = None
    source: str = ""
    note: str = ""
    normalize: bool = True
    path: str = "<text>"
    steps: list = field(default_factory=list)
    assumptions: list = field(default_factory=list)
    conclusions: list = field(default_factory=list)
    params: list = field(default_factory=list)
    variables: list = field(default_factory=list)
    hypotheses: list = field(default_factory=list)
    nondegenerate: list = field(default_factory=list)
    polynomial_conclusions: list = field(default_factory=list)
    figure: dict = None

    # figure: a numeric instance ({name: float}) — free coordinates x_P, y_P, parameters t_P and k, and the
    # root t_P a quadratic construction takes; the methods then prove on the component that contains it
    # (symnum.proving.model.figure_values). Header ``figure: x_B=1.2 y_C=0.8 t_P=0.31``.

    @property
    def is_algebraic(self):
        """True for a statement given by polynomials rather than constructions."""
        return bool(self.variables or self.hypotheses or self.polynomial_conclusions)

    def __str__(self):
        return f"Statement({self.name!r}, expect={self.expect})"


def tokenize(text, line=1, path="<text>", start=0):
    """Tokens ``(kind, text, column)`` of one line (``kind`` in number, name, op); comments removed.

    Examples
    --------
    >>> [t[1] for t in tokenize("M = midpoint(A, B)  # mid")]
    ['M', '=', 'midpoint', '(', 'A', ',', 'B', ')']
    """
    cur = TextCursor(text.split("#", 1)[0], path, StatementSyntaxError, line=line)
    cur.advance(start)
    tokens = []
    while (m := cur.match(_TOKEN)) is None or m.lastgroup != "end":
        if m is None:
            cur.match(_SPACE)
            cur.error(f"unexpected character {cur.peek()!r}")
        tokens.append((m.lastgroup, m.group(m.lastgroup), cur.line_column(m.start(m.lastgroup))[1]))
    return tokens


class _TokenCursor:
    """A position in the token list of one line, with error reporting."""

    def __init__(self, tokens, line, path, width):
        self.tokens, self.i, self.line, self.path, self.width = tokens, 0, line, path, width

    def peek(self):
        return self.tokens[self.i] if self.i < len(self.tokens) else ("end", "", self.width + 1)

    def take(self):
        tok = self.peek()
        self.i += 1
        return tok

    def error(self, message, tok=None):
        tok = tok or self.peek()
        raise StatementSyntaxError(message, self.line, tok[2], self.path)

    def expect(self, text):
        tok = self.take()
        if tok[1] != text:
            self.error(f"expected {text!r}, found {tok[1] or 'end of line'!r}", tok)
        return tok

    def done(self):
        if self.i < len(self.tokens):
            self.error(f"unexpected {self.peek()[1]!r}")


def _parse_call(cur):
    kind, text, col = cur.take()
    if kind == "number":
        value = _number(text)
        if cur.peek()[1] == "/":  # a fraction p/q
            cur.take()
            den = cur.take()
            if den[0] != "number" or _number(den[1]) == 0:
                cur.error("expected a non-zero number after '/'", den)
            value = value / _number(den[1])
        return value
    if kind != "name":
        cur.error(f"expected a name, found {text or 'end of line'!r}", (kind, text, col))
    if cur.peek()[1] != "(":
        return text
    cur.take()
    args = []
    while cur.peek()[1] != ")":
        sign = -1 if cur.peek()[1] == "-" else 1
        if cur.peek()[1] in "+-":
            cur.take()
            if cur.peek()[0] != "number":
                cur.error("a sign must be followed by a number")
        arg = _parse_call(cur)
        args.append(sign * arg if sign == -1 else arg)
        if cur.peek()[1] == ",":
            cur.take()
        elif cur.peek()[1] != ")":
            cur.error(f"expected ',' or ')', found {cur.peek()[1] or 'end of line'!r}")
    cur.expect(")")
    return Call(text, tuple(args), col)


def _number(text):
    if "." in text:
        whole, frac = text.split(".")
        return sympy.Rational(int(whole + frac), 10 ** len(frac))
    return sympy.Integer(int(text))


class _PolyParser:
    """Recursive descent over + - * / ^ ** ( ) numbers and declared names → sympy (no sympify)."""

    def __init__(self, cur, symbols):
        self.cur, self.symbols = cur, symbols

    def expr(self):
        terms = [self.term()]
        while self.cur.peek()[1] in ("+", "-"):
            op = self.cur.take()[1]
            t = self.term()
            terms.append(t if op == "+" else sympy.Mul(sympy.Integer(-1), t))
        return sympy.Add(*terms)

    def term(self):
        factors = [self.unary()]
        while self.cur.peek()[1] in ("*", "/"):
            op = self.cur.take()
            f = self.unary()
            if op[1] == "/":
                if not f.is_Rational or f == 0:
                    self.cur.error("only division by a non-zero number is allowed", op)
                f = sympy.Rational(1) / f
            factors.append(f)
        return sympy.Mul(*factors)

    def unary(self):
        if self.cur.peek()[1] in ("+", "-"):
            op = self.cur.take()[1]
            u = self.unary()
            return u if op == "+" else sympy.Mul(sympy.Integer(-1), u)
        return self.power()

    def power(self):
        base = self.atom()
        if self.cur.peek()[1] in ("^", "**"):
            self.cur.take()
            tok = self.cur.take()
            if tok[0] != "number" or "." in tok[1]:
                self.cur.error("an exponent must be a non-negative integer", tok)
            return sympy.Pow(base, sympy.Integer(int(tok[1])))
        return base

    def atom(self):
        tok = self.cur.take()
        if tok[0] == "number":
            return _number(tok[1])
        if tok[0] == "name":
            if tok[1] not in self.symbols:
                self.cur.error(f"undeclared name {tok[1]!r} (declare it with 'param' or 'var')", tok)
            return self.symbols[tok[1]]
        if tok[1] == "(":
            e = self.expr()
            self.cur.expect(")")
            return e
        self.cur.error(f"expected a number, a name or '(', found {tok[1] or 'end of line'!r}", tok)


def parse_statement(text, path="<text>"):
    """Parse the text of one statement; raise :class:`StatementSyntaxError` naming line and column."""
    st = Statement(path=str(path))
    symbols = {}
    for number, raw in enumerate(text.splitlines(), start=1):
        body = raw.split("#", 1)[0]
        if not body.strip():
            continue
        head = re.match(r"\s*([A-Za-z_]+)\s*:", body)
        if head and head.group(1) in HEADERS:
            _header(st, head.group(1), body[head.end() :].strip(), number, head.end() + 1, path)
            continue
        cur = _TokenCursor(tokenize(body, number, path), number, path, len(body))
        _statement_line(st, cur, symbols)
    _check(st)
    return st


def _header(st, key, value, line, column, path):
    if key == "expect" or key == "normalize":
        if value not in ("true", "false"):
            col = column + 1
            raise StatementSyntaxError(f"{key} must be 'true' or 'false', not {value!r}", line, col, path)
        setattr(st, key, value == "true")
    elif key == "theorem":
        st.name = value
    elif key == "figure":
        st.figure = _figure_values(value, line, column, path)
    else:
        setattr(st, key, value)


def _figure_values(text, line, column, path):
    """``name=number`` pairs of a ``figure:`` header (our own number grammar; nothing evaluated)."""
    cur = TextCursor(text, path, StatementSyntaxError, line=line, column=column + 1)
    values = {}
    while cur.match(_SPACE) and not cur.at_end():
        m = cur.match(_FIGURE_PAIR)
        if m is None:
            cur.error("figure: expected name=number pairs")
        values[m.group(1)] = float(m.group(2))
    return values


def _statement_line(st, cur, symbols):
    kind, word, col = cur.peek()
    if kind != "name":
        cur.error(f"a line starts with a name, not {word!r}")
    if word == "points":
        cur.take()
        while cur.peek()[0] == "name":
            st.steps.append(Step(cur.take()[1], Call("free", (), col), cur.line))
        cur.done()
    elif word in ("param", "var"):
        cur.take()
        while cur.peek()[0] == "name":
            sym = sympy.Symbol(cur.take()[1])
            symbols[sym.name] = sym
            (st.params if word == "param" else st.variables).append(sym)
        cur.done()
    elif word in ("hyp", "ndg", "concl"):
        cur.take()
        label = cur.take()
        if label[0] != "name":
            cur.error("expected a label after " + word, label)
        cur.expect(":")
        poly = _PolyParser(cur, symbols).expr()
        cur.done()
        target = {"hyp": st.hypotheses, "ndg": st.nondegenerate, "concl": st.polynomial_conclusions}[word]
        target.append((label[1], poly))
    elif word in ("assume", "show"):
        cur.take()
        call = _parse_call(cur)
        cur.done()
        if not isinstance(call, Call) or call.name not in PREDICATES:
            known = ", ".join(sorted(PREDICATES))
            cur.error(f"unknown predicate {str(call)!r}; known: {known}", (0, 0, cur.tokens[1][2]))
        call = dataclasses.replace(call, line=cur.line)
        (st.assumptions if word == "assume" else st.conclusions).append(call)
    else:
        cur.take()
        cur.expect("=")
        call = _parse_call(cur)
        cur.done()
        if not isinstance(call, Call):
            call = Call(str(call), (), col)
        st.steps.append(Step(word, call, cur.line))


def _check(st):
    """Names, arities and kinds of the constructive part (errors name the line)."""
    declared = {str(p) for p in st.params}
    kinds = dict.fromkeys(declared, "n")  # declared parameters are numbers of the constructions
    for step in st.steps:
        if step.name in declared:
            msg = f"{step.name!r} is declared a parameter ('param')"
            raise StatementSyntaxError(msg, step.line, 1, st.path)
        if step.name in kinds:
            raise StatementSyntaxError(f"{step.name!r} is defined twice", step.line, 1, st.path)
        kinds[step.name] = _kind_of(step.call, kinds, step.line, st.path)
    for call in st.assumptions + st.conclusions:
        _check_predicate(call, kinds, st.path)
    if not st.name:
        st.name = Path(st.path).stem if st.path != "<text>" else "statement"
    if not (st.conclusions or st.polynomial_conclusions):
        raise StatementSyntaxError("no conclusion ('show ...' or 'concl ...')", 1, 1, st.path)


def _kind_of(call, kinds, line, path):
    """The kind ('p', 'l', 'c') an expression defines, checking its arguments recursively."""
    if isinstance(call, str):
        if call not in kinds:
            raise StatementSyntaxError(f"undefined object {call!r}", line, 1, path)
        return kinds[call]
    if not isinstance(call, Call):
        return "n"
    if call.name not in CONSTRUCTIONS:
        known = ", ".join(sorted(CONSTRUCTIONS))
        raise StatementSyntaxError(
            f"unknown construction {call.name!r}; known: {known}", line, call.column, path
        )
    sig = CONSTRUCTIONS[call.name]
    if len(call.args) != len(sig):
        msg = f"{call.name} takes {len(sig)} arguments, {len(call.args)} given"
        raise StatementSyntaxError(msg, line, call.column, path)
    for want, arg in zip(sig, call.args, strict=True):
        got = "n" if not isinstance(arg, (str, Call)) else _kind_of(arg, kinds, line, path)
        if want == "n":
            if got not in ("n",) and not (isinstance(arg, str) and arg not in kinds):
                raise StatementSyntaxError(f"{call.name}: expected a number", line, call.column, path)
        elif want == "x":
            if got not in "lc":
                raise StatementSyntaxError(
                    f"{call.name}: expected a line or a circle", line, call.column, path
                )
        elif got != want:
            names = {"p": "a point", "l": "a line", "c": "a circle", "n": "a number"}
            msg = f"{call.name}: expected {names[want]}, got {names.get(got, got)} ({arg})"
            raise StatementSyntaxError(msg, line, call.column, path)
    if call.name in LINE_MAKERS:
        return "l"
    if call.name in CIRCLE_MAKERS:
        return "c"
    return "p"


def _check_predicate(call, kinds, path):
    arity = PREDICATES[call.name]
    where = (call.line, call.column, path)
    if arity < 0 and (len(call.args) % -arity or not call.args):
        raise StatementSyntaxError(f"{call.name} takes a multiple of {-arity} points", *where)
    if arity > 0 and len(call.args) != arity:
        raise StatementSyntaxError(f"{call.name} takes {arity} arguments, {len(call.args)} given", *where)
    if call.name == "vanishes":
        for name in _tree_points(call.args[0]):
            if kinds.get(name) != "p":
                raise StatementSyntaxError(f"{call.name}: {name} is not a defined point", *where)
        return
    for i, arg in enumerate(call.args):
        if call.name == "ratio" and i == 4:
            if isinstance(arg, (str, Call)):
                raise StatementSyntaxError("ratio: the last argument must be a number", *where)
            continue
        if not isinstance(arg, str) or kinds.get(arg) != "p":
            raise StatementSyntaxError(f"{call.name}: {arg} is not a defined point", *where)


def _tree_points(tree):
    if isinstance(tree, str):
        return {tree}
    if isinstance(tree, tuple):
        return set().union(set(), *(_tree_points(a) for a in tree[1:]))
    return set()


def load_statement(path):
    """Parse the statement file at `path`.

    Raises
    ------
    StatementSyntaxError
        Also for a file that cannot be read, that is binary, or that is not UTF-8 text (the message names
        the file and, for bad UTF-8, the line).
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise StatementSyntaxError(f"cannot read the file: {exc.strerror or exc}", 0, 0, str(path)) from None
    if b"\0" in data:
        raise StatementSyntaxError("not a statement file: binary data (a NUL byte)", 0, 0, str(path))
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise StatementSyntaxError("not UTF-8 text", line, col, str(path)) from None
    return parse_statement(text.lstrip("\ufeff"), path=str(path))


def _format_call(call):
    if isinstance(call, Call):
        return f"{call.name}({', '.join(_format_call(a) for a in call.args)})"
    return str(call)


def format_statement(st):
    """The text of a constructive statement in this format (parsed back by :func:`parse_statement`).

    Consecutive free points share one ``points`` line; a figure is written as a ``figure:`` header.

    Examples
    --------
    >>> st = parse_statement("theorem: t\\npoints A B\\nM = midpoint(A, B)\\nshow collinear(A, B, M)")
    >>> print(format_statement(st))
    theorem: t
    points A B
    M = midpoint(A, B)
    show collinear(A, B, M)
    >>> parse_statement(format_statement(st)).steps == st.steps
    True
    """
    if st.is_algebraic:
        raise ValueError("format_statement writes constructive statements")
    out = [f"theorem: {_header_text(st.name)}"]
    for key in ("source", "note"):
        if getattr(st, key):
            out.append(f"{key}: {_header_text(getattr(st, key))}")
    if st.expect is not None:
        out.append(f"expect: {str(st.expect).lower()}")
    if not st.normalize:
        out.append("normalize: false")
    if st.figure:
        out.append("figure: " + " ".join(f"{k}={v!r}" for k, v in st.figure.items()))
    if st.params:
        out.append("param " + " ".join(str(p) for p in st.params))
    free = []
    for step in st.steps:
        if step.call.name == "free":
            free.append(step.name)
            continue
        if free:
            out.append("points " + " ".join(free))
            free = []
        out.append(f"{step.name} = {_format_call(step.call)}")
    if free:
        out.append("points " + " ".join(free))
    for word, calls in (("assume", st.assumptions), ("show", st.conclusions)):
        out += [f"{word} {_format_call(c)}" for c in calls]
    return "\n".join(out)


def _header_text(text):
    """A header value on one line, without the comment sign."""
    return " ".join(str(text).replace("#", "No.").split())
