"""The real-valued references and error measures of Part II (Richard 2011, §4.1.4, §5.1.3): the exact
circle and ellipse (4.3), (5.16), the real Euler (4.4) and Heun (5.2)–(5.3) iterates, the traces (4.13),
the bound (4.21) and the fitted order (Def. 17), checked against their formulas in exact arithmetic and
at a radius that is not an integer (where a numerator/denominator slip shows)."""

import math
from fractions import Fraction

import mpmath
import numpy as np
import pytest

from symnum.digital import analysis, sweep


@pytest.mark.parametrize("backend", ["float", "mpmath"])
def test_exact_circle_and_ellipse_at_a_rational_radius(backend):
    t = [0, 1]
    circle = analysis.exact_circle("4/5", t, backend)
    assert np.allclose(np.array(circle, dtype=float), [[0, 0.8], [-0.8 * math.sin(1), 0.8 * math.cos(1)]])
    ellipse = analysis.exact_ellipse("3/2", "2/3", t, backend)
    assert np.allclose(
        np.array(ellipse, dtype=float), [[0, 2 / 3], [-1.5 * math.sin(1), 2 / 3 * math.cos(1)]]
    )


def test_reference_arguments_are_named():
    with pytest.raises(TypeError, match=r"^b: the float 0\.5 is not exact"):
        analysis.exact_ellipse(2, 0.5, [0.0])
    with pytest.raises(TypeError, match=r"^R: the float 1\.0 is not exact"):
        analysis.real_circle(1.0, 10, 1)
    with pytest.raises(TypeError, match=r"^R: the float 2\.0 is not exact"):
        analysis.error_bound(2.0, 20, 30)
    with pytest.raises(ValueError, match=r"^beta must be a positive integer, got 0$"):
        analysis.real_circle(1, 0, 1)
    with pytest.raises(ValueError, match=r"^scheme must be 'euler' or 'heun', got 'rk4'$"):
        analysis.real_circle(1, 10, 1, "rk4")
    with pytest.raises(ValueError, match=r"^backend must be 'float' or 'mpmath', got 'gmpy'$"):
        analysis.exact_circle(1, [0.0], "gmpy")


def _real_iterates(R, beta, steps, scheme):
    """(4.4) and (5.2)–(5.3) in exact rationals."""
    h = Fraction(1, beta)
    x, y = Fraction(0), Fraction(R)
    rows = [(x, y)]
    for _ in range(steps):
        if scheme == "euler":
            x, y = x - h * y, y + h * x
        else:
            bx, by = x - h * y, y + h * x
            x, y = x + h / 2 * (-y - by), y + h / 2 * (x + bx)
        rows.append((x, y))
    return np.array(rows, dtype=float)


@pytest.mark.parametrize("scheme", ["euler", "heun"])
@pytest.mark.parametrize("backend", ["float", "mpmath"])
def test_real_iterates_are_4_4_and_5_2_from_a_rational_radius(scheme, backend):
    rows = analysis.real_circle("4/5", 7, 5, scheme, backend)
    assert rows.dtype == (float if backend == "float" else object)
    assert np.allclose(np.array(rows, dtype=float), _real_iterates(Fraction(4, 5), 7, 5, scheme), rtol=1e-14)


def test_trace_divides_by_omega_exactly_or_in_floats():
    pts = [[-25, 48], [3, -7]]
    assert analysis.trace(pts, 24, exact_values=True).tolist() == [
        [Fraction(-25, 24), Fraction(2)],
        [Fraction(1, 8), Fraction(-7, 24)],
    ]
    assert np.allclose(analysis.trace(pts, 24), np.array(pts) / 24)
    big = np.array([[10**30, -(10**30)]], dtype=object)  # object ints from a huge scale
    assert analysis.trace(big, 10**30).tolist() == [[1.0, -1.0]]


@pytest.mark.parametrize("scheme", ["euler", "heun"])
def test_circle_error_float_and_mpmath_agree_and_match_a_direct_computation(scheme):
    R, alpha, beta = "4/5", 10, 12
    steps = 20
    err = analysis.circle_error(R, alpha, beta, scheme, steps)
    with mpmath.workdps(30):
        err_mp = analysis.circle_error(R, alpha, beta, scheme, steps, backend="mpmath")
    assert float(err_mp) == pytest.approx(err, rel=1e-9)
    run = analysis.euler_circle if scheme == "euler" else analysis.heun_circle
    pts = run(R, alpha, beta, steps, scale="omega") / (alpha * beta)
    ts = np.arange(steps + 1) / beta
    direct = np.abs(pts - np.stack([-0.8 * np.sin(ts), 0.8 * np.cos(ts)], -1)).max()
    assert err == pytest.approx(direct, rel=1e-12)


def test_error_bound_is_4_21():
    e = math.exp(2 * math.pi)
    assert analysis.error_bound("1/2", 20, 30) == pytest.approx(
        e / 600 + 2 * (e - 1) / 20 + 0.5 * (e - 1) / 30
    )


def test_fit_order_recovers_the_slope_and_needs_two_points():
    betas = np.array([10, 20, 40, 80])
    assert analysis.fit_order(betas, 3.0 / betas**1.5) == pytest.approx(1.5)
    assert math.isnan(analysis.fit_order([10], [0.1]))


def test_order_study_ties_alpha_to_beta_and_scales_by_the_expected_order():
    study = analysis.order_study("heun", [5, 10], 2)
    assert study["alpha"] == [25, 100] and study["beta"] == [5, 10]
    assert study["error"] == [analysis.circle_error(1, a, b, "heun") for a, b in ((25, 5), (100, 10))]
    assert study["scaled"] == [b**2 * e for b, e in zip((5, 10), study["error"], strict=True)]  # order 2
    euler = analysis.order_study("euler", [5, 10], 1)
    assert euler["scaled"] == [b * e for b, e in zip((5, 10), euler["error"], strict=True)]


def test_sweep_task_splits_the_radii_and_defaults_to_the_automatic_method():
    """A task of the exhaustive sweep (App. E): the radii split in two parts count as the whole, and the
    default method is the automatic choice (events where they pay, steps elsewhere)."""
    whole = sweep.sweep_task("heun", 3, 30)
    explicit = sweep.sweep_task("heun", 3, 30, method="auto")
    parts = [sweep.sweep_task("heun", 3, 30, part=p, parts=2) for p in (0, 1)]
    timing = {"cpu_seconds", "seconds"}
    assert {k: v for k, v in whole.items() if k not in timing} == {
        k: v for k, v in explicit.items() if k not in timing
    }
    for key in ("radii", "pixel_steps", "broken", "open", "violations", "covered"):
        assert whole[key] == parts[0][key] + parts[1][key]
    assert whole["radii"] == 30
    steps = sweep.run_scale("heun", 3, [1])["steps"]  # one turn, ⌊2πβ⌋ + 1 steps at β = 8
    assert steps == analysis.one_turn(8) + 1 and whole["pixel_steps"] == 30 * steps
    assert sweep.sweep_task("heun", 3, 0) == {"radii": 0}


def test_run_scale_refuses_an_unknown_method_and_reports_nothing_for_a_masked_radius():
    with pytest.raises(ValueError, match=r"^method must be 'auto', 'steps' or 'events', got 'fast'$"):
        sweep.run_scale("euler", 3, [5], method="fast")
    bad = sweep.run_scale("euler", 5, [0, 20])
    assert bad["mask"].tolist() == [False, True]
    assert (bad["breaks"][0], bad["first_break"][0], bad["violations"][0]) == (0, -1, 0)
