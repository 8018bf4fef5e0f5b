"""What the two routes of the P3P distances (Bondyfalat 2000, system (2.1)) compute, to the last bit.

- ``method="macaulay"``: the eigen-solutions of the Macaulay matrix (Alg. 2) after three Newton steps, the
  same computation as the régionnement's :func:`symnum.vision.p3p_regions.complex_roots`: the real
  positive roots it lists are the distances, bit for bit.
- ``method="fast"``: Lambda Twist's candidates after one Newton step, and two more where the relative
  residual is still above ``POLISHED`` (a rounding-level residual); a residual equal to ``POLISHED`` is
  "already polished" (the bound is inclusive). Three stored instances (a short side against two long ones)
  have Lambda Twist roots whose one-step residual is ~1e-12: the two further steps bring them to ~1e-16.
"""

import numpy as np
import pytest

from symnum.vision import _p3p_distances as dist
from symnum.vision import p3p, p3p_regions
from symnum.vision._p3p_lambda_twist import _lambda_twist

# (a, b, c, alpha, beta, gamma): scenes of p3p.random_instances(20000, 5) (instances 4443, 10360, 1937)
# where Lambda Twist's roots are ~1e-12 off after one Newton step
SLOW_TO_POLISH = [
    (0.1951869190998523, 11.164492320018661, 11.023868280679496, 0.4844884662845679, 1.3486898246062573,
     1.0247538948900201),
    (0.13299016308702766, 9.578990879664861, 9.702841162955517, 0.22548787785176705, 0.5014586400556037,
     0.6803274463569993),
    (0.21351549496859948, 11.865820446970043, 11.862459917146026, 0.9233581016953739, 0.6549286797962185,
     0.4182267695067765),
]  # fmt: skip


def _scene_parameters(n, seed):
    """Sides and viewing angles of n random scenes."""
    world, y, _, _ = p3p.random_instances(n, seed)
    d12, d13, d23 = (world[:, i] - world[:, j] for i, j in ((0, 1), (0, 2), (1, 2)))
    a, b, c = (np.sqrt((v * v).sum(-1)) for v in (d23, d13, d12))
    angles = (np.arccos(np.clip((y[:, i] * y[:, j]).sum(-1), -1, 1)) for i, j in ((1, 2), (0, 2), (0, 1)))
    return (a, b, c, *angles)


def _lambda_twist_route(args, polished=None):
    """Per instance, the sorted real positive roots the fast route should return, computed step by step:
    Lambda Twist's candidates, one Newton step, two more where the residual is above `polished`."""
    polished = dist.POLISHED if polished is None else polished
    par = [np.atleast_1d(v) for v in dist._params(*args)]
    lam = _lambda_twist(*par)
    roots = []
    for i in range(len(par[0])):
        cand = lam[:, :, i][:, np.isfinite(lam[:, :, i].sum(axis=0))]
        pi = [np.full(cand.shape[1], v[i]) for v in par]
        l1, l2, l3, res = dist._polish(*cand, *pi, steps=1)
        for k in np.flatnonzero(~(res <= polished)):
            more = dist._polish(l1[k : k + 1], l2[k : k + 1], l3[k : k + 1], *(v[:1] for v in pi), steps=2)
            l1[k], l2[k], l3[k], res[k] = (v[0] for v in more)
        good = (res <= 1e-10) & (l1 > 0) & (l2 > 0) & (l3 > 0)
        rows = sorted(zip(l1[good], l2[good], l3[good], res[good], strict=True))
        roots.append(np.array(rows).reshape(-1, 4))
    return roots


def test_macaulay_distances_are_the_real_positive_complex_roots_of_the_regionnement():
    args = _scene_parameters(200, 7)
    out = dist.distances(*args, method="macaulay")
    roots = p3p_regions.complex_roots(*args)[:, :4]  # one representative per ± pair
    assert out.mask.sum() > 250
    for i in range(len(args[0])):
        real = roots[i][(roots[i].imag == 0).all(axis=1)].real
        positive = real[(real > 0).all(axis=1)]
        # the ones the residual test keeps (all of them here: no double root in this sample)
        expected = positive[np.argsort(positive[:, 0])]
        np.testing.assert_array_equal(out[0][i][out[1][i]], expected)


def test_fast_distances_are_lambda_twist_roots_after_the_newton_steps():
    args = [
        np.concatenate([a, s])
        for a, s in zip(_scene_parameters(200, 8), np.transpose(SLOW_TO_POLISH), strict=True)
    ]
    out = dist.distances(*args)
    expected = _lambda_twist_route(args)
    assert out.mask.sum() > 250
    for i, rows in enumerate(expected):
        np.testing.assert_array_equal(out[0][i][out[1][i]], rows[:, :3])
        np.testing.assert_array_equal(out.residual[i][out[1][i]], rows[:, 3])


@pytest.mark.parametrize("args", SLOW_TO_POLISH)
def test_roots_one_step_from_rounding_get_two_more_newton_steps(args):
    par = [np.atleast_1d(v) for v in dist._params(*args)]
    lam = _lambda_twist(*par)[:, :, 0]
    cand = lam[:, np.isfinite(lam.sum(axis=0)) & (lam > 0).all(axis=0)]
    one_step = dist._polish(*cand, *(np.full(cand.shape[1], v[0]) for v in par), steps=1)[3]
    assert (one_step > 5 * dist.POLISHED).all()  # why these instances: one step is not enough
    out = dist.distances(*args)
    reference = dist.distances(*args, method="macaulay")
    assert out.mask.sum() == reference.mask.sum() == len(one_step) >= 1
    np.testing.assert_allclose(out[0][out[1]], reference[0][reference[1]], rtol=1e-12)
    assert (out.residual[out[1]] <= dist.POLISHED).all()  # brought to rounding level


def test_a_one_step_residual_equal_to_polished_gets_no_further_step(monkeypatch):
    args = SLOW_TO_POLISH[1]
    (steps_everywhere,) = _lambda_twist_route(args, polished=-1.0)
    (one_step_only,) = _lambda_twist_route(args, polished=np.inf)
    assert len(one_step_only) == 2 and (one_step_only[:, 3] > steps_everywhere[:, 3]).all()
    # the bound set to the first root's one-step residual exactly: that root stops, the other goes on
    monkeypatch.setattr(dist, "POLISHED", float(one_step_only[0, 3]))
    out = dist.distances(*args)
    np.testing.assert_array_equal(out[0][out[1]][0], one_step_only[0, :3])
    np.testing.assert_array_equal(out.residual[out[1]], [one_step_only[0, 3], steps_everywhere[1, 3]])
