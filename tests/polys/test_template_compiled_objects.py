"""What :func:`symnum.polys.compile_solver` keeps of the symbolic stage (Bondyfalat 2000, Props. 2 and 3):
the Macaulay matrix of (f_0 = x_1, f_1..f_n) in the parameters, the degrees with δ = Π d_i, and the choice
of the symbolic Schur complement M_{x_i} = A_i − B D⁻¹ C_i (D of at most 60 rows, at most 200 000
operations). Each test compiles its own template: a fixture shared by the module would be built by (and
attributed to) the first test alone."""

from math import prod

import numpy as np
import pytest
import sympy as sp

from symnum import polys

X, Y, A, B = sp.symbols("x y a b")
# two conics: 4 roots for generic a, b, none at infinity, D invertible over Q(a, b)
CONICS = [X**2 + X * Y + 2 * Y**2 + X - A, X**2 - X * Y + Y**2 - Y - B]


def _dense(rng, degree):
    """A dense polynomial of `degree` in x, y with nonzero small integer coefficients (seeded)."""
    return sum(
        int(rng.choice([-3, -2, -1, 1, 2, 3])) * X**i * Y**j
        for i in range(degree + 1)
        for j in range(degree + 1 - i)
    )


def test_the_symbolic_macaulay_matrix_is_the_one_of_f0_x1_at_every_instance():
    template = polys.compile_solver(CONICS, [X, Y], [A, B])
    point = {A: sp.Rational(5, 2), B: sp.Rational(-3, 4)}
    system = [f.subs(point) for f in CONICS]
    mac = polys.macaulay_matrix(system, [X, Y], f0=X, format="sympy")  # f_0 = x_1, as documented
    assert mac.rows == template.macaulay.rows and mac.cols == template.macaulay.cols
    assert template.macaulay.matrix.subs(point) == mac.matrix
    filled = template.matrices(np.array([[2.5, -0.75]]))[0]  # dyadic values: the floats are exact
    assert np.array_equal(filled, np.array(mac.matrix, dtype=float))


def test_the_degrees_are_the_equations_and_delta_is_their_product():
    template = polys.compile_solver([X**2 + Y**2 - A, X**3 * Y - B * X - 1], [X, Y], [A, B])
    assert template.degrees == (2, 4)
    assert template.delta == prod(template.degrees) == len(template.basis)  # Prop. 2: δ = Π d_i


def test_a_D_of_25_rows_in_a_macaulay_matrix_of_45_takes_the_symbolic_schur_complement():
    # degrees (4, 5): N = C(10, 2) = 45, δ = 20, D has N − δ = 25 ≤ 60 rows (N + δ = 65 would not pass)
    rng = np.random.default_rng(1)
    system = [_dense(rng, 4) + A, _dense(rng, 5) - A * X]
    template = polys.compile_solver(system, [X, Y], [A])
    assert (template.size, template.delta) == (45, 20)
    assert template.multiplication is not None and "symbolic Schur complement" in repr(template)
    assert polys.compile_solver(system, [X, Y], [A], symbolic=True).multiplication is not None
    numeric = polys.compile_solver(system, [X, Y], [A], symbolic=False)
    values = np.array([[3.0], [0.5]])
    a, b = template.multiplication_matrices(values), numeric.multiplication_matrices(values)
    np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9 * np.abs(b).max())
    out = template(values)
    assert out.mask.all()
    for k, v in enumerate(values[:, 0]):  # each root solves its instance (residual below tol, as masked)
        f = [sp.lambdify((X, Y), e.subs(A, v)) for e in system]
        assert all(max(abs(fi(*r)) for fi in f) < 1e-6 * (1 + np.abs(r).max()) ** 5 for r in out.roots[k])


@pytest.mark.parametrize(("ops", "kept"), [((100_000, 100_000), True), ((100_000, 100_001), False)])
def test_the_symbolic_schur_complement_is_kept_up_to_200000_operations(monkeypatch, ops, kept):
    template = polys.compile_solver(CONICS, [X, Y], [A, B])
    assert template.multiplication is not None  # a few operations
    sizes = iter(ops)  # sp.count_ops of M_x and M_y: 200 000 in all is not beyond the default max_ops
    monkeypatch.setattr(sp, "count_ops", lambda m: next(sizes))
    assert (template._symbolic_schur() is not None) is kept
