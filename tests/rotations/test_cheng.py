"""Cheng's two 3D baselines (Richard 2011 ch. 1 §2, spec §3.1–3.2), checked on random rotations."""

import numpy as np
import pytest

from symnum.rotations import random_rotations
from symnum.rotations.baselines import cheng_longitude_latitude, cheng_swing_twist, rodrigues


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def test_rodrigues_matches_the_axis_angle_conversion():
    from symnum.rotations import Rotation3D

    rng = np.random.default_rng(0)
    axis, angle = _unit(rng.normal(size=(20, 3))), rng.uniform(-np.pi, np.pi, 20)
    ours = rodrigues(axis, angle)
    ref = np.stack([Rotation3D.from_axis_angle(a, t).as_matrix() for a, t in zip(axis, angle, strict=True)])
    assert np.abs(ours - ref).max() < 1e-14


def test_cheng_swing_twist_recovers_the_rotation_from_a_limb_direction_and_a_body_axis():
    rng = np.random.default_rng(1)
    r = random_rotations(3, 200, rng)
    n1 = _unit(rng.normal(size=(200, 3)))
    x1 = _unit(np.cross(n1, rng.normal(size=(200, 3))))  # a body axis orthogonal to the limb
    n2, x3 = np.einsum("bij,bj->bi", r, n1), np.einsum("bij,bj->bi", r, x1)
    theta, axis, phi, m = cheng_swing_twist(n1, n2, x1, x3)
    assert np.abs(m - r).max() < 1e-12
    assert np.allclose(np.cos(theta), np.sum(n1 * n2, -1), atol=1e-14)
    assert np.allclose(np.sum(axis * n1, -1), 0, atol=1e-14) and np.allclose(
        np.sum(axis * n2, -1), 0, atol=1e-14
    )
    # "they commute" (thesis): only with the twist axis carried along, R(φ, n2) R(θ, n) = R(θ, n) R(φ, n1)
    swing, twist = rodrigues(axis, theta), rodrigues(n2, phi)
    assert np.abs(twist @ swing - swing @ rodrigues(n1, phi)).max() < 1e-12
    # with both axes fixed they do not (ERRATA, "Cheng's commuting rotations")
    assert np.median(np.linalg.norm(twist @ swing - swing @ twist, axis=(-2, -1))) > 0.1


def test_cheng_swing_twist_rejects_a_limb_that_does_not_move():
    with pytest.raises(ValueError, match="parallel"):
        cheng_swing_twist([0, 0, 1.0], [0, 0, 1.0], [1.0, 0, 0], [0, 1.0, 0])


def test_cheng_longitude_latitude_both_orders_give_the_same_rotation():
    rng = np.random.default_rng(2)
    lon = rng.uniform(-np.pi, np.pi, size=(100, 2))
    lat = rng.uniform(0.05, np.pi - 0.05, size=(100, 2))

    def point(i):
        return np.stack([np.cos(lat[:, i]), np.sin(lat[:, i]) * np.cos(lon[:, i]),
                         np.sin(lat[:, i]) * np.sin(lon[:, i])], -1)  # fmt: skip

    a, b = point(0), point(1)
    alpha, beta, r1, r2 = cheng_longitude_latitude(a, b)
    assert np.allclose(alpha, lon[:, 1] - lon[:, 0], atol=1e-12)
    assert np.allclose(beta, lat[:, 1] - lat[:, 0], atol=1e-12)
    assert np.abs(np.einsum("bij,bj->bi", r1, a) - b).max() < 1e-12
    assert np.abs(r1 - r2).max() < 1e-12
    # the factors commute only with the meridian carried along, not with both axes fixed (ERRATA)
    x_rot = rodrigues(np.broadcast_to([1.0, 0, 0], a.shape), alpha)
    m1 = np.stack([np.zeros(100), -np.sin(lon[:, 0]), np.cos(lon[:, 0])], -1)
    lat_rot = rodrigues(m1, beta)
    assert np.median(np.linalg.norm(x_rot @ lat_rot - lat_rot @ x_rot, axis=(-2, -1))) > 0.1
    assert np.allclose(np.linalg.det(r1), 1) and np.allclose(r1 @ np.swapaxes(r1, 1, 2), np.eye(3))
