"""The result of a proving method: :class:`Proof`, and the cooperative :class:`Deadline`."""

from dataclasses import asdict, dataclass, field

from symnum._deadline import Deadline as _Deadline
from symnum.errors import SymnumError

STATUSES = ("proved", "disproved", "unknown", "timeout")


class Timeout(SymnumError):
    """Raised by :meth:`Deadline.check` when the time budget of a method is spent."""


class Deadline(_Deadline):
    """A cooperative time budget: long loops call :meth:`check` between sympy calls; raises :class:`Timeout`.

    Wall seconds by default; the worker of :func:`symnum.proving.prove` passes ``time.process_time`` (a
    budget of CPU seconds, whatever the load). The provers' ``timeout=`` takes seconds or a running deadline
    (:meth:`of`).

    Examples
    --------
    >>> d = Deadline(10.0)
    >>> d.check()  # plenty of time left
    >>> Deadline(0.0).expired
    True
    """

    error = Timeout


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
