"""Kernels agree with sympy.N, follow the shape/dtype rules, and handle the 10^6 bracket batch."""

import mpmath
import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from symnum import kernels

x, y, z = sympy.symbols("x y z")
RNG_SEED = 20240601

EXPRESSIONS = {
    "polynomial": 3 * x**4 - 2 * x**3 * y + x * y * z**2 - 7 * z**3 + sympy.Rational(1, 3),
    "rational": (x**2 + y + 1) / (1 + x**2 + y**2 + z**4),
    "trigonometric": (sympy.sin(x) ** 3 * sympy.cos(y) + sympy.cos(z * x)) / (2 + sympy.sin(y + z)),
    "mixed": sympy.exp(x / 4) * sympy.sqrt(1 + y**2) - sympy.pi * sympy.tan(z / 3),
    # small powers are printed as products: in a denominator they must stay one factor
    "inverse_powers": y / x**3 + z / (x * y) ** 4 - 1 / z**3 + x**3 / (y**4 * z**3),
}


def exact(expr, point, digits=30):
    """sympy.N of ``expr`` at float ``point`` (binary values taken exactly)."""
    subs = {s: sympy.Float(float(v), digits) for s, v in point.items()}
    return complex(sympy.N(expr.subs(subs), digits))


@pytest.mark.parametrize("name", sorted(EXPRESSIONS))
def test_agrees_with_sympy_N_on_random_inputs(name):
    expr = EXPRESSIONS[name]
    rng = np.random.default_rng(RNG_SEED)
    values = rng.uniform(-2, 2, size=(3, 40))
    got = kernels.compile(expr, [x, y, z])(*values)
    want = [exact(expr, dict(zip((x, y, z), col, strict=True))).real for col in values.T]
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=0)


@settings(max_examples=40, deadline=None, database=None)
@given(st.lists(st.floats(-3, 3, allow_nan=False), min_size=2, max_size=2))
def test_rational_agrees_with_sympy_N_hypothesis(point):
    expr = (x**3 - x * y + 2) / (3 + x**2 + y**2)
    got = kernels.compile(expr, [x, y])(*point)
    assert got.shape == ()
    want = exact(expr, {x: point[0], y: point[1]}).real
    assert abs(float(got) - want) <= 1e-12 * abs(want) + 1e-300


def test_matrix_agrees_with_sympy_N():
    c, s = sympy.cos(x), sympy.sin(x)
    m = sympy.Matrix([[c, -s, y], [s, c, y**2 / (1 + x**2)], [0, 1, sympy.E]])
    rng = np.random.default_rng(RNG_SEED)
    xs, ys = rng.uniform(-3, 3, size=(2, 25))
    got = kernels.compile(m, [x, y])(xs, ys)
    assert got.shape == (25, 3, 3)
    for i in range(25):
        want = np.array(sympy.N(m.subs({x: xs[i], y: ys[i]}), 30).tolist(), dtype=float)
        np.testing.assert_allclose(got[i], want, rtol=1e-12, atol=1e-15)


def test_cse_and_no_cse_agree_and_cse_shares_temporaries():
    expr = sympy.sin(x * y) ** 2 + sympy.sin(x * y) * z
    with_cse = kernels.compile(expr, [x, y, z])
    without = kernels.compile(expr, [x, y, z], cse=False)
    assert with_cse.source.count("numpy.sin") == 1 and without.source.count("numpy.sin") == 2
    assert with_cse.key != without.key
    vals = np.random.default_rng(1).normal(size=(3, 100))
    np.testing.assert_allclose(with_cse(*vals), without(*vals), rtol=1e-14)


def test_generated_code_is_straight_line():
    k = kernels.compile(sympy.Matrix([[x + y, x * y], [sympy.sin(x), 2]]), [x, y])
    assert "for " not in k.source and "while " not in k.source
    assert "def kernel(out, x, y):" in k.source


def test_scalar_list_and_matrix_shapes():
    xs = np.linspace(0, 1, 7)
    assert kernels.compile(x**2, [x])(xs).shape == (7,)
    assert kernels.compile([x, x**2, 1], [x])(xs).shape == (7, 3)
    assert kernels.compile(sympy.Matrix([[x, 1, 2], [3, x, 4]]), [x])(xs).shape == (7, 2, 3)


def test_constant_entries_are_broadcast():
    xs = np.arange(4.0)
    np.testing.assert_array_equal(kernels.compile(sympy.Integer(2), [x])(xs), np.full(4, 2.0))
    vec = kernels.compile([0, sympy.pi, x], [x])(xs)
    np.testing.assert_array_equal(vec[:, 0], 0.0)
    np.testing.assert_allclose(vec[:, 1], np.pi)
    np.testing.assert_array_equal(vec[:, 2], xs)
    eye = kernels.compile(sympy.eye(2), [x])(np.zeros((3, 2)))
    np.testing.assert_array_equal(eye, np.broadcast_to(np.eye(2), (3, 2, 2, 2)))


def test_batch_axes_0d_1d_2d():
    k = kernels.compile([x + y, x * y], [x, y])
    assert k(2.0, 3.0).shape == (2,) and isinstance(k(2.0, 3.0), np.ndarray)
    np.testing.assert_array_equal(k(2.0, 3.0), [5.0, 6.0])
    assert k(np.ones(5), 2.0).shape == (5, 2)
    a = np.arange(12.0).reshape(3, 4)
    out = k(a, a)
    assert out.shape == (3, 4, 2)
    np.testing.assert_array_equal(out[..., 1], a * a)
    scalar = kernels.compile(x * y, [x, y])(2.0, 4.0)
    assert isinstance(scalar, np.ndarray) and scalar.shape == () and scalar == 8.0


