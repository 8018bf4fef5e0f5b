"""The polynomial layer of Part I ch. 1 at its definitions and edges: the benchmark systems are the
published ones (eco-n as in its docstring, the unknowns named as printed), a reordered Macaulay matrix is
the same matrix with the same equations, a power iteration that stops at maxiter still reads its root,
random separating forms have the coefficients they promise, and a singular D is reported as such."""

import importlib

import numpy as np
import pytest
import sympy as sp

from symnum.polys import systems

quotient = importlib.import_module("symnum.polys.quotient")
resultants = importlib.import_module("symnum.polys.resultants")
iterative = importlib.import_module("symnum.polys.iterative")
core = importlib.import_module("symnum.polys._core")


@pytest.mark.parametrize("n", [3, 4, 6])
def test_eco_is_its_published_definition(n):
    """(x_k + Σ_{i=1}^{n−k−1} x_i x_{i+k}) x_n − k for k = 1..n−1, and x_1 + … + x_{n−1} + 1."""
    polys, x = systems.eco(n)
    assert [str(v) for v in x] == [f"x{i}" for i in range(1, n + 1)]
    expected = [
        (x[k - 1] + sum((x[i - 1] * x[i + k - 1] for i in range(1, n - k)), sp.Integer(0))) * x[n - 1] - k
        for k in range(1, n)
    ]
    expected.append(sum(x[: n - 1]) + 1)
    assert len(polys) == n
    assert all(sp.expand(p - q) == 0 for p, q in zip(polys, expected, strict=True))


def test_unknowns_are_named_as_printed():
    polys, x = systems.quadrics(3, rng=0)
    assert [str(v) for v in x] == ["x1", "x2", "x3"] and len(polys) == 3
    p, (a, b) = systems.sing_curve()
    assert (str(a), str(b)) == ("x", "y") and p.free_symbols == {a, b}


def _mac():
    x, y = sp.symbols("x y")
    return resultants.macaulay_matrix([x**2 - 1, y**2 - 4], [x, y], f0=x + 3 * y + 1, format="dense")


def test_reorder_keeps_the_matrix_and_its_equations():
    mac = _mac()
    delta = mac.delta
    rows = mac.rows[:delta] + mac.rows[delta:][::-1]
    cols = mac.cols[:delta] + mac.cols[delta:][::-1]
    new = mac.reorder(rows=rows, cols=cols)
    assert new.terms == mac.terms and new.gens == mac.gens
    r, c = [mac.rows.index(m) for m in rows], [mac.cols.index(k) for k in cols]
    assert np.array_equal(np.asarray(new.matrix), np.asarray(mac.matrix)[np.ix_(r, c)])
    with pytest.raises(ValueError, match=r"^reorder: the labels must be a permutation of the current ones$"):
        mac.reorder(rows=mac.rows[:-1])
    with pytest.raises(ValueError, match=r"^reorder: x\^E0 rows and f0-columns must stay first$"):
        mac.reorder(rows=mac.rows[::-1])


def test_power_iteration_stopped_at_maxiter_reads_its_current_root():
    x, y = sp.symbols("x y")
    S = resultants.macaulay_matrix([x**2 - 1, y**2 - 4], [x, y], f0=x + 3 * y + 1, format="sparse")
    res = iterative.power_iteration(S, rng=0, tol=1e-30, maxiter=2)
    assert not res.converged and res.iterations == 2 and len(res.errors) == 2
    # the root is read from the current vector (1, y, x, xy) normalised on the monomial 1
    assert np.allclose(res.root, [res.vector[2], res.vector[1]])


@pytest.mark.parametrize("kind", ["exact", "float"])
def test_random_linear_forms_have_the_promised_coefficients(kind):
    x, y, z = sp.symbols("x y z")
    form = core.random_linear_form([x, y, z], 3, kind)
    poly = sp.Poly(form, x, y, z)
    coeffs = [poly.coeff_monomial(m) for m in (1, x, y, z)]
    assert len(poly.terms()) == 4 and all(c != 0 for c in coeffs)
    if kind == "exact":
        assert all(c.is_Integer and 1 <= abs(int(c)) <= 29 for c in coeffs)
    else:
        assert all(c.is_Float for c in coeffs)
    assert sp.expand(form - core.random_linear_form([x, y, z], 3, kind)) == 0  # a function of the seed


@pytest.mark.parametrize("fmt", ["dense", "sparse"])
def test_a_system_with_roots_at_infinity_has_a_singular_D(fmt):
    x, y = sp.symbols("x y")
    with pytest.raises(
        quotient.SingularBlockError, match=r"^D is singular \(.*\); the system may have roots at"
    ):
        quotient.multiplication_matrix([x * y - 1, x * y - 2], [x, y], f0=x + 2 * y + 3, format=fmt)


def test_power_iteration_from_a_given_start_at_an_eigenvector_stays_there():
    """u0 = (1, y, x, xy) at the root ζ = (−1, −2): an eigenvector of the multiplication map, so the
    iteration started there converges to ζ at once (not to the dominant root (1, 2) a random start finds)."""
    x, y = sp.symbols("x y")
    S = resultants.macaulay_matrix([x**2 - 1, y**2 - 4], [x, y], f0=x + 3 * y + 1, format="sparse")
    res = iterative.power_iteration(S, u0=[1, -2, -1, 2], tol=1e-12)
    assert res.converged and res.iterations == 1
    assert np.allclose(res.root, [-1, -2])
    assert np.allclose(iterative.power_iteration(S, rng=0, tol=1e-12).root, [1, 2])
