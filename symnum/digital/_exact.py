"""Exact integer core: floor division, non-negative remainder, ψ_ω and φ_ω (Richard 2011, §4.1.1).

Every division of Part II is ``A ÷ B = ⌊A/B⌋`` (Notation 1) and every remainder lies in ``{0, …, B−1}``.
Python's ``//`` and ``%`` on ints (and NumPy's on integer arrays) are exactly these for ``B > 0``; C-style
truncation would give other pixels for negative coordinates, so nothing here ever truncates.
"""

import math
import re
from decimal import Decimal
from fractions import Fraction
from numbers import Integral

import numpy as np

_DECIMAL = re.compile(r"^\s*([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?\s*$")
_RATIO = re.compile(r"^\s*([+-]?\d+)\s*/\s*(\d+)\s*$")


def fdiv(a, b):
    """Floor division ``a ÷ b = ⌊a/b⌋`` for a positive divisor (Richard 2011, Notation 1).

    Works on ints and on NumPy integer arrays (both floor; never truncation).

    Examples
    --------
    >>> fdiv(-25, 24), fdiv(25, 24)
    (-2, 1)
    """
    _check_divisor(b)
    return a // b


def fmod(a, b):
    """Remainder of the Euclidean division, in ``{0, …, b−1}`` for ``b > 0`` (Notation 1).

    Examples
    --------
    >>> fmod(-25, 24)
    23
    """
    _check_divisor(b)
    return a % b


def split(x, d):
    """Change of scale by ``d``: ``x = x̃·d + x̂`` with ``x̃ = x ÷ d`` and ``x̂ = x mod d`` (§4.1.2).

    Examples
    --------
    >>> split(-25, 24)
    (-2, 23)
    """
    _check_divisor(d)
    return x // d, x % d


def _check_divisor(b):
    if isinstance(b, np.ndarray):
        if np.any(b <= 0):
            raise ValueError("divisor must be a positive integer")
    elif not b > 0:
        raise ValueError(f"divisor must be a positive integer, got {b!r}")


def exact(x, name="value"):
    """Turn `x` into an exact :class:`~fractions.Fraction` without any rounding.

    Accepts ints, Fractions, :class:`decimal.Decimal`, sympy Rationals, mpmath ``mpf`` (dyadic, hence exact)
    and strings ``"1.2"``, ``"-3/7"``, ``"2.5e-3"`` parsed by our own grammar (never ``eval``).
    Floats are refused: ``1.2`` is the binary number 5404319552844595/4503599627370496, and
    ``⌊400·1.2⌋`` would silently become 479 (spec §5).

    Examples
    --------
    >>> exact("1.2"), exact("-3/7"), exact(2)
    (Fraction(6, 5), Fraction(-3, 7), Fraction(2, 1))
    >>> exact(1.2)
    Traceback (most recent call last):
    ...
    TypeError: value: the float 1.2 is not exact; pass the string '1.2' or Fraction(6, 5)
    """
    if isinstance(x, bool):
        raise TypeError(f"{name}: expected a number, got {x!r}")
    if isinstance(x, (Integral, np.integer)):
        return Fraction(int(x))
    if isinstance(x, Fraction):
        return x
    if isinstance(x, Decimal):
        return Fraction(x)
    if isinstance(x, (float, np.floating)):
        hint = Fraction(str(float(x))).limit_denominator(10**12)
        raise TypeError(
            f"{name}: the float {x!r} is not exact; pass the string '{x!r}' or Fraction"
            f"({hint.numerator}, {hint.denominator})"
        )
    if isinstance(x, str):
        return _parse(x, name)
    if getattr(x, "is_Rational", False):  # sympy Integer / Rational, read from p and q
        return Fraction(int(x.p), int(x.q))
    mpf = _mpf_fraction(x)
    if mpf is not None:
        return mpf
    raise TypeError(f"{name}: cannot read {x!r} ({type(x).__name__}) as an exact rational")


