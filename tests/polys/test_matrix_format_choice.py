"""``format="auto"`` (`_core.default_format`): one notion of a small matrix: exact matrices stay exact
(sympy) exactly where float ones stay dense, and both leave for a sparse float matrix beyond; symbolic
matrices are always sympy, mpmath ones always mpmath."""

from symnum.polys import _core

SIZES = range(1, 3000)


def test_exact_stays_exact_where_float_stays_dense():
    for size in SIZES:
        exact, float_ = _core.default_format("exact", size), _core.default_format("float", size)
        assert float_ in ("dense", "sparse")
        assert (exact == "sympy") == (float_ == "dense"), size
        assert exact in ("sympy", float_)


def test_large_float_matrices_go_sparse_and_stay_sparse():
    formats = [_core.default_format("float", size) for size in SIZES]
    assert formats[0] == "dense" and formats[-1] == "sparse"
    first_sparse = formats.index("sparse")
    assert set(formats[first_sparse:]) == {"sparse"}


def test_symbolic_and_mpmath_keep_their_number_system():
    for size in SIZES:
        assert _core.default_format("symbolic", size) == "sympy"
        assert _core.default_format("mpmath", size) == "mpmath"
