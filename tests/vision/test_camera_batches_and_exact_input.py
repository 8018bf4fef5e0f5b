"""The camera model (Bondyfalat 2000, §2.2.1, Prop. 14–16): batched over leading axes like one camera at a
time, exact input read as its float value, and the synthetic views' poses are the cameras' own."""

from fractions import Fraction

import numpy as np
import pytest

from symnum.vision import camera


def _batch_of_K():
    rng = np.random.default_rng(3)
    n = 4
    params = (
        rng.uniform(800, 1500, n),
        rng.uniform(800, 2000, n),
        rng.uniform(1.3, 1.8, n),
        rng.uniform(200, 300, n),
        rng.uniform(150, 250, n),
    )
    A = camera.intrinsic_matrix(*params)
    return A @ np.swapaxes(A, -1, -2), params


def test_K_from_vector_batched_equals_one_at_a_time():
    K, _ = _batch_of_K()
    K = K / K[:, 2:3, 2:3]
    vectors = np.stack([K[:, 0, 0], K[:, 1, 1], K[:, 0, 1], K[:, 0, 2], K[:, 1, 2]], -1)
    batched = camera.K_from_vector(vectors)
    assert batched.shape == (4, 3, 3)
    for k, vector in zip(batched, vectors, strict=True):
        assert np.array_equal(k, camera.K_from_vector(vector))
    assert np.allclose(batched, K, rtol=1e-12)
    assert np.array_equal(camera.K_from_vector(vectors.reshape(2, 2, 5)), batched.reshape(2, 2, 3, 3))


def test_intrinsics_from_K_batched_recovers_each_camera():
    K, params = _batch_of_K()
    cam = camera.intrinsics_from_K(K)
    assert cam.mask.all() and cam.mask.shape == (4,)
    assert np.allclose(cam.as_tuple(), params, rtol=1e-9)
    assert np.all(cam.residual < 1e-12)
    for i in range(4):
        one = camera.intrinsics_from_K(K[i])
        assert np.allclose(one.as_tuple(), [v[i] for v in cam.as_tuple()], rtol=1e-12)


def test_exact_K_decodes_as_its_float_value():
    """Table 2.3's theoretical K given as exact rationals (Fractions, as SymPy or a file would give)."""
    floats = camera.K_from_vector(camera.THESIS_K)
    exact = np.array([[Fraction(v) for v in row] for row in floats], dtype=object)
    a, b = camera.intrinsics_from_K(exact), camera.intrinsics_from_K(floats)
    assert bool(a.mask) and np.allclose(a.as_tuple(), b.as_tuple(), rtol=1e-12)
    integer = np.array([[4, 1, 1], [1, 9, 2], [1, 2, 1]])  # positive definite, K33 = 1
    assert np.allclose(
        camera.intrinsics_from_K(integer).as_tuple(), camera.intrinsics_from_K(integer / 1.0).as_tuple()
    )


def test_projection_matrix_of_exact_rotation_and_translation_is_float():
    A = camera.intrinsic_matrix(*camera.THESIS_INTRINSICS)
    R = np.array([[Fraction(3, 5), Fraction(-4, 5), 0], [Fraction(4, 5), Fraction(3, 5), 0], [0, 0, 1]])
    t = np.array([Fraction(1, 3), 2, -7], dtype=object)
    P = camera.projection_matrix(A, R, t)
    assert P.dtype == np.float64
    assert np.allclose(P, camera.projection_matrix(A, R.astype(float), t.astype(float)), rtol=1e-15)


def test_synthetic_views_return_each_camera_pose():
    """P_k = A [R_k | t_k] with R_k a rotation, and each camera looks at the calibration target."""
    P, A, poses = camera.synthetic_views(3)
    assert len(poses) == 3
    X = camera.calibration_target()
    for P_k, (R, t) in zip(P, poses, strict=True):
        assert np.allclose(R @ R.T, np.eye(3), atol=1e-12) and np.isclose(np.linalg.det(R), 1.0)
        assert np.allclose(camera.projection_matrix(A, R, t), P_k, rtol=1e-12)
        depth = X @ R[2] + t[2]
        assert np.all(depth > 0)  # every target point in front of the camera


@pytest.mark.parametrize("n", [1, 4])
def test_synthetic_views_count(n):
    P, _, poses = camera.synthetic_views(n)
    assert P.shape == (n, 3, 4) and len(poses) == n


def test_intrinsic_matrix_of_exact_parameters_is_the_float_one():
    params = (Fraction(1345), Fraction(1983), Fraction(157, 100), Fraction(261), Fraction(201))
    assert np.array_equal(camera.intrinsic_matrix(*params), camera.intrinsic_matrix(*map(float, params)))


def test_normalised_cameras_of_focal_below_one_decode():
    """K of a camera in normalised image units (focal lengths below 1, centre near 0) decodes like any
    other: the decoding does not depend on the unit of the pixels."""
    params = (0.7, 0.9, 1.4, 0.1, -0.2)
    A = camera.intrinsic_matrix(*params)
    cam = camera.intrinsics_from_K(A @ A.T)
    assert bool(cam.mask) and cam.reason.item() == ""
    assert np.allclose(cam.as_tuple(), params, rtol=1e-12)
    # K22 − v0² = 0.25 − 0.25 = 0 (b = 0): not a camera, at the same small scale
    flat = camera.intrinsics_from_K(np.array([[0.5, 0.0, 0.1], [0.0, 0.25, 0.5], [0.1, 0.5, 1.0]]))
    assert not bool(flat.mask) and flat.reason.item() == "not positive definite"


def test_residuals_are_per_camera_and_nan_where_not_a_camera():
    K, _ = _batch_of_K()
    K = K * (1 + 1e-9 * np.random.default_rng(0).standard_normal(K.shape))  # not exactly A Aᵀ
    K = (K + np.swapaxes(K, -1, -2)) / 2
    K[2] = np.diag([-1.0, 1.0, 1.0])  # not positive definite
    cam = camera.intrinsics_from_K(K)
    assert cam.mask.tolist() == [True, True, False, True]
    assert cam.reason.tolist() == ["", "", "not positive definite", ""]
    assert np.isnan(cam.residual[2]) and np.all(np.isfinite(cam.residual[[0, 1, 3]]))
    for i in (0, 1, 3):
        assert cam.residual[i] == camera.intrinsics_from_K(K[i]).residual
    assert np.all(cam.residual[[0, 1, 3]] > 0) and np.all(cam.residual[[0, 1, 3]] < 1e-6)


def test_project_and_look_at_batched_equal_one_at_a_time():
    centres = np.array([[0.0, -10, 2], [5, -8, 1], [-4, -9, 3], [1, 1, 12]])
    R, t = camera.look_at(centres, [0.0, 0, 0])
    assert R.shape == (4, 3, 3) and t.shape == (4, 3)
    A = camera.intrinsic_matrix(*camera.THESIS_INTRINSICS)
    P = camera.projection_matrix(A, R, t)
    X = np.random.default_rng(1).uniform(-1, 1, (4, 5, 3))  # one point set per camera
    pix = camera.project(P, X)
    assert pix.shape == (4, 5, 2)
    for k in range(4):
        Rk, tk = camera.look_at(centres[k], [0.0, 0, 0])
        assert np.allclose(R[k], Rk, rtol=1e-14) and np.allclose(t[k], tk, rtol=1e-14)
        assert np.allclose(pix[k], camera.project(P[k], X[k]), rtol=1e-14)
        assert np.allclose(Rk @ Rk.T, np.eye(3), atol=1e-14)
