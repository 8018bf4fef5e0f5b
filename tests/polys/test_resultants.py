"""Macaulay, Sylvester and Bézoutian matrices: spec §9.2 checks 1, 2, 3 (Bondyfalat 2000, §1.2)."""

from math import comb, prod

import numpy as np
import pytest
import sympy as sp

from symnum import polys
from symnum.polys import systems

x, y = sp.symbols("x y")
R = sp.Rational
F = 13 * x**2 + 8 * x * y + 4 * y**2 - 8 * x - 8 * y + 2
G = x**2 + x * y - x - R(1, 6)
THESIS_ROWS = [1, y, x, x * y, x**2 * y, x * y**2, x**2, y**2, x**3, y**3]
THESIS_COLS = [(0, 1), (0, y), (0, x), (0, x * y), (1, x), (1, 1), (1, y), (2, y), (2, 1), (2, x)]
THESIS_S = [
    [0, 0, 0, 0, 0, 2, 0, 0, R(-1, 6), 0],
    [0, 0, 0, 0, 0, -8, 2, R(-1, 6), 0, 0],
    [1, 0, 0, 0, 2, -8, 0, 0, -1, R(-1, 6)],
    [0, 1, 0, 0, -8, 8, -8, -1, 1, 0],
    [0, 0, 0, 1, 8, 0, 13, 1, 0, 1],
    [0, 0, 0, 0, 4, 0, 8, 1, 0, 0],
    [0, 0, 1, 0, -8, 13, 0, 0, 1, -1],
    [0, 0, 0, 0, 0, 4, -8, 0, 0, 0],
    [0, 0, 0, 0, 13, 0, 0, 0, 0, 1],
    [0, 0, 0, 0, 0, 0, 4, 0, 0, 0],
]
THESIS_M = [[0, 0, R(1, 6), R(5, 54)], [0, 0, 0, R(2, 27)], [1, 0, 1, R(55, 54)], [0, 1, -1, -1]]


def example1():
    mac = polys.macaulay_matrix([F, G], [x, y], f0=x)
    cols = [(i, mac._exp(sp.sympify(m))) for i, m in THESIS_COLS]
    return mac.reorder(rows=[sp.sympify(m) for m in THESIS_ROWS], cols=cols)


def test_example1_matrix_exact():
    mac = example1()
    assert mac.nu == 3 and mac.size == 10 and mac.kind == "exact"
    assert mac.matrix == sp.Matrix(THESIS_S)
    assert mac.matrix.det() == R(16, 9)
    assert mac.blocks()[3].det() == 144
    assert sorted(mac.multipliers[0]) == [(0, 0), (0, 1), (1, 0), (1, 1)]


def test_example1_schur_complement_and_eigenvectors_exact():
    m = polys.multiplication_matrix(example1())
    assert m == sp.Matrix(THESIS_M)
    data = polys.eigen_roots(m, [(0, 0), (0, 1), (1, 0), (1, 1)], [x, y])
    assert [(val, alg, vec, root) for val, alg, vec, root in data] == [
        (R(-1, 3), 2, (1, R(5, 6), R(-1, 3), R(-5, 18)), (R(-1, 3), R(5, 6))),
        (R(1, 3), 2, (1, R(7, 6), R(1, 3), R(7, 18)), (R(1, 3), R(7, 6))),
    ]
    # geometric multiplicity 1 for each double eigenvalue: two 2x2 Jordan blocks
    assert [len(v) for _, _, v in m.T.eigenvects()] == [1, 1]


def test_example1_float_and_sparse_agree_with_exact():
    exact = np.array(sp.Matrix(THESIS_M), dtype=float)
    for fmt in ("dense", "sparse"):
        m = polys.multiplication_matrix([F, G], [x, y], f0=x, format=fmt)
        assert np.allclose(m, exact, atol=1e-13)
    floats = [sp.Float(13) * x**2 + 8.0 * x * y + 4.0 * y**2 - 8 * x - 8 * y + 2, G.subs(R(1, 6), 1 / 6.0)]
    assert np.allclose(polys.multiplication_matrix(floats, [x, y], f0=x), exact, atol=1e-12)


