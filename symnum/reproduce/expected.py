"""Printed values of a thesis: reading and validating ``papers/<thesis>/expected.toml``.

The file holds only numbers copied from the thesis (or from its spec, marked so in ``source``), never
computed ones. Every tolerance says where it comes from. Its layout::

    thesis = "richard2011"

    [items."fig-1.4".checks.q_rot]
    expected = [0, -1, -1, 0]      # number, nested list of numbers, string or boolean
    decimals = 0                   # printed precision: tolerance = half a unit of the last printed digit
    source = "ch. 1 §1.1.2, Fig. 1.4(b)"

Tolerances, by origin:

- ``decimals = k`` / ``significant = k``: the printed precision; the tolerance is half a unit of the last
  printed digit (``0.5·10^-k``, or per element ``0.5·10^(e−k+1)`` for a number ``m·10^e``).
- ``band = "mean" | "single"`` (``compare = "band"``): statistical; the item returns
  :class:`~symnum.reproduce.compare.Repetitions` and the harness computes the band from their spread: a
  Student-t confidence band of the mean (``mean``: the printed value is a mean over many trials) or a
  prediction band for one more realisation (``single``: the thesis prints one noisy run), at ``level``
  (default 0.95, for the whole check: Bonferroni over its numbers), on a linear or a ``scale = "log"``
  axis.
- ``tolerance`` / ``rtol`` / ``factor`` given by hand: only with ``derivation``, a sentence saying where
  the number comes from.

Comparisons (``compare``): ``close`` (|ours − printed| ≤ tolerance), ``equal`` (exact), ``order`` (same
sign and |ours| / |printed| within ``factor``), ``magnitude`` (the ratio of absolute values only — when a
sign is not meaningful, which ``derivation`` must say), ``at_most`` / ``at_least`` (a bound), ``band``.

A check that is known to differ from the thesis is not loosened until it passes: it keeps the printed
value and the tolerance its digits give, and says why it differs in ``expected_difference`` (the erratum
or the reason, also in ``ERRATA.md``). ``corrected`` may give the value that replaces the printed one
(from the thesis's own data or the spec, with ``corrected_source``): ours is then held to it.

Every problem is reported with the file, the key and what was wrong.
"""

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

import numpy as np

from symnum.errors import InputError
from symnum.reproduce.guard import ExpectedAccessError

COMPARES = ("close", "equal", "order", "magnitude", "at_most", "at_least", "band")
BANDS = ("mean", "single")
SCALES = ("linear", "log")
CHECK_KEYS = {
    "expected",
    "tolerance",
    "rtol",
    "compare",
    "factor",
    "source",
    "note",
    "derivation",
    "decimals",
    "significant",
    "band",
    "level",
    "scale",
    "expected_difference",
    "corrected",
    "corrected_source",
    "baseline",
}
ITEM_KEYS = {"checks", "source", "title", "note"}


class ExpectedFileError(InputError):
    """A malformed ``expected.toml``: the message names the file, the key and the problem."""


@dataclass(frozen=True)
class Check:
    """One printed value to compare with ours.

    Attributes
    ----------
    name : str
        Key of the value in the item's result dict.
    expected : object
        The printed value (number, nested list, string or bool).
    compare : str
        One of :data:`COMPARES` (see the module docstring).
    tolerance, rtol : float
        Absolute and relative tolerance of ``close``; the slack of ``at_most`` / ``at_least``.
    decimals, significant : int or None
        The printed precision, when the tolerance is half a unit of the last printed digit.
    band, level, scale :
        The statistical band of ``compare = "band"``.
    derivation : str
        Where a hand-given tolerance comes from.
    expected_difference : str
        Why ours is known to differ from the printed value (empty when it must agree).
    corrected : object or None
        The value ours is held to instead, when `expected_difference` names one.
    baseline : str
        Another check of the item: compare the printed change ``expected − baseline's expected`` (both
        printed) with ours — e.g. a noisy row against the printed noise-free row, when the two share a
        frame that ours does not.
    """

    name: str
    expected: object
    compare: str = "close"
    tolerance: float = 0.0
    rtol: float = 0.0
    factor: float = 10.0
    source: str = ""
    note: str = ""
    derivation: str = ""
    decimals: int = None
    significant: int = None
    band: str = ""
    level: float = 0.95
    scale: str = "linear"
    expected_difference: str = ""
    corrected: object = None
    corrected_source: str = ""
    baseline: str = ""
    baseline_check: object = None

    @property
    def origin(self):
        """One line saying where the tolerance comes from."""
        if self.compare == "equal":
            return "exact"
        if self.decimals is not None:
            return f"half a unit of the printed {_ordinal(self.decimals)} decimal" + _also(self.derivation)
        if self.significant is not None:
            return f"half a unit of the {_ordinal(self.significant)} printed significant digit" + _also(
                self.derivation
            )
        if self.compare == "band":
            kind = "mean of the repetitions" if self.band == "mean" else "one more realisation"
            return f"{self.level:.0%} {self.scale} band for the {kind}" + _also(self.derivation)
        if self.compare in ("at_most", "at_least") and not self.tolerance:
            return "the printed value is the bound" + _also(self.derivation)
        return self.derivation


