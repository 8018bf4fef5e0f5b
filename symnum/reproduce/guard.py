"""No item reads its own answer: while an item's script loads or its compute function runs, opening any
``expected.toml`` (the printed values) raises :class:`ExpectedAccessError`.

The check is a Python audit hook (:pep:`578`) on the ``open`` event, which every file opening from Python
raises (``open``, ``io.open``, ``pathlib``, ``os.open``, ``tomllib`` through them), and on
``subprocess.Popen``, so a compute function cannot shell out to read the file either. The hook is installed
once per process and does nothing outside :func:`no_expected_values`.
"""

import contextlib
import os
import sys
import threading

from symnum.errors import SymnumError

#: The file name the guard refuses.
EXPECTED_NAME = "expected.toml"
_STATE = threading.local()
_INSTALLED = []
_LOCK = threading.Lock()


class ExpectedAccessError(SymnumError, PermissionError):
    """An item's code tried to read the printed values: the comparison is the harness's alone."""


@contextlib.contextmanager
def no_expected_values(who):
    """Refuse every opening of an ``expected.toml`` inside the block (on this thread); `who` names the item.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "expected.toml"
    >>> _ = path.write_text('thesis = "t"')
    >>> with no_expected_values("demo:item"):
    ...     path.read_text()
    Traceback (most recent call last):
    ...
    symnum.reproduce.guard.ExpectedAccessError: demo:item tried to open ...expected.toml: ...
    >>> path.read_text()  # outside the block
    'thesis = "t"'
    """
    _install()
    previous = getattr(_STATE, "who", None)
    _STATE.who = who
    try:
        yield
    finally:
        _STATE.who = previous


def _install():
    with _LOCK:
        if not _INSTALLED:
            sys.addaudithook(_hook)
            _INSTALLED.append(True)


def _hook(event, args):
    who = getattr(_STATE, "who", None)
    if who is None:
        return
    if event == "open":
        target = args[0]
        if isinstance(target, (str, bytes, os.PathLike)) and _names_expected(target):
            _refuse(who, os.fsdecode(target))
    elif event == "subprocess.Popen":
        words = args[1] if isinstance(args[1], (list, tuple)) else [args[1]]
        for word in words:
            if isinstance(word, (str, bytes, os.PathLike)) and EXPECTED_NAME in os.fsdecode(word):
                _refuse(who, os.fsdecode(word))


def _names_expected(target):
    return os.path.basename(os.fsdecode(target)) == EXPECTED_NAME


def _refuse(who, target):
    raise ExpectedAccessError(
        f"{who} tried to open {target}: an item's code may not read the printed values "
        "(the harness compares; see symnum.reproduce.guard)"
    )
