"""Comparison of a computed value with a printed one (one row of the reproduction report).

A check ends in one of three states: ``pass`` (ours agrees with the printed value), ``known`` (it differs,
as ``expected_difference`` says it does, and agrees with the ``corrected`` value when one is given) or
``fail``. A check marked ``expected_difference`` that agrees with the printed value fails too: the mark is
stale, and a mark that can never be wrong would hide the next regression.
"""

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

STATUSES = ("pass", "known", "fail")


class Repetitions:
    """The values of one quantity over seeded repetitions of an experiment; the harness turns their spread
    into the band a ``compare = "band"`` check holds the printed value to.

    Parameters
    ----------
    values : array_like, shape ``(n,) + shape``
        One row per repetition.

    Examples
    --------
    >>> reps = Repetitions([1.0, 1.2, 0.9, 1.1, 1.0])
    >>> reps.n, round(float(reps.center()), 3)
    (5, 1.04)
    >>> [round(float(v), 3) for v in reps.band("mean", 0.95)]
    [0.898, 1.182]

    A mean and a standard deviation over ``n`` trials (too many to keep) band the same way:

    >>> [round(float(v), 3) for v in Repetitions.from_summary(1.04, 0.114, 5).band("mean", 0.95)]
    [0.898, 1.182]
    """

    def __init__(self, values):
        values = np.asarray(values, dtype=float)
        if values.ndim == 0 or len(values) < 2:
            raise ValueError(f"Repetitions: need at least 2 repetitions, got shape {values.shape}")
        self.values = values
        self.n = len(values)
        self._summary = None

    @classmethod
    def from_summary(cls, mean, std, n):
        """From the mean and standard deviation (ddof = 1) of `n` repetitions (linear scale only)."""
        if n < 2:
            raise ValueError(f"Repetitions.from_summary: need n >= 2, got {n}")
        out = cls.__new__(cls)
        out.values = np.asarray(mean, dtype=float)[None]  # one row standing for the mean, for shapes
        out.n = int(n)
        out._summary = (np.asarray(mean, dtype=float), np.asarray(std, dtype=float))
        return out

    def _stats(self, scale):
        if self._summary is not None:
            if scale != "linear":
                raise ValueError("a band from a summary (mean, std) is on a linear scale only")
            return self._summary
        x = _to(scale, self.values)
        return np.mean(x, axis=0), np.std(x, axis=0, ddof=1)

    def center(self, scale="linear"):
        """The mean (``scale="log"``: the geometric mean)."""
        return _from(scale, self._stats(scale)[0])

    def band(self, kind, level, scale="linear"):
        """``(low, high)``: Student-t band of the mean (``kind="mean"``) or for one more realisation
        (``kind="single"``), at confidence `level` per element, on a linear or log axis."""
        from scipy.stats import t

        mean, std = self._stats(scale)
        spread = std / np.sqrt(self.n) if kind == "mean" else std * np.sqrt(1 + 1 / self.n)
        half = t.ppf((1 + level) / 2, self.n - 1) * spread
        return _from(scale, mean - half), _from(scale, mean + half)

    def __repr__(self):
        return f"Repetitions(n={self.n}, center={self.center()!r})"


def _to(scale, x):
    if scale == "log":
        if np.any(x <= 0):
            raise ValueError("a log-scale band needs positive repetitions")
        return np.log(x)
    return x


def _from(scale, x):
    return np.exp(x) if scale == "log" else x


@dataclass(frozen=True)
class CheckResult:
    """Outcome of one check: printed value, ours, their difference, the tolerance and its origin, the status.

    ``passed`` is False only for ``status == "fail"``; ``known`` (a documented difference) does not fail the
    run but is listed in the report's summary with its reason.
    """

    name: str
    expected: object
    got: object
    difference: object
    tolerance: str
    passed: bool
    message: str = ""
    status: str = ""
    origin: str = ""
    expected_difference: str = ""
    corrected: object = None
    repetitions: int = None

    def __post_init__(self):
        if not self.status:
            object.__setattr__(self, "status", "pass" if self.passed else "fail")

    def as_dict(self):
        """JSON-ready form (numbers as floats or ints, arrays as lists)."""
        return {
            "name": self.name,
            "expected": self.expected,
            "got": plain(self.got),
            "difference": plain(self.difference),
            "tolerance": self.tolerance,
            "origin": self.origin,
            "passed": self.passed,
            "status": self.status,
            "expected_difference": self.expected_difference,
            "corrected": self.corrected,
            "repetitions": self.repetitions,
            "message": self.message,
        }


