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
    assert cam.valid.all() and cam.valid.shape == (4,)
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
    assert bool(a.valid) and np.allclose(a.as_tuple(), b.as_tuple(), rtol=1e-12)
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
