"""Alg. 4 (Bondyfalat 2000, §1.3): the substitution x = scale·X of `inverse_power` is a change of
coordinates (the root found is the same, given back in x), real data stay real, and the GMRES solver's
iteration counter counts GMRES's iterations."""

import importlib

import numpy as np
import pytest
import scipy.sparse as sps
import sympy as sp

from symnum import polys

iterative = importlib.import_module("symnum.polys.iterative")

X, Y = sp.symbols("x y")
SYSTEM = [X**2 - 4, Y**2 - 9]  # roots (±2, ±3)
FORM = X + Y / 10  # its values 2.3, 1.7, -1.7, -2.3 at the roots: distinct


@pytest.mark.parametrize("scale", [None, 0.5, 4.0])
@pytest.mark.parametrize("shift", [2.2, -1.5])
def test_scaled_inverse_power_finds_the_root_closest_to_the_shift(scale, shift):
    res = polys.inverse_power(SYSTEM, [X, Y], shift=shift, form=FORM, rng=0, tol=1e-12, scale=scale)
    roots = [(sx * 2, sy * 3) for sx in (1, -1) for sy in (1, -1)]
    expected = min(roots, key=lambda r: abs(FORM.subs({X: r[0], Y: r[1]}) - shift))  # Prop. 7
    assert res.converged
    np.testing.assert_allclose(res.root, expected, rtol=1e-9)
    # a real system, form and shift: Alg. 4 runs in real arithmetic (SuperLU is much faster there)
    assert np.isrealobj(res.vector) and np.isrealobj(res.root)


def test_scaled_polynomials_are_normalised_to_largest_coefficient_one():
    # scale 10: x^2 + 3 x y - 4 -> 100 X^2 + 300 X Y - 4, divided by its largest |coefficient| 300
    g = sp.expand((X**2 + 3 * X * Y - 4).subs({X: 10 * X, Y: 10 * Y}, simultaneous=True))
    f = iterative._normalise(g, [X, Y])
    assert max(abs(c) for c in sp.Poly(f, X, Y).coeffs()) == 1
    assert sp.expand(300 * f - g) == 0


def test_the_gmres_counter_counts_gmres_iterations(monkeypatch):
    rng = np.random.default_rng(0)
    a = sps.csc_matrix(np.eye(30) * 4 + sps.random(30, 30, density=0.2, random_state=1).toarray())
    solver = iterative._Solver(a, "gmres")
    assert solver.gmres_iterations == 0  # none run yet
    calls = []
    real_gmres = iterative.spla.gmres

    def counting_gmres(*args, callback, **kwargs):
        def cb(r):
            calls.append(r)
            callback(r)

        return real_gmres(*args, callback=cb, **kwargs)

    monkeypatch.setattr(iterative.spla, "gmres", counting_gmres)
    for _ in range(3):
        b = rng.standard_normal(30)
        np.testing.assert_allclose(a @ solver(b), b, atol=1e-9)
    assert solver.gmres_iterations == len(calls) > 0
