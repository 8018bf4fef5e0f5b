"""The Bézoutian of eqs. (1.4)–(1.6) (Bondyfalat 2000, §1.2.3 "Autres formes") against SymPy, on systems
without a symmetry between the variables: the divided differences θ_i satisfy f(x) − f(y) = Σ θ_i(f)(x_i −
y_i) (Remark 5, with the corrected sign of spec §8 erratum 3) and θ_i(f)(x, x) = ∂f/∂x_i, so Θ(x, x) is the
determinant of [f_j, ∂f_j/∂x_1, …, ∂f_j/∂x_n]; the pencil's eigenvalues are f_0 at the roots (Prop. 5)."""

import numpy as np
import pytest
import sympy as sp

from symnum.polys import _core
from symnum.polys.resultants import _theta, bezoutian, bezoutian_eigenvalues

X = sp.symbols("x1:4")
Y = sp.symbols("y1:4")


def _theta_expr(f, i, n):
    t = _core.terms([f], X[:n])[0]
    return sum(
        c * _core.monomial_expr(a, X[:n]) * _core.monomial_expr(b, Y[:n])
        for (a, b), c in _theta(t, i, n).items()
    )


@pytest.mark.parametrize(
    "f",
    [
        X[0] ** 3 * X[1] ** 2 - 4 * X[0] ** 2 * X[2] + 3 * X[1] * X[2] ** 2 - 7,
        2 * X[0] ** 4 + X[0] * X[1] ** 3 * X[2] - X[2] ** 3 + X[0] ** 2 * X[1],
    ],
)
def test_divided_differences_give_f_x_minus_f_y(f):
    n = 3
    thetas = [_theta_expr(f, i, n) for i in range(n)]
    f_y = f.xreplace(dict(zip(X, Y, strict=True)))
    assert sp.expand(sum(th * (X[i] - Y[i]) for i, th in enumerate(thetas)) - (f - f_y)) == 0
    on_diagonal = dict(zip(Y, X, strict=True))
    for i, th in enumerate(thetas):
        assert sp.expand(th.xreplace(on_diagonal) - sp.diff(f, X[i])) == 0


def test_bezoutian_on_the_diagonal_is_the_jacobian_determinant():
    x, y = X[:2]
    polys = [x + 3 * y, x**2 - 2 * x * y + 3, y**2 + x - 5 * y]
    b, rows, cols = bezoutian(polys, [x, y])
    theta = sum(
        b[r, c] * _core.monomial_expr(a, [x, y]) * _core.monomial_expr(e, Y[:2])
        for r, a in enumerate(rows)
        for c, e in enumerate(cols)
    )
    jac = sp.Matrix([[f, sp.diff(f, x), sp.diff(f, y)] for f in polys]).det()
    assert sp.expand(theta.xreplace({Y[0]: x, Y[1]: y}) - jac) == 0


def test_bezoutian_eigenvalues_without_symmetry():
    x, y = X[:2]
    system = [x**2 - 3 * y - 1, y**2 - 2 * x + y]
    roots = sp.solve_poly_system(system, x, y)
    expected = np.sort_complex(np.array([complex(a + 2 * b) for a, b in roots]))
    vals = bezoutian_eigenvalues(system, [x, y], f0=x + 2 * y)
    np.testing.assert_allclose(np.sort_complex(np.asarray(vals, dtype=complex)), expected, atol=1e-8)
    b, _, _ = bezoutian([1, *system], [x, y])
    assert b.rank() == len(roots) == 4  # dim of the quotient (Bézout: 2 · 2)