def plain(value):
    """Turn numpy, sympy and Fraction values into JSON-ready Python values.

    Examples
    --------
    >>> import numpy as np, sympy
    >>> plain(np.array([1.5, 2.0])), plain(sympy.Rational(1, 2)), plain(sympy.Integer(3))
    ([1.5, 2.0], 0.5, 3)
    """
    if isinstance(value, (bool, str, type(None))):
        return value
    if isinstance(value, Repetitions):
        return plain(value.center())
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return [plain(v) for v in value.tolist()] if value.ndim else plain(value.item())
    if isinstance(value, (np.bool_,)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if getattr(value, "is_Integer", False):
        return int(value)
    try:
        number = complex(value)
    except (TypeError, ValueError):
        return str(value)
    return number.real if number.imag == 0 else [number.real, number.imag]


def compare(check, got):
    """Compare our value `got` with the printed value of `check` (a :class:`Check`).

    Returns
    -------
    CheckResult

    Examples
    --------
    >>> from symnum.reproduce.expected import Check
    >>> compare(Check("x", [1.0, 2.0], tolerance=1e-3), [1.0004, 2.0]).status
    'pass'
    >>> compare(Check("x", 364, compare="equal", expected_difference="erratum", corrected=455), 455).status
    'known'
    """
    reps = got.n if isinstance(got, Repetitions) else None
    agrees, diff, tol, message = _agreement(check, check.expected, got)
    if check.baseline_check is not None:
        message = f"as the change from {check.baseline}" + (f"; {message}" if message else "")
    status = "pass" if agrees else "fail"
    if check.expected_difference:
        status, message = _known(check, got, agrees, message)
    return CheckResult(
        check.name,
        check.expected,
        got,
        diff,
        tol,
        status != "fail",
        message,
        status,
        check.origin,
        check.expected_difference,
        check.corrected,
        reps,
    )


def _known(check, got, agrees, message):
    """A marked difference: it must still differ, and match the corrected value when there is one."""
    if agrees:
        return "fail", "agrees with the printed value: the expected_difference mark is stale (remove it)"
    if check.corrected is None:
        return "known", message
    ok, diff, tol, why = _agreement(check, check.corrected, got)
    if ok:
        return "known", message
    return "fail", f"differs from the corrected value {plain(check.corrected)} by {plain(diff)} ({tol}){why}"


def _agreement(check, printed, got):
    """``(agrees, difference, tolerance text, message)`` of ours against one printed value."""
    if check.compare == "equal":
        return _exact(got) == _exact(printed), None, "exact", ""
    if check.compare == "band":
        if not isinstance(got, Repetitions):
            return False, None, "-", f"compare 'band' needs Repetitions, got {type(got).__name__}"
    elif isinstance(got, Repetitions):
        return False, None, "-", f"compare {check.compare!r} needs one value, got Repetitions"
    try:
        ours = np.asarray(_numeric(got.values if isinstance(got, Repetitions) else got), dtype=float)
    except (TypeError, ValueError) as exc:
        return False, None, "-", f"not numeric: {exc}"
    target = np.asarray(printed, dtype=float)
    if check.baseline_check is not None:
        target = target - np.asarray(check.baseline_check.expected, dtype=float)
    shape = ours.shape[1:] if isinstance(got, Repetitions) else ours.shape
    if shape != target.shape:
        return False, None, "-", f"shape {shape} differs from the printed shape {target.shape}"
    if not np.all(np.isfinite(ours)):
        return False, None, "-", "not finite"
    return _numeric_verdict(check, got, ours, target)


def _numeric_verdict(check, got, ours, printed):
    rounding = printed_rounding(check, printed)
    if check.baseline_check is not None:  # the change between two printed values: both roundings
        base = check.baseline_check
        rounding = printed_rounding(check, np.asarray(check.expected, float)) + printed_rounding(
            base, np.asarray(base.expected, float)
        )
    if check.compare == "close":
        diff = np.abs(ours - printed)
        bound = rounding + check.tolerance * (check.decimals is None) + check.rtol * np.abs(printed)
        return bool(np.all(diff <= bound)), _scalar(diff.max()), _tol_text(check, bound), ""
    if check.compare in ("order", "magnitude"):
        if np.any(printed == 0):
            return False, None, "-", f"compare {check.compare!r} needs nonzero printed values"
        ratio = ours / printed if check.compare == "order" else np.abs(ours) / np.abs(printed)
        inside = (ratio <= check.factor) & (ratio >= 1 / check.factor)
        worst = ratio.flat[np.argmax(np.abs(np.log(np.abs(ratio) + 1e-300)))]
        message = "" if check.compare == "magnitude" or np.all(ratio > 0) else "sign differs"
        return bool(np.all(inside)), _scalar(worst), _tol_text(check), message
    if check.compare == "band":
        # `level` holds for the whole check: each of its m numbers gets 1 - (1 - level)/m (Bonferroni)
        each = 1 - (1 - check.level) / max(1, printed.size)
        low, high = got.band(check.band, each, check.scale)
        inside = (printed >= low - rounding) & (printed <= high + rounding)
        center = got.center(check.scale)
        text = f"{check.level:.0%} band [{_fmt(low)}, {_fmt(high)}] of {got.n} reps"
        return bool(np.all(inside)), _scalar(np.abs(center - printed).max()), text, ""
    diff = ours - printed
    if check.compare == "at_most":
        return bool(np.all(diff <= check.tolerance)), _scalar(diff.max()), _tol_text(check), ""
    return bool(np.all(diff >= -check.tolerance)), _scalar(diff.min()), _tol_text(check), ""


def printed_rounding(check, printed):
    """Half a unit of the last printed digit of each printed number (0 when the precision is not given).

    Examples
    --------
    >>> from symnum.reproduce.expected import Check
    >>> printed_rounding(Check("x", 0, significant=5), np.array([2.0570e-7, -6.8108e-3])).tolist()
    [5e-12, 5e-08]
    """
    if check.decimals is not None:
        return np.full(np.shape(printed), 0.5 * 10.0**-check.decimals)
    if check.significant is not None:
        exponent = np.floor(np.log10(np.where(printed == 0, 1.0, np.abs(printed))))
        # round() strips the float noise of 10.0**k (e.g. 5.000000000000001e-12)
        return np.vectorize(lambda e: float(f"{0.5 * 10.0 ** (e - check.significant + 1):.6g}"))(exponent)
    return np.zeros(np.shape(printed))


def _tol_text(check, bound=None):
    if check.compare == "order":
        return f"same sign, ratio within x{check.factor:g}"
    if check.compare == "magnitude":
        return f"|ratio| within x{check.factor:g}"
    if check.compare in ("at_most", "at_least"):
        sign = "<=" if check.compare == "at_most" else ">="
        return f"{sign} printed" + (f" (slack {check.tolerance:g})" if check.tolerance else "")
    if check.decimals is not None:
        return f"abs {0.5 * 10.0**-check.decimals:g}"
    if check.significant is not None:
        return f"{check.significant} significant digits (abs <= {np.max(bound):.3g})"
    parts = [f"abs {check.tolerance:g}"] if check.tolerance else []
    parts += [f"rel {check.rtol:g}"] if check.rtol else []
    return " + ".join(parts) or "abs 0"


def _fmt(value):
    values = np.atleast_1d(value)
    text = ", ".join(f"{v:.4g}" for v in values.ravel()[:3])
    return text + (", ..." if values.size > 3 else "")


def _numeric(value):
    if isinstance(value, np.ndarray):
        return value
    if isinstance(value, (list, tuple)):
        return [_numeric(v) for v in value]
    return float(value)


def _exact(value):
    """Normal form for exact comparison: ints, Fractions, strings, bools, nested lists."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return [_exact(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (str, int, Fraction)):
        return value
    if isinstance(value, np.integer):
        return int(value)
    if getattr(value, "is_Rational", False):
        return Fraction(int(value.p), int(value.q))
    if isinstance(value, (float, np.floating)) and math.isfinite(value) and float(value).is_integer():
        return int(value)
    return value


def _scalar(value):
    return float(value)


def sample_count_bound(count, sampled, total, level=0.95):
    """The count over `total` cases that a sample allows: `count` itself when every case ran, else the
    upper end of the Clopper–Pearson interval of the proportion `count`/`sampled` at `level`, times
    `total` (rounded down).

    A quick run of a corpus item proves a sample only; compared with a published count ("at least"), the
    check then says that the published count is not above what the sample allows.

    Parameters
    ----------
    count : int
        Cases of the sample that succeeded.
    sampled, total : int
        Size of the sample and of the whole corpus.
    level : float
        Confidence level of the two-sided interval.

    Returns
    -------
    int

    Examples
    --------
    >>> sample_count_bound(228, 231, 231), sample_count_bound(10, 11, 231), sample_count_bound(7, 8, 104)
    (228, 230, 103)
    """
    if sampled == total:
        return count
    from scipy.stats import beta

    upper = 1.0 if count == sampled else beta.ppf(1 - (1 - level) / 2, count + 1, sampled - count)
    return int(upper * total)
