""":class:`UnknownVariableError` is a ``KeyError`` (a lookup that failed) whose text is its message, as the
other errors' is, not KeyError's quoted repr of it: the message names the symbol and the ring."""

import pytest
import sympy as sp

from symnum.errors import SymnumError
from symnum.polys.errors import UnknownVariableError
from symnum.polys.ring import PolyRing


def test_the_text_is_the_message():
    err = UnknownVariableError("w is not a variable")
    assert isinstance(err, KeyError) and isinstance(err, SymnumError)
    assert str(err) == "w is not a variable"
    assert str(KeyError("w is not a variable")) == "'w is not a variable'"  # what the override avoids


def test_the_ring_names_the_symbol():
    ring = PolyRing(["x", "y"], "QQ")
    with pytest.raises(UnknownVariableError) as info:
        ring.index(sp.Symbol("w"))
    assert str(info.value) == f"w is not a variable of {ring!r}"
    qu = PolyRing(["x"], params=["u"])
    with pytest.raises(UnknownVariableError) as info:
        qu.index(sp.Symbol("u"))
    assert str(info.value) == f"u is a parameter of {qu!r}, not a variable"
