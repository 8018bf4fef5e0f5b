"""The errors of :mod:`symnum.polys` in one module (as SymPy's ``polyerrors``): the exact engine's (a ring
or a conversion refused, an inexact division) and the solvers'; each one a :class:`symnum.errors.SymnumError`,
the bad-input one a :class:`symnum.errors.InputError`."""

import numpy as np

from symnum import errors
from symnum.errors import SymnumError

__all__ = [
    "SolverError",
    "PositiveDimensionalError",
    "InconsistentSystemError",
    "IllPosedError",
    "SolverBudgetError",
    "InputError",
    "SingularBlockError",
    "RingError",
    "UnknownVariableError",
    "ExactDivisionError",
    "NotPolynomialError",
]


class SolverError(SymnumError, ValueError):
    """The system cannot be solved as posed; the message says why."""


class PositiveDimensionalError(SolverError):
    """The solution set has positive dimension (infinitely many roots)."""


class InconsistentSystemError(SolverError):
    """The system has no (affine) root: 1 lies in the ideal."""


class IllPosedError(SolverError):
    """The numerical method could not decide (no clear rank gap, roots not recovered to tolerance)."""


class SolverBudgetError(SolverError):
    """A route reached its cap (degree, matrix size or time) before deciding: nothing is claimed about the
    system; another route (``method="groebner"``, a larger budget) may decide it."""


class InputError(errors.InputError, SolverError):
    """An equation is not a polynomial with finite numeric coefficients in the unknowns; the message names
    it (index and expression). A :class:`symnum.errors.InputError` and a :class:`SolverError`."""


class SingularBlockError(SymnumError, np.linalg.LinAlgError):
    """D (or Δ) is singular: roots at infinity, a non-generic system, or a positive-dimensional one."""


class RingError(SymnumError, TypeError):
    """Elements of two different rings combined, or a value a ring cannot hold."""


class UnknownVariableError(SymnumError, KeyError):
    """A symbol that is not a variable (nor a parameter) of the ring."""

    def __str__(self):
        return str(self.args[0])


class ExactDivisionError(SymnumError, ArithmeticError):
    """A division that is not exact in the ring."""


class NotPolynomialError(SymnumError, ValueError):
    """An expression that is not a polynomial (a float, a root, a function, a negative power …)."""
