"""What the Kruppa solvers report is what they claim to report (Bondyfalat 2000, §2.2.2, Table 2.4).

The residual column r of Table 2.4 is the sum of squares of the equations at the root; the Jacobian the
local solvers use is the derivative of the equation values in the scaled unknowns of §6.5; the Macaulay
solution's singular values are the smallest ones of its matrix, ascending, with the gap that makes the
null space one-dimensional (spec §9.2 check 9). Each is checked here on a balanced system (non-trivial
scalings), where a wrong scale factor would show.
"""

import itertools

import numpy as np
import pytest

from symnum.vision import camera, epipolar, kruppa

PAIRS = ((0, 1), (0, 2), (1, 2))


def _fundamentals(sigma=0.0, seed=0):
    """F of the three synthetic views, estimated from noisy pixels of the calibration target when
    sigma > 0 (the 8-point method), exact from the projections otherwise."""
    P, A, _ = camera.synthetic_views(3)
    if sigma == 0:
        return [epipolar.fundamental_from_projections(P[i], P[j]) for i, j in PAIRS], A
    rng = np.random.default_rng(seed)
    pix = camera.add_noise(camera.project(P, camera.calibration_target()), sigma, rng)
    return [epipolar.eight_point(pix[i], pix[j]) for i, j in PAIRS], A


@pytest.fixture(scope="module")
def balanced():
    Fs, _ = _fundamentals()
    system = kruppa.balance(kruppa.three_view_system(*Fs))
    assert not np.allclose(system.var_scale, 1)  # the scalings are really there
    return system


def test_jacobian_is_the_derivative_of_the_values(balanced):
    _, A = _fundamentals()
    K = A @ A.T
    truth = np.array([K[0, 0], K[1, 1], K[0, 1], K[0, 2], K[1, 2]])
    y = truth / balanced.var_scale * np.array([1.1, 0.9, 1.3, 0.7, 1.2])  # a generic point near the root
    jac = balanced.jacobian(y)
    step = 1e-6 * np.maximum(np.abs(y), 1)
    numeric = np.stack(
        [(balanced.values(y + h) - balanced.values(y - h)) / (2 * h[j]) for j, h in enumerate(np.diag(step))],
        axis=-1,
    )
    assert jac.shape == (len(balanced.Q), 5)
    assert np.allclose(jac, numeric, rtol=1e-6, atol=1e-8 * np.abs(numeric).max())


def test_values_are_the_quadrics_at_K_with_K33_one(balanced):
    y = np.array([0.3, -1.2, 0.8, 2.0, -0.5])
    k = balanced.to_K(y)
    k6 = np.array([k[0], k[1], 1.0, k[2], k[3], k[4]])  # (K11, K22, K33, K12, K13, K23)
    direct = balanced.eq_scale * np.einsum("i,nij,j->n", k6, balanced.Q, k6)
    assert np.allclose(balanced.values(y), direct, rtol=1e-12)
    assert np.allclose(balanced.to_K(y), y * balanced.var_scale)


def test_residual_is_the_sum_of_squares_at_the_root_under_noise():
    Fs, _ = _fundamentals(sigma=0.5)
    system = kruppa.balance(kruppa.three_view_system(*Fs))
    sol = kruppa.solve_macaulay(system)
    y = sol.K / system.var_scale
    values = system.values(y)
    assert sol.residual > 0  # noisy data: the over-determined system has no exact root
    assert sol.residual == pytest.approx(float(values @ values), rel=1e-9)


def test_singular_values_are_the_smallest_ascending_with_a_one_dimensional_null_space(balanced):
    sol = kruppa.solve_macaulay(balanced)
    s = np.asarray(sol.singular_values)
    assert s.shape == (8,)
    assert np.all(np.diff(s) >= 0) and s[0] >= 0
    # exact data: one null vector, far below the next singular value (the gap read as null_dim = 1)
    assert sol.null_dim == 1 and s[0] < 1e-6 * s[1]


def test_kept_coefficients_complement_the_best_minor_of_J():
    """J of (2.14) is the derivative of M e' in v = (M11, M22, M33, M12, M13, M23) (M e' = 0 for every
    K, k); the three coefficients kept are those outside its 3×3 minor of largest |det|."""
    Fs, _ = _fundamentals()
    for F in Fs:
        _, e2 = epipolar.epipoles(epipolar.normalize_f(F))
        J = np.zeros((3, 6))
        for m, (i, j) in enumerate(kruppa.PAIRS):
            E = np.zeros((3, 3))
            E[i, j] = E[j, i] = 1.0
            J[:, m] = E @ e2
        minors = {c: abs(np.linalg.det(J[:, c])) for c in itertools.combinations(range(6), 3)}
        best = max(minors, key=minors.get)
        _, kept = kruppa.pair_quadrics(F)
        assert kept == tuple(s for s in range(6) if s not in best)


def test_calibrate_refines_from_the_macaulay_root_and_its_neighbours():
    """calibrate = refine from starts(Macaulay root) when no image size is given (the documented
    pipeline), under pixel noise where the start decides which local minimum is found."""
    Fs, _ = _fundamentals(sigma=0.5, seed=1)
    cam, sol = kruppa.calibrate(*Fs)
    K, _ = kruppa.refine(*Fs, kruppa.starts(sol.K))
    expected = camera.intrinsics_from_K(K)
    assert bool(cam.mask) == bool(expected.mask)
    assert np.allclose(cam.as_tuple(), expected.as_tuple(), rtol=1e-9, equal_nan=True)


def test_a_non_positive_definite_root_is_moved_onto_the_cone():
    """starts() from a K with K22 < K23² (not a camera): the moved root keeps u0, v0 and has
    b² = K22 − v0² clipped at 1e-6 K22 (> 0), so every start after the root is a camera."""
    K = np.array([1.0e6, 4.0e4, 0.0, 250.0, 250.0])
    assert not bool(camera.intrinsics_from_K(K).mask)
    root, *moved = kruppa.starts(K)  # the root itself, then it moved with α_u, α_v scaled and zero skew
    assert np.array_equal(root, K)
    for start in moved:
        assert bool(camera.intrinsics_from_K(start).mask)
    b2 = {round(float(k[1] - k[4] ** 2), 9) for k in moved}
    assert b2 == {round(f * f * 1e-6 * 4.0e4, 9) for f in kruppa.START_FACTORS}
    assert all(k[3] == 250.0 and k[4] == 250.0 for k in moved)
