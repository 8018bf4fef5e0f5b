"""The errors of the solvers in :mod:`symnum.polys` (one module, as SymPy's ``polyerrors``): each one a
:class:`symnum.errors.SymnumError`, the bad-input one a :class:`symnum.errors.InputError`."""

import numpy as np
import scipy.sparse.linalg  # noqa: F401  (sps.linalg)

from symnum import errors
from symnum.errors import SymnumError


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
