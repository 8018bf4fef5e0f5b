"""The worked examples of Richard 2011 Part I (§8) against the matrices the thesis prints: the reference
rotation of §8.10 (33° in e1∧e5, 34° in e3∧e6, 60° in e2∧e4) rounds to the printed A to the printed three
decimals, and it is a rotation with those planes and angles."""

import numpy as np

from symnum.rotations import examples


def test_rotation_6d_rounds_to_the_printed_A():
    R = examples.rotation_6d()
    assert np.array_equal(np.round(R, 3), examples.A6)
    assert np.abs(R - examples.A6).max() <= 0.0005  # half a unit of the last printed digit


def test_rotation_6d_is_the_three_plane_rotations():
    R = examples.rotation_6d()
    assert np.allclose(R @ R.T, np.eye(6), atol=1e-14) and np.isclose(np.linalg.det(R), 1.0)
    for (i, j), degrees in (((0, 4), 33), ((2, 5), 34), ((1, 3), 60)):
        c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
        # active rotation in the plane e_i ∧ e_j: e_i ↦ c e_i + s e_j
        assert np.allclose(R[[i, j]][:, [i, j]], [[c, -s], [s, c]], atol=1e-14)
    angles = np.sort(np.abs(np.angle(np.linalg.eigvals(R))))[::2]
    assert np.allclose(np.degrees(angles), [33, 34, 60])
