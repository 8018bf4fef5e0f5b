"""`_core.to_sympy` keeps the digits of mpmath numbers (\"mpmath keeps digits\"): at 50 digits π and e come
back as SymPy's to 50 digits, and the real and imaginary parts of a complex number get the precision a
real number gets alone, whatever the working precision."""

import mpmath
import pytest
import sympy as sp

from symnum.polys import _core


def test_fifty_digits_survive_the_conversion():
    with mpmath.workdps(50):
        z = _core.to_sympy(mpmath.mpc(mpmath.pi, mpmath.e))
        x = _core.to_sympy(+mpmath.pi)  # an mpf (mpmath.pi itself is a lazy constant)
    re, im = z.as_real_imag()
    for value, exact in ((re, sp.pi), (im, sp.E), (x, sp.pi)):
        assert abs(value - exact) < sp.Float("1e-48")


@pytest.mark.parametrize("prec", [54, 60, 100, 200])
def test_both_parts_of_a_complex_number_keep_a_real_numbers_precision(prec):
    with mpmath.workprec(prec):
        z = mpmath.mpc(mpmath.pi, mpmath.e)
        re, im = _core.to_sympy(z).as_real_imag()
        alone = _core.to_sympy(z.real)
    assert re._prec == im._prec == alone._prec
    assert re == alone
