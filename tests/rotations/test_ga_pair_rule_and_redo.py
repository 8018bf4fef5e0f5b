"""Two branches of the GA route (Richard 2011 Alg. 2–3) that no other test reached with a value to check:
the ``pair_rule="max"`` choice of Alg. 2, and the redo of the data-driven route, which keeps for each
matrix the better of its first result and the Schur step's (found unchecked by a mutation sample)."""

import numpy as np
import pytest

from symnum.rotations import decompose, haar_rotations, random_rotations, rotations_from_angles
from symnum.rotations._validate import orthogonality_distance
from symnum.rotations.decompose_ga import _ga
from symnum.rotations.planar import plane_error


@pytest.mark.parametrize("rule", ["max", "threshold", "index"])
def test_every_pair_rule_is_exact_on_equal_grouped_angles_batch_or_one_by_one(rule):
    """β = 15° groups the two equal angles into one quasi-isogonal subspace, where the literal Alg. 2 is
    exact whichever pair (x̄_i, ȳ_i) it takes, as long as the pair is not inside the planes already built:
    each rule then gives the rotation's angles, on a batch as on each matrix alone."""
    q = haar_rotations(6, 12, np.random.default_rng(4))
    angles = np.array([1.1, 1.1, 0.4])
    m = np.stack([rotations_from_angles(angles, b) for b in q])
    d = decompose(m, "ga", 15, pair_rule=rule)
    assert d.error.max() <= 1e-13 and d.mask.all()
    np.testing.assert_allclose(
        np.sort(np.abs(d.angles), -1), np.broadcast_to(np.sort(angles), (12, 3)), atol=1e-13
    )
    one = np.stack([decompose(x, "ga", 15, pair_rule=rule).angles for x in m])
    np.testing.assert_array_equal(one, d.angles)


def test_the_redo_keeps_for_each_matrix_the_better_result():
    """Noisy reflections (det −1) fail every check (no rotation is nearer than 2), so every matrix is
    redone; the result is, matrix by matrix, no worse than the first GA pass and orthonormal."""
    rng = np.random.default_rng(0)
    for n in (3, 4, 6):
        flip = random_rotations(n, 60, rng) @ np.diag([1.0] * (n - 1) + [-1.0])
        m = flip + 1e-3 * rng.standard_normal(flip.shape)
        d = decompose(m, max_distance=np.inf)
        assert d.fallbacks == len(m)
        a, p, _, _, _ = _ga(m, None, None, "threshold", True, orthogonality_distance(m))
        first = plane_error(m, a, p)
        assert np.all(d.error <= first + 1e-15)
        assert np.all(d.error >= 2 - 1e-2)  # ≥ 2 − the noise: the distance of a reflection from SO(n)
        w = d.planes.reshape(len(m), -1, n)
        assert np.abs(w @ np.swapaxes(w, 1, 2) - np.eye(w.shape[1])).max() <= 1e-12