def _parse(text, name):
    ratio = _RATIO.match(text)
    if ratio:
        den = int(ratio.group(2))
        if den == 0:
            raise ValueError(f"{name}: zero denominator in {text!r}")
        return Fraction(int(ratio.group(1)), den)
    m = _DECIMAL.match(text)
    if not m or not (m.group(2) or m.group(3)):
        raise ValueError(f"{name}: {text!r} is not a decimal number or a ratio p/q")
    sign, whole, frac, expo = m.group(1), m.group(2) or "0", m.group(3) or "", m.group(4) or "0"
    value = Fraction(int(whole + frac), 10 ** len(frac)) * Fraction(10) ** int(expo)
    return -value if sign == "-" else value


def _mpf_fraction(x):
    try:
        import mpmath
    except ImportError:  # pragma: no cover - mpmath is a dependency
        return None
    if isinstance(x, mpmath.mpf):
        if not mpmath.isfinite(x):
            raise ValueError(f"{x!r} is not finite")
        # mpf.man is the unsigned mantissa: the sign is separate
        man, exp = (-1 if x < 0 else 1) * int(x.man), int(x.exp)
        return Fraction(man * 2**exp) if exp >= 0 else Fraction(man, 2**-exp)
    return None


def psi(omega, x):
    """ψ_ω(x) = ⌊ωx⌋, computed exactly (Richard 2011, (4.2)).

    Parameters
    ----------
    omega : int
        The scale (a positive integer).
    x : int, Fraction, str, Decimal, sympy Rational, mpmath number or mpmath constant
        Exact rationals are floored exactly. An mpmath constant or callable (``mpmath.pi``,
        ``lambda: mpmath.sqrt(2)``) is evaluated with a guarded floor: the result must be the same at two
        precisions and stay away from an integer, else :class:`ValueError`.

    Examples
    --------
    >>> psi(400, "1.2"), psi(20, "-0.8"), psi(10**6, "3.14")
    (480, -16, 3140000)
    >>> import mpmath
    >>> psi(10**6, mpmath.pi)
    3141592
    """
    omega = _positive_int(omega, "omega")
    if callable(x) or _is_mp_constant(x):
        return _guarded_floor(omega, x)
    return math.floor(omega * exact(x, "x"))


def phi(omega, big_x):
    """φ_ω(X) = X/ω as an exact Fraction (Richard 2011, (4.1)).

    Examples
    --------
    >>> phi(20, 16)
    Fraction(4, 5)
    """
    return Fraction(int(big_x), _positive_int(omega, "omega"))


def _positive_int(value, name):
    if isinstance(value, bool) or not isinstance(value, (Integral, np.integer)):
        raise TypeError(f"{name} must be a positive integer, got {value!r}")
    if value <= 0:
        raise ValueError(f"{name} must be a positive integer, got {value!r}")
    return int(value)


def _is_mp_constant(x):
    import mpmath

    return isinstance(x, type(mpmath.pi))  # mpmath's lazily evaluated constants (pi, e, ...)


def _guarded_floor(omega, x, digits=(40, 80)):
    """⌊ωx⌋ for an mpmath constant or callable: equal at two precisions and certified.

    A value that comes out as the same exact integer at both precisions (cos 0 = 1) is accepted; one
    merely close to an integer (within 10^(−dps/2)) cannot be floored safely and raises.
    """
    import mpmath

    results, exact_hits = [], 0
    for dps in digits:
        with mpmath.workdps(dps + len(str(omega))):
            value = mpmath.mpf(omega) * (x() if callable(x) and not _is_mp_constant(x) else +x)
            floor = int(mpmath.floor(value))
            gap = min(value - floor, floor + 1 - value)
            if value == floor:
                exact_hits += 1
            elif gap < mpmath.mpf(10) ** (-dps // 2):
                raise ValueError(f"psi: omega*x = {value} is too close to an integer to floor safely")
            results.append(floor)
    if len(set(results)) != 1 or exact_hits not in (0, len(digits)):
        raise ValueError("psi: the floor changed with the precision")
    return results[0]


def positive_int(value, name):
    """Validate a positive integer parameter (α, β, ω, steps) with a clear error."""
    return _positive_int(value, name)
