"""The split of multivector and brackets (issue 18, item 2): the documented names keep their paths."""

from symnum import algebra
from symnum.algebra import (
    algebras,
    bracket_eval,
    bracket_parse,
    bracket_points,
    bracket_ring,
    brackets,
    multivector,
)


def test_algebra_and_multivector_have_their_own_modules():
    assert algebra.Algebra is algebras.Algebra and algebra.Multivector is multivector.Multivector
    assert algebras.Algebra.__module__ == "symnum.algebra.algebras"


def test_brackets_is_the_public_door_of_the_bracket_modules():
    homes = (bracket_ring, bracket_eval, bracket_points)
    for name in brackets.__all__:
        obj = getattr(brackets, name)
        assert name == "parse" or any(vars(m).get(name) is obj for m in homes), name
    assert brackets.parse("[abc]") == brackets.bracket("abc") == bracket_parse.parse_polynomial("[abc]")
    assert algebra.parse_brackets is brackets.parse and algebra.BracketKernel is bracket_eval.BracketKernel


def test_every_name_of_the_subpackage_resolves():
    for name in algebra.__all__:
        assert getattr(algebra, name) is not None, name
