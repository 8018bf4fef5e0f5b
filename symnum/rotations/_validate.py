"""Input checks shared by the decompositions: shape, finiteness, distance from SO(n)."""

import numpy as np

from symnum.errors import SymnumError

MAX_N = 15


class NotARotationError(SymnumError, ValueError):
    """The input is not a (near-)rotation: wrong shape, NaN/inf, improper or too far from SO(n)."""


def as_matrices(matrix, what="decompose"):
    """A float array ``batch + (n, n)``, ``2 ≤ n ≤ 15``, with finite entries (no orthogonality check).

    Examples
    --------
    >>> as_matrices(np.ones((3, 4)))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    symnum.rotations._validate.NotARotationError: decompose: expected square matrices of shape ...
    """
    m = np.asarray(matrix, dtype=float)
    if m.ndim < 2 or m.shape[-1] != m.shape[-2]:
        raise NotARotationError(f"{what}: expected square matrices of shape batch + (n, n), got {m.shape}")
    n = m.shape[-1]
    if not 2 <= n <= MAX_N:
        raise NotARotationError(f"{what}: dimension n = {n} outside 2..{MAX_N}")
    # one sum per matrix is finite iff every entry is (NaN and ±inf propagate; overflow needs |M| ~ 1e307)
    bad = ~np.isfinite(m.sum(axis=(-2, -1)))
    if bad.any():
        bad = ~np.isfinite(m).all(axis=(-2, -1))
        raise NotARotationError(f"{what}: matrix {_first(bad)} has NaN or infinite entries")
    return m


def orthogonality_distance(m):
    """``‖MᵀM − I‖_F / 2`` per matrix: the distance ``‖M − polar(M)‖_F`` to O(n), to first order.

    ``MᵀM − I = Σ (σ_i² − 1) v_i v_iᵀ ≈ 2 Σ (σ_i − 1) v_i v_iᵀ``, at a fraction of the cost of a batched SVD.
    """
    n = m.shape[-1]
    gram = np.swapaxes(m, -1, -2) @ m - np.eye(n)
    return np.sqrt(np.einsum("...ij,...ij->...", gram, gram)) / 2


def as_rotations(matrix, max_distance=1.0, what="decompose"):
    """A float array ``batch + (n, n)`` of near-rotations, and its distance from SO(n).

    Parameters
    ----------
    matrix : array_like, shape ``batch + (n, n)``
        Images of ``e_1..e_n`` as columns (Richard 2011 §0).
    max_distance : float
        Largest accepted ``distance``; ``numpy.inf`` accepts any finite square matrix (the thesis runs
        Algorithms 3–4 on very noisy data, down to precision 10^-1).

    Returns
    -------
    m : ndarray
    distance : ndarray, shape ``batch``
        :func:`orthogonality_distance`.

    Examples
    --------
    >>> m, d = as_rotations(np.eye(3) + 0.001)   # the nearest orthogonal matrix is I
    >>> round(float(d), 4)
    0.003
    >>> as_rotations(np.diag([1.0, 1.0, -1.0]))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    symnum.rotations._validate.NotARotationError: decompose: matrix 0 has det <= 0 (a reflection, ...)
    """
    m = as_matrices(matrix, what)
    distance = orthogonality_distance(m)
    if np.isfinite(max_distance):
        _reject_far(distance, max_distance, what)
        _reject_improper(np.linalg.det(m) <= 0, what)
    return m, distance


def check_reconstruction(m, error, max_distance=1.0, what="decompose"):
    """Accept near-rotations given a decomposition's error ``e = ‖M − R'‖_F`` with ``R' ∈ SO(n)``.

    Used by the batched Schur method instead of :func:`as_rotations` so that exact rotations cost no
    ``MᵀM`` and no determinant. Two bounds certify a row without either:

    - ``M = R' + E`` gives ``MᵀM − I = R'ᵀE + EᵀR' + EᵀE``, so ``distance ≤ e + e²/2``;
    - ``e < 1`` makes ``M`` proper: its nearest orthogonal ``W`` is within ``e`` of ``M``, hence within
      ``2e < 2`` of ``R'``, while every reflection is at distance ``≥ 2`` from every rotation
      (``‖I − G‖_F ≥ |1 − (−1)|`` for the eigenvalue ``−1`` of ``G = R'ᵀF``); and ``σ_min(M) ≥ 1 − e > 0``.

    The other rows (NaN errors included) get the exact distance or the determinant. ``max_distance`` as in
    :func:`as_rotations` (``numpy.inf``: no check).

    Examples
    --------
    >>> flip = np.diag([1.0, 1.0, -1.0])
    >>> check_reconstruction(flip[None], np.array([2.0]))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    symnum.rotations._validate.NotARotationError: decompose: matrix 0 has det <= 0 (a reflection, ...)
    """
    if not np.isfinite(max_distance):
        return
    n = m.shape[-1]
    flat_m, flat_e = m.reshape(-1, n, n), np.reshape(error, -1)
    far = np.flatnonzero(~(flat_e + flat_e * flat_e / 2 <= max_distance))
    if far.size:
        distance = np.zeros(flat_e.shape)
        distance[far] = orthogonality_distance(flat_m[far])
        _reject_far(distance.reshape(np.shape(error)), max_distance, what)
    doubt = np.flatnonzero(~(flat_e < 1))
    if doubt.size:
        improper = np.zeros(flat_e.shape, bool)
        improper[doubt] = np.linalg.det(flat_m[doubt]) <= 0
        _reject_improper(improper.reshape(np.shape(error)), what)


def _reject_far(distance, max_distance, what):
    far = distance > max_distance
    if far.any():
        i = _first(far)
        raise NotARotationError(
            f"{what}: matrix {i} is not orthogonal (distance ||M^T M - I||_F / 2 = "
            f"{float(distance[i] if distance.ndim else distance):.3g} > max_distance = {max_distance};"
            " pass max_distance=numpy.inf to decompose very noisy data)"
        )


def _reject_improper(improper, what):
    if np.any(improper):
        raise NotARotationError(
            f"{what}: matrix {_first(improper)} has det <= 0 (a reflection, not a rotation)"
        )


def _first(mask):
    """Index of the first True entry (an int for one batch axis, a tuple for several)."""
    if mask.ndim == 0:
        return 0
    idx = tuple(int(i) for i in np.argwhere(mask)[0])
    return idx[0] if len(idx) == 1 else idx
