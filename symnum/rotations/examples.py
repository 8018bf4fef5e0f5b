"""The worked examples of Richard 2011 Part I as data (spec §8): the matrices exactly as printed.

Images are columns (``Y = [y_1 … y_n]``). Used by ``papers/richard2011/examples.py`` and the tests.
"""

import numpy as np

from symnum._compat import deprecated_alias


def _cols(*columns):
    return np.array(columns, float).T


# §8.3 Aragón: R = R_Y(π/6) ∘ R_X(π/4) (active), columns y1, y2, y3.
ARAGON = _cols(
    [np.sqrt(3) / 2, 0, -1 / 2],
    [np.sqrt(2) / 4, np.sqrt(2) / 2, np.sqrt(6) / 4],
    [np.sqrt(2) / 4, -np.sqrt(2) / 2, np.sqrt(6) / 4],
)

# §8.6 3D example, p = 3: noisy images.
Y3 = _cols([-0.735, 0.636, -0.214], [-0.618, -0.762, -0.172], [-0.269, 0.002, 0.965])

# §8.7 4D general case, p = 3.
Y4 = _cols(
    [0.037, -0.326, -0.946, 0.034],
    [0.877, 0.049, 0.030, 0.460],
    [-0.467, 0.094, -0.012, 0.869],
    [0.009, 0.946, -0.331, -0.095],
)

# §8.8 strongly noisy 4D matrix (p = 1), rows as printed.
Y4_P1 = np.array([[0.2, 1, -0.1, -0.1], [-0.5, 0.1, 0.8, -0.4], [0.8, -0.2, 0.5, -0.2], [0, 0.1, 0.4, 0.9]])

# §8.9 4D quasi-isoclinic case, p = 3, with y4,1 = -0.757 as in the Schur matrix M' (the text has -0.756).
Y4_ISO = _cols(
    [0.656, -0.003, -0.004, 0.746],
    [0.000, 0.567, 0.815, 0.006],
    [-0.003, -0.811, 0.572, -0.003],
    [-0.757, 0.005, -0.005, 0.656],
)

# §8.10 6D evaluation example: A exact (rounded), B noisy; and the test vector v.
A6 = np.array([
    [0.839, 0, 0, 0, -0.545, 0], [0, 0.500, 0, -0.866, 0, 0], [0, 0, 0.829, 0, 0, -0.559],
    [0, 0.866, 0, 0.500, 0, 0], [0.545, 0, 0, 0, 0.839, 0], [0, 0, 0.559, 0, 0, 0.829],
])  # fmt: skip
B6 = np.array([
    [0.836, 0.005, 0.003, 0.006, -0.542, 0.009], [0.005, 0.501, 0.001, -0.859, 0.006, 0.005],
    [-0.001, 0.002, 0.829, -0.003, 0.000, -0.559], [-0.004, 0.871, 0.009, 0.505, -0.002, -0.001],
    [0.552, -0.003, 0.005, -0.004, 0.841, 0.004], [-0.007, -0.007, 0.557, -0.004, 0.001, 0.835],
])  # fmt: skip
V6 = np.array([0.108, 0.463, 0.097, 0.445, 0.206, 0.724])

# §8.11 Frobenius counterexample.
FROB_M = np.array([
    [0.345, 0.000, -0.121, 0.853, -0.372, -0.000], [-0.001, 0.146, -0.937, -0.000, 0.303, -0.094],
    [0.147, 0.004, 0.283, 0.362, 0.875, -0.001], [-0.895, -0.140, 0.001, 0.362, -0.000, -0.217],
    [-0.000, -0.826, -0.165, 0.001, 0.054, 0.536], [-0.239, 0.526, 0.001, 0.097, 0.000, 0.810],
])  # fmt: skip
FROB_M2 = np.array([
    [0.982, -0.075, -0.078, 0.117, 0.102, -0.033], [0.068, 0.963, -0.010, 0.179, -0.184, -0.055],
    [0.081, 0.034, 0.978, -0.021, 0.078, 0.172], [-0.095, -0.203, 0.027, 0.933, -0.235, 0.150],
    [-0.119, 0.147, -0.081, 0.245, 0.943, 0.092], [0.049, 0.063, -0.174, -0.150, -0.074, 0.967],
])  # fmt: skip

# §8.12 point-cloud example.
CLOUD_M = np.array([
    [-0.114, -0.811, -0.158, 0.551], [0.650, -0.091, 0.725, 0.208], [-0.747, 0.105, 0.631, 0.181],
    [0.080, 0.568, -0.226, 0.787],
])  # fmt: skip
CLOUD_X = np.array([
    [0.038, 0.217, 0.274, 0.412, 0.047, 0.097, 0.707, 0.345, 0.548, 0.859],
    [0.593, 0.077, 0.472, 0.598, 0.323, 0.480, 0.265, 0.655, 0.786, 0.061],
    [0.1726, 0.687, 0.725, 0.052, 0.640, 0.471, 0.109, 0.571, 0.248, 0.508],
    [0.7854, 0.689, 0.421, 0.686, 0.696, 0.734, 0.647, 0.354, 0.145, 0.009],
])  # fmt: skip
CLOUD_Y = np.array([
    [-0.080, 0.184, -0.296, -0.162, 0.015, -0.071, 0.044, -0.466, -0.659, -0.223],
    [0.259, 0.776, 0.748, 0.394, 0.610, 0.514, 0.649, 0.652, 0.495, 0.923],
    [0.285, 0.404, 0.379, -0.088, 0.528, 0.408, -0.314, 0.235, -0.144, -0.313],
    [0.919, 0.448, 0.457, 0.901, 0.591, 0.751, 0.691, 0.550, 0.548, -0.005],
])  # fmt: skip


def rotation_6d_overlapping_planes():
    """A 6D rotation built in planes that are not completely orthogonal (Richard 2011 §8.5, Example 4).

    ``R = R_{e2∧e4}(73°) R_{e3∧e5}(272°) R_{e3∧e4}(23°)``, active: ``e3∧e5`` and ``e3∧e4`` share ``e3``. By
    Theorem 6 it is still a product of planar rotations in ``⌊6/2⌋ = 3`` completely orthogonal planes,
    which :func:`~symnum.rotations.decompose` finds.

    Examples
    --------
    >>> r = rotation_6d_overlapping_planes()
    >>> bool(np.allclose(r.T @ r, np.eye(6))), round(float(np.linalg.det(r)), 12)
    (True, 1.0)
    """
    from .decompose import plane_rotation

    e = np.eye(6)
    r = plane_rotation(e[1], e[3], np.radians(73)) @ plane_rotation(e[2], e[4], np.radians(272))
    return r @ plane_rotation(e[2], e[3], np.radians(23))


def rotation_6d():
    """§8.10 reference rotation: 33° in e1∧e5, 34° in e3∧e6, 60° in e2∧e4 (active)."""
    from .decompose import plane_rotation

    e = np.eye(6)
    r = plane_rotation(e[0], e[4], np.radians(33)) @ plane_rotation(e[2], e[5], np.radians(34))
    return r @ plane_rotation(e[1], e[3], np.radians(60))


# The thesis-numbered name (issue 18, item 5), importable where it was documented, with a DeprecationWarning.
example_4 = deprecated_alias(rotation_6d_overlapping_planes, "example_4")
