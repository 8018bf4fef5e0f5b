"""The batched Schur engine splits large batches into chunks of ``SCHUR_CHUNK`` matrices (a cache-size
choice, not a result): decomposing in chunks gives exactly what one pass gives. The chunked path is
otherwise reached only by batches over 1024 matrices (slow tests); a mutation sample found it unchecked."""

import numpy as np
import pytest

from symnum.rotations import decompose, decompose_schur, random_rotations


@pytest.mark.parametrize("n", [4, 5, 6])
def test_chunks_give_what_one_pass_gives(monkeypatch, n):
    rng = np.random.default_rng(n)
    m = random_rotations(n, 11, rng) + 1e-9 * rng.standard_normal((11, n, n))  # near-rotations: err > 0
    whole = decompose(m, method="schur")
    monkeypatch.setattr(decompose_schur, "SCHUR_CHUNK", 3)
    chunked = decompose(m, method="schur")
    for field in ("angles", "planes", "count", "error"):
        np.testing.assert_array_equal(getattr(chunked, field), getattr(whole, field), err_msg=field)
    assert chunked.fallbacks == whole.fallbacks
    assert np.all(whole.error > 0)
