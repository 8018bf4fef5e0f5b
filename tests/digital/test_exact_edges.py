"""The exact integer core of Part II at its edges (Richard 2011, §4.1.1, Notation 1; spec §5).

Division and remainder accept every positive divisor, 1 included, and refuse 0 and negative ones (as ints
and as arrays) with a message that says what is wrong; every rational input form reads to the exact value
(decimal strings without a leading digit, exponents, mpmath numbers with positive and negative binary
exponents), malformed ones are refused naming the argument.
"""

from decimal import Decimal
from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy

from symnum.digital import exact, fdiv, fmod, phi, psi, split
from symnum.digital._exact import positive_int

DIVISOR = "divisor must be a positive integer"


@pytest.mark.parametrize("op", [fdiv, fmod, split])
def test_divisor_one_is_a_divisor(op):
    expected = {fdiv: -7, fmod: 0, split: (-7, 0)}[op]
    assert op(-7, 1) == expected
    ones = np.ones(3, dtype=np.int64)
    out = op(np.array([-7, 0, 5]), ones)
    expected_arrays = {fdiv: [[-7, 0, 5]], fmod: [[0, 0, 0]], split: [[-7, 0, 5], [0, 0, 0]]}[op]
    assert np.array_equal(np.reshape(out, (-1, 3)), expected_arrays)


@pytest.mark.parametrize("op", [fdiv, fmod, split])
@pytest.mark.parametrize("bad", [0, -3])
def test_zero_and_negative_divisors_are_refused(op, bad):
    with pytest.raises(ValueError, match=f"^{DIVISOR}, got {bad}$"):
        op(5, bad)
    with pytest.raises(ValueError, match=f"^{DIVISOR}$"):
        op(np.array([5, 6]), np.array([2, bad]))


def test_floor_not_truncation_on_arrays_with_a_divisor_array():
    a, b = np.array([-25, 25, -1, 0]), np.array([24, 24, 7, 7])
    assert fdiv(a, b).tolist() == [-2, 1, -1, 0]
    assert fmod(a, b).tolist() == [23, 1, 6, 0]
    q, r = split(a, b)
    assert np.array_equal(q * b + r, a) and ((0 <= r) & (r < b)).all()


@pytest.mark.parametrize(
    "text, value",
    [
        (".5", Fraction(1, 2)),
        ("-.25", Fraction(-1, 4)),
        ("+3.", Fraction(3)),
        ("2.5e-3", Fraction(1, 400)),
        ("1E2", Fraction(100)),
        ("  -3 / 7 ", Fraction(-3, 7)),
        ("0.000", Fraction(0)),
    ],
)
def test_every_decimal_and_ratio_form_is_exact(text, value):
    assert exact(text) == value


@pytest.mark.parametrize("text", ["e5", ".", "-", "", "1.2.3", "1/0", "1/-2", "0x10", "1e", "pi"])
def test_malformed_strings_are_refused_naming_the_argument(text):
    with pytest.raises(ValueError, match=r"^radius: "):
        exact(text, "radius")


def test_zero_denominator_is_named():
    with pytest.raises(ValueError, match=r"^R: zero denominator in '3/0'$"):
        exact("3/0", "R")


def test_floats_and_bools_are_refused_naming_the_argument():
    with pytest.raises(TypeError, match=r"^alpha: the float 1\.2 is not exact; pass the string '1\.2' or "):
        exact(1.2, "alpha")
    with pytest.raises(TypeError, match=r"Fraction\(6, 5\)$"):
        exact(np.float64(1.2), "alpha")
    with pytest.raises(TypeError, match=r"^beta: expected a number, got True$"):
        exact(True, "beta")
    with pytest.raises(TypeError, match=r"^value: cannot read \[1\] \(list\) as an exact rational$"):
        exact([1])


def test_every_exact_type_reads_to_its_value():
    assert exact(np.int64(-7)) == -7 and isinstance(exact(np.int64(-7)), Fraction)
    assert exact(Fraction(-3, 7)) == Fraction(-3, 7)
    assert exact(Decimal("-0.125")) == Fraction(-1, 8)
    assert exact(sympy.Integer(5)) == 5 and exact(sympy.Rational(-2, 3)) == Fraction(-2, 3)


@pytest.mark.parametrize(
    "value, fraction",
    [
        (mpmath.mpf(0.375), Fraction(3, 8)),  # negative binary exponent
        (mpmath.mpf(3), Fraction(3)),  # exponent 0
        (mpmath.mpf(12), Fraction(12)),  # 3 · 2²: positive exponent
        (mpmath.mpf(2) ** 70, Fraction(2**70)),
        (mpmath.mpf(-5) / 2**40, Fraction(-5, 2**40)),  # negative: mpmath keeps the sign apart
        (mpmath.mpf(-12), Fraction(-12)),
        (mpmath.mpf(0), Fraction(0)),
    ],
)
def test_mpmath_numbers_are_read_exactly(value, fraction):
    assert exact(value) == fraction


def test_psi_of_a_negative_mpmath_number_floors_below():
    """⌊10 · (−0.25)⌋ = −3 (read as +0.25 before the sign fix, it gave 2)."""
    assert psi(10, mpmath.mpf(-0.25)) == -3 == psi(10, "-0.25")


def test_non_finite_mpmath_numbers_are_refused():
    for bad in (mpmath.inf, mpmath.nan):
        with pytest.raises(ValueError, match="is not finite$"):
            exact(bad)


def test_phi_is_exact_and_names_omega():
    assert phi(24, -25) == Fraction(-25, 24)
    assert phi(np.int64(20), np.int64(16)) == Fraction(4, 5)
    with pytest.raises(ValueError, match=r"^omega must be a positive integer, got 0$"):
        phi(0, 3)
    with pytest.raises(TypeError, match=r"^omega must be a positive integer, got 2\.0$"):
        phi(2.0, 3)


def test_psi_names_its_arguments():
    with pytest.raises(ValueError, match=r"^omega must be a positive integer, got -1$"):
        psi(-1, "1.2")
    with pytest.raises(TypeError, match=r"^x: the float 0\.5 is not exact"):
        psi(10, 0.5)
    with pytest.raises(ValueError, match=r"^x: 'abc' is not a decimal number or a ratio p/q$"):
        psi(10, "abc")


def test_positive_int_refuses_bools_and_non_integers_with_the_name():
    assert positive_int(np.int32(3), "steps") == 3 and type(positive_int(np.int32(3), "steps")) is int
    with pytest.raises(TypeError, match=r"^steps must be a positive integer, got True$"):
        positive_int(True, "steps")
    with pytest.raises(TypeError, match=r"^steps must be a positive integer, got '3'$"):
        positive_int("3", "steps")
    with pytest.raises(ValueError, match=r"^steps must be a positive integer, got 0$"):
        positive_int(0, "steps")


def test_guarded_floor_refuses_values_just_below_an_integer_too():
    """ω x within 10⁻³⁰ below 10³⁰ cannot be floored safely, like 10⁻³⁰ above it (test_digital_core)."""
    with pytest.raises(ValueError, match=r"^psi: omega\*x = .* is too close to an integer to floor safely$"):
        psi(10**30, lambda: 1 - mpmath.mpf(10) ** -60)


def test_guarded_floor_accepts_a_value_clearly_away_from_an_integer():
    """The guard is 10^(−dps/2) = 10⁻²⁰ at the first precision (40 digits): 1 + 10⁻¹⁷ floors to 1."""
    assert psi(1, lambda: 1 + mpmath.mpf(10) ** -17) == 1
    assert psi(1, lambda: 2 - mpmath.mpf(10) ** -17) == 1
