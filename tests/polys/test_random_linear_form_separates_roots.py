"""A random f_0 separates the roots: two roots share the value f_0(ζ) only on a hyperplane of coefficients
(Bondyfalat 2000, §1.1, remark after Alg. 1), so a draw fails only rarely."""

import numpy as np
import pytest
import sympy as sp

from symnum.polys import _core

X, Y, Z = sp.symbols("x y z")


@pytest.mark.parametrize("kind", ["exact", "float"])
def test_random_forms_separate_the_roots_of_a_symmetric_system(kind):
    # the roots of x + y = 3, x y = 2 are (1, 2) and (2, 1): u0 + u1 x + u2 y separates them iff u1 != u2
    draws = 60
    same = 0
    for seed in range(draws):
        f = _core.random_linear_form([X, Y], seed, kind)
        same += f.subs({X: 1, Y: 2}) == f.subs({X: 2, Y: 1})
    # exact coefficients: ±(1..29) independently, P(u1 = u2) = 1/58 (about one draw in 60); float: never
    assert same <= 6


@pytest.mark.parametrize("kind", ["exact", "float"])
def test_a_random_form_is_affine_in_every_unknown(kind):
    f = _core.random_linear_form([X, Y, Z], np.random.default_rng(3), kind)
    poly = sp.Poly(f, X, Y, Z)
    assert poly.total_degree() == 1
    assert all(poly.coeff_monomial(g) != 0 for g in (X, Y, Z))
    assert poly.coeff_monomial(1) != 0
