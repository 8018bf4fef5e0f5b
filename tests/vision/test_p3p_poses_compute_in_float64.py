"""P3P poses (Bondyfalat 2000, §2.1, system (2.1)) are computed in float64 whatever the input's dtype:
float32 world points or bearings give, to the last bit, the poses of the same values cast to float64
(the cast is exact), for both methods, one instance or a batch."""

import numpy as np
import pytest

from symnum.vision import p3p


def _same(a, b):
    for x, y in zip((*a, a.residual, a.code), (*b, b.residual, b.code), strict=True):
        assert x.dtype == y.dtype
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("method", p3p.METHODS)
@pytest.mark.parametrize("n", [None, 5])
@pytest.mark.parametrize("which", ["world", "bearings", "both"])
def test_float32_input_gives_the_float64_poses(method, n, which):
    world, y, _, _ = p3p.random_instances(5, 3)
    world, y = world.astype(np.float32), y.astype(np.float32)  # values a float32 holds exactly
    if n is None:
        world, y = world[0], y[0]
    ref = p3p.poses(world.astype(float), y.astype(float), method=method)
    assert ref.mask.any() and ref.R.dtype == np.float64
    args = (world if which != "bearings" else world.astype(float), y if which != "world" else y.astype(float))
    _same(p3p.poses(*args, method=method), ref)
