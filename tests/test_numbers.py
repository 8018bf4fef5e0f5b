"""symnum.numbers: the number contexts agree with each other (exact values, float and mpmath to their
precision) and pick the widest number type, as the three mechanisms they replaced did."""

from fractions import Fraction

import mpmath
import numpy as np
import pytest
import scipy.sparse as sps
import sympy

from symnum.numbers import EXACT, FLOAT, MPMATH, SYMBOLIC, MPMath, context, context_of, matrix_context

A_ROWS = [[4, 1, 0], [1, 3, 1], [0, 1, 2]]
B_ROWS = [[1, 2], [0, 1], [3, -1]]


def test_the_three_solves_give_the_exact_solution():
    exact = EXACT.solve(sympy.Matrix(A_ROWS), sympy.Matrix(B_ROWS))
    assert sympy.Matrix(A_ROWS) * exact == sympy.Matrix(B_ROWS)  # exactly
    expected = np.array(exact.evalf(20).tolist(), dtype=float)
    dense = FLOAT.solve(np.array(A_ROWS, float), np.array(B_ROWS, float))
    sparse = FLOAT.solve(sps.csr_matrix(np.array(A_ROWS, float)), sps.csr_matrix(np.array(B_ROWS, float)))
    np.testing.assert_allclose(dense, expected, rtol=1e-14)
    np.testing.assert_allclose(sparse, expected, rtol=1e-14)
    with mpmath.workdps(40):
        mp = MPMATH.solve(mpmath.matrix(A_ROWS), mpmath.matrix(B_ROWS))
        worst = max(abs(mp[i, j] - sympy.N(exact[i, j], 50)) for i in range(3) for j in range(2))
        assert worst < mpmath.mpf(10) ** -38


def test_eig_clusters_and_agrees_across_contexts():
    # eigenvalues 3 ± sqrt(3) and 3, and a double eigenvalue 5: closed form, float and mpmath agree
    a = [[4, 1, 0, 0], [1, 3, 1, 0], [0, 1, 2, 0], [0, 0, 0, 5]]
    b = sympy.Matrix(a)
    a2 = sympy.diag(b, sympy.Matrix([[5]]))  # 5 twice
    exact = EXACT.eig(a2)
    assert exact == [(5, 2), (3 + sympy.sqrt(3), 1), (3, 1), (3 - sympy.sqrt(3), 1)]
    floats = FLOAT.eig(np.array(a2.tolist(), float))
    assert [k for _, k in floats] == [2, 1, 1, 1]
    np.testing.assert_allclose([v for v, _ in floats], [float(v) for v, _ in exact], rtol=1e-14)
    with mpmath.workdps(50):
        mp = MPMATH.eig(a2.tolist())
        assert [k for _, k in mp] == [2, 1, 1, 1]
        assert max(abs(v - sympy.N(e, 60)) for (v, _), (e, _) in zip(mp, exact, strict=True)) < 1e-45


def test_near_equal_float_eigenvalues_are_one_below_tol():
    gap = FLOAT.tol / 10
    values = FLOAT.eig(np.diag([1.0, 1.0 + gap, 2.0]))
    assert [k for _, k in values] == [1, 2] and values[1][0] == pytest.approx(1 + gap / 2, abs=1e-15)
    assert [k for _, k in FLOAT.eig(np.diag([1.0, 1.0 + 10 * FLOAT.tol, 2.0]))] == [1, 1, 1]


def test_convert_keeps_the_value():
    third = sympy.Rational(1, 3)
    assert FLOAT.convert(third) == 1 / 3 and FLOAT.convert(Fraction(1, 4)) == 0.25
    assert FLOAT.convert(sympy.sqrt(2)) == 2**0.5 and FLOAT.convert(sympy.I + 1) == 1 + 1j
    assert EXACT.convert(0.1) == sympy.Rational(3602879701896397, 36028797018963968)  # the double, exactly
    assert EXACT.convert(Fraction(2, 6)) == third
    x = sympy.Symbol("x")
    assert FLOAT.convert(2 * x) == 2 * x and MPMATH.convert(2 * x) == 2 * x  # symbolic stays symbolic
    ctx = MPMath(dps=60)
    v = ctx.convert(third)
    with mpmath.workdps(60):
        assert abs(v * 3 - 1) < mpmath.mpf(10) ** -59
        assert abs(ctx.convert(sympy.sqrt(2)) ** 2 - 2) < mpmath.mpf(10) ** -58
        assert ctx.tol == mpmath.mpf(10) ** -30
    assert ctx.dps == 60 and MPMath(dps=60) == ctx and ctx != MPMATH


