"""random_instances draws the scenes its docstring describes (Lambda Twist's protocol, the P3P experiments).

A documented distribution is a contract: the generic scenes' ranges (image points in [−1, 1]², depths in
[0.1, 10], translations in [−5, 5]³, reached at both ends over many seeded draws), the rotation of the drawn
unit quaternion, and for the coplanar and right-angle scenes a camera that looks at the centroid from 3..10
with every point in front, the world points drawn in the cube [−2, 2]³ (the plane Z = 0 for the coplanar
ones), and a right angle at X_1 obtained by moving X_3 along X_1X_2 only.
"""

import numpy as np
import pytest

from symnum.vision.p3p import _random_rotations, random_instances

N = 4000


def _camera_points(world, R, t):
    return np.einsum("nij,nkj->nki", R, world) + t[:, None]


def test_generic_scenes_follow_the_documented_ranges():
    world, y, R, t = random_instances(N, 3)
    cam = _camera_points(world, R, t)
    depth = cam[..., 2]
    image = cam[..., :2] / depth[..., None]
    # the bounds hold for every draw, and 3N uniform draws come within 1 % of both ends
    assert depth.min() >= 0.1 and depth.max() <= 10.0
    assert depth.min() < 0.2 and depth.max() > 9.9
    # uniform depths, not another law on the same range (1/U has mean ln(100)/9.9 ≈ 0.47): mean 5.05,
    # standard deviation 9.9/√12 ≈ 2.86, so the mean of 3N draws is within 0.15 of it by many standard errors
    assert abs(depth.mean() - 5.05) < 0.15 and abs(depth.std() - 9.9 / np.sqrt(12)) < 0.15
    assert np.abs(image).max() <= 1.0 + 1e-9 and np.abs(image).max() > 0.99
    assert np.abs(t).max() <= 5.0 and t.min() < -4.9 and t.max() > 4.9
    assert abs(t.mean()) < 0.15  # uniform on [−5, 5]: mean 0, standard error 2.9/√(3N) ≈ 0.03
    np.testing.assert_allclose(y, cam / np.linalg.norm(cam, axis=-1, keepdims=True), rtol=0, atol=1e-12)


def _quaternion_rotate(q, v):
    """v rotated by the unit quaternion q = (w, x, y, z): the vector part of q v q̄ (Hamilton product)."""
    w, u = q[..., :1], q[..., 1:]
    return v + 2 * w * np.cross(u, v) + 2 * np.cross(u, np.cross(u, v))


def test_random_rotations_are_the_rotations_of_the_drawn_unit_quaternions():
    q = np.random.default_rng(11).standard_normal((50, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    R = _random_rotations(50, np.random.default_rng(11))
    v = np.random.default_rng(12).standard_normal((50, 3))
    np.testing.assert_allclose(np.einsum("nij,nj->ni", R, v), _quaternion_rotate(q, v), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-12)


@pytest.mark.parametrize("kind", ["coplanar", "right-angle"])
def test_the_camera_looks_at_the_centroid_from_3_to_10_with_every_point_in_front(kind):
    world, y, R, t = random_instances(N, 5, kind=kind)
    centroid = np.einsum("nij,nj->ni", R, world.mean(axis=1)) + t
    np.testing.assert_allclose(centroid[:, :2], 0.0, atol=1e-12)
    assert centroid[:, 2].min() >= 3.0 and centroid[:, 2].max() <= 10.0
    assert centroid[:, 2].min() < 3.05 and centroid[:, 2].max() > 9.95
    assert (_camera_points(world, R, t)[..., 2] > 0).all()


def test_right_angle_scenes_have_a_right_angle_at_x1_by_moving_x3_along_x1x2():
    world, y, R, t = random_instances(N, 9, kind="right-angle")
    u, v = world[:, 1] - world[:, 0], world[:, 2] - world[:, 0]
    cosine = (u * v).sum(-1) / (np.linalg.norm(u, axis=-1) * np.linalg.norm(v, axis=-1))
    np.testing.assert_allclose(cosine, 0.0, atol=1e-12)
    # X_3 moved along u only: its component across u is the one of a point drawn in the cube [−2, 2]³,
    # at most the half-diagonal 2√3 long
    unit = u / np.linalg.norm(u, axis=-1, keepdims=True)
    across = world[:, 2] - (world[:, 2] * unit).sum(-1, keepdims=True) * unit
    assert np.linalg.norm(across, axis=-1).max() <= 2 * np.sqrt(3)
    assert np.abs(world[:, :2]).max() <= 2.0


def test_coplanar_scenes_are_drawn_in_the_square_of_the_plane_z0():
    world, y, R, t = random_instances(N, 13, kind="coplanar")
    assert (world[..., 2] == 0).all()
    xy = world[..., :2]
    assert np.abs(xy).max() <= 2.0 and xy.min() < -1.99 and xy.max() > 1.99
    assert abs(xy.mean()) < 0.05  # uniform on [−2, 2]: mean 0, standard error 1.15/√(6N) ≈ 0.007
