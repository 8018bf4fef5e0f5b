"""compile(exprs, inputs={...}): shaped, batch-first inputs checked and flattened at the kernel's door."""

import mpmath
import numpy as np
import pytest
import sympy

from symnum import kernels
from symnum.kernels.kernel import CHUNK

P = sympy.Matrix(3, 4, sympy.symbols("p0:12"))
A = sympy.Matrix(sympy.symbols("a0:4"))


def test_shaped_kernel_equals_the_flat_one_and_shares_its_cache_key():
    exprs = P * A
    flat = kernels.compile(exprs, list(P) + list(A))
    shaped = kernels.compile(exprs, inputs={"P": P, "a": A})
    assert shaped.key == flat.key and shaped.args == flat.args and shaped.source == flat.source
    rng = np.random.default_rng(0)
    cams, pts = rng.standard_normal((7, 3, 4)), rng.standard_normal((7, 4))
    expected = np.einsum("bij,bj->bi", cams, pts)[..., None]
    columns = [*cams.reshape(7, 12).T, *pts.T]
    np.testing.assert_array_equal(shaped(cams, pts), flat(*columns))
    np.testing.assert_allclose(shaped(cams, pts), expected, rtol=1e-13)
    np.testing.assert_array_equal(shaped(a=pts, P=cams), shaped(cams, pts))
    np.testing.assert_array_equal(shaped(cams, a=pts), shaped(cams, pts))
    assert flat.inputs is None  # the cached flat kernel is not changed by the shaped compile


def test_batches_broadcast_between_inputs():
    k = kernels.compile(lambda P, a: list(P * a), inputs={"P": (3, 4), "a": (4,)})
    rng = np.random.default_rng(1)
    cams, pts = rng.standard_normal((2, 1, 3, 4)), rng.standard_normal((5, 4))
    out = k(cams, pts)
    assert out.shape == (2, 5, 3)
    np.testing.assert_allclose(out, np.einsum("xyij,yj->xyi", cams, pts), rtol=1e-13)
    np.testing.assert_allclose(k(cams[0, 0], pts[0]), cams[0, 0] @ pts[0], rtol=1e-13)  # no batch


def test_shape_tuples_make_the_documented_symbols():
    k = kernels.compile(lambda M, s: M.det() * s, inputs={"M": (2, 2), "s": ()})
    assert [a.name for a in k.args] == ["M_0_0", "M_0_1", "M_1_0", "M_1_1", "s"]
    assert kernels.input_symbols("M", (2, 2)) == k.inputs.symbols[0]
    m = np.random.default_rng(2).standard_normal((6, 2, 2))
    np.testing.assert_allclose(k(m, 3.0), 3.0 * np.linalg.det(m), rtol=1e-12)
    t = kernels.compile(lambda T: T[0, 1, 1] - T[1, 0, 0], inputs={"T": (2, 2, 2)})
    x = np.arange(8.0).reshape(2, 2, 2)
    assert t(x) == x[0, 1, 1] - x[1, 0, 0]


def test_lists_and_arrays_of_symbols_are_inputs():
    u = sympy.symbols("u0:3")
    k = kernels.compile(u[0] * u[1] + u[2], inputs={"u": list(u)})
    assert k.inputs.shapes == ((3,),)
    assert k([[2.0, 3, 4], [1, 1, 1]]).tolist() == [10.0, 2.0]
    nested = kernels.compile(u[0] - u[2], inputs={"w": [[u[0], u[1]], [u[2], sympy.Symbol("z")]]})
    assert nested.inputs.shapes == ((2, 2),) and nested([[5.0, 0], [2, 0]]) == 3.0


def test_the_wrong_trailing_shape_is_named():
    k = kernels.compile(P * A, inputs={"P": P, "a": A})
    with pytest.raises(
        ValueError, match=r"input 'P': expected an array of shape batch \+ \(3, 4\), got shape \(5, 4, 3\)"
    ):
        k(np.zeros((5, 4, 3)), np.zeros(4))
    with pytest.raises(ValueError, match=r"input 'a': .* batch \+ \(4,\), got shape \(\)"):
        k(np.zeros((3, 4)), 1.0)
    with pytest.raises(ValueError, match=r"batch shapes do not broadcast \(P: \(2,\), a: \(3,\)\)"):
        k(np.zeros((2, 3, 4)), np.zeros((3, 4)))


def test_bad_calls_and_bad_inputs_are_named():
    k = kernels.compile(P * A, inputs={"P": P, "a": A})
    with pytest.raises(TypeError, match="takes 2 inputs, 1 given"):
        k(np.zeros((3, 4)))
    with pytest.raises(TypeError, match="missing input 'a'"):
        k(P=np.zeros((3, 4)))
    with pytest.raises(TypeError, match="no input 'b'"):
        k(np.zeros((3, 4)), b=np.zeros(4))
    with pytest.raises(TypeError, match="'P' given by position and by name"):
        k(np.zeros((3, 4)), P=np.zeros((3, 4)))
    with pytest.raises(TypeError, match="input 'P': expected numbers"):
        k(np.full((3, 4), "x"), np.zeros(4))
    x = sympy.Symbol("x")
    with pytest.raises(TypeError, match="exactly one of them"):
        kernels.compile(x, [x], inputs={"x": x})
    with pytest.raises(TypeError, match="exactly one of them"):
        kernels.compile(x)
    with pytest.raises(TypeError, match="input 'u': entries must be sympy Symbols"):
        kernels.compile(x, inputs={"u": [x, x + 1]})
    with pytest.raises(ValueError, match="input 'M': a shape is a tuple of positive ints"):
        kernels.compile(x, inputs={"M": (0, 2), "x": x})
    with pytest.raises(ValueError, match="repeat a symbol"):
        kernels.compile(x, inputs={"a": x, "b": [x]})
    with pytest.raises(ValueError, match="free symbols not in args: y"):
        kernels.compile(x * sympy.Symbol("y"), inputs={"x": x})
    with pytest.raises(TypeError, match="positional"):
        kernels.compile(x, [x])(x=1.0)


def test_complex_inputs_and_the_mpmath_backend():
    z = sympy.Matrix(sympy.symbols("z0:2"))
    k = kernels.compile(z[0] * z[1], inputs={"z": z})
    assert k(np.array([1j, 2.0])) == 2j
    m = kernels.compile(sympy.pi * z[0] + z[1], inputs={"z": z}, backend="mpmath", dps=30)
    value = m(np.array([1, 0], dtype=object))
    with mpmath.workdps(30):
        assert mpmath.almosteq(value[()], mpmath.pi, 1e-29)


def test_large_batches_run_in_blocks_with_the_flat_values():
    x = sympy.Matrix(sympy.symbols("x0:3"))
    k = kernels.compile(x[0] * x[1] - x[2] ** 3, inputs={"x": x})
    pts = np.random.default_rng(3).standard_normal((2 * CHUNK + 5, 3))
    np.testing.assert_array_equal(k(pts), pts[:, 0] * pts[:, 1] - pts[:, 2] ** 2 * pts[:, 2])
