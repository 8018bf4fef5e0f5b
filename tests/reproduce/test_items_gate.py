"""Each reproduction item as its own test (slow): the test selection of the mutation job (.ci/run-mutation).

A mutant of symnum's code survives only if no test and no item notices it; running each item through the
harness here lets the mutation tool map every function to the items that exercise it.
"""

import pytest

from symnum.reproduce import discover, run

#: Items outside the mutated modules' reach or too slow for a mutant's run (the provers' corpus).
EXCLUDED = {"gclc:corpus"}
GATED = sorted(it.id for it in discover() if it.id not in EXCLUDED)


@pytest.mark.slow
@pytest.mark.parametrize("item_id", GATED)
def test_item_passes(item_id, tmp_path):
    report = run([item_id], quick=True, progress=False, out_dir=tmp_path)
    assert report.exit_code == 0, report.summary()
