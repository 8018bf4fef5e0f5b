"""The articulated box of Bondyfalat 2000, Part III §4.1: vertex codes and edges, the square-pixel camera,
the 8 vertices and their images, and random boxes for the Table 4.1 trials.
"""

import numpy as np
from scipy.spatial.transform import Rotation

# Table 4.1, σ = 0 row: the true f, u_0, v_0 of the simulation (the α_u, u_0, v_0 of Table 2.3's camera).
TRUE_INTRINSICS = (1345.7805, 261.3579, 201.1541)

CODES = np.array([[(v >> i) & 1 for i in range(3)] for v in range(8)])  # ε(l), shape (8, 3)
EDGES = np.array([[(v, v + (1 << i)) for v in range(8) if not (v >> i) & 1] for i in range(3)])  # (3, 4, 2)


def square_pixel_matrix(f, u0, v0):
    """K(f, u_0, v_0) with zero skew and square pixels (§4.1's assumptions), shape ``batch + (3, 3)``.

    Examples
    --------
    >>> square_pixel_matrix(1000.0, 250.0, 200.0)
    array([[1000.,    0.,  250.],
           [   0., 1000.,  200.],
           [   0.,    0.,    1.]])
    """
    f, u0, v0 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (f, u0, v0)))
    K = np.zeros(f.shape + (3, 3))
    K[..., 0, 0] = K[..., 1, 1] = f
    K[..., 0, 2], K[..., 1, 2], K[..., 2, 2] = u0, v0, 1.0
    return K


def box_vertices(R, centre, dims):
    """The 8 vertices ``centre + Σ_i (ε_i − ½) dims_i R[:, i]`` of the articulated box (Alg. 7 step 1).

    Parameters
    ----------
    R : array_like (..., 3, 3)
        Columns: the three orthogonal edge directions.
    centre, dims : array_like (..., 3)

    Returns
    -------
    ndarray (..., 8, 3), vertex l with code :data:`CODES` [l].

    Examples
    --------
    >>> box_vertices(np.eye(3), np.zeros(3), [2.0, 4.0, 6.0])[[0, 7]]
    array([[-1., -2., -3.],
           [ 1.,  2.,  3.]])
    """
    R, centre, dims = (np.asarray(v, dtype=float) for v in (R, centre, dims))
    offsets = (CODES - 0.5) * dims[..., None, :]  # (..., 8, 3)
    return centre[..., None, :] + np.einsum("...ij,...lj->...li", R, offsets)


def project_box(K, R, centre, dims):
    """Pixels ``(..., 8, 2)`` of the box's vertices through the camera K [I | 0] (Alg. 7 step 3).

    Examples
    --------
    >>> project_box(square_pixel_matrix(100.0, 0, 0), np.eye(3), [0.0, 0, 10], [2.0, 2, 2])[0]
    array([-11.11111111, -11.11111111])
    """
    h = np.einsum("...ij,...lj->...li", np.asarray(K, dtype=float), box_vertices(R, centre, dims))
    return h[..., :2] / h[..., 2:3]


def random_box(rng=None, distance=20.0, size=(0.6, 1.4)):
    """A random rectangular box seen by the camera K [I | 0]: ``(R, centre, dims)``.

    Uniform random orientation (redrawn until every edge direction makes at least 15° with the image
    plane, so the three vanishing points are finite and the triangle acute), edge lengths uniform in
    `size`, centre at `distance` on a direction within 0.05 rad of the optical axis. With the Table 4.1
    camera the default image is about 110 px wide, the thesis's "coordinates of the order of 100 pixels"
    (§4.1.1, footnote 4); the closer the box, the stronger the perspective and the better conditioned f.

    Examples
    --------
    >>> R, centre, dims = random_box(np.random.default_rng(0))
    >>> bool(np.allclose(R.T @ R, np.eye(3))), bool(centre[2] > 19)
    (True, True)
    """
    rng = np.random.default_rng(rng)
    while True:
        R = Rotation.random(random_state=rng).as_matrix()
        if (np.abs(R[2]) > np.sin(np.radians(15))).all():
            break
    dims = rng.uniform(*size, 3)
    direction = np.append(rng.uniform(-0.05, 0.05, 2), 1.0)
    return R, distance * direction / np.linalg.norm(direction), dims
