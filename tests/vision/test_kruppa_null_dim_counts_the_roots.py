"""solve_macaulay's null_dim is the dimension of the left null space of the degree-6 Macaulay matrix
(Bondyfalat 2000, §1.4, Prop. 9; spec §9.2 check 9): for a zero-dimensional system whose quadrics form a
Gröbner basis without roots at infinity, the number of its roots. The systems below are quadrics in the
affine Kruppa form (k = (y1, y2, 1, y3, y4, y5)) with a known root set: y ∈ {u, v} from (y − u)(y − v),
y = u from y − u, and the three points (0, 0), (1, 0), (0, 1) of (y1, y2) from y1² = y1, y2² = y2,
y1 y2 = 0. null_dim = 1 (a unique root) is what calibrate's caller relies on; a larger null space must not
read as 1, whatever its size.
"""

import numpy as np
import pytest

from symnum.vision import kruppa

SLOT = {1: 0, 2: 1, 3: 3, 4: 4, 5: 5}  # y_i's position in k; the constant 1 is at position 2
ONE = 2


def _quadric(terms):
    """The symmetric 6×6 form of Σ c k_i k_j over {(i, j): c}."""
    Q = np.zeros((6, 6))
    for (i, j), c in terms.items():
        Q[i, j] += c / 2
        Q[j, i] += c / 2
    return Q


def _two_values(v, a, b):  # (y_v − a)(y_v − b)
    return _quadric({(SLOT[v], SLOT[v]): 1, (SLOT[v], ONE): -(a + b), (ONE, ONE): a * b})


def _value(v, a):  # y_v − a
    return _quadric({(SLOT[v], ONE): 1, (ONE, ONE): -a})


def _three_points():  # (y1, y2) ∈ {(0, 0), (1, 0), (0, 1)}
    return [_two_values(1, 0, 1), _two_values(2, 0, 1), _quadric({(SLOT[1], SLOT[2]): 1})]


SYSTEMS = {
    1: [_value(1, 1), _value(2, 2), _value(3, 1), _value(4, 3), _value(5, 2)],
    2: [_two_values(1, 1, 2), _value(2, 2), _value(3, 1), _value(4, 3), _value(5, 2)],
    3: _three_points() + [_value(3, 1), _value(4, 3), _value(5, 2)],
    4: [_two_values(1, 1, 2), _two_values(2, 1, 3), _value(3, 1), _value(4, 3), _value(5, 2)],
    6: _three_points() + [_two_values(3, 1, 2), _value(4, 3), _value(5, 2)],
    8: [_two_values(1, 1, 2), _two_values(2, 1, 3), _two_values(3, -1, 1), _value(4, 3), _value(5, 2)],
    12: _three_points() + [_two_values(3, 1, 2), _two_values(4, -1, 2), _value(5, 2)],
    16: [
        _two_values(1, 1, 2),
        _two_values(2, 1, 3),
        _two_values(3, -1, 1),
        _two_values(4, 2, 5),
        _value(5, 2),
    ],
}


@pytest.mark.parametrize("roots", sorted(SYSTEMS))
def test_null_dim_is_the_number_of_roots(roots):
    sol = kruppa.solve_macaulay(kruppa.KruppaSystem(np.array(SYSTEMS[roots])))
    assert sol.null_dim == roots
    if roots == 1:  # the unique root is read off the null vector: y = (1, 2, 1, 3, 2)
        assert np.allclose(sol.K, [1, 2, 1, 3, 2], atol=1e-9)
