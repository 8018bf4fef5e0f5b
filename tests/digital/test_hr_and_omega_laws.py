"""The Harthong–Reeb line HR_ω and Ω-integers (Richard 2011, §4.1.1, §4.2, Def. 13–15): the operations
are the thesis's integer formulas (results stay integers, the floors are floors), the external equality
and order are the printed inequalities with their boundary cases, and misuse is refused with a message.
"""

from fractions import Fraction

import numpy as np
import pytest

from symnum.digital import HRNumber, OmegaInteger

W = 1000


def hr(x, omega=W):
    return HRNumber.from_real(x, omega)


def test_operations_are_the_integer_formulas_of_def_15():
    x, y = HRNumber(1501, W), HRNumber(-667, W)  # 1.501 and −0.667
    assert (x * y).value == (1501 * -667) // W == -1002
    assert (x / y).value == (1501 * W) // -667 == -2251
    assert x.inverse().value == W**2 // 1501 == 666
    assert HRNumber(-3, W).inverse().value == W**2 // -3 == -333334  # floor, not truncation
    for r in (x * y, x / y, x.inverse(), (x + y), (x - y), -x):
        assert type(r.value) is int and r.omega == W


def test_huge_units_stay_exact():
    """ω = 10³⁰: a float division would lose the last digits of x ×_ω y, x /_ω y and ω² ÷ x."""
    w = 10**30
    x, y = HRNumber(3 * w + 7, w), HRNumber(2 * w - 1, w)
    assert (x * y).value == ((3 * w + 7) * (2 * w - 1)) // w
    assert (x / y).value == ((3 * w + 7) * w) // (2 * w - 1)
    assert x.inverse().value == w**2 // (3 * w + 7)
    assert x.rescale(10**10).value == (3 * w + 7) // 10**10
    assert x.rescale(10**10).omega == 10**20


def test_one_is_a_valid_value_and_divisor():
    one = HRNumber(1, W)  # the real 1/ω, not 0
    assert one.inverse().value == W**2
    assert (HRNumber(5, W) / one).value == 5 * W
    assert HRNumber.one(W).inverse() == HRNumber.one(W)


def test_division_by_zero_is_refused_with_its_message():
    with pytest.raises(ZeroDivisionError, match=r"^division by 0 in HR_omega$"):
        HRNumber(5, W) / HRNumber(0, W)
    with pytest.raises(ZeroDivisionError, match=r"^0 has no inverse in HR_omega$"):
        HRNumber(0, W).inverse()


def test_mixing_units_or_types_is_refused():
    with pytest.raises(ValueError, match=r"^different units: 1000 and 10$"):
        HRNumber(1, W) + HRNumber(1, 10)
    with pytest.raises(TypeError, match=r"^HRNumber operations need another HRNumber, got int$"):
        HRNumber(1, W) * 3
    with pytest.raises(ValueError, match=r"^omega must be a positive integer, got 0$"):
        HRNumber(1, 0)
    with pytest.raises(ValueError, match=r"^3 does not divide omega = 1000$"):
        HRNumber(1, W).rescale(3)


def test_value_is_stored_as_an_int():
    x = HRNumber(np.int64(5), np.int64(W))  # NumPy integers (from a batch) become Python ints
    assert x.value == 5 and type(x.value) is int
    assert float(HRNumber(1500, W)) == 1.5 and HRNumber(1500, W).to_fraction() == Fraction(3, 2)


def test_external_equality_and_order_at_their_boundaries():
    """x =_ω y iff p|x − y| ≤ ω; x >_ω y iff p(x − y) ≥ ω (the equality cases included)."""
    x = HRNumber(100, W)
    assert x.eq(HRNumber(110, W), p=100)  # 100 · 10 = ω: equal
    assert not x.eq(HRNumber(111, W), p=100)
    assert HRNumber(110, W).gt(x, p=100)  # 100 · 10 = ω: greater
    assert not HRNumber(109, W).gt(x, p=100)
    assert not x.gt(HRNumber(110, W), p=100)  # the difference has a sign
    assert HRNumber(-100, W).gt(HRNumber(-110, W), p=100)


def test_omega_integer_terms_and_messages():
    with pytest.raises(TypeError, match=r"^an Omega-integer term must be an int or a callable$"):
        OmegaInteger(True)
    with pytest.raises(TypeError, match=r"^an Omega-integer term must be an int or a callable, got 1\.5$"):
        OmegaInteger(1.5)
    with pytest.raises(TypeError, match=r"^level 2 of an Omega-integer is 1\.0, not an int$"):
        OmegaInteger(lambda m: m / 2)[2]
    assert OmegaInteger(7).constant == 7 and repr(OmegaInteger(7)) == "OmegaInteger(7)"
    assert OmegaInteger(lambda m: m).constant is None


def test_omega_psi_is_floor_at_every_level_and_names_x():
    n = OmegaInteger.identity()
    a = OmegaInteger.psi(10 * n, "-0.25")
    assert a.levels([1, 2, 3]) == [-3, -5, -8]
    with pytest.raises(TypeError, match=r"^x: the float 0\.25 is not exact"):
        OmegaInteger.psi(n, 0.25)


def test_omega_negation_and_order_from_some_rank_on():
    n = OmegaInteger.identity()
    assert (-n).levels([1, 2, 3]) == [-1, -2, -3]
    assert (n - n).equals(0)
    assert (n + 1).gt(n) and not n.gt(n) and n.ge(n)
    # equal on the tail only: equals looks at the last `tail` levels of the window
    late = OmegaInteger(lambda m: 0 if m < 30 else m)
    assert late.equals(n, window=range(1, 33), tail=3)
    assert not late.equals(n, window=range(1, 33), tail=None)
    assert not late.equals(n, window=range(1, 33), tail=4)


def test_omega_integer_repr_shows_its_first_five_levels():
    assert repr(OmegaInteger.identity() * 3) == "OmegaInteger((3, 6, 9, 12, 15, ...))"
