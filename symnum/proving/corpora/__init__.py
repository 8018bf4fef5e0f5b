"""Outside theorem corpora shipped with symnum: GCLC's prover samples and AlphaGeometry's problems.

The files are copied verbatim from their projects (each folder's ``README.md`` gives origin, commit and
licence) and installed as package data, so a clone or a wheel can prove them with no path outside the
package. They are named, not located: ``gclc:GoranPredovicCollection`` is GCLC's 104-theorem
collection, ``gclc:samples_prover`` every GCLC prover sample, ``ag:jgex`` AlphaGeometry's 231 JGEX
problems and ``ag:defs`` its construction definitions. An environment variable may point a family at
another copy (``SYMNUM_GCLC`` at a ``samples_prover`` folder, ``SYMNUM_AG`` at a folder holding
``defs.txt`` and ``jgex_ag_231.txt``).

Examples
--------
>>> from symnum.proving.corpora import corpus_path, corpus_names
>>> "gclc:GoranPredovicCollection" in corpus_names()
True
>>> len(list(corpus_path("gclc:GoranPredovicCollection").glob("*.gcl")))
104
>>> corpus_path("ag:jgex").name
'jgex_ag_231.txt'
"""

import os
from importlib import resources
from pathlib import Path

from symnum.errors import SymnumError

#: family prefix → (environment variable overriding its folder, packaged folder)
FAMILIES = {"gclc": ("SYMNUM_GCLC", "gclc"), "ag": ("SYMNUM_AG", "alphageometry")}
#: named members of each family, relative to the family's folder ("" is the folder itself)
MEMBERS = {
    "gclc": {
        "samples_prover": "",
        "GoranPredovicCollection": "GoranPredovicCollection",
        "other_samples": "other_samples",
    },
    "ag": {"jgex": "jgex_ag_231.txt", "defs": "defs.txt"},
}


class CorpusNotFoundError(SymnumError, LookupError):
    """A corpus name that is not known, or whose files are missing."""


def family_dir(family):
    """The folder of one family: the environment variable's value when set, else the packaged copy."""
    if family not in FAMILIES:
        raise CorpusNotFoundError(f"unknown corpus family {family!r}; known: {', '.join(FAMILIES)}")
    env, packaged = FAMILIES[family]
    override = os.environ.get(env)
    if override:
        return Path(override)
    return Path(str(resources.files(__name__) / packaged))


def corpus_names():
    """Every corpus name ``family:member`` this module resolves."""
    return [f"{family}:{member}" for family, members in MEMBERS.items() for member in members]


def is_corpus_name(text):
    """True when `text` looks like ``family:member`` of a known family (not a path such as ``C:\\x``)."""
    family, sep, _ = str(text).partition(":")
    return bool(sep) and family in FAMILIES


def corpus_path(name):
    """The path of corpus `name` (``gclc:GoranPredovicCollection``, ``ag:jgex`` …).

    Raises
    ------
    CorpusNotFoundError
        For an unknown name (the message lists the known ones) or when the files are missing, naming
        the folder looked in and the environment variable that overrides it.
    """
    family, sep, member = str(name).partition(":")
    if not sep or family not in MEMBERS or member not in MEMBERS[family]:
        raise CorpusNotFoundError(f"unknown corpus {name!r}; known: {', '.join(corpus_names())}")
    path = family_dir(family) / MEMBERS[family][member]
    if not path.exists():
        env = FAMILIES[family][0]
        raise CorpusNotFoundError(
            f"corpus {name!r} not found at {path}"
            + (f" (from ${env})" if os.environ.get(env) else f" (set ${env} to another copy)")
        )
    return path


__all__ = [
    "CorpusNotFoundError",
    "corpus_names",
    "corpus_path",
    "family_dir",
    "is_corpus_name",
]