def test_mpmath_context_follows_the_current_precision():
    with mpmath.workdps(20):
        assert MPMATH.dps == 20 and MPMATH.tol == mpmath.mpf(10) ** -10
    with mpmath.workdps(40):
        assert MPMATH.dps == 40 and MPMATH.is_zero(mpmath.mpf(10) ** -25) and not MPMATH.is_zero(1e-15)


def test_zero_tests_and_order():
    assert EXACT.is_zero(sympy.sqrt(12) - 2 * sympy.sqrt(3)) and not EXACT.is_zero(sympy.Rational(1, 10**30))
    assert FLOAT.is_zero(np.array([0.0, FLOAT.tol])) and not FLOAT.is_zero(np.array([0.0, 2 * FLOAT.tol]))
    assert EXACT.negative(1 - sympy.sqrt(2)) and not EXACT.negative(sympy.sqrt(2) - 1)
    assert MPMATH.negative(mpmath.mpf(-1)) and not MPMATH.negative(mpmath.mpf(0))


def test_context_of_picks_the_widest_type():
    a = sympy.Symbol("a")
    assert context_of([1, Fraction(1, 2), sympy.sqrt(3)]) is EXACT
    assert context_of([1, 2.0]) is FLOAT and context_of([np.float64(1)]) is FLOAT
    assert context_of([True]) is FLOAT  # a bool is not a coefficient the exact contexts keep
    assert context_of([1, 2.0, mpmath.mpf(1)]) is MPMATH and context_of([mpmath.mpc(1), 2.0]) is MPMATH
    assert context_of([2.0, a + 1, mpmath.mpf(1)]) is SYMBOLIC and SYMBOLIC.exact
    assert context_of([]) is EXACT


def test_context_names_and_matrix_types():
    for ctx in (EXACT, SYMBOLIC, FLOAT, MPMATH):
        assert context(ctx.name) is ctx and context(ctx) is ctx
    with pytest.raises(ValueError, match="kind must be one of .* got 'double'"):
        context("double")
    with pytest.raises(ValueError, match="dps must be a positive int"):
        MPMath(dps=0)
    assert matrix_context(sympy.zeros(2)) is EXACT and matrix_context(mpmath.zeros(2)) is MPMATH
    assert matrix_context(sps.eye(2)) is FLOAT and matrix_context(np.eye(2)) is FLOAT
    for ctx in (EXACT, FLOAT, MPMATH):
        z = ctx.zeros(2, 3)
        assert matrix_context(z) is ctx and (z.shape if ctx is not MPMATH else (z.rows, z.cols)) == (2, 3)


def test_elementary_functions_agree():
    for fn in ("sqrt", "cos", "sin", "acos"):
        exact = getattr(EXACT, fn)(sympy.Rational(1, 3))
        assert getattr(FLOAT, fn)(1 / 3) == pytest.approx(float(exact), rel=1e-15)
        with mpmath.workdps(30):
            assert abs(getattr(MPMATH, fn)(MPMATH.convert(sympy.Rational(1, 3))) - sympy.N(exact, 40)) < 1e-28
    assert float(EXACT.atan2(1, -1)) == FLOAT.atan2(1, -1) == pytest.approx(3 * np.pi / 4, rel=1e-15)
    assert float(EXACT.pi) == FLOAT.pi and abs(MPMATH.pi - mpmath.pi) == 0


