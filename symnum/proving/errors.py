"""The errors of building and proving a statement (each reader's syntax error is beside its reader).

Examples
--------
>>> from symnum.proving import coordinate_model, parse_statement
>>> try:
...     coordinate_model(parse_statement("points A B\\nM = midpoint(A, A)\\nshow collinear(A, B, M)"))
... except DegenerateConstruction as exc:
...     print(exc)
degenerate construction: the points of midpoint M differ fails identically
"""

from symnum.errors import SymnumError

__all__ = ["DegenerateConstruction", "NotSupported"]


class DegenerateConstruction(SymnumError, ValueError):
    """A construction that is impossible for every choice of the free parameters (e.g. ``AB ∩ AB``)."""


class NotSupported(SymnumError, ValueError):
    """A statement a method cannot handle (the reason is the message)."""
