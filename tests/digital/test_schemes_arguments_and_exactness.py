"""The arithmetized schemes of Part II (Richard 2011, Schemes 1–12, (4.5)–(5.20), App. D): every bad
argument is refused naming it, and the schemes stay integer-only and exact far beyond float precision.

Heun's midpoint of (5.4), ``X + A¹ ÷ β``, gives the same pixels as ``X + A¹/β`` (⌊(k + ⌊x⌋)/m⌋ =
⌊(k + x)/m⌋ for integers k, m > 0), so no pixel test can tell them apart at small scales: what does is
that the scheme is integer-only — the states are Python ints, exact at ω = 10²⁴ where a float midpoint
loses the last digits.
"""

from fractions import Fraction

import mpmath
import numpy as np
import pytest

from symnum.digital import schemes
from symnum.digital.schemes import (
    arithmetize,
    circle_batch,
    circle_start,
    ellipse_ratio,
    euler_circle,
    euler_ellipse_states,
    euler_scheme,
    heun_circle_states,
    heun_increments,
    heun_scheme,
    heun_step,
)

CIRCLE = lambda t, z: (-z[1], z[0])  # noqa: E731  f(t, (x, y)) = (−y, x): Schemes 7–12 give the circle


def _heun_reference(X, Y, beta):
    """(5.4) with exact rationals: A = (−Y, X), B = Z + A ÷ β, C = (−B², B¹), F = (A + C) ÷ 2β."""
    floor = lambda q: q.numerator // q.denominator  # noqa: E731
    a1, a2 = -Y, X
    b1, b2 = X + floor(Fraction(a1, beta)), Y + floor(Fraction(a2, beta))
    return floor(Fraction(a1 - b2, 2 * beta)), floor(Fraction(a2 + b1, 2 * beta))


@pytest.mark.parametrize("X, Y, beta", [(0, 10**24, 10**12 + 1), (3 * 10**23 + 7, -(10**24) + 1, 999_983)])
def test_heun_step_is_exact_beyond_float_precision(X, Y, beta):
    f = heun_increments(X, Y, beta)
    assert f == _heun_reference(X, Y, beta)
    assert all(type(v) is int for v in f)
    assert heun_step(X, Y, beta) == (X + f[0], Y + f[1])


def test_heun_circle_at_a_huge_scale_is_the_exact_recurrence_at_every_scale():
    """ω = 10²⁴: the ω-scale states are Python ints equal to (5.4) in exact rationals, and the α- and
    β-scale states (Schemes 5, 6) are their decompositions X = X̃ d + X̂."""
    alpha = beta = 10**12
    rows = heun_circle_states(1, alpha, beta, 3, "omega")
    assert rows.dtype == object and all(type(v) is int for v in rows.ravel())
    state = (0, 10**24)
    for row in rows[1:]:
        f = _heun_reference(*state, beta)
        state = (state[0] + f[0], state[1] + f[1])
        assert tuple(row) == state
    for scale, d in (("alpha", beta), ("beta", alpha)):
        split = heun_circle_states(1, alpha, beta, 3, scale).astype(object)  # no int64 overflow here
        assert np.array_equal(split[:, :2] * d + split[:, 2:], rows)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: circle_start(1, 0, 10), r"^alpha must be a positive integer \(alpha >= 1\), got 0$"),
        (lambda: circle_start(1, 10, -2), r"^beta must be a positive integer \(beta >= 1\), got -2$"),
        (lambda: circle_start(0, 10, 10), r"^R must be positive \(Richard 2011, §4\.1\.3\), got 0$"),
        (lambda: circle_start("-1/2", 10, 10), r"^R must be positive .*got '-1/2'$"),
        (lambda: euler_circle(1, 2, 10, -1), r"^steps must be a non-negative integer, got -1$"),
        (lambda: euler_circle(1, 2, 10, 3, scale="gamma"), r"^scale must be one of \('omega', "),
        (lambda: ellipse_ratio("-1", 2), r"^the semi-axes a and b must be positive$"),
        (lambda: ellipse_ratio(0, 2), r"^the semi-axes a and b must be positive$"),
        (lambda: euler_ellipse_states(4, 2, 0, 7, 3), r"^alpha must be a positive integer \(alpha >= 1\)"),
        (lambda: euler_ellipse_states(4, 2, 2, 0, 3), r"^beta must be a positive integer \(beta >= 1\)"),
        (lambda: euler_ellipse_states(4, 2, 2, 7, 3, "x"), r"^scale must be one of"),
        (lambda: euler_scheme(arithmetize(CIRCLE, 20), 0, (0, 1), 0, 10, 2), r"^alpha must be a positive"),
        (lambda: heun_scheme(arithmetize(CIRCLE, 20), 0, (0, 1), 2, -3, 2), r"^beta must be a positive"),
        (lambda: arithmetize(CIRCLE, 0), r"^omega must be a positive integer, got 0$"),
        (lambda: arithmetize(CIRCLE, 20, backend="numpy"), r"^backend must be 'exact' or 'mpmath', got 'n"),
        (lambda: circle_batch([1], 20, 20, 2, scheme="rk4"), r"^scheme must be 'euler' or 'heun', got 'rk4'"),
    ],
)
def test_bad_arguments_are_refused_naming_them(call, message):
    with pytest.raises(ValueError, match=message):
        call()


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: circle_start(1.5, 10, 10), r"^R: the float 1\.5 is not exact"),
        (lambda: ellipse_ratio(4.0, 2), r"^a: the float 4\.0 is not exact"),
        (lambda: ellipse_ratio(4, 0.5), r"^b: the float 0\.5 is not exact"),
        (lambda: euler_ellipse_states(4, 2, 2.0, 7, 3), r"^alpha must be a positive integer, got 2\.0$"),
        (lambda: euler_ellipse_states(4, 2, 2, 7.0, 3), r"^beta must be a positive integer, got 7\.0$"),
        (lambda: euler_scheme(arithmetize(CIRCLE, 20), 0, (0, 1), 2.0, 10, 2), r"^alpha must be a positive"),
        (lambda: euler_scheme(arithmetize(CIRCLE, 20), 0, (0, 1), 2, True, 2), r"^beta must be a positive"),
        (lambda: arithmetize(lambda t, z: (0.5,), 20)(0, (1,)), r"^f\(t, z\): the float 0\.5 is not exact"),
    ],
)
def test_inexact_arguments_are_refused_naming_them(call, message):
    with pytest.raises(TypeError, match=message):
        call()


