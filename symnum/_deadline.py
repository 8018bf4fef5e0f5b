"""The one "time left" of the package: a budget of seconds on a clock, checked by long loops.

The provers (:class:`symnum.proving.Deadline`, wall or CPU seconds, raising ``Timeout``) and the exact
solvers (:class:`symnum.polys.budget.Budget`, CPU seconds, raising ``SolverBudgetError``) subclass it,
each naming the error it raises. Public functions take ``timeout`` in seconds (DESIGN.md, "Arguments and
results"); :meth:`Deadline.of` turns that into a deadline, or passes on the deadline an outer call already
started, so nested calls share one budget.

Examples
--------
>>> d = Deadline(10.0)
>>> d.check()  # plenty of time left
>>> Deadline(0.0).expired, Deadline(None).expired
(True, False)
>>> Deadline.of(d) is d, Deadline.of(2.5).seconds
(True, 2.5)
>>> Deadline.of(-1)
Traceback (most recent call last):
    ...
ValueError: timeout must be a number of seconds >= 0 or None, got -1
"""

import numbers
import time

__all__ = ["Deadline"]


class Deadline:
    """`seconds` (None: no limit) measured on `clock` from now; :meth:`check` raises :attr:`error` once spent.

    Parameters
    ----------
    seconds : float or None
        The budget.
    clock : callable, optional
        ``time.perf_counter`` (wall time) unless the subclass says otherwise; ``time.process_time`` counts
        this process's CPU seconds, which the load of a shared machine does not change.
    """

    #: the exception :meth:`check` raises (subclasses name their own)
    error = TimeoutError
    clock = staticmethod(time.perf_counter)

    def __init__(self, seconds=None, clock=None):
        if clock is not None:
            self.clock = clock
        self.seconds = seconds
        self.start = self.clock()

    @classmethod
    def of(cls, timeout):
        """A deadline for a ``timeout=`` argument: seconds or None, or a deadline already running."""
        if hasattr(timeout, "check"):
            return timeout
        if timeout is not None and (
            not isinstance(timeout, numbers.Real) or isinstance(timeout, bool) or not timeout >= 0
        ):
            raise ValueError(f"timeout must be a number of seconds >= 0 or None, got {timeout!r}")
        return cls(None if timeout is None else float(timeout))

    @property
    def expired(self):
        return self.seconds is not None and self.clock() - self.start >= self.seconds

    def elapsed(self):
        return self.clock() - self.start

    def message(self):
        return f"time budget of {self.seconds} s spent"

    def check(self):
        if self.expired:
            raise self.error(self.message())
