"""P3P results (:class:`symnum.vision.p3p.Poses`, :class:`~symnum.vision.p3p.Distances`) pickle and copy
with their ``residual`` and ``code``: a batch solved in a process pool comes back whole (Bondyfalat 2000,
§2.1, system (2.1))."""

import copy
import pickle

import numpy as np
import pytest

from symnum.vision import p3p


def _same(a, b):
    assert type(a) is type(b) and len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        np.testing.assert_array_equal(x, y)
    np.testing.assert_array_equal(a.residual, b.residual)
    np.testing.assert_array_equal(a.code, b.code)
    np.testing.assert_array_equal(a.reason, b.reason)


def _results():
    """A batch of poses with an ill-posed instance, one instance solved, one ill-posed, and distances."""
    world, y, _, _ = p3p.random_instances(4, 11)
    y[1, 1] = y[1, 2] = [0.0, 0.0, 1.0]  # exactly parallel bearings: the code ILL_POSED
    a, b, c = (np.linalg.norm(world[:, i] - world[:, j], axis=-1) for i, j in ((1, 2), (0, 2), (0, 1)))
    angles = [np.arccos(np.einsum("nk,nk->n", y[:, i], y[:, j])) for i, j in ((1, 2), (0, 2), (0, 1))]
    out = [p3p.poses(world, y), p3p.poses(world[0], y[0]), p3p.poses(world[1], y[1])]
    out.append(p3p.distances(a, b, c, *angles))
    assert [bool(r.mask.any()) for r in out] == [True, True, False, True]
    assert [int(np.sum(np.asarray(r.code) == p3p.ILL_POSED)) for r in out] == [1, 0, 1, 1]
    return out


@pytest.mark.parametrize("index", range(4))
def test_results_pickle_whole(index):
    result = _results()[index]
    _same(pickle.loads(pickle.dumps(result)), result)


@pytest.mark.parametrize("index", range(4))
def test_results_copy_whole(index):
    result = _results()[index]
    _same(copy.copy(result), result)
    _same(copy.deepcopy(result), result)