@pytest.mark.parametrize("steps", [True, 2.0, "2"])
def test_steps_must_be_an_integer(steps):
    with pytest.raises(ValueError, match=r"^steps must be a non-negative integer"):
        euler_circle(1, 2, 10, steps)


def test_zero_steps_is_the_start():
    assert euler_circle(1, 2, 10, 0, scale="omega").tolist() == [[0, 20]]
    assert heun_circle_states(1, 2, 10, 0, scale="alpha").tolist() == [[0, 2, 0, 0]]


def test_ellipse_start_is_floor_of_omega_b_for_a_rational_b():
    """E(0, a', b') starts at (0, ⌊ω b'⌋): b' = 5/3, ω = 2·7 gives ⌊70/3⌋ = 23."""
    rows = euler_ellipse_states("4", "5/3", 2, 7, 0, scale="omega")
    assert rows.tolist() == [[0, 23]]
    assert ellipse_ratio("4", "5/3") == (12, 5)


def test_arithmetize_reads_T_and_Z_over_omega():
    """F(T, Z) = ⌊ω f(T/ω, Z/ω)⌋ (Def. 12): with f(t, z) = (t + z₀, z₀ z₁) at ω = 10."""
    F = arithmetize(lambda t, z: (t + z[0], z[0] * z[1]), 10)
    assert F(3, (5, -7)) == (8, -4)  # ⌊10 (0.3 + 0.5)⌋, ⌊10 · 0.5 · (−0.7)⌋ = ⌊−3.5⌋
    G = arithmetize(lambda t, z: (t + z[0], z[0] * z[1]), 10, backend="mpmath")
    assert G(3, (5, -7)) == (8, -4)


def test_arithmetize_mpmath_evaluates_at_z_over_omega():
    G = arithmetize(lambda t, z: (mpmath.exp(z[0]), mpmath.mpf(t) - z[0]), 1000, backend="mpmath")
    assert G(500, (1000,)) == (2718, -500)


@pytest.mark.parametrize("scale", ["alpha", "beta"])
def test_general_heun_scheme_equals_scheme_4_on_the_circle(scale):
    """Schemes 10–12 with f = (−y, x) are Schemes 4–6: same pixels, same remainders."""
    F = arithmetize(CIRCLE, 6 * 9)
    rows = heun_scheme(F, 0, (0, 1), 6, 9, 12, scale)
    circle = heun_circle_states(1, 6, 9, 12, scale)
    assert np.array_equal(rows[:, 1:3], circle[:, :2])
    assert np.array_equal(rows[:, 4:6], circle[:, 2:])
    # T advances by α at scale ω: T̃·d + T̂ = n α
    d = 9 if scale == "alpha" else 6
    assert (rows[:, 0] * d + rows[:, 3]).tolist() == [6 * n for n in range(13)]


def test_scales_are_the_thesis_three():
    assert schemes.SCALES == ("omega", "alpha", "beta")


@pytest.mark.parametrize("scale, d", [("alpha", 9), ("beta", 6)])
@pytest.mark.parametrize("scheme", [euler_scheme, heun_scheme])
def test_split_schemes_of_a_time_dependent_ode_are_the_omega_scheme_split(scale, d, scheme):
    """Schemes 8, 9, 11, 12 against 7, 10 for z' = 1 − t z (non-autonomous: F reads T as well as Z)."""
    F = arithmetize(lambda t, z: (1 - t * z[0],), 6 * 9)
    omega = scheme(F, "1/3", ("1/2",), 6, 9, 15, "omega")
    split = scheme(F, "1/3", ("1/2",), 6, 9, 15, scale)
    assert np.array_equal(split[:, :2] * d + split[:, 2:], omega)
