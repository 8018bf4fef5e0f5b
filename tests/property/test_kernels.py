"""Property tests of :func:`symnum.kernels.compile` on the hard inputs: random expressions, broadcasting
shapes (0-d, size-1 axes, empty batches), non-contiguous views, large (chunked) batches, non-finite values.

The property: a kernel's output has the shape ``broadcast(args) + kernel.shape`` and equals, element by
element, the same expressions evaluated by numpy one batch element at a time (``sympy.lambdify``),
non-finite values included — a NaN or inf in the output is where numpy puts one, never a finite number
made up.
"""

import numpy as np
import pytest
import sympy
from hypothesis import assume, given
from hypothesis import strategies as st

from symnum import kernels
from symnum.kernels import kernel as kernel_module

X, Y, Z = SYMBOLS = sympy.symbols("x y z")
LEAVES = st.sampled_from([X, Y, Z, sympy.Integer(2), sympy.Rational(1, 3), sympy.Integer(-1), sympy.pi])
UNARY = [sympy.sin, sympy.cos, sympy.exp, sympy.sqrt, sympy.log, sympy.Abs, sympy.tanh]


def _combine(children):
    return st.one_of(
        st.tuples(children, children).map(lambda p: p[0] + p[1]),
        st.tuples(children, children).map(lambda p: p[0] * p[1]),
        st.tuples(children, children).map(lambda p: p[0] / p[1]),
        st.tuples(children, children).map(lambda p: p[0] - p[1]),
        st.tuples(children, st.sampled_from([2, 3, 4, -1, -3, -4])).map(lambda p: p[0] ** p[1]),
        st.tuples(st.sampled_from(UNARY), children).map(lambda p: p[0](p[1])),
    )


EXPRS = st.recursive(LEAVES, _combine, max_leaves=8)
VALUES = st.sampled_from(
    [0.0, -0.0, 1.0, -1.5, 2.5, 1e-300, 1e300, -1e300, np.inf, -np.inf, np.nan, 0.5, -3.0]
)


@st.composite
def calls(draw):
    """(exprs, argument arrays): 1-3 expressions (scalar, list or 2x2 matrix) and broadcastable arrays."""
    shape_kind = draw(st.sampled_from(["scalar", "list", "matrix"]))
    count = {"scalar": 1, "list": draw(st.integers(1, 3)), "matrix": 4}[shape_kind]
    entries = [draw(EXPRS) for _ in range(count)]
    exprs = {
        "scalar": entries[0],
        "list": entries,
        "matrix": sympy.Matrix(2, 2, entries) if count == 4 else entries,
    }[shape_kind]
    batch = draw(st.lists(st.integers(0, 3), min_size=0, max_size=3))
    arrays = []
    for _ in SYMBOLS:
        # each argument broadcasts to `batch`: some axes dropped or of size 1
        shape = [d if draw(st.booleans()) else 1 for d in batch][draw(st.integers(0, len(batch))) :]
        size = int(np.prod(shape, dtype=int))
        vals = np.array(draw(st.lists(VALUES, min_size=size, max_size=size)), dtype=float).reshape(shape)
        if vals.ndim >= 2 and draw(st.booleans()):
            vals = np.ascontiguousarray(vals.swapaxes(0, 1)).swapaxes(0, 1)  # a non-contiguous view
        arrays.append(vals)
    return exprs, arrays


def _reference(exprs, arrays, dtype):
    """numpy, one batch element at a time, through sympy.lambdify (no CSE, sympy's own printer), on the
    inputs promoted as the kernel promotes them (complex128 for a complex kernel)."""
    f = sympy.lambdify(SYMBOLS, exprs, modules="numpy")
    batch = np.broadcast_shapes(*(a.shape for a in arrays))
    flat = [np.broadcast_to(a, batch).reshape(-1).astype(dtype) for a in arrays]
    with np.errstate(all="ignore"):
        rows = [
            np.asarray(f(*(v[i] for v in flat)), dtype=complex) for i in range(int(np.prod(batch, dtype=int)))
        ]
    return batch, rows