def test_broadcasting_between_args():
    a, b = np.arange(5.0).reshape(5, 1), np.arange(4.0).reshape(1, 4)
    out = kernels.compile(sympy.Matrix([[x - y, 1]]), [x, y])(a, b)
    assert out.shape == (5, 4, 1, 2)
    np.testing.assert_array_equal(out[..., 0, 0], a - b)
    np.testing.assert_array_equal(out[..., 0, 1], np.ones((5, 4)))
    assert kernels.compile(x - y, [x, y])(a, b).shape == (5, 4)


def test_large_batch_chunks_agree_with_unchunked():
    k = kernels.compile([x * y + sympy.sin(x), 3], [x, y])
    a = np.random.default_rng(2).normal(size=(2, 200_003))
    out = k(a[0], a[1])
    assert out.shape == (200_003, 2)
    np.testing.assert_allclose(out[:, 0], a[0] * a[1] + np.sin(a[0]), rtol=1e-15)
    np.testing.assert_array_equal(out[:, 1], 3.0)
    strided = k(a[0][::2], a[1][::2])  # not contiguous: the unchunked path
    np.testing.assert_array_equal(strided, out[::2])


def test_result_never_aliases_an_input():
    xs = np.arange(3.0)
    out = kernels.compile(x, [x])(xs)
    out[0] = 99.0
    assert xs[0] == 0.0
    big = np.ones(100_000)
    big_out = kernels.compile(x, [x])(big)
    big_out[0] = 5.0
    assert big[0] == 1.0


def test_ints_promote_to_float64():
    out = kernels.compile(x / 2, [x])(np.arange(4))
    assert out.dtype == np.float64
    np.testing.assert_array_equal(out, [0.0, 0.5, 1.0, 1.5])


def test_complex_input_gives_complex128():
    k = kernels.compile(x**2 + y, [x, y])
    zs = np.array([1 + 2j, -1j, 3.0])
    out = k(zs, 1.0)
    assert out.dtype == np.complex128
    np.testing.assert_allclose(out, zs**2 + 1, rtol=1e-15)
    assert k(np.ones(3), 1.0).dtype == np.float64


def test_complex_expression_gives_complex128():
    k = kernels.compile([sympy.exp(sympy.I * x), 1], [x])
    out = k(np.array([0.0, np.pi / 2]))
    assert out.dtype == np.complex128 and k.is_complex
    np.testing.assert_allclose(out[:, 0], [1, 1j], atol=1e-15)
    # complex arithmetic, not float nan: sqrt(-4) + I = 3i
    np.testing.assert_allclose(kernels.compile(sympy.sqrt(x) + sympy.I, [x])(-4.0), 3j)


def test_million_brackets_in_one_call_match_numpy_det():
    a = sympy.Matrix(3, 3, sympy.symbols("a1:4 b1:4 c1:4"))  # rows: three homogeneous points
    bracket = kernels.compile(a.det(), list(a))
    pts = np.random.default_rng(RNG_SEED).uniform(-1, 1, size=(10**6, 3, 3))
    values = bracket(*pts.reshape(-1, 9).T)
    assert values.shape == (10**6,)
    np.testing.assert_allclose(values, np.linalg.det(pts), rtol=1e-9, atol=1e-13)


def test_mpmath_backend_matches_sympy_N_to_50_digits():
    expr = (sympy.sin(x) ** 2 + sympy.Rational(1, 3) * y) / (1 + sympy.exp(-x * y)) + sympy.pi
    k = kernels.compile(expr, [x, y], backend="mpmath", dps=50)
    xs = np.array([[0.5, -1.25], [2.0, 0.1]])
    ys = np.array([3.0, -0.75])
    out = k(xs, ys)
    assert out.shape == (2, 2) and out.dtype == object
    assert all(isinstance(v, mpmath.mpf) for v in out.flat)
    for idx in np.ndindex(out.shape):
        want = sympy.N(expr.subs({x: sympy.Float(xs[idx], 60), y: sympy.Float(ys[idx[1]], 60)}), 50)
        with mpmath.workdps(60):
            assert abs(out[idx] - mpmath.mpf(str(want))) <= mpmath.mpf("1e-45") * abs(out[idx])


def test_mpmath_precision_is_local_and_shapes_follow_the_rules():
    before = mpmath.mp.dps
    k = kernels.compile(sympy.Matrix([[sympy.sqrt(x), 0], [sympy.I * x, 1]]), [x], backend="mpmath")
    out = k(np.arange(3.0))
    assert mpmath.mp.dps == before and k.dps == 50
    assert out.shape == (3, 2, 2) and isinstance(out[2, 1, 0], mpmath.mpc)
    assert isinstance(out[0, 0, 1], mpmath.mpf) and out[0, 0, 1] == 0
    with mpmath.workdps(60):
        assert abs(out[2, 0, 0] - mpmath.sqrt(2)) < mpmath.mpf("1e-49")


def test_mpmath_kernel_reused_at_another_precision():
    k50 = kernels.compile(sympy.pi * x, [x], backend="mpmath")
    k20 = kernels.compile(sympy.pi * x, [x], backend="mpmath", dps=20)
    assert k20.dps == 20 and k50.dps == 50 and k20.source is k50.source
    with mpmath.workdps(80):
        err20 = abs(k20(1.0)[()] - mpmath.pi)
        err50 = abs(k50(1.0)[()] - mpmath.pi)
    assert mpmath.mpf("1e-50") < err20 < mpmath.mpf("1e-19") and err50 < mpmath.mpf("1e-49")
