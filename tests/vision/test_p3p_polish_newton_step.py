"""The Newton polish of the P3P distances (Bondyfalat 2000, system (2.1); ``_p3p_distances._polish``).

- It computes in float64 whatever the start's dtype: a float32 start gives the bits of the same values
  cast to float64 (the cast is exact), as the poses do (test_p3p_poses_compute_in_float64.py).
- A step is the closed-form Newton step J⁻¹ f at the values f of (2.1) that the residual is measured on
  (:func:`symnum.polys.newton.newton`: F is evaluated once per point and step, the guard and the next step
  share it): one step from a start is start − J⁻¹ f(start) with f from ``_equations``, to the last bit,
  where it lowers the residual (elsewhere the start is kept).
"""

import numpy as np

from symnum.vision import _p3p_distances as dist
from symnum.vision import p3p


def _starts(n, seed, noise):
    """Parameters of (2.1) for n random scenes and starts `noise` (relative) off the true distances."""
    world, y, R, t = p3p.random_instances(n, seed)
    d12, d13, d23 = (world[:, i] - world[:, j] for i, j in ((0, 1), (0, 2), (1, 2)))
    par = [(v * v).sum(-1) for v in (d23, d13, d12)]
    par += [(y[:, i] * y[:, j]).sum(-1) for i, j in ((0, 1), (0, 2), (1, 2))]
    truth = np.linalg.norm(np.einsum("nij,nkj->nki", R, world) + t[:, None], axis=-1).T  # (3, n)
    rng = np.random.default_rng(seed)
    return truth * (1 + noise * rng.standard_normal(truth.shape)), par


def test_a_float32_start_is_polished_in_float64():
    start, par = _starts(300, 3, 1e-3)
    start32 = start.astype(np.float32)
    for steps in (1, 3):
        got = dist._polish(*start32, *par, steps=steps)
        ref = dist._polish(*start32.astype(float), *par, steps=steps)
        for x, y in zip(got, ref, strict=True):
            assert x.dtype == np.float64
            np.testing.assert_array_equal(x, y)


def test_one_step_is_the_newton_step_at_the_values_the_residual_reads():
    start, par = _starts(300, 4, 1e-6)
    f = dist._equations(*start, *par)
    step = np.array(dist._newton_increments(*start, *par, f))
    trial = start - step
    scale = np.array(par[2::-1])  # c², b², a²: each equation over its side squared

    def residual(x):
        return (np.abs(np.array(dist._equations(*x, *par))) / scale).max(axis=0)

    def guard(x):
        return np.abs(np.array(dist._equations(*x, *par))).sum(axis=0)

    better = guard(trial) < guard(start)
    assert better.mean() > 0.9
    l1, l2, l3, res = dist._polish(*start, *par, steps=1)
    got = np.array([l1, l2, l3])
    np.testing.assert_array_equal(got[:, better], trial[:, better])
    np.testing.assert_array_equal(got[:, ~better], start[:, ~better])
    np.testing.assert_array_equal(res, residual(got))
