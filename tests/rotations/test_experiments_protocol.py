"""The protocol of the rotation experiments (Richard 2011 ch. 3, Fig. 3.1–3.3; spec §9.1–9.2): the error
criteria are one value per rotation of a batch, the uniform noise model is centred, a cell is a function of
its seed, and the adversarial kinds are the documented ones."""

import numpy as np

from symnum.rotations.experiments import add_noise, frobenius_error, ga_schur_task, mean_vector_error
from symnum.rotations.generate import adversarial_rotations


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
    c1 = frobenius_error(a, _Reconstructed(e))
    c2 = mean_vector_error(a, _Reconstructed(e), vectors)
    assert c1.shape == c2.shape == (5,)
    for k in range(5):
        assert np.isclose(c1[k], np.linalg.norm(a[k] - e[k]))
        assert np.isclose(c2[k], np.mean([np.linalg.norm((a[k] - e[k]) @ v) for v in vectors.T]))


def test_uniform_noise_is_centred_and_bounded_by_the_step():
    a = np.zeros((2000, 3, 3))
    d = add_noise(a, 2, np.random.default_rng(0), model="uniform") - a
    assert np.abs(d).max() <= 0.01
    assert d.min() < -0.009 and d.max() > 0.009 and abs(d.mean()) < 5e-4


def test_a_fig_3_3_cell_is_a_function_of_its_seed():
    one = ga_schur_task(np.random.default_rng(5), 4, 2, count=20, vectors=10)
    two = ga_schur_task(np.random.default_rng(5), 4, 2, count=20, vectors=10)
    other = ga_schur_task(np.random.default_rng(6), 4, 2, count=20, vectors=10)
    assert one == two and one != other


def test_adversarial_kinds_and_their_angles():
    kinds = adversarial_rotations(6, 3, np.random.default_rng(0))
    assert set(kinds) == {"equal", "isoclinic", "right_isoclinic", "close", "near_pi", "pi", "mixed"}
    for r in kinds["close"]:
        angles = np.sort(np.abs(np.angle(np.linalg.eigvals(r))))[::2]
        assert np.ptp(angles) < 1e-6  # three angles within 1e-12 (seen through an eigensolver)
    for r in kinds["mixed"]:  # a pair within 1e-12 of π beside an isoclinic pair
        angles = np.sort(np.abs(np.angle(np.linalg.eigvals(r))))[::2]
        assert abs(angles[-1] - np.pi) < 1e-6 and np.ptp(angles[:-1]) < 1e-6
    for r in kinds["pi"]:
        assert np.isclose(np.sort(np.abs(np.angle(np.linalg.eigvals(r))))[-1], np.pi)


def test_random_rotations_in_given_planes_turn_them_by_the_given_angles():
    """planes = the identity: the active rotation turns e1∧e2 by the first angle (e1 ↦ c e1 + s e2) and
    e3∧e4 by the second, for every rotation of the batch."""
    from symnum.rotations.generate import random_rotations

    R = random_rotations(4, 3, np.random.default_rng(0), angles=[0.3, 1.1], planes=np.eye(4))
    assert R.shape == (3, 4, 4)
    block = lambda t: [[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]]  # noqa: E731
    for r in R:
        assert np.allclose(r[:2, :2], block(0.3)) and np.allclose(r[2:, 2:], block(1.1))
        assert np.allclose(r[:2, 2:], 0) and np.allclose(r[2:, :2], 0)


def test_haar_rotations_of_so_1_are_the_identity():
    from symnum.rotations.generate import haar_rotations

    R = haar_rotations(1, 3, np.random.default_rng(0))
    assert R.shape == (3, 1, 1) and np.array_equal(R, np.ones((3, 1, 1)))


def test_uniform_angles_cover_the_whole_turn():
    """angles="uniform": ⌊n/2⌋ angles ~ U(0, 2π) (spec §9.1 [R]): seen through the eigenvalues, the
    angles |θ| fill [0, π]."""
    from symnum.rotations.generate import random_rotations

    R = random_rotations(4, 400, np.random.default_rng(3), angles="uniform")
    angles = np.abs(np.angle(np.linalg.eigvals(R))).ravel()
    assert angles.max() > 3.0 and angles.min() < 0.2
    assert 0.4 < np.mean(angles > np.pi / 2) < 0.6  # |θ| of a uniform θ is uniform on [0, π]


def test_a_fig_3_3_cell_uses_the_noise_model_it_is_given():
    """The cell's noise is its ``model``: ``"uniform"`` is about 10× less noisy than the default
    ``"digit"`` (rms 0.58 against 5.5 steps, see add_noise), ``"gaussian"`` (rms 4.5 steps) a little less;
    the errors of both methods follow, on the same rotations (same seed)."""
    cells = {
        model: ga_schur_task(np.random.default_rng(9), 4, 3, count=60, vectors=20, model=model)
        for model in ("digit", "uniform", "gaussian")
    }
    for method in ("ga_frobenius", "schur_frobenius"):
        digit, uniform, gaussian = (cells[m][method] for m in ("digit", "uniform", "gaussian"))
        assert uniform < 0.25 * digit
        assert 0.5 * digit < gaussian < digit
