"""Prop. 8 of Richard 2011 (the SVD route of Algorithm 4): the singular values of Y − I come in pairs
2 sin(θ_j / 2), so θ_j = 2 arcsin(s̄_j / 2) — checked on rotations with fewer planes than ⌊n/2⌋ (a fixed
subspace of dimension > 1), where the pairs do not fill the spectrum, one at a time and batched; and the
reconstruction error of a decomposition, ‖M − Π R_{P_i}(θ_i)‖_F."""

import numpy as np
import pytest

from symnum.rotations.decompose import plane_rotation, svd_angles


def _rotation(n, degrees):
    e = np.eye(n)
    r = np.eye(n)
    for j, t in enumerate(degrees):
        r = r @ plane_rotation(e[2 * j], e[2 * j + 1], np.radians(t))
    return r


@pytest.mark.parametrize(
    "n, degrees", [(4, [50.0]), (6, [70.0, 20.0]), (7, [120.0, 45.0]), (8, [150.0, 80.0, 10.0])]
)
def test_angles_from_the_singular_pairs_of_y_minus_i(n, degrees):
    s = np.linalg.svd(_rotation(n, degrees) - np.eye(n), compute_uv=False)
    r = len(degrees)
    assert np.allclose(svd_angles(s, r), sorted(degrees, reverse=True), atol=1e-9)


def test_batched_singular_values_give_one_row_of_angles_each():
    n, batch = 6, [[70.0, 20.0], [100.0, 30.0], [5.0, 1.0]]
    s = np.stack([np.linalg.svd(_rotation(n, d) - np.eye(n), compute_uv=False) for d in batch])
    assert np.allclose(svd_angles(s, 2), batch, atol=1e-9)


def test_plane_error_is_the_distance_to_the_product_even_for_loose_planes():
    """‖M − Π R_{P_i}(θ_i)‖_F, by the closed form for orthonormal planes and by the product itself for
    planes that are orthonormal only to 1e-8 (the value never understates the error)."""
    from symnum.rotations.decompose import plane_error

    rng = np.random.default_rng(4)
    n, b = 4, 3
    e = np.eye(n)
    angles = rng.uniform(0.2, 2.5, (b, 2))
    planes = np.broadcast_to(np.stack([[e[0], e[1]], [e[2], e[3]]]), (b, 2, 2, n)).copy()
    m = np.stack([_rotation(n, [30.0, 40.0])] * b)  # any matrices: the error is against the product
    for loose in (0.0, 1e-8):
        p = planes + loose * rng.standard_normal(planes.shape)
        direct = []
        for k in range(b):
            prod = np.eye(n)
            for i in range(2):
                prod = prod @ plane_rotation(p[k, i, 0], p[k, i, 1], angles[k, i])
            direct.append(np.linalg.norm(m[k] - prod))
        assert np.allclose(plane_error(m, angles, p), direct, rtol=1e-6, atol=1e-12)