def _same(got, want):
    """Equal to rounding, with the same non-finite values (NaN where NaN, ±inf where ±inf; for complex
    values only where: IEEE leaves the parts of a complex infinity open, e.g. 1/0j or 0j**-1)."""
    if np.iscomplexobj(got) or np.iscomplexobj(want):
        got, want = np.asarray(got, complex), np.asarray(want, complex)
        bad_g, bad_w = ~np.isfinite(got), ~np.isfinite(want)
        if not np.array_equal(bad_g, bad_w):
            return False
        got, want = got[~bad_g], want[~bad_w]
    got, want = np.asarray(got, complex), np.asarray(want, complex)
    g, w = np.stack([got.real, got.imag]), np.stack([want.real, want.imag])
    nan_g, nan_w = np.isnan(g), np.isnan(w)
    if not np.array_equal(nan_g, nan_w):
        return False
    inf_g, inf_w = np.isinf(g), np.isinf(w)
    if not np.array_equal(inf_g, inf_w) or not np.array_equal(g[inf_g], w[inf_w]):
        return False
    fin = ~nan_g & ~inf_g
    return bool(np.all(np.abs(g[fin] - w[fin]) <= 1e-9 * np.maximum(1.0, np.abs(w[fin]))))


def _compile(exprs):
    entries = list(exprs) if isinstance(exprs, (list, sympy.MatrixBase)) else [exprs]
    if any(e.has(sympy.zoo) for e in entries):
        with pytest.raises(ValueError, match="zoo"):
            kernels.compile(exprs, list(SYMBOLS))
        return None
    return kernels.compile(exprs, list(SYMBOLS))


@given(calls())
def test_kernel_equals_numpy_elementwise_with_its_shapes(call):
    exprs, arrays = call
    k = _compile(exprs)
    assume(k is not None)
    with np.errstate(all="ignore"):
        out = k(*arrays)
    batch, rows = _reference(exprs, arrays, out.dtype)
    assert out.shape == batch + k.shape
    flat = out.reshape((-1,) + k.shape)
    for i, want in enumerate(rows):
        assert _same(flat[i], np.broadcast_to(want, k.shape)), (
            exprs,
            [a.ravel()[:4] for a in arrays],
            flat[i],
            want,
        )


@given(calls())
def test_chunked_batches_equal_one_block(call):
    """Batches of ≥ 2·CHUNK elements run block by block: the result must not depend on it."""
    exprs, arrays = call
    k = _compile(exprs)
    assume(k is not None)
    reps = (
        2
        * kernel_module.CHUNK
        // max(1, int(np.prod(np.broadcast_shapes(*(a.shape for a in arrays)), dtype=int)))
        + 1
    )
    big = [
        np.ascontiguousarray(np.broadcast_to(a, np.broadcast_shapes(*(b.shape for b in arrays))).reshape(-1))
        for a in arrays
    ]
    big = [np.tile(a, reps) if a.size else a for a in big]
    with np.errstate(all="ignore"):
        whole = k(*big)
        pieces = [k(*(a[i : i + 7] for a in big)) for i in range(0, min(len(big[0]), 70), 7)]
    if len(big[0]):
        assert _same(whole[:70], np.concatenate(pieces)[:70])


def test_zoo_gets_a_clear_error():
    """Found: ``compile(1/x)`` is fine, but an expression sympy folded into ``zoo`` (``2/0``) raised a
    KeyError from deep inside sympy's printer."""
    with pytest.raises(ValueError, match="expression 1 contains zoo"):
        kernels.compile([X, X + sympy.Integer(2) / 0], [X])
    assert np.isinf(kernels.compile(sympy.oo * X, [X])(1.0)) and np.isnan(
        kernels.compile(sympy.nan, [X])(1.0)
    )