@pytest.mark.parametrize(
    "name, n_rows, dim",
    [
        ("s44", 36, 16),
        ("s442", 165, 32),
        ("s4422", 715, 64),
        ("s2445", 1820, 160),
        ("s22445", 8568, 320),
        ("sq4", 126, 16),
        ("sq5", 462, 32),
        ("sq6", 1716, 64),
        ("s455", 455, 100),
    ],
)
def test_table_1_1_sizes(name, n_rows, dim):
    # s455: computed N = 455 (D = 100), the thesis prints 364 (spec §8 erratum 10, see ERRATA.md)
    system, gens = systems.table_system(name, rng=1)
    degrees = [sp.Poly(f, *gens).total_degree() for f in system]
    nu = sum(d - 1 for d in degrees) + 1
    assert comb(nu + len(gens), len(gens)) == n_rows and prod(degrees) == dim
    if n_rows <= 2000:
        mac = polys.macaulay_matrix(system, gens, rng=0)
        assert (mac.size, mac.delta) == (n_rows, dim)


def test_sing_sizes():
    system, gens = systems.sing()
    mat, rows, _ = polys.multiples_matrix(system, gens, 19)
    assert len(rows) == 210
    assert np.linalg.matrix_rank(mat / np.linalg.norm(mat, axis=0), tol=1e-12) == 189


def test_p3p_macaulay_sizes():
    system, gens = systems.p3p((0.3, 0.2, 0.1, 1.0, 1.2, 1.3))
    mac = polys.macaulay_matrix(system, gens, f0=gens[0])
    assert (mac.nu, mac.size) == (4, 35)
    assert [len(e) for e in mac.multipliers] == [8, 8, 9, 10]
    assert set(mac.basis) == {
        (0, 0, 0),
        (1, 0, 0),
        (0, 1, 0),
        (0, 0, 1),
        (1, 1, 0),
        (1, 0, 1),
        (0, 1, 1),
        (1, 1, 1),
    }


def test_roots_at_infinity_make_d_singular():
    system = [x * y - 1, x**2 + y - 3]  # top forms xy and x^2 share (0 : 1)
    assert polys.has_roots_at_infinity(system, [x, y])
    with pytest.raises(polys.SingularBlockError):
        polys.multiplication_matrix(system, [x, y], f0=x + 2 * y)
    assert not polys.has_roots_at_infinity([F, G], [x, y])


def test_sylvester_is_macaulay_for_one_variable():
    f0, f1 = x**2 - 3 * x + 2, x - 2
    assert polys.sylvester(f0, f1, x).det() == 0
    assert polys.sylvester(f0, x - 5, x).det() != 0
    mac = polys.macaulay_matrix([x**3 - 1], [x], f0=x**2 + 1)
    assert abs(mac.matrix.det()) == abs(polys.sylvester(x**2 + 1, x**3 - 1, x).det())


def test_bezoutian_eigenvalues_give_f0_at_roots():
    vals = polys.bezoutian_eigenvalues([x**2 + y**2 - 5, x * y - 2], [x, y], f0=x)
    assert np.allclose(np.sort(vals.real), [-2, -1, 1, 2], atol=1e-8)
    b, _, _ = polys.bezoutian([1, x**2 + y**2 - 5, x * y - 2], [x, y])
    assert b.rank() == 4  # the size of the quotient


def test_macaulay_matrix_with_parameters():
    """Symbolic coefficients: S(params) substituted at a point is the numeric S (same labels)."""
    a, b = sp.symbols("a b")
    system = [x**2 + a * x * y - b, y**2 - 2 * b * x + a]
    sym = polys.macaulay_matrix(system, [x, y], f0=x, params=[a, b])
    point = {a: R(3, 7), b: R(-2, 5)}
    num = polys.macaulay_matrix([f.subs(point) for f in system], [x, y], f0=x, format="sympy")
    assert sym.kind == "symbolic" and sym.rows == num.rows and sym.cols == num.cols
    assert sym.matrix.subs(point) == num.matrix
    m = polys.multiplication_matrix(sym)  # Schur complement over Q(a, b)
    assert (m.subs(point) - polys.multiplication_matrix(num)).applyfunc(sp.simplify) == sp.zeros(4, 4)
    with pytest.raises(ValueError, match="neither gens nor params"):
        polys.macaulay_matrix([x**2 - a, y**2 - b], [x, y], f0=x, params=[a])
    with pytest.raises(ValueError, match="format='sympy'"):
        polys.macaulay_matrix(system, [x, y], f0=x, params=[a, b], format="dense")
