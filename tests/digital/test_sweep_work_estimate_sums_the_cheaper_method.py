"""sweep.work_estimate, the cost of the exhaustive study (Richard 2011, App. E) in plain pixel steps with
the ``"auto"`` method: per scale β = 2^k and per radius ρ, the cheaper of a turn by events (about
EVENT_COST × ρ steps) and a turn step by step (one_turn(β) + 1 steps), summed over ρ = 1..R and
k = 0..K. Here the sum is taken radius by radius and compared with the closed form of the function."""

import pytest

from symnum.digital import sweep
from symnum.digital.schemes import one_turn


@pytest.mark.parametrize("scheme", sorted(sweep.EVENT_COST))
@pytest.mark.parametrize(("max_radius", "max_k"), [(1, 0), (7, 3), (60, 6), (400, 9), (3000, 12)])
def test_work_estimate_is_the_sum_over_radii_of_the_cheaper_turn(scheme, max_radius, max_k):
    cost = sweep.EVENT_COST[scheme]
    turns = [one_turn(2**k) + 1 for k in range(max_k + 1)]  # steps of a turn step by step, per scale
    direct = sum(min(cost * rho, turn) for turn in turns for rho in range(1, max_radius + 1))
    assert sweep.work_estimate(max_radius, max_k, scheme) == direct
