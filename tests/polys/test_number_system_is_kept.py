"""A matrix keeps the number system of its input (DESIGN.md, one algorithm over several number systems):
real float coefficients give real float64 matrices, a sparse Macaulay matrix gives a plain numpy Schur
complement, a permuted Macaulay matrix keeps its type, and the roots-at-infinity test (Remark 4) answers the
same over the rationals, floats and mpmath."""

import mpmath
import numpy as np
import pytest
import scipy.sparse as sps
import sympy as sp

from symnum.polys import _core, _linalg
from symnum.polys.quotient import multiplication_matrix
from symnum.polys.resultants import has_roots_at_infinity, macaulay_matrix

x, y = sp.symbols("x y")
# roots x = ±√(3/2), y = ±√x (dyadic coefficients: exact in floats)
SYSTEM = [x**2 - sp.Rational(3, 2), y**2 - x]
F0 = x + 2 * y


def _floats(polys):
    """The same polynomials with Float coefficients (the exponents stay integers)."""
    return [sum(sp.Float(c) * x**i * y**j for (i, j), c in sp.Poly(p, x, y).terms()) for p in polys]


def test_real_float_coefficients_stay_real():
    assert all(type(c) is float for c in _core.terms(_floats(SYSTEM), [x, y])[0].values())
    given = [{(2, 0): 1.0, (0, 0): np.float64(-1.5)}, {(0, 2): 1.0, (1, 0): -1.0}]
    assert all(type(c) is float for t in _core.terms(given, [x, y]) for c in t.values())
    exact = _linalg.to_dense(macaulay_matrix(SYSTEM, [x, y], f0=F0, format="sympy").matrix)
    for fmt in ("dense", "sparse"):
        m = macaulay_matrix(_floats(SYSTEM), [x, y], f0=F0, format=fmt).matrix
        assert m.dtype == np.float64
        np.testing.assert_array_equal(_linalg.to_dense(m), exact)
    assert not np.iscomplexobj(multiplication_matrix(_floats(SYSTEM), [x, y], f0=F0, format="dense"))


def test_schur_complement_of_a_sparse_macaulay_matrix_is_an_array():
    dense = multiplication_matrix(macaulay_matrix(_floats(SYSTEM), [x, y], f0=F0, format="dense"))
    m = multiplication_matrix(macaulay_matrix(_floats(SYSTEM), [x, y], f0=F0, format="sparse"))
    assert type(m) is np.ndarray  # not numpy.matrix (sparse − dense is one)
    assert m[:, 0].shape == (4,)
    np.testing.assert_allclose(m, dense, rtol=0, atol=1e-13)
    xs = np.array([np.sqrt(1.5), -np.sqrt(1.5)], dtype=complex)
    f0_at_roots = [a + 2 * s * np.sqrt(a) for a in xs for s in (1, -1)]
    np.testing.assert_allclose(
        np.sort_complex(np.linalg.eigvals(m)), np.sort_complex(f0_at_roots), atol=1e-12
    )


@pytest.mark.parametrize("fmt", ["sympy", "dense", "sparse", "mpmath"])
def test_reorder_keeps_the_matrix_type_and_permutes_the_entries(fmt):
    system = SYSTEM if fmt == "sympy" else _floats(SYSTEM)
    mac = macaulay_matrix(system, [x, y], f0=F0, format=fmt)
    d = mac.delta
    rows = list(mac.rows[:d][::-1]) + list(mac.rows[d:][::-1])
    cols = list(mac.cols[:d][::-1]) + list(mac.cols[d:][::-1])
    new = mac.reorder(rows=rows, cols=cols)
    assert type(new.matrix) is type(mac.matrix)
    old = _linalg.to_dense(mac.matrix)
    pr = [mac.rows.index(r) for r in rows]
    pc = [mac.cols.index(c) for c in cols]
    np.testing.assert_array_equal(_linalg.to_dense(new.matrix), old[np.ix_(pr, pc)])
    if fmt == "sparse":
        assert sps.issparse(new.matrix)


def _mp_terms(polys):
    return [{m: mpmath.mpf(c.p) / c.q for m, c in t.items()} for t in _core.terms(polys, [x, y])]


@pytest.mark.parametrize(
    ("system", "at_infinity"),
    [
        ([x**2 + sp.Rational(1, 3) * y**2 - 1, x * y - 2], False),
        ([x * y - sp.Rational(1, 3) * x**2, x - 2], True),  # x(y − x/3) and x: the point (0 : 1)
    ],
)
def test_roots_at_infinity_agree_over_the_number_systems(system, at_infinity):
    assert has_roots_at_infinity(system, [x, y]) is at_infinity
    assert has_roots_at_infinity(_floats(system), [x, y]) is at_infinity
    mp = _mp_terms(system)
    assert _core.number_context(_core.terms(mp, [x, y])).name == "mpmath"
    assert has_roots_at_infinity(mp, [x, y]) is at_infinity
