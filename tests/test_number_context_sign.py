"""The number contexts' ``sign`` (DESIGN.md, "Numbers": an operation the contexts lack is added to them):
exact contexts decide it from SymPy's assumptions or say they cannot, float ones are ``numpy.sign``; the
geometric algebra's exp and rotor ask it for the sign of B²."""

import mpmath
import numpy as np
import pytest
import sympy

from symnum.algebra import Algebra, clifford
from symnum.numbers import EXACT, FLOAT, MPMATH, QQ, ZZ


def test_each_context_gives_minus_one_zero_or_one():
    x = sympy.Symbol("x", positive=True)
    assert [EXACT.sign(v) for v in (-(x**2) - 1, 0, sympy.sqrt(2) - sympy.Rational(141, 100))] == [-1, 0, 1]
    assert EXACT.sign(sympy.pi - sympy.Rational(355, 113)) == -1  # π < 355/113 by 2.7e-7
    np.testing.assert_array_equal(FLOAT.sign(np.array([-2.5, 0.0, 3.0])), [-1.0, 0.0, 1.0])
    assert [MPMATH.sign(mpmath.mpf(v)) for v in ("-1e-50", "0", "2")] == [-1, 0, 1]
    assert [ZZ.sign(ZZ.convert(v)) for v in (-3, 0, 7)] == [-1, 0, 1]
    assert [QQ.sign(QQ.convert(v)) for v in (sympy.Rational(-1, 3), 0, sympy.Rational(2, 9))] == [-1, 0, 1]


def test_an_undecidable_sign_is_an_error_naming_the_expression_and_the_operation():
    y = sympy.Symbol("y")
    with pytest.raises(ValueError, match=r"^cannot decide the sign of y; give the symbols real/positive"):
        EXACT.sign(y)
    alg = Algebra(3)
    with pytest.raises(ValueError, match=r"^rotor: cannot decide the sign of -y\*\*2"):
        clifford.rotor(y * alg.e12, sympy.pi / 3)
    with pytest.raises(ValueError, match=r"^exp: cannot decide the sign of -y\*\*2"):
        clifford.exp(y * alg.e12)


def test_exp_of_a_blade_follows_the_sign_of_its_square_in_every_context():
    e12 = Algebra(3).e12  # e12² = −1: cos + e12 sin
    st = Algebra(signature=(3, 1))  # e4² = −1
    e14 = st.vector([1, 0, 0, 0]) ^ st.vector([0, 0, 0, 1])
    half = sympy.Rational(1, 2)
    exact = clifford.exp(half * e12)
    assert exact[""] == sympy.cos(half) and exact["e12"] == sympy.sin(half)
    mp = clifford.exp(mpmath.mpf("0.5") * e12)
    assert abs(mp[""] - mpmath.cos(0.5)) < 1e-15 and abs(mp["e12"] - mpmath.sin(0.5)) < 1e-15
    boost = clifford.exp(half * e14)  # (e1 e4)² = +1 with e4² = −1: cosh + B sinh
    assert sympy.simplify(boost[""] - sympy.cosh(half)) == 0
