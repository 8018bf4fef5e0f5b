"""symnum.reproduce: the registry of thesis tables and figures, the runner and the comparison report.

Each table or figure of a thesis is one item (``bondyfalat2000:table-2.1``), defined by a small script in
``papers/<thesis>/`` with :func:`item`; its printed values live in ``papers/<thesis>/expected.toml`` and
are compared with what the item computes (:func:`run`, or ``symnum reproduce`` on the command line).
The comparison is the harness's alone: an item's code never sees the printed values
(:mod:`~symnum.reproduce.guard`), and any failed check, whatever the item's kind, fails the run.
"""

from symnum.reproduce.compare import CheckResult, Repetitions, compare, sample_count_bound
from symnum.reproduce.expected import Check, ExpectedFileError, ItemValues, load_expected
from symnum.reproduce.guard import ExpectedAccessError, no_expected_values
from symnum.reproduce.html import write_html
from symnum.reproduce.registry import (
    KINDS,
    Item,
    UnknownItemError,
    broken_scripts,
    default_papers_dir,
    discover,
    get,
    item,
    items,
    select,
    unregister,
)
from symnum.reproduce.runner import Context, ItemReport, Report, run, run_item, versions

__all__ = [
    "KINDS",
    "Check",
    "CheckResult",
    "Context",
    "ExpectedAccessError",
    "ExpectedFileError",
    "Item",
    "ItemReport",
    "ItemValues",
    "Repetitions",
    "Report",
    "UnknownItemError",
    "broken_scripts",
    "compare",
    "default_papers_dir",
    "discover",
    "get",
    "item",
    "items",
    "load_expected",
    "no_expected_values",
    "run",
    "run_item",
    "sample_count_bound",
    "select",
    "unregister",
    "versions",
    "write_html",
]
