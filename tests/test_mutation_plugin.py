"""The mutation job's cache plugin (.ci/mutation_plugin.py) names memo dicts that exist: a module split that
moves one (``_BLOCKS`` from rotations.decompose to decompose_schur) made every mutant's clean run fail."""

import importlib
import runpy
from pathlib import Path

PLUGIN = Path(__file__).resolve().parents[1] / ".ci" / "mutation_plugin.py"


def test_every_memo_dict_the_plugin_clears_exists_and_is_emptied():
    plugin = runpy.run_path(str(PLUGIN))
    for name, memos in plugin["MEMO_DICTS"].items():
        module = importlib.import_module(name)
        for memo in memos:
            assert isinstance(getattr(module, memo, None), dict), f"{name}.{memo} is not a memo dict"
    schur = importlib.import_module("symnum.rotations.decompose_schur")
    schur._block_indices(4)
    assert schur._BLOCKS
    plugin["_clear_symnum_caches"]()
    assert schur._BLOCKS == {}
