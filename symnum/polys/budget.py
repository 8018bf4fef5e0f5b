"""The exact solvers' time budget: CPU seconds of this process, raising :class:`SolverBudgetError`.

Examples
--------
>>> Budget(None).check()
>>> Budget(0.0).expired
True
>>> Budget.of(0.0).check()
Traceback (most recent call last):
    ...
symnum.polys.errors.SolverBudgetError: the Gröbner basis did not finish within the budget of 0.0 s
"""

import time

from symnum._deadline import Deadline

from .errors import SolverBudgetError

__all__ = ["Budget", "budget_of"]


class Budget(Deadline):
    """A time budget (CPU seconds of this process) checked in the Gröbner loop; raises SolverBudgetError."""

    error = SolverBudgetError
    # CPU seconds: the wall clock of a loaded machine (5 engineers on 2 cores) would spend it for others
    clock = staticmethod(time.process_time)

    def message(self):
        return f"the Gröbner basis did not finish within the budget of {self.seconds} s"


def budget_of(timeout):
    """The :class:`Budget` of a ``timeout=`` argument (seconds or a running deadline), None for no limit
    (the loops then skip the clock)."""
    return None if timeout is None else Budget.of(timeout)