@dataclass(frozen=True)
class ItemValues:
    """The printed values of one item: its checks in file order."""

    name: str
    checks: tuple = field(default_factory=tuple)
    source: str = ""
    title: str = ""


def load_expected(path):
    """Read and validate an ``expected.toml``.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    dict
        ``{"thesis": str, "items": {item name: ItemValues}}``.

    Raises
    ------
    ExpectedFileError
        Naming the file, the key and what was wrong.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "expected.toml"
    >>> _ = p.write_text('thesis = "t"\\n[items.a.checks.x]\\nexpected = 1.5\\ndecimals = 1\\n')
    >>> check = load_expected(p)["items"]["a"].checks[0]
    >>> check.tolerance, check.origin
    (0.05, 'half a unit of the printed 1st decimal')
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except ExpectedAccessError:
        raise  # an item's code asked for the printed values: not a problem of the file
    except OSError as exc:
        raise ExpectedFileError(f"{path}: cannot read: {exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ExpectedFileError(f"{path}: invalid TOML: {exc}") from None
    thesis = data.get("thesis")
    if not isinstance(thesis, str) or not thesis:
        raise ExpectedFileError(f"{path}: key 'thesis': expected the thesis name as a string, got {thesis!r}")
    unknown = set(data) - {"thesis", "items"}
    if unknown:
        raise ExpectedFileError(f"{path}: unknown top-level key(s) {sorted(unknown)}; allowed: thesis, items")
    items = data.get("items", {})
    if not isinstance(items, dict):
        raise ExpectedFileError(f"{path}: key 'items': expected a table of items")
    return {"thesis": thesis, "items": {name: _item(path, name, raw) for name, raw in items.items()}}


def _item(path, name, raw):
    where = f"{path}: [items.{name}]"
    if not isinstance(raw, dict):
        raise ExpectedFileError(f"{where}: expected a table, got {type(raw).__name__}")
    unknown = set(raw) - ITEM_KEYS
    if unknown:
        raise ExpectedFileError(f"{where}: unknown key(s) {sorted(unknown)}; allowed: {sorted(ITEM_KEYS)}")
    checks = raw.get("checks", {})
    if not isinstance(checks, dict) or not checks:
        raise ExpectedFileError(f"{where}: key 'checks': expected a non-empty table of checks")
    parsed = {key: _check(f"{path}: [items.{name}.checks.{key}]", key, val) for key, val in checks.items()}
    for key, check in parsed.items():
        if check.baseline:
            base = parsed.get(check.baseline)
            if base is None or base.baseline or np.shape(base.expected) != np.shape(check.expected):
                raise ExpectedFileError(
                    f"{path}: [items.{name}.checks.{key}]: key 'baseline': {check.baseline!r} must be another"
                    " check of the item, without a baseline, with a printed value of the same shape"
                )
            parsed[key] = dataclasses.replace(check, baseline_check=base)
    return ItemValues(name, tuple(parsed.values()), _text(where, raw, "source"), _text(where, raw, "title"))


def _check(where, name, raw):
    if not isinstance(raw, dict):
        raise ExpectedFileError(f"{where}: expected a table with 'expected', got {raw!r}")
    unknown = set(raw) - CHECK_KEYS
    if unknown:
        raise ExpectedFileError(f"{where}: unknown key(s) {sorted(unknown)}; allowed: {sorted(CHECK_KEYS)}")
    if "expected" not in raw:
        raise ExpectedFileError(f"{where}: key 'expected' is missing")
    expected = _value(where, raw, "expected")
    numeric = _is_numeric(expected)
    compare = raw.get("compare", "close" if numeric else "equal")
    if compare not in COMPARES:
        raise ExpectedFileError(f"{where}: key 'compare': {compare!r} is not one of {', '.join(COMPARES)}")
    if compare != "equal" and not numeric:
        raise ExpectedFileError(f"{where}: key 'compare': {compare!r} needs a numeric 'expected'")
    decimals = _count(where, raw, "decimals")
    significant = _count(where, raw, "significant")
    if decimals is not None and significant is not None:
        raise ExpectedFileError(f"{where}: give 'decimals' or 'significant', not both")
    tolerance = _nonnegative(where, raw, "tolerance", 0.0)
    rtol = _nonnegative(where, raw, "rtol", 0.0)
    factor = _nonnegative(where, raw, "factor", 10.0)
    derivation = _text(where, raw, "derivation")
    _require_origin(where, raw, compare, decimals, significant, derivation)
    band = raw.get("band", "")
    if compare == "band" and band not in BANDS:
        raise ExpectedFileError(f"{where}: compare 'band' needs band = {' or '.join(map(repr, BANDS))}")
    if compare != "band" and ("band" in raw or "level" in raw or "scale" in raw):
        raise ExpectedFileError(f"{where}: 'band', 'level' and 'scale' belong to compare = 'band'")
    scale = raw.get("scale", "linear")
    if scale not in SCALES:
        raise ExpectedFileError(f"{where}: key 'scale': {scale!r} is not one of {', '.join(SCALES)}")
    level = raw.get("level", 0.95)
    if isinstance(level, bool) or not isinstance(level, (int, float)) or not 0 < level < 1:
        raise ExpectedFileError(f"{where}: key 'level': expected a probability in (0, 1), got {level!r}")
    difference = _text(where, raw, "expected_difference")
    corrected = _value(where, raw, "corrected") if "corrected" in raw else None
    if corrected is not None and not difference:
        raise ExpectedFileError(f"{where}: 'corrected' needs 'expected_difference' (the reason)")
    if corrected is not None and numeric != _is_numeric(corrected):
        raise ExpectedFileError(f"{where}: 'corrected' must be of the same kind as 'expected'")
    if decimals is not None:
        tolerance = 0.5 * 10.0**-decimals
    return Check(
        name=name,
        expected=expected,
        compare=compare,
        tolerance=tolerance,
        rtol=rtol,
        factor=factor,
        source=_text(where, raw, "source"),
        note=_text(where, raw, "note"),
        derivation=derivation,
        decimals=decimals,
        significant=significant,
        band=band,
        level=float(level),
        scale=scale,
        expected_difference=difference,
        corrected=corrected,
        corrected_source=_text(where, raw, "corrected_source"),
        baseline=_text(where, raw, "baseline"),
    )


def _require_origin(where, raw, compare, decimals, significant, derivation):
    """Every tolerance says where it comes from: printed digits, a band, or a written derivation."""
    printed = decimals is not None or significant is not None
    hand = [k for k in ("tolerance", "rtol") if k in raw]
    if printed and hand:
        raise ExpectedFileError(
            f"{where}: {hand[0]!r} and the printed precision ('decimals'/'significant') both set a tolerance"
        )
    if compare == "close" and not (printed or hand):
        raise ExpectedFileError(
            f"{where}: compare 'close' needs 'decimals' or 'significant' (the printed precision), or"
            " 'tolerance' (absolute) / 'rtol' (relative) with their 'derivation'"
        )
    if printed and compare not in ("close", "band"):
        raise ExpectedFileError(f"{where}: 'decimals'/'significant' belong to compare 'close' or 'band'")
    needs = (
        (compare == "close" and not printed)
        or compare in ("order", "magnitude")
        or (compare in ("at_most", "at_least") and raw.get("tolerance", 0))
    )
    if needs and not derivation:
        what = "tolerance" if compare != "order" and compare != "magnitude" else "factor"
        raise ExpectedFileError(f"{where}: a hand-given {what} needs 'derivation' (where it comes from)")
    if compare in ("order", "magnitude") and "factor" not in raw:
        raise ExpectedFileError(f"{where}: compare {compare!r} needs 'factor'")


def _value(where, raw, key):
    value = raw[key]
    if not _is_numeric(value) and not isinstance(value, (str, bool)):
        raise ExpectedFileError(
            f"{where}: key {key!r}: expected a number, a (nested) list of numbers, a string or a boolean,"
            f" got {value!r}"
        )
    return value


def _is_numeric(value):
    if isinstance(value, bool):
        return False
    if isinstance(value, (int, float)):
        return True
    return isinstance(value, list) and len(value) > 0 and all(_is_numeric(v) for v in value)


def _count(where, raw, key):
    if key not in raw:
        return None
    value = raw[key]
    if isinstance(value, bool) or not isinstance(value, int) or value < (1 if key == "significant" else 0):
        raise ExpectedFileError(f"{where}: key {key!r}: expected a count of printed digits, got {value!r}")
    return value


def _nonnegative(where, raw, key, default):
    value = raw.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value >= 0 or math.isinf(value):
        raise ExpectedFileError(f"{where}: key {key!r}: expected a finite non-negative number, got {value!r}")
    return float(value)


def _text(where, raw, key):
    value = raw.get(key, "")
    if not isinstance(value, str):
        raise ExpectedFileError(f"{where}: key {key!r}: expected a string, got {value!r}")
    return value


def _ordinal(k):
    return f"{k}{'th' if 10 <= k % 100 <= 20 else {1: 'st', 2: 'nd', 3: 'rd'}.get(k % 10, 'th')}"


def _also(text):
    return f"; {text}" if text else ""