def test_polys_take_a_context_or_its_name():
    from symnum.polys import _core, macaulay_matrix

    x, y = sympy.symbols("x y")
    for ctx in (EXACT, SYMBOLIC, FLOAT, MPMATH):
        for size in (10, 400, 401, 5000):
            assert _core.default_format(ctx, size) == _core.default_format(ctx.name, size)
        assert (
            sympy.expand(
                _core.random_linear_form([x, y], 5, ctx) - _core.random_linear_form([x, y], 5, ctx.name)
            )
            == 0
        )
    system = [x**2 + y**2 - 5, x * y - 2]
    mp_system = [
        {(2, 0): mpmath.mpf(1), (0, 2): 1, (0, 0): -5},
        {(1, 1): 1, (0, 0): -2},
    ]  # dicts: kept as given
    kinds = {
        "exact": macaulay_matrix(system, [x, y], f0=x + 2 * y).kind,
        "float": macaulay_matrix([x**2 + y**2 - 5.0, x * y - 2], [x, y], f0=x + 2 * y).kind,
        "mpmath": macaulay_matrix(mp_system, [x, y], f0=x + 2 * y).kind,
    }
    assert all(name == kind for name, kind in kinds.items())
    t = _core.terms(system, [x, y])
    assert _core.number_context(t) is EXACT and _core.number_context(t).name == "exact"
    assert (
        context(FLOAT).convert(sympy.Rational(1, 8))
        == context("float").convert(sympy.Rational(1, 8))
        == 0.125
    )


def test_multivectors_widen_exact_numbers_through_the_contexts():
    from symnum.algebra import Algebra

    alg = Algebra(3)
    x = sympy.Symbol("x")
    exact = alg.multivector({"e1": sympy.Rational(1, 3), "e2": Fraction(2, 7), "e3": x, "e12": sympy.sqrt(2)})
    floats = (exact + alg.e1 * 0.5).values
    assert floats == (1 / 3 + 0.5, 2 / 7, x, 2**0.5)  # numbers to float, the symbol kept
    with mpmath.workdps(40):
        mp = exact + alg.e1 * mpmath.mpf(0)
        assert mp.values[:2] == (MPMATH.convert(sympy.Rational(1, 3)), MPMATH.convert(Fraction(2, 7)))
        assert mp.values[2] == x and abs(mp.values[3] - mpmath.sqrt(2)) < mpmath.mpf(10) ** -39


def test_macaulay_matrices_carry_their_context():
    from symnum.polys import macaulay_matrix

    x, y, t = sympy.symbols("x y t")
    system = [x**2 + y**2 - 5, x * y - 2]
    exact = macaulay_matrix(system, [x, y], f0=x + 2 * y)
    floats = macaulay_matrix([x**2 + y**2 - 5.0, x * y - 2], [x, y], f0=x + 2 * y)
    family = macaulay_matrix([x**2 - t, y**2 - 2 * t * x], [x, y], f0=x, params=[t])
    assert (exact.context, floats.context, family.context) == (EXACT, FLOAT, SYMBOLIC)
    assert [m.kind for m in (exact, floats, family)] == [m.context.name for m in (exact, floats, family)]
    with pytest.raises(AttributeError):
        exact.kind = "float"  # the name follows the context
    assert exact.reorder(rows=list(reversed(exact.basis)) + exact.rows[exact.delta :]).context is EXACT
    # the context is the one to pass on: Example 1's S (det 16/9) solved with it, exactly
    f = 13 * x**2 + 8 * x * y + 4 * y**2 - 8 * x - 8 * y + 2
    example = macaulay_matrix([f, x**2 + x * y - x - sympy.Rational(1, 6)], [x, y], f0=x)
    rhs = sympy.ones(example.size, 1)
    solution = example.context.solve(example.matrix, rhs)
    assert example.matrix * solution == rhs and all(v.is_Rational for v in solution)


def test_float_context_converts_complex_rationals_to_the_nearest_doubles():
    # complex() of a SymPy number rounds twice (evalf, then double); each rational part's float() is exact
    rng = np.random.default_rng(1)
    for _ in range(300):
        p = [int(v) for v in rng.integers(-(10**6), 10**6, 2)]
        q = [int(v) for v in rng.integers(1, 10**5, 2)]
        re, im = sympy.Rational(p[0], q[0]), sympy.Rational(p[1], q[1])
        assert FLOAT.convert(re + sympy.I * im) == complex(p[0] / q[0], p[1] / q[1])
