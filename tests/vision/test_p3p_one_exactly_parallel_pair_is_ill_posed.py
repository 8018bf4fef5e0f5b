"""P3P (Bondyfalat 2000, system (2.1)) with exactly one pair of bearings parallel, to the last bit.

Two bearings equal to (0, 0, 1) have the cosine 1.0 exactly; the third bearing is generic, so the other
two cosines are below 1 and only the one of the parallel pair can reveal the degeneracy (in
tests/vision/test_p3p_degenerate_reasons.py the third bearing is (0, 0, 1) as well, so all three
cosines are 1). Each pair, each method: no pose, and the reason is the documented ill-posed code.
"""

import numpy as np
import pytest

from symnum.vision import p3p

ILL_POSED = p3p.REASONS[p3p.ILL_POSED]


@pytest.mark.parametrize("method", p3p.METHODS)
@pytest.mark.parametrize("pair", [(0, 1), (0, 2), (1, 2)])
def test_one_exactly_parallel_pair_alone_is_ill_posed(method, pair):
    world = np.array([[0.3, -0.2, 5.0], [1.0, 0.4, 6.0], [-0.5, 1.0, 4.0]])
    y = world / np.linalg.norm(world, axis=1, keepdims=True)  # the identity pose: solvable
    assert p3p.poses(world, y, method=method).mask.any()
    y[list(pair)] = [0.0, 0.0, 1.0]
    other = ({0, 1, 2} - set(pair)).pop()
    cosines = {(i, j): float(y[i] @ y[j]) for i, j in ((0, 1), (0, 2), (1, 2))}
    assert cosines[pair] == 1.0 and all(c < 1 for k, c in cosines.items() if other in k)
    result = p3p.poses(world, y, method=method)
    assert not result.mask.any()
    assert set(result.reason.tolist()) == {ILL_POSED}
