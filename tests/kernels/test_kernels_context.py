"""compile(..., context=): a kernel's numbers as a symnum.numbers context (FLOAT, MPMath(dps=...), MPMATH at
the precision in force), the same kernels as backend=/dps= give, and contradictions refused."""

import mpmath
import numpy as np
import pytest
import sympy

from symnum import kernels
from symnum.numbers import EXACT, FLOAT, MPMATH, MPMath

x, y = sympy.symbols("x y")
EXPR = sympy.sqrt(x) * sympy.pi + sympy.Rational(1, 3) * y


def test_a_context_gives_the_kernel_its_backend_names():
    xs, ys = np.array([0.5, 2.0, 9.0]), np.array([1.0, -3.0, 0.25])
    by_name = kernels.compile(EXPR, [x, y], backend="mpmath", dps=30)
    by_context = kernels.compile(EXPR, [x, y], context=MPMath(dps=30))
    assert by_context.backend == "mpmath" and by_context.dps == 30 and by_context.context == MPMath(dps=30)
    assert by_name.context == by_context.context and by_name.source is by_context.source
    assert list(by_context(xs, ys)) == list(by_name(xs, ys))  # the same mpmath numbers, bit for bit
    floats = kernels.compile(EXPR, [x, y], context=FLOAT)
    assert floats.backend == "numpy" and floats.dps is None and floats.context is FLOAT
    assert np.array_equal(floats(xs, ys), kernels.compile(EXPR, [x, y])(xs, ys))
    assert kernels.compile(EXPR, [x, y]).context is FLOAT and by_name.backend == "mpmath"


def test_mpmath_follows_the_precision_in_force_at_each_call():
    k = kernels.compile(sympy.pi * x, [x], context=MPMATH)
    values = {}
    for dps in (20, 60):
        with mpmath.workdps(dps):
            values[dps] = k(1)[()]
            assert k.dps == dps and values[dps] == +mpmath.pi  # pi rounded to the digits in force
    with mpmath.workdps(80):
        assert abs(values[20] - mpmath.pi) > mpmath.mpf(10) ** -25 and abs(values[60] - mpmath.pi) < 1e-59


def test_contradictions_and_other_contexts_are_refused():
    with pytest.raises(ValueError, match="backend='numpy' contradicts context=MPMath"):
        kernels.compile(x, [x], backend="numpy", context=MPMath(dps=30))
    with pytest.raises(ValueError, match=r"dps with context=MPMATH: give the digits in the context"):
        kernels.compile(x, [x], context=MPMATH, dps=30)
    with pytest.raises(ValueError, match="context must be FLOAT or an MPMath context, got EXACT"):
        kernels.compile(x, [x], context=EXACT)
    with pytest.raises(ValueError, match="backend must be one of"):
        kernels.compile(x, [x], backend="jax")
