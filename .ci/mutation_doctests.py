"""The docstring examples of the mutated modules, one test per docstring (part of the mutation job's
selection, .ci/mutation.py; not collected by the default suite, which runs them with --doctest-modules).

mutmut replaces every function `f` of a mutated module by a trampoline and keeps the body as
``x_f__mutmut_orig`` beside the mutants ``x_f__mutmut_<n>``, all with `f`'s docstring; pytest's own
doctest collection would then run each example once per mutant. Here each docstring runs once, from the
unmutated copy (its examples call `f`, that is the trampoline, that is the mutant under test).

The modules come from ``SYMNUM_MUTATION_DOCTESTS`` (space-separated dotted names, set by .ci/mutation.py).
"""

import doctest
import importlib
import os

import pytest

MODULES = os.environ.get("SYMNUM_MUTATION_DOCTESTS", "").split()
_ORIG = "__mutmut_orig"


def _plain_name(name):
    """``pkg.mod.x_f__mutmut_orig`` -> ``pkg.mod.f``; ``pkg.mod.C.xǁCǁm__mutmut_orig`` -> ``pkg.mod.C.m``."""
    head, _, last = name.rpartition(".")
    if last.endswith(_ORIG):
        last = last[: -len(_ORIG)]
        last = last[2:] if last.startswith("x_") else last.rpartition("ǁ")[2]
    return f"{head}.{last}" if head else last


def _doctests():
    finder = doctest.DocTestFinder()
    found = []
    for module_name in MODULES:
        module = importlib.import_module(module_name)
        for test in finder.find(module, module_name):
            last = test.name.rpartition(".")[2]
            if test.examples and ("__mutmut_" not in last or last.endswith(_ORIG)):
                found.append(test)
    return sorted(found, key=lambda t: _plain_name(t.name))


DOCTESTS = _doctests()


@pytest.mark.parametrize("test", DOCTESTS, ids=[_plain_name(t.name) for t in DOCTESTS])
def test_docstring_examples(test):
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    out = []
    result = runner.run(test, out=out.append, clear_globs=False)
    assert result.failed == 0, "".join(out)
