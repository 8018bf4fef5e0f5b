"""The error criteria of the rotation experiments (Richard 2011 ch. 3, Fig. 3.3; spec §9.2), one value per
rotation of a batch."""

import numpy as np

from symnum.rotations.experiments import criterion_1, criterion_2


class _Reconstructed:
    def __init__(self, e):
        self.e = e

    def reconstruct(self):
        return self.e


def test_criteria_1_and_2_are_per_rotation():
    """Criterion 1 is ‖A_k − E_k‖_F and criterion 2 the mean of ‖(A_k − E_k) v‖ over the columns v, one
    value per rotation k of the batch (spec §9.2), not one over the whole batch."""
    rng = np.random.default_rng(2)
    a = rng.standard_normal((5, 4, 4))
    e = a + rng.standard_normal((5, 4, 4)) * np.arange(1, 6)[:, None, None]
    vectors = rng.standard_normal((4, 7))
    c1 = criterion_1(a, _Reconstructed(e))
    c2 = criterion_2(a, _Reconstructed(e), vectors)
    assert c1.shape == c2.shape == (5,)
    for k in range(5):
        assert np.isclose(c1[k], np.linalg.norm(a[k] - e[k]))
        assert np.isclose(c2[k], np.mean([np.linalg.norm((a[k] - e[k]) @ v) for v in vectors.T]))
