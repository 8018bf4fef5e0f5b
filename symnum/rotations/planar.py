"""The planar rotations a decomposition is made of (Richard 2011 Part I ch. 2): their matrices and products,
and how accurate a set of them is — the tolerance a result is held to, given the input's own distance from
SO(n), and the error of planes and angles against the matrix."""

import numpy as np

from ._validate import orthogonality_distance

EPS = np.finfo(float).eps


GROUP_ATOL = 1e-5  # degrees


REFINE_GAP = 0.1  # singular values of Y − I, see _ga


def plane_rotation(u, v, angle):
    """Matrix of the active rotation by ``angle`` in the plane of the orthonormal pair ``(u, v)``.

    ``I + (cos θ − 1)(u uᵀ + v vᵀ) + sin θ (v uᵀ − u vᵀ)``: ``u ↦ cos θ u + sin θ v`` (Richard 2011 §0).
    Broadcasts over leading axes of ``u``, ``v`` (``… + (n,)``) and ``angle`` (``…``).

    Examples
    --------
    >>> plane_rotation(np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.pi / 2).round(12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    u, v, angle = np.asarray(u, float), np.asarray(v, float), np.asarray(angle, float)
    c, s = np.cos(angle)[..., None, None], np.sin(angle)[..., None, None]
    uu = u[..., :, None] * u[..., None, :]
    vv = v[..., :, None] * v[..., None, :]
    vu = v[..., :, None] * u[..., None, :]
    n = u.shape[-1]
    return np.eye(n) + (c - 1) * (uu + vv) + s * (vu - np.swapaxes(vu, -1, -2))


# --- accuracy of a result --------------------------------------------------------------------------------
NOISE_FACTOR = 10.0  # the error a decomposition may add to the input's own distance from SO(n)


ROUNDING = 4e-14  # per dimension: exact rotations reconstruct to ≤ 1.5e-13 (n ≤ 15, tests/rotations)


def tolerance(distance, n):
    """What the input explains: ``NOISE_FACTOR · distance + ROUNDING · n``.

    The distance ``‖MᵀM − I‖_F / 2`` is the input's own noise (to first order its Frobenius distance to
    O(n), which no rotation can beat); the batched Schur check accepts the same 10× (``_schur_eigh``).
    The rounding term is the error of a backward-stable decomposition of an exact rotation: below the
    ``10⁻¹²`` that exact rotations are held to for every ``n ≤ 15``.

    Examples
    --------
    >>> float(tolerance(0.0, 15)), float(tolerance(1e-3, 4))
    (6e-13, 0.01000000000016)
    """
    return NOISE_FACTOR * np.asarray(distance, float) + ROUNDING * n


def plane_error(m, angles, planes):
    """``‖M − Π R_{P_i}(θ_i)‖_F`` per matrix, in two products (for ``m (b, n, n)``, ``planes (b, k, 2, n)``).

    For orthonormal planes the product of the planar rotations is the sum
    ``I + Σ_i (cos θ_i − 1)(u_i u_iᵀ + v_i v_iᵀ) + sin θ_i (v_i u_iᵀ − u_i v_iᵀ) = I + W D Wᵀ``
    (``W = [u_1 v_1 … u_k v_k]``, ``D`` block diagonal); rows whose planes are not orthonormal to
    ``10⁻¹³`` get the product itself, so the value never understates the error.
    """
    big, n = m.shape[0], m.shape[-1]
    k = n // 2
    if big == 0:
        return np.zeros(0)
    w = planes.reshape(big, 2 * k, n)  # rows u_1, v_1, u_2, …
    c, s = np.cos(angles) - 1, np.sin(angles)
    # (D Wᵀ) rows: row 2i = (c u_i − s v_i)ᵀ... as rows of D W (D acts on the row index of W)
    dw = np.empty_like(w)
    u, v = w[:, 0::2], w[:, 1::2]
    dw[:, 0::2] = c[..., None] * u - s[..., None] * v
    dw[:, 1::2] = s[..., None] * u + c[..., None] * v
    diff = m - np.eye(n) - np.swapaxes(w, 1, 2) @ dw
    err = np.sqrt(np.einsum("bij,bij->b", diff, diff))
    gram = w @ np.swapaxes(w, 1, 2) - np.eye(2 * k)
    loose = np.flatnonzero(~(np.sqrt(np.einsum("bij,bij->b", gram, gram)) <= 1e-13))
    if loose.size:
        rec = _product(plane_rotation(planes[loose, :, 0], planes[loose, :, 1], angles[loose]))
        err[loose] = np.linalg.norm(m[loose] - rec, axis=(-2, -1))
    return err


def _within(m, err, distance):
    """``mask = err ≤ tolerance``; the distance is computed only for rows above the rounding floor."""
    n = m.shape[-1]
    floor = ROUNDING * n
    mask = err <= floor
    if mask.all():
        return mask, distance
    if distance is None:
        rows = np.flatnonzero(~mask)
        part = orthogonality_distance(m[rows])
        mask[rows] = err[rows] <= tolerance(part, n)
        distance = np.full(len(m), np.nan)
        distance[rows] = part
        if not np.all(np.isfinite(distance)):
            distance = None if mask.all() else distance
        return mask, distance
    return err <= tolerance(distance, n), distance


def _product(f):
    out = f[..., 0, :, :]
    for i in range(1, f.shape[-3]):
        out = out @ f[..., i, :, :]
    return out
