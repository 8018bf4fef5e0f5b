"""When `newton_polish` stops. In doubles: once every root's step is ≤ 1e-15 (1 + |ζ|) (the `xtol` of
:func:`symnum.polys.newton.newton`), so roots already converged cost one Jacobian, not `iterations`. In
mpmath at d digits: after the first step below 10^(5-d), strictly; the step sizes returned are those of the
last step taken (at d = 5 the bound is exactly 1, so a step of exactly 1 is followed by another one)."""

import numpy as np
import sympy as sp

from symnum.polys import _core, newton_polish
from symnum.polys.evaluate import PolyEval

X, Y = sp.symbols("x y")


class _Counting(PolyEval):
    """PolyEval that counts its Jacobian evaluations (one per Newton step)."""

    jacobians = 0

    def jacobian(self, x):
        self.jacobians += 1
        return super().jacobian(x)


def test_converged_roots_stop_the_iterations():
    ev = _Counting(_core.terms([X**2 - 4, X * Y - 6], [X, Y]), 2)
    exact = np.array([[2.0, 3.0], [-2.0, -3.0]])  # the roots, exactly: the first step is 0
    roots, step = newton_polish(ev, exact, iterations=8)
    np.testing.assert_array_equal(roots, exact)
    assert np.all(step == 0) and ev.jacobians == 1


def test_roots_stop_once_their_steps_are_below_xtol():
    ev = _Counting(_core.terms([X**2 - 2, Y - X], [X, Y]), 2)
    start = np.sqrt(2) * np.array([[1, 1], [-1, -1]]) + 1e-6  # quadratic convergence: 1e-12, 1e-24
    roots, step = newton_polish(ev, start, iterations=8)
    np.testing.assert_allclose(roots, np.sqrt(2) * np.array([[1, 1], [-1, -1]]), rtol=1e-15)
    assert np.all(step <= 1e-15 * (1 + np.linalg.norm(roots, axis=1)))
    assert ev.jacobians < 8


def test_mpmath_stops_after_the_first_step_strictly_below_the_bound():
    ev = _Counting(_core.terms([X], [X]), 1)  # linear: one step reaches the root 0 exactly
    for start, steps, last in ((1.0, 2, 0.0), (0.5, 1, 0.5), (2.0, 2, 0.0)):
        ev.jacobians = 0
        roots, step = newton_polish(ev, np.array([[start]]), dps=5)  # bound 10^0 = 1
        assert complex(roots[0, 0]) == 0
        assert (ev.jacobians, float(step[0])) == (steps, last), start
