"""sympy → numpy/mpmath kernels: symbolic once, numeric many times.

:func:`compile` turns sympy expressions (a scalar, a list, a Matrix) into a :class:`Kernel` that evaluates
them on whole batches of float64/complex128 arguments with straight-line vectorised numpy code (after
common-subexpression elimination), or with mpmath at a chosen precision (``backend=``/``dps=``, or the
number context itself: ``context=FLOAT`` or ``MPMath(dps=30)``, :mod:`symnum.numbers`). Generated source
text is kept in a content-addressed cache, in memory and optionally on disk (:func:`cache_dir`).

Examples
--------
>>> import numpy as np, sympy
>>> from symnum import kernels
>>> a = sympy.Matrix(3, 3, sympy.symbols("a1:4 b1:4 c1:4"))
>>> bracket = kernels.compile(a.det(), list(a))
>>> points = np.random.default_rng(0).standard_normal((1000, 3, 3))
>>> values = bracket(*np.moveaxis(points.reshape(1000, 9), -1, 0))
>>> values.shape, bool(np.allclose(values, np.linalg.det(points)))
((1000,), True)

The same kernel with one shaped, batch-first input (checked and flattened at the kernel's door):

>>> bracket = kernels.compile(a.det(), inputs={"points": a})
>>> bool(np.allclose(bracket(points), np.linalg.det(points)))
True
"""

from .cache import cache_dir, cache_info, clear_cache
from .inputs import input_symbols
from .kernel import Kernel, compile

__all__ = ["compile", "Kernel", "input_symbols", "clear_cache", "cache_info", "cache_dir"]
