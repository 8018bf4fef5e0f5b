"""Old keyword names kept working while callers move to the house's names (DESIGN.md, "Arguments and
results").

:func:`renamed_keywords` wraps a function whose parameter was renamed (``seed`` → ``rng``, ``deadline`` →
``timeout``): the old keyword still works, with a :class:`DeprecationWarning` that names the new one, and
gives the same result because it is passed on unchanged as the new one; on a class (a result dataclass) it
renames the constructor's keyword. :func:`deprecated_alias` does the same for a renamed function (``eq46`` →
``generic_horizontal_plane_parallelism``, DESIGN.md "Names"), :func:`deprecated_attribute` for a renamed
attribute (``Solutions.certified`` → ``Solutions.mask``).
:func:`python_random` turns an ``rng`` into the :class:`random.Random` that the pure-Python draws use (the
same stream as before for an integer seed).

Examples
--------
>>> import warnings
>>> @renamed_keywords(seed="rng")
... def draw(n, rng=0):
...     return rng
>>> draw(3, rng=5)
5
>>> with warnings.catch_warnings(record=True) as caught:
...     warnings.simplefilter("always")
...     draw(3, seed=5)
5
>>> print(caught[0].category.__name__, caught[0].message)
DeprecationWarning draw(seed=...) is deprecated: use rng=...
>>> draw(3, seed=1, rng=2)
Traceback (most recent call last):
    ...
TypeError: draw() got both rng= and its deprecated alias seed=
"""

import functools
import random
import warnings

import numpy as np

__all__ = ["deprecated_alias", "deprecated_attribute", "python_random", "renamed_keywords"]


def renamed_keywords(**renames):
    """Decorator: each ``old="new"`` keeps the keyword ``old`` as a deprecated alias of parameter ``new``.

    Parameters
    ----------
    **renames : str
        Old keyword name → new parameter name of the decorated function.

    Returns
    -------
    callable
        A decorator; the wrapped function has the decorated one's signature and docstring
        (``functools.wraps``), so ``help`` and the API pages show only the new names. Decorating a class
        wraps its ``__init__`` (a dataclass whose field was renamed: put it above ``@dataclass``), and the
        warning names the class.

    Examples
    --------
    >>> import warnings
    >>> from dataclasses import dataclass
    >>> @renamed_keywords(certified="mask")
    ... @dataclass
    ... class Result:
    ...     mask: bool
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     Result(certified=True)
    Result(mask=True)
    >>> print(caught[0].message)
    Result(certified=...) is deprecated: use mask=...
    """

    def decorate(target):
        if isinstance(target, type):
            target.__init__ = _renaming(target.__init__, target.__name__, renames)
            return target
        return _renaming(target, target.__qualname__, renames)

    return decorate


def _renaming(func, name, renames):
    """`func` taking each old keyword of `renames` as its new one, with a warning that says `name`."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        for old, new in renames.items():
            if old in kwargs:
                if new in kwargs:
                    raise TypeError(f"{name}() got both {new}= and its deprecated alias {old}=")
                # stacklevel 2: the warning points at the caller's line, the one to change
                warnings.warn(f"{name}({old}=...) is deprecated: use {new}=...", DeprecationWarning, 2)
                kwargs[new] = kwargs.pop(old)
        return func(*args, **kwargs)

    return wrapper


def deprecated_alias(new, old_name):
    """The function ``old_name``: calls `new` unchanged after a :class:`DeprecationWarning` naming it.

    For public names that were renamed (the thesis-numbered ones, DESIGN.md "Names"): the old name stays
    importable where it was documented, and gives the same result.

    Parameters
    ----------
    new : callable
        The function under its new name.
    old_name : str
        The name the alias is bound to.

    Returns
    -------
    callable
        A wrapper with `new`'s signature whose ``__wrapped__`` is `new`.

    Examples
    --------
    >>> import warnings
    >>> def double(x):
    ...     return 2 * x
    >>> twice = deprecated_alias(double, "twice")
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     twice(4)
    8
    >>> print(caught[0].category.__name__, caught[0].message)
    DeprecationWarning twice() is deprecated: use double()
    >>> twice.__wrapped__ is double
    True
    """

    @functools.wraps(new)
    def alias(*args, **kwargs):
        # stacklevel 2: the warning points at the caller's line, the one to change
        warnings.warn(f"{old_name}() is deprecated: use {new.__name__}()", DeprecationWarning, 2)
        return new(*args, **kwargs)

    alias.__name__ = alias.__qualname__ = old_name
    alias.__doc__ = f"Deprecated alias of :func:`{new.__name__}` (same arguments, same result)."
    return alias


def deprecated_attribute(new, negate=False):
    """A read-only attribute under an old name: the attribute `new` after a :class:`DeprecationWarning`.

    For result fields that were renamed (DESIGN.md: ``mask`` in every batched result): the old name still
    reads the same value, ``~new`` when the old word meant the opposite (``failed`` = ``~mask``).

    Parameters
    ----------
    new : str
        The attribute's new name.
    negate : bool
        The old attribute is the boolean array's negation.

    Returns
    -------
    descriptor
        To bind in the class body to the old name (``certified = deprecated_attribute("mask")``).

    Examples
    --------
    >>> import warnings
    >>> class Split:
    ...     mask = np.array([True, False])
    ...     failed = deprecated_attribute("mask", negate=True)
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     Split().failed
    array([False,  True])
    >>> print(caught[0].category.__name__, caught[0].message)
    DeprecationWarning Split.failed is deprecated: use ~Split.mask
    """
    return _DeprecatedAttribute(new, negate)


class _DeprecatedAttribute:
    """The descriptor of :func:`deprecated_attribute`."""

    def __init__(self, new, negate):
        self.new, self.negate = new, negate
        self.__doc__ = f"Deprecated alias of {'~' if negate else ''}:attr:`{new}` (the same value)."

    def _message(self, obj):
        cls = type(obj)
        # The name is looked up here, not kept by __set_name__: a NamedTuple copies its class body into a
        # new class without calling __set_name__ (Python 3.11).
        old = next(k for c in cls.__mro__ for k, v in vars(c).items() if v is self)
        return (
            f"{cls.__name__}.{old} is deprecated: use {'~' if self.negate else ''}{cls.__name__}.{self.new}"
        )

    def __get__(self, obj, owner=None):
        if obj is None:
            return self
        # stacklevel 2: the warning points at the caller's line, the one to change
        warnings.warn(self._message(obj), DeprecationWarning, 2)
        value = getattr(obj, self.new)
        return ~value if self.negate else value

    def __set__(self, obj, value):
        # A data descriptor: an assignment to the old name sets the new one (a frozen result refuses it),
        # rather than an instance attribute that would hide it from then on.
        warnings.warn(self._message(obj), DeprecationWarning, 2)
        setattr(obj, self.new, np.logical_not(value) if self.negate else value)


def python_random(rng):
    """The :class:`random.Random` of an ``rng`` argument (a seed, a numpy Generator or None).

    An integer seed (or None) seeds :class:`random.Random` directly, so the pure-Python draws are the ones
    they were when the parameter was a ``seed``; a numpy Generator gives the seed of a fresh stream.

    Examples
    --------
    >>> python_random(7).random() == random.Random(7).random()
    True
    >>> a = python_random(np.random.default_rng(0)).random()
    >>> a == python_random(np.random.default_rng(0)).random()
    True
    """
    if isinstance(rng, np.random.Generator):
        return random.Random(int(rng.integers(2**63)))
    if isinstance(rng, random.Random):
        return rng
    return random.Random(rng)
