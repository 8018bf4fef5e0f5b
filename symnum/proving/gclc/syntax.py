"""The words of a GCLC file, its numbers and its conjectures ``{ rel args }``, read by our own lexer.

Examples
--------
>>> parse_conjecture("{ equal { segment A B } { segment A C } }", path="iso.gcl", line=7)
('equal', ('segment', 'A', 'B'), ('segment', 'A', 'C'))
>>> parse_conjecture("{ equal { segment A B } }", path="iso.gcl", line=7)
Traceback (most recent call last):
...
symnum.proving.gclc.GclcError: iso.gcl:7: conjecture '{ equal { segment A B } }': unexpected '}'
"""

import re

import sympy

from symnum._text import TextCursor
from symnum.errors import InputError

from ..predicates import QUANTITIES, RELATIONS


class GclcError(InputError):
    """A GCLC file we cannot translate; the message is ``file:line: what``."""

    __module__ = "symnum.proving.gclc"  # its documented home (the package re-exports it)

    def __init__(self, message, path="<gcl>", line=0):
        self.path, self.line, self.reason = path, line, message
        super().__init__(f"{path}:{line}: {message}")

    @classmethod
    def at(cls, message, path="<gcl>", line=0, column=None):
        """The error at a line (what :class:`symnum._text.TextCursor` raises); GCLC errors name no column."""
        return cls(message, path, line)


_WORD = re.compile(r"\s*(\{|\}|[^\s{}]+)")
_NUMBER = re.compile(r"^[-+]?(\d+(\.\d*)?|\.\d+)$")


def _words(text):
    """The words and braces of one line (no place to report: a command's errors name its line)."""
    return [m.group(1) for m in _WORD.finditer(text)]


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
