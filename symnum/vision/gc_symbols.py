"""The symbols of the Grassmann–Cayley calibration equations and the decorator that compiles each
equation once to a shaped batched kernel (Bondyfalat 2000, Part II; spec part2-3 §2 conventions).
"""

import functools

import numpy as np
import sympy

from symnum import kernels

#: The map as a camera at infinity with vertical rays: (X, Y, Z, T) ↦ (X, Z, T) (spec §2.4, chapter 3).
MAP_CAMERA = np.array([[1.0, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


# ---- symbols and the one generic batched evaluator -------------------------------------------------------


def _vector(name, n):
    return sympy.Matrix([sympy.Symbol(f"{name}{i}") for i in range(1, n + 1)])


def _matrix(name, rows=3, cols=4):
    return sympy.Matrix(rows, cols, lambda r, c: sympy.Symbol(f"{name}{r + 1}{c + 1}"))


def _dot(x, y):
    return (x.T * y)[0]


def _det3(x, y, z):
    """The bracket |x, y, z| of three 3-vectors (determinant of the columns)."""
    return sympy.Matrix.hstack(x, y, z).det(method="berkowitz")


def _form(build):
    """Decorator: `build()` returns (exprs, [(input name, sympy.Matrix of symbols)]); the decorated
    function returns the shaped kernel, compiled once on first use; ``.symbolic()`` the built pair."""
    build = functools.cache(build)

    @functools.cache
    def kernel():
        exprs, inputs = build()
        return kernels.compile(exprs, inputs=dict(inputs))

    kernel.symbolic = build
    return kernel


def _linear_rows(expr, unknowns):
    """Coefficients of `expr` (affine in `unknowns`): [constant term, d/d u_1, …]."""
    zero = dict.fromkeys(unknowns, 0)
    return [sympy.expand(expr.subs(zero))] + [sympy.expand(sympy.diff(expr, u)) for u in unknowns]


P, Q, B = _matrix("P"), _matrix("Q"), _matrix("B")
PI, A_PT = _vector("pi", 4), _vector("a", 3)
U, V = _vector("u", 3), _vector("v", 3)
MP, MQ, MC = _vector("mp", 3), _vector("mq", 3), _vector("mc", 3)
X_CONST, L_PAR = _vector("x", 4), _vector("l", 4)
LAM, MU1, MU3, MU4 = sympy.symbols("lam mu1 mu3 mu4")
F_SYM = _matrix("f", 3, 3)


def _cols(m):
    return [m[:, i] for i in range(m.cols)]
