"""A pytest plugin of the mutation job (.ci/mutation.py, loaded with ``-p mutation_plugin``): empty the
in-memory caches of symnum's functions (``lru_cache`` and the module-level memo dicts of MEMO_DICTS) when a
test session starts.

mutmut runs each mutant in a process forked from one that has already collected (and, for its test map,
run) the tests with the original code. A function memoised with ``functools.lru_cache`` (the symbolic
Macaulay Schur complement of P3P, the compiled kernels built from it, ...) would then answer from the
parent's cache and its mutants would never run: they would survive unseen. Emptying the caches costs the
recomputation once per mutant (about a second for P3P's M_{x1}).
"""

import sys

# Memo dicts at module level (filled on first use, like an lru_cache): emptied too.
MEMO_DICTS = {"symnum.rotations.decompose_schur": ("_BLOCKS",), "symnum.rotations.baselines": ("_DENSE",)}


def _clear_symnum_caches():
    for name, module in list(sys.modules.items()):
        if module is None or not (name == "symnum" or name.startswith("symnum.")):
            continue
        for value in list(vars(module).values()):
            clear = getattr(value, "cache_clear", None)
            if callable(clear):
                clear()
        for memo in MEMO_DICTS.get(name, ()):
            getattr(module, memo).clear()


def pytest_sessionstart(session):
    _clear_symnum_caches()
