"""Registry of reproduction items: each table or figure of a thesis, with its kind and compute function.

Items are defined by the small scripts in ``papers/<thesis>/*.py`` with the :func:`item` decorator; the
runner finds them by loading those files (our own code, shipped with the repository), never by importing
``papers`` as a package.
"""

import difflib
import fnmatch
import importlib.util
import os
import sys
import traceback
from dataclasses import dataclass
from pathlib import Path

from symnum.errors import SymnumError
from symnum.reproduce.guard import no_expected_values

KINDS = ("exact", "statistical", "qualitative")
#: Folders of ``papers/`` whose item ids have a shorter prefix (``gclc:corpus`` is in ``papers/gclc-corpus``).
FOLDERS = {"gclc": "gclc-corpus", "ag": "alphageometry"}
_REGISTRY = {}
_LOADED = set()
_BROKEN = {}  # script path -> traceback of the error that stopped it loading


class UnknownItemError(SymnumError, LookupError):
    """An item id that is not registered; the message names the closest known ids."""


@dataclass(frozen=True)
class Item:
    """One reproduction item.

    Attributes
    ----------
    id : str
        ``"<thesis>:<name>"``, e.g. ``"bondyfalat2000:table-2.1"``.
    kind : str
        How its checks were chosen — ``exact`` (printed digits, within half a unit of the last one),
        ``statistical`` (same experiment with seeds: the printed value within a band of our repetitions) or
        ``qualitative`` (figure regenerated, its claim checked). Every kind gates the run alike.
    title : str
        One line saying what the item is.
    compute : callable
        ``compute(ctx) -> dict`` of our values, keyed like the checks of ``expected.toml``.
    path : str
        The script that defines it.
    """

    id: str
    kind: str
    title: str
    compute: object
    path: str = ""

    @property
    def thesis(self):
        """The folder of ``papers/`` that holds the item (its id prefix, or :data:`FOLDERS` of it)."""
        return folder(self.id.split(":", 1)[0])

    @property
    def name(self):
        return self.id.split(":", 1)[1]


def item(id, *, kind, title=""):
    """Register the decorated function as the compute function of reproduction item `id`.

    Parameters
    ----------
    id : str
        ``"<thesis>:<name>"``; the thesis must be the folder of the script under ``papers/``.
    kind : {"exact", "statistical", "qualitative"}
    title : str

    Examples
    --------
    >>> @item("demo:answer", kind="exact", title="a doctest item")
    ... def answer(ctx):
    ...     return {"value": 42}
    >>> get("demo:answer").kind
    'exact'
    >>> unregister("demo:answer")
    """
    if not isinstance(id, str) or id.count(":") != 1 or not all(id.split(":")):
        raise ValueError(f"item id {id!r} must look like 'thesis:name'")
    if kind not in KINDS:
        raise ValueError(f"item {id}: kind {kind!r} is not one of {', '.join(KINDS)}")

    def register(func):
        # A script executed from a spec without a sys.modules entry still has its code's file name.
        module_file = getattr(sys.modules.get(func.__module__), "__file__", "")
        path = os.path.abspath(module_file or func.__code__.co_filename)
        old = _REGISTRY.get(id)
        # The same script loaded twice (run as __main__, then discovered) is not a conflict.
        if old is not None and old.path != path:
            raise ValueError(f"item {id} is defined twice: in {old.path} and in {path}")
        _REGISTRY[id] = Item(id, kind, title or (func.__doc__ or "").strip().split("\n")[0], func, path)
        return func

    return register


def folder(prefix):
    """The ``papers/`` folder of an id prefix (``"gclc"`` → ``"gclc-corpus"``; a thesis name is its own).

    Examples
    --------
    >>> folder("gclc"), folder("richard2011")
    ('gclc-corpus', 'richard2011')
    """
    return FOLDERS.get(prefix, prefix)


def unregister(id):
    """Remove item `id` from the registry (used by tests and doctests)."""
    _REGISTRY.pop(id, None)


def get(id):
    """Return the registered :class:`Item` `id`, or raise :class:`UnknownItemError` naming close ids."""
    try:
        return _REGISTRY[id]
    except KeyError:
        raise UnknownItemError(_unknown_message(id)) from None


def items():
    """All registered items, sorted by id."""
    return [_REGISTRY[k] for k in sorted(_REGISTRY)]


def select(patterns):
    """Items matching `patterns`: exact ids, thesis names (``richard2011``) or globs (``*:table-*``).

    Raises
    ------
    UnknownItemError
        For the first pattern that matches nothing, naming the closest known ids.
    """
    chosen = {}
    for pattern in patterns:
        hits = [
            it
            for it in items()
            if fnmatch.fnmatchcase(it.id, pattern) or pattern in (it.thesis, it.id.split(":")[0])
        ]
        if not hits:
            raise UnknownItemError(_unknown_message(pattern))
        chosen.update((it.id, it) for it in hits)
    return [chosen[k] for k in sorted(chosen)]


def _unknown_message(id):
    known = sorted(_REGISTRY)
    close = difflib.get_close_matches(id, known, n=3, cutoff=0.4)
    hint = f"; closest: {', '.join(close)}" if close else ""
    return f"unknown item {id!r}{hint} (symnum reproduce --list shows all {len(known)})"


def default_papers_dir():
    """The ``papers/`` folder: ``$SYMNUM_PAPERS``, else beside the installed package, else ``./papers``."""
    env = os.environ.get("SYMNUM_PAPERS")
    if env:
        return Path(env)
    beside = Path(__file__).resolve().parents[2] / "papers"
    return beside if beside.is_dir() else Path.cwd() / "papers"


def discover(papers_dir=None):
    """Load every item script ``papers/<thesis>/*.py`` (names not starting with ``_``) once.

    Returns
    -------
    list of Item
        Everything registered afterwards.
    """
    root = Path(papers_dir) if papers_dir is not None else default_papers_dir()
    if not root.is_dir():
        raise FileNotFoundError(
            f"papers folder {root} not found: run from a clone installed with 'pip install -e .', "
            "or set SYMNUM_PAPERS / pass --papers"
        )
    for script in sorted(root.glob("*/*.py")):
        if not script.name.startswith("_"):
            _load_script(script.resolve())
    return items()


def broken_scripts():
    """Item scripts that failed to load: ``{path: traceback}``. One broken script does not stop the others."""
    return dict(_BROKEN)


def _load_script(path):
    if path in _LOADED:
        return
    thesis = path.parent.name
    name = f"symnum_papers_{thesis}_{path.stem}".replace("-", "_").replace(".", "_")
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    before = set(_REGISTRY)
    _LOADED.add(path)
    try:
        # An item script may not read its printed values at import time either.
        with no_expected_values(f"item script {path}"):
            spec.loader.exec_module(module)
    except Exception:
        _BROKEN[path] = traceback.format_exc()
        return
    for new in set(_REGISTRY) - before:
        if _REGISTRY[new].thesis != thesis:
            unregister(new)
            raise ValueError(f"{path}: item {new} belongs to thesis {new.split(':')[0]!r}, not {thesis!r}")
