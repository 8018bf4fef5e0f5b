"""The result of a proving method: :class:`Proof`, and the cooperative :class:`Deadline`."""

import time
from dataclasses import asdict, dataclass, field

from symnum.errors import SymnumError

STATUSES = ("proved", "disproved", "unknown", "timeout")


class Timeout(SymnumError):
    """Raised by :meth:`Deadline.check` when the time budget of a method is spent."""


class Deadline:
    """A cooperative time budget: long loops call :meth:`check` between sympy calls.

    Examples
    --------
    >>> d = Deadline(10.0)
    >>> d.check()  # plenty of time left
    >>> Deadline(0.0).expired
    True
    """

    def __init__(self, seconds=None, clock=time.perf_counter):
        self.clock = clock  # time.process_time in a worker: a budget of CPU seconds, whatever the load
        self.start = clock()
        self.seconds = seconds

    @property
    def expired(self):
        return self.seconds is not None and self.clock() - self.start >= self.seconds

    def check(self):
        if self.expired:
            raise Timeout(f"time budget of {self.seconds} s spent")

    def elapsed(self):
        return self.clock() - self.start


@dataclass
class Proof:
    """What a method concluded about a statement.

    Attributes
    ----------
    statement : str
        Name of the statement.
    method : str
        ``wu``, ``groebner``, ``area``, ``binomial`` or ``numeric``.
    status : str
        ``proved``, ``disproved``, ``unknown`` or ``timeout``.
    ndg : list of str
        Non-degeneracy conditions the proof needs (polynomials or their geometric meaning).
    certificate : list of str
        A checkable certificate (remainders, a Gröbner basis, an exponent combination) as text.
    trace : list of str
        Readable steps.
    seconds : float
        Wall time of the method.
    reason : str
        Why the status is ``unknown`` or ``disproved`` (or a one-line summary).
    """

    statement: str
    method: str
    status: str
    ndg: list = field(default_factory=list)
    certificate: list = field(default_factory=list)
    trace: list = field(default_factory=list)
    seconds: float = 0.0
    reason: str = ""

    def __post_init__(self):
        if self.status not in STATUSES:
            raise ValueError(f"status must be one of {STATUSES}, not {self.status!r}")

    def __str__(self):
        lines = [f"{self.statement} [{self.method}]: {self.status} in {self.seconds:.3f} s"]
        if self.reason:
            lines.append(f"  {self.reason}")
        if self.ndg:
            lines.append("  non-degeneracy conditions:")
            lines += [f"    {c}" for c in self.ndg]
        if self.trace:
            lines.append("  trace:")
            lines += [f"    {t}" for t in self.trace]
        if self.certificate:
            lines.append("  certificate:")
            lines += [f"    {c}" for c in self.certificate]
        return "\n".join(lines)

    def to_dict(self):
        return asdict(self)
