"""A small recursive-descent grammar for bracket polynomials (text is never ``eval``'d nor sympified).

Grammar::

    expr    := ["+" | "-"] term (("+" | "-") term)*
    term    := factor (["*"] factor)*
    factor  := atom ["^" INTEGER]
    atom    := NUMBER ["/" NUMBER] | "(" expr ")" | bracket | "H(" name ")" | "Q(" name "," name ")"
    bracket := "[" points "]" | "|" points "|"
    points  := name ("," name)*        (names separated by commas or spaces)
             | letters                  (no separator: one letter per point, digits/primes attached)

Examples: ``"[abc][ade] - [abd][ace]"``, ``"|A,B,C| |A,E,F|"``, ``"2[a1 b1 c1]^2 - 1/3 H(a)[bcd]"``.
A syntax error raises :class:`BracketSyntaxError`, whose message names the 0-based character position.

Examples
--------
>>> from symnum.algebra.bracket_parse import parse_polynomial
>>> print(parse_polynomial("|A,B,C| |A,E,F| - ([abe][acf])"))
[ABC][AEF] - [abe][acf]
>>> parse_polynomial("[abc] + [ab")
Traceback (most recent call last):
...
symnum.algebra.bracket_parse.BracketSyntaxError: expected ']' at position 11: '[abc] + [ab'
"""

import re

import sympy

from symnum.algebra import bracket_ring as _b
from symnum.errors import InputError

_NAME = re.compile(r"[^\W\d_][\w']*|∞\d+")
_NUMBER = re.compile(r"\d+")
#: One point of a bracket written without separators: a letter, then digits or primes (a, a1, a').
_LETTER = re.compile(r"[^\W\d_][\d']*|∞\d+")


class BracketSyntaxError(InputError):
    """A bracket-polynomial text that does not follow the grammar; ``position`` is 0-based."""

    def __init__(self, message, text, position):
        super().__init__(f"{message} at position {position}: {text!r}")
        self.text, self.position = text, position


class _Parser:
    def __init__(self, text, rank):
        self.text, self.pos, self.rank = text, 0, rank

    # --- lexing helpers -------------------------------------------------------------------------
    def error(self, message, pos=None):
        raise BracketSyntaxError(message, self.text, self.pos if pos is None else pos)

    def skip(self):
        while self.pos < len(self.text) and self.text[self.pos].isspace():
            self.pos += 1

    def peek(self):
        self.skip()
        return self.text[self.pos] if self.pos < len(self.text) else ""

    def expect(self, char):
        if self.peek() != char:
            found = repr(self.peek()) if self.peek() else "end of text"
            self.error(f"expected {char!r}, found {found}" if self.peek() else f"expected {char!r}")
        self.pos += 1

    def match(self, pattern):
        self.skip()
        m = pattern.match(self.text, self.pos)
        if m:
            self.pos = m.end()
        return m.group(0) if m else None

    # --- grammar ----------------------------------------------------------------------------------
    def parse(self):
        result = self.expr()
        if self.peek():
            self.error(f"unexpected {self.peek()!r}")
        if self.rank is None:
            self.rank = 3
        return _b.BracketPolynomial(result.terms, self.rank) if result.is_constant() else result

    def expr(self):
        sign = -1 if self.peek() == "-" else 1
        if self.peek() in "+-" and self.peek():
            self.pos += 1
        total = self.term() * sign
        while self.peek() and self.peek() in "+-":
            op = self.text[self.pos]
            self.pos += 1
            t = self.term()
            total = total + t if op == "+" else total - t
        return total

    def term(self):
        result = self.factor()
        while True:
            c = self.peek()
            if c == "*":
                self.pos += 1
                result = result * self.factor()
            elif c and (c in "([|" or c.isdigit() or c in "HQ"):
                result = result * self.factor()
            else:
                return result

    def factor(self):
        base = self.atom()
        if self.peek() == "^":
            self.pos += 1
            start = self.pos
            n = self.match(_NUMBER)
            if n is None:
                self.error("expected an integer exponent", start)
            base = base ** int(n)
        return base

    def atom(self):
        c = self.peek()
        start = self.pos
        if not c:
            self.error("unexpected end of text")
        if c.isdigit():
            num = int(self.match(_NUMBER))
            den = 1
            if self.peek() == "/":
                self.pos += 1
                d = self.match(_NUMBER)
                if d is None:
                    self.error("expected a denominator")
                den = int(d)
                if den == 0:
                    self.error("division by zero", start)
            return _b.constant(sympy.Rational(num, den), self.rank or 3)
        if c == "(":
            self.pos += 1
            inner = self.expr()
            self.expect(")")
            return inner
        if c in "[|":
            return self.bracket()
        if c in "HQ":
            return self.form()
        self.error(f"unexpected {c!r}")

    def bracket(self):
        start = self.pos
        close = "]" if self.text[self.pos] == "[" else "|"
        self.pos += 1
        end = self.text.find(close, self.pos)
        if end < 0:
            self.pos = len(self.text)
            self.error(f"expected {close!r}")
        names = self.point_names(self.text[self.pos : end], self.pos)
        self.pos = end + 1
        self.check_rank(len(names), start)
        return _b.bracket(*names)

    def point_names(self, body, offset):
        separated = "," in body or len(body.split()) > 1
        tokens = re.split(r"[,\s]+", body.strip()) if separated else None
        names, pos = [], 0
        if tokens is not None:
            for token in tokens:
                if not re.fullmatch(_NAME, token):
                    self.error(f"bad point name {token!r}", offset + body.find(token))
                names.append(token)
            return names
        while pos < len(body):
            m = _LETTER.match(body, pos)
            if not m:
                self.error(f"bad point name {body[pos]!r}", offset + pos)
            names.append(m.group(0))
            pos = m.end()
        if not names:
            self.error("empty bracket", offset)
        return names

    def check_rank(self, n, pos):
        if self.rank is None:
            self.rank = n
        elif n != self.rank:
            self.error(f"bracket of {n} points in a polynomial of rank {self.rank}", pos)

    def form(self):
        start = self.pos
        kind = self.text[self.pos]
        self.pos += 1
        self.expect("(")
        x = self.match(_NAME)
        if x is None:
            self.error("expected a point name")
        if kind == "Q":
            self.expect(",")
            y = self.match(_NAME)
            if y is None:
                self.error("expected a point name")
            self.expect(")")
            return _b.dot(x, y, self.rank or 3)
        self.expect(")")
        if self.rank is None:
            self.error("H(x) needs the rank: give a bracket first or pass rank=", start)
        return _b.hyperplane(x, self.rank)


def parse_polynomial(text, rank=None):
    """Parse ``text`` into a :class:`~symnum.algebra.brackets.BracketPolynomial` (see module docstring).

    Parameters
    ----------
    text : str
    rank : int, optional
        Bracket size; inferred from the first bracket when omitted (3 for a constant).

    Raises
    ------
    BracketSyntaxError
        With the position of the offending character.
    """
    if not isinstance(text, str):
        raise TypeError(f"expected text, got {type(text).__name__}")
    return _Parser(text, rank).parse()
