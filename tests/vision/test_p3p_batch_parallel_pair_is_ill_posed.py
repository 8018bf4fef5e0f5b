"""A batch of P3P instances (Bondyfalat 2000, system (2.1)) with one pair of bearings exactly parallel.

The batched fast path (``_p3p_poses._poses_fast``) tests the three cosines of (2.1) itself; the single
instance path tests them in plain floats (tests/vision/test_p3p_one_exactly_parallel_pair_is_ill_posed.py).
Two bearings equal to (0, 0, 1) have the cosine 1.0 exactly: in a batch beside a solvable instance, that
instance has no pose and the documented ill-posed reason, the same answer as the one-instance path, while
its neighbour keeps its poses.
"""

import numpy as np
import pytest

from symnum.vision import p3p

WORLD = np.array([[0.3, -0.2, 5.0], [1.0, 0.4, 6.0], [-0.5, 1.0, 4.0]])


@pytest.mark.parametrize("method", p3p.METHODS)
@pytest.mark.parametrize("pair", [(0, 1), (0, 2), (1, 2)])
def test_a_parallel_pair_in_a_batch_is_ill_posed(method, pair):
    y = WORLD / np.linalg.norm(WORLD, axis=1, keepdims=True)  # the identity pose: solvable
    parallel = y.copy()
    parallel[list(pair)] = [0.0, 0.0, 1.0]
    cosines = parallel @ parallel.T
    assert cosines[pair] == 1.0 and np.abs(cosines[np.triu_indices(3, 1)]).min() < 1
    result = p3p.poses(np.stack([WORLD, WORLD]), np.stack([y, parallel]), method=method)
    assert result.mask[0].any() and not result.mask[1].any()
    assert result.code[1] == p3p.ILL_POSED
    assert set(result.reason[1].tolist()) == {p3p.REASONS[p3p.ILL_POSED]}
    single = p3p.poses(WORLD, parallel, method=method)
    assert single.code == result.code[1] and not single.mask.any()
