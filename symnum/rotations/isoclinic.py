"""Isoclinic decomposition of p-rotations (Richard 2011 ch. 2 §5, Theorem 9, Property 9; spec §7)."""

import numpy as np

from symnum._compat import deprecated_alias

from .decompose import plane_rotation


def isoclinic_signs(p):
    """Sign matrix ``ε[k, i]`` of ``Θ_k`` in plane ``P_i`` (rows: isoclinic factors, columns: planes).

    Corrected construction (spec §7 / errata 13: the thesis's indices are off by one): plane ``P_1`` gets
    ``+`` in every factor; plane ``P_i`` (``i ≥ 2``) gets ``+`` in factor ``i − 1`` and ``−`` elsewhere.

    Examples
    --------
    >>> isoclinic_signs(3)
    array([[ 1,  1, -1],
           [ 1, -1,  1],
           [ 1, -1, -1]])
    """
    eps = -np.ones((p, p), dtype=int)
    eps[:, 0] = 1
    for i in range(1, p):
        eps[i - 1, i] = 1
    return eps


def isoclinic_angles(theta):
    """The isoclinic angles ``Θ_1..Θ_p`` of a p-rotation with angles ``θ_1..θ_p`` (Theorem 9, corrected).

    ``Θ_k = (θ_1 + θ_{k+1}) / 2`` for ``k < p`` and ``Θ_p = θ_1 − Σ_{k<p} Θ_k``, so that
    ``Σ_k ε_{k,i} Θ_k = θ_i`` for every plane (spec §7). Broadcasts over leading axes.

    Examples
    --------
    Mebius's 4D case: ``Θ_1 = (θ_1 + θ_2)/2`` (left), ``Θ_2 = (θ_1 − θ_2)/2`` (right).

    >>> isoclinic_angles([0.9, 0.3])
    array([0.6, 0.3])
    """
    theta = np.asarray(theta, float)
    p = theta.shape[-1]
    out = np.empty_like(theta)
    out[..., : p - 1] = (theta[..., :1] + theta[..., 1:]) / 2
    out[..., p - 1] = theta[..., 0] - out[..., : p - 1].sum(axis=-1)
    return out


def isoclinic_factors(decomposition):
    """The ``p = ⌊n/2⌋`` isoclinic rotations whose product is the decomposed rotation (Theorem 9).

    Factor ``k`` rotates every plane ``P_i`` by ``ε_{k,i} Θ_k``: all its angles are equal up to sign. For
    ``p = 1`` the single factor is the rotation itself.

    Parameters
    ----------
    decomposition : Decomposition
        From :func:`symnum.rotations.decompose`.

    Returns
    -------
    factors : ndarray, shape ``batch + (p, n, n)``
    error : ndarray, shape ``batch``
        ``‖Π_k factor_k − Π_i R_{P_i}(θ_i)‖_F``: the check that the product reproduces the rotation.

    Examples
    --------
    >>> from symnum.rotations import decompose, random_rotations
    >>> R = random_rotations(6, 4, np.random.default_rng(0))
    >>> f, err = isoclinic_factors(decompose(R, "schur"))
    >>> f.shape, bool(err.max() < 1e-12)
    ((4, 3, 6, 6), True)
    """
    theta = decomposition.angles
    p = theta.shape[-1]
    big = isoclinic_angles(theta)
    eps = isoclinic_signs(p)
    per_plane = big[..., :, None] * eps  # batch + (factor k, plane i)
    u = decomposition.planes[..., None, :, 0, :]
    v = decomposition.planes[..., None, :, 1, :]
    rot = plane_rotation(u, v, per_plane)  # batch + (k, i, n, n)
    factors = rot[..., 0, :, :]
    for i in range(1, p):
        factors = factors @ rot[..., i, :, :]
    product = factors[..., 0, :, :]
    for k in range(1, p):
        product = product @ factors[..., k, :, :]
    error = np.linalg.norm(product - decomposition.reconstruct(), axis=(-2, -1))
    return factors, error


def plane_rotation_isoclinic_factors(u1, u2, theta):
    """The left and right isoclinic factors of a plane rotation (Richard 2011, Property 9).

    ``R_{P1}(θ) = [R_{P1}(θ/2) R_{P2}(θ/2)] · [R_{P1}(θ/2) R_{P2}(−θ/2)]`` for n > 3: ``u1, u2`` are
    orthonormal pairs (shape ``(2, n)``) of two completely orthogonal planes P1, P2; returns the two
    bracketed factors (left, right).

    Examples
    --------
    >>> e = np.eye(4)
    >>> left, right = plane_rotation_isoclinic_factors(e[[0, 1]], e[[2, 3]], 0.8)
    >>> bool(np.allclose(left @ right, plane_rotation(e[0], e[1], 0.8)))
    True
    """
    half = theta / 2
    left = plane_rotation(*u1, half) @ plane_rotation(*u2, half)
    right = plane_rotation(*u1, half) @ plane_rotation(*u2, -half)
    return left, right


# The thesis-numbered name (issue 18, item 5), importable where it was documented, with a DeprecationWarning.
property_9 = deprecated_alias(plane_rotation_isoclinic_factors, "property_9")
