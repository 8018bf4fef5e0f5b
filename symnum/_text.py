"""One cursor over a text for symnum's hand-written lexers: position, regex matching and located errors.

Every reader of a text format (theorem statements, GCLC files, AlphaGeometry problems, scene
descriptions) walks its text the same way: match a regular expression at the current offset, move past
it, and on bad input raise its own :class:`~symnum.errors.InputError` subclass naming the file, line and
column. :class:`TextCursor` does that once; a reader passes its error class, and the cursor calls the
class's :meth:`~symnum.errors.InputError.at` with the place of the error.

Examples
--------
>>> from symnum.errors import InputError
>>> cur = TextCursor("point A 0 0\\npoint B ?", path="demo.txt", error=InputError)
>>> words = []
>>> while cur.match(r"\\s*") and not cur.at_end():
...     m = cur.match(r"[A-Za-z0-9]+")
...     if m is None:
...         cur.error(f"unexpected character {cur.peek()!r}")
...     words.append(m.group())
Traceback (most recent call last):
...
symnum.errors.InputError: demo.txt:2:9: unexpected character '?'
>>> words, cur.line_column()
(['point', 'A', '0', '0', 'point', 'B'], (2, 9))
"""

import bisect
import re

from symnum.errors import InputError

__all__ = ["TextCursor"]


class TextCursor:
    """A position in `text` (read from `path`), moved by regex matches; errors name line and column.

    Parameters
    ----------
    text : str
        The text to read.
    path : str, optional
        Where the text came from, for error messages (``"<text>"`` when typed in).
    error : type, optional
        The :class:`~symnum.errors.InputError` subclass :meth:`error` raises (built by its ``at``).
    line, column : int, optional
        Line and column (1-based) of ``text[0]`` in its file, when `text` is a piece of a larger text
        (one line, the value of a header); the lines after the first start at column 1.

    Attributes
    ----------
    offset : int
        Index in `text` of the next character to read.
    """

    def __init__(self, text, path="<text>", error=InputError, line=1, column=1):
        self.text, self.path, self.error_class = text, path, error
        self.first_line, self.first_column = line, column
        self.offset = 0
        self._line_starts = None  # offsets where each line begins, computed when a position is asked

    def at_end(self):
        """True when every character has been read."""
        return self.offset >= len(self.text)

    def peek(self, pattern=None):
        """The match of `pattern` at the offset (None if it does not match), without moving.

        Without `pattern`, the next character (``""`` at the end).
        """
        if pattern is None:
            return self.text[self.offset : self.offset + 1]
        return _compiled(pattern).match(self.text, self.offset)

    def match(self, pattern):
        """The match of `pattern` (a regex or its source) at the offset, moving past it (None: no move)."""
        m = _compiled(pattern).match(self.text, self.offset)
        if m is not None:
            self.offset = m.end()
        return m

    def advance(self, count=1):
        """Move past the next `count` characters and return them."""
        taken = self.text[self.offset : self.offset + count]
        self.offset += len(taken)
        return taken

    def line_column(self, offset=None):
        """1-based ``(line, column)`` of `offset` (default: the cursor's) in the file."""
        offset = self.offset if offset is None else offset
        if self._line_starts is None:
            self._line_starts = [0] + [m.end() for m in re.finditer("\n", self.text)]
        if len(self._line_starts) == 1:  # one line (the usual piece): no search
            return self.first_line, offset + self.first_column
        k = bisect.bisect_right(self._line_starts, offset) - 1
        column = offset - self._line_starts[k] + (self.first_column if k == 0 else 1)
        return self.first_line + k, column

    def exception(self, message, offset=None):
        """The reader's error with `message` at `offset` (default: the cursor's), to raise ``from``."""
        line, column = self.line_column(offset)
        return self.error_class.at(message, path=self.path, line=line, column=column)

    def error(self, message, offset=None):
        """Raise the reader's error class with `message` at `offset` (default: the cursor's)."""
        raise self.exception(message, offset)


def _compiled(pattern):
    """`pattern` compiled (a compiled one as it is: the lexers' inner loops skip ``re``'s cache lookup)."""
    return re.compile(pattern) if isinstance(pattern, str) else pattern
