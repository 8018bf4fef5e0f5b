"""The base errors of symnum: ``except SymnumError`` catches every error the package raises on purpose.

Each subpackage's errors subclass :class:`SymnumError` beside the built-in exception they always were
(``ValueError``, ``LookupError``, …), so existing ``except ValueError`` code keeps working. Bad input —
an equation that is not a polynomial, a malformed theorem, scene or ``expected.toml`` file — is an
:class:`InputError`, which says where when it was read from text.

Examples
--------
>>> from symnum.errors import InputError, SymnumError
>>> err = InputError("unknown command 'circel'", path="thm.gcl", line=3, column=1)
>>> str(err), isinstance(err, SymnumError), isinstance(err, ValueError)
("thm.gcl:3:1: unknown command 'circel'", True, True)
"""

__all__ = ["InputError", "SymnumError"]


class SymnumError(Exception):
    """Base of every error that symnum raises on purpose."""


class InputError(SymnumError, ValueError):
    """Bad input, with where it is when it was read from text (``path``, 1-based ``line`` and ``column``).

    Subclasses that format their own message (the readers of each file format) set the attributes
    themselves; this constructor leaves those it is not given alone.
    """

    path = None
    line = None
    column = None

    def __init__(self, message, path=None, line=None, column=None):
        for name, value in (("path", path), ("line", line), ("column", column)):
            if value is not None:
                setattr(self, name, value)
        self.__dict__.setdefault("reason", message)  # a subclass may have set the bare message
        where = ":".join(str(v) for v in (path, line, column) if v is not None)
        super().__init__(f"{where}: {message}" if where else message)

    @classmethod
    def at(cls, message, path=None, line=None, column=None):
        """This error at a place of a text (what :class:`symnum._text.TextCursor` raises).

        A subclass whose constructor takes other arguments, or whose messages name no column,
        overrides this.
        """
        return cls(message, path=path, line=line, column=column)
