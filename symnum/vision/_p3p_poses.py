"""Camera poses from three points and their bearings, batched: the distances of (2.1), then R = Y X⁻¹
(Bondyfalat 2000, §2.1; Lambda Twist's alignment), checked against the constraints.
"""

import numpy as np

from ._p3p_common import (
    CHUNK,
    EPS,
    ILL_POSED,
    NO_MORE,
    ROUNDING_FACTOR,
    UNVERIFIABLE,
    Poses,
    _cofactors,
    _cross,
    _cross_into,
    _dot,
    _instance_code,
    _sub,
)
from ._p3p_distances import _newton_step, _polish, _slots, _solve_flat
from ._p3p_lambda_twist import _lambda_twist
from ._p3p_single import poses_single

# ---------------------------------------------------------------------------------------------------
# Poses: vectors are tuples of three component arrays, so every operation is one elementwise pass


def poses(world_points, bearings, *, method="fast", tol=1e-9):
    """Camera poses (R, t) with x_camera = R X_world + t from three points and their bearings.

    The distances come from :func:`distances` (system (2.1) of Bondyfalat 2000 with
    cos γ = y_1·y_2, cos β = y_1·y_3, cos α = y_2·y_3), then R = Y X⁻¹ with
    X = [X_1−X_2, X_1−X_3, (X_1−X_2)×(X_1−X_3)] and Y the same in the camera frame, as in Lambda Twist
    and OpenCV's ``solveP3P``.

    One instance (both inputs of shape (3, 3), ``method="fast"``) takes a path in plain Python floats
    with the same operations in the same order (``symnum.vision._p3p_single``): the same results as in a
    batch, at a fraction of the per-call cost.

    Parameters
    ----------
    world_points : array_like, shape ``batch + (3, 3)``
        X_1, X_2, X_3, one per row.
    bearings : array_like, shape ``batch + (3, 3)``
        Viewing directions y_1, y_2, y_3 in the camera frame, one per row (normalised here).
    method : {"fast", "macaulay"}
    tol : float
        Largest accepted violation of the constraints (:func:`pose_residuals`).

    Returns
    -------
    Poses
        A tuple ``(R, t, mask)`` (unpack it as before) that also carries ``residual`` and ``reason``:

        R : ndarray, ``batch + (4, 3, 3)``
            The rotations, one per slot.
        t : ndarray, ``batch + (4, 3)``
            The translations.
        mask : ndarray of bool, ``batch + (4,)``
            True where the slot holds a pose whose constraint violation (:func:`pose_residuals`) is
            ≤ `tol`. Degenerate input (collinear points, parallel bearings, NaN) gives an all-False mask.
        residual : ndarray, ``batch + (4,)``
            An upper bound of that violation (the exact value for the poses that needed the full
            polish); NaN where masked.
        reason : ndarray of str, ``batch + (4,)``
            "" where valid, else why not (:data:`REASONS`).

    Examples
    --------
    >>> X = np.array([[0.0, 0, 5], [1, 0, 6], [0, 1, 4]])
    >>> y = X / np.linalg.norm(X, axis=1, keepdims=True)  # identity pose
    >>> R, t, mask = poses(X, y)
    >>> err = np.where(mask, np.abs(R - np.eye(3)).max(axis=(-2, -1)), np.inf)
    >>> bool(err.min() < 1e-12), bool(np.abs(t[np.argmin(err)]).max() < 1e-12)
    (True, True)
    """
    world = np.asarray(world_points, dtype=float)
    y = np.asarray(bearings, dtype=float)
    if world.shape[-2:] != (3, 3) or y.shape[-2:] != (3, 3):
        raise ValueError(f"world_points and bearings need shape (..., 3, 3), got {world.shape} and {y.shape}")
    if method == "fast" and world.shape == y.shape == (3, 3):
        # one instance (a RANSAC loop): plain Python floats, the batched results to the last bit
        single = poses_single(world, y, tol)
        if single is not None:
            return single
    world, y = np.broadcast_arrays(world, y)
    shape = world.shape[:-2]
    n = int(np.prod(shape, dtype=int))
    world, y = world.reshape(n, 3, 3), y.reshape(n, 3, 3)
    R = np.empty((n, 4, 3, 3))
    T = np.empty((n, 4, 3))
    res = np.empty((n, 4))
    mask = np.zeros((n, 4), dtype=bool)
    code = np.empty(n, dtype=np.int8)
    for start in range(0, n, CHUNK):  # chunks that stay in cache: elementwise passes run ~2× faster
        part = slice(start, start + CHUNK)
        R[part], T[part], res[part] = np.nan, np.nan, np.nan  # filled chunk by chunk: still in cache
        if method == "fast":
            _poses_fast(world[part], y[part], tol, R[part], T[part], res[part], mask[part], code[part])
        else:
            _poses_chunk(
                world[part], y[part], method, tol, R[part], T[part], res[part], mask[part], code[part]
            )
    return Poses(
        (R.reshape(shape + (4, 3, 3)), T.reshape(shape + (4, 3)), mask.reshape(shape + (4,))),
        res.reshape(shape + (4,)),
        code.reshape(shape),
    )


def _poses_chunk(world, y, method, tol, R, T, res, mask, code):
    """poses() on one chunk, written into the output slices R, T, res (violation), mask and code."""
    X = [tuple(world[:, i, k].copy() for k in range(3)) for i in range(3)]
    Y = [tuple(y[:, i, k].copy() for k in range(3)) for i in range(3)]
    with np.errstate(all="ignore"):
        Y = [tuple(c / np.sqrt(_dot(v, v)) for c in v) for v in Y]
    d12, d13, d23 = _sub(X[0], X[1]), _sub(X[0], X[2]), _sub(X[1], X[2])
    normal = _cross(d12, d13)
    a2, b2, c2 = _dot(d23, d23), _dot(d13, d13), _dot(d12, d12)
    with np.errstate(invalid="ignore"):
        # Collinear points leave the rotation about their line free: rejected (relative area test).
        ok = _dot(normal, normal) > 1e-20 * np.maximum(np.maximum(a2, b2), c2) ** 2
    p, q, r = _dot(Y[0], Y[1]), _dot(Y[0], Y[2]), _dot(Y[1], Y[2])
    inst, slot, l1, l2, l3, _, instance = _solve_flat(a2, b2, c2, p, q, r, method, 1e-8, sort=False)
    code[:] = _instance_code(world, y, ok, instance)
    keep = ok[inst]
    inst, l1, l2, l3 = inst[keep], l1[keep], l2[keep], l3[keep]
    Xs = [[c[inst] for c in v] for v in X]
    Ys = [[c[inst] for c in v] for v in Y]
    rot, t = _align((l1, l2, l3), Xs, Ys)
    viol = _violation(rot, t, Xs, Ys, behind_check=not tol < 1)
    with np.errstate(all="ignore"):
        good = viol <= tol
        # the rounding of R X_i + t alone (see _rounding_bound): what float64 cannot check to `tol`
        size = np.max([np.abs(c) for v in Xs for c in v], axis=0) + np.max(np.abs(t), axis=0)
        unverifiable = np.unique(
            inst[size * ROUNDING_FACTOR * EPS / np.minimum(np.minimum(l1, l2), l3) > tol]
        )
    code[unverifiable] = UNVERIFIABLE
    inst = inst[good]
    slot = _slots(inst)
    R[inst, slot] = np.stack([np.stack(row, axis=-1) for row in rot], axis=-2)[good]
    T[inst, slot] = np.stack(t, axis=-1)[good]
    res[inst, slot] = viol[good]
    mask[inst, slot] = True


# Rows of the per-instance slab gathered for each candidate root in the "fast" pose path.
_XINV, _D, _X1, _Y, _PAR = slice(0, 9), slice(9, 15), slice(15, 18), slice(18, 27), slice(27, 33)
_ROWS = 33


def _poses_fast(world, y, tol, R, T, res, mask, code):
    """poses(method="fast") on one chunk, written into R, T, res, mask, code: Lambda Twist, one Newton
    step, the pose and a bound of its constraint violation; candidates above `tol` get the full polish of
    :func:`_retry` (accepted only if they then pass the exact check).

    Per-instance quantities (X⁻¹, X_1, edge vectors, bearings, parameters of (2.1)) are computed once and
    gathered per candidate root; :func:`_pose_and_bound` bounds the violation of
    :func:`pose_residuals` from above without square roots."""
    n = len(world)
    X = np.ascontiguousarray(world.transpose(1, 2, 0))  # X[k] = point k, shape (3, n)
    S = np.empty((_ROWS, n))
    Y = S[_Y].reshape(3, 3, n)
    Y[...] = y.transpose(1, 2, 0)
    with np.errstate(all="ignore"):
        # sums of three products written out, in one order whatever n (einsum's order depends on the
        # operands' strides and alignment: seen for n = 1), the order _p3p_single follows
        Y *= (1 / np.sqrt(_dot(Y.transpose(1, 0, 2), Y.transpose(1, 0, 2))))[:, None]
        d = S[_D].reshape(2, 3, n)
        d12, d13 = np.subtract(X[0], X[1], out=d[0]), np.subtract(X[0], X[2], out=d[1])
        d23 = X[1] - X[2]
        a2, b2, c2, p, q, r = S[_PAR]
        for out, u, v in (
            (a2, d23, d23),
            (b2, d13, d13),
            (c2, d12, d12),
            (p, Y[0], Y[1]),
            (q, Y[0], Y[2]),
            (r, Y[1], Y[2]),
        ):
            _dot_into(u, v, out)
        normal = np.array(_cross(d12, d13))
        area = _dot(normal, normal)
        # Collinear points leave the rotation about their line free: rejected (relative area test). The
        # comparisons are False for NaN: non-finite input is rejected too.
        collinear = ~(area > 1e-20 * np.maximum(np.maximum(a2, b2), c2) ** 2)
        parallel = ~((np.abs(p) < 1) & (np.abs(q) < 1) & (np.abs(r) < 1))
        ok = ~collinear & ~parallel
    code[:] = _instance_code(world, y, ~collinear, np.where(parallel, ILL_POSED, NO_MORE))
    lam = _lambda_twist(*S[_PAR])  # garbage where not ok: masked below
    with np.errstate(all="ignore"):
        cand = ok & (lam[0] > 0) & (lam[1] > 0) & (lam[2] > 0)  # False for NaN: complex roots
        # X⁻¹ for X = [d12, d13, normal] (columns): rows d13 × normal, normal × d12, normal, over
        # |normal|²; after Lambda Twist, so that the slab is still in cache when gathered
        xinv = S[_XINV].reshape(3, 3, n)
        xinv[0], xinv[1], xinv[2] = _cross(d13, normal), _cross(normal, d12), normal
        xinv /= area
        S[_X1] = X[0]
    flat = np.flatnonzero(cand.T)  # (instance, slot) pairs in instance order; 2-D nonzero is slower
    inst, slot = flat >> 2, flat & 3
    m = len(inst)
    g = np.empty((_ROWS, m))
    for row in range(_ROWS):
        S[row].take(inst, out=g[row], mode="clip")  # "clip": "raise" would copy S[row] first
    dist = np.empty((3, m))
    flat = slot * n + inst  # in lam[i], shape (4, n)
    for i in range(3):
        lam[i].reshape(-1).take(flat, out=dist[i], mode="clip")
    _newton_step(dist, g[_PAR])
    rot, t, bound = _pose_and_bound(dist, g)
    rounding = _rounding_bound(dist, g, t)  # pose_residuals evaluates R X_i + t in float64 too
    bound += rounding
    with np.errstate(invalid="ignore"):
        # Only real positive distances are camera positions (Remark 9, Bondyfalat 2000 §2.1): the Newton
        # step can take a λ that Lambda Twist gave at rounding level above 0 (the optical centre on a world
        # point) to ≤ 0, and the rounding bound 20ε·size / min λ is then ≤ 0 and passes any tol. The
        # retry (which requires λ > 0 after its polish) decides these candidates.
        good = (bound <= min(tol, 0.5)) & (dist.min(axis=0) > 0)
        unverifiable = np.unique(inst[rounding > tol])
    if not good.all():
        retry = np.nonzero(~good)[0]
        start = dist[:, retry]
        # where the step is not finite (the Jacobian singular: an exact double root), the retry starts
        # from Lambda Twist's candidate itself
        step_failed = np.nonzero(~np.isfinite(start).all(axis=0))[0]
        for i in range(3):
            start[i, step_failed] = lam[i].reshape(-1)[flat[retry[step_failed]]]
        more, lost = _retry(start, g[:, retry], inst[retry], tol)
        inst, rot, t, bound = inst[good], rot[:, good], t[:, good], bound[good]
        if len(more[0]):
            inst = np.concatenate([inst, more[0]])
            order = np.argsort(inst, kind="stable")
            inst = inst[order]
            rot = np.concatenate([rot, more[1]], axis=1)[:, order]
            t = np.concatenate([t, more[2]], axis=1)[:, order]
            bound = np.concatenate([bound, more[3]])[order]
    else:
        lost = inst[:0]
    pos = 4 * inst + _slots(inst)  # valid solutions first
    R.reshape(-1, 9)[pos] = rot.T
    T.reshape(-1, 3)[pos] = t.T
    res.reshape(-1)[pos] = bound
    mask.reshape(-1)[pos] = True
    code[unverifiable] = UNVERIFIABLE
    if len(lost):
        _solve_lost(world, y, tol, lost, R, T, res, mask, code)


def _solve_lost(world, y, tol, lost, R, T, res, mask, code):
    """The instances `lost` (one of their Lambda Twist candidates is a root the polish cannot take to
    the residual test: a double root, the camera on the danger cylinder, where the closed form loses
    it) solved again by the Macaulay route (:func:`_poses_chunk`); an instance takes that route's poses
    where it verifies more of them."""
    k = len(lost)
    out = (np.full((k, 4, 3, 3), np.nan), np.full((k, 4, 3), np.nan), np.full((k, 4), np.nan))
    m, c = np.zeros((k, 4), dtype=bool), np.empty(k, dtype=np.int8)
    _poses_chunk(world[lost], y[lost], "macaulay", tol, *out, m, c)
    better = m.sum(axis=1) > mask[lost].sum(axis=1)
    lost = lost[better]
    R[lost], T[lost], res[lost] = (v[better] for v in out)
    mask[lost], code[lost] = m[better], c[better]


def _pose_and_bound(dist, g):
    """R = Y X⁻¹ (Lambda Twist), t = λ_1 y_1 − R X_1, and an upper bound of :func:`pose_residuals` at
    (R, t), up to the rounding of R X_i + t (of order ε (|X_i| + |t|) / λ_i, :func:`_rounding_bound`).

    With e_1 = λ_1y_1 − λ_2y_2, e_2 = λ_1y_1 − λ_3y_3, d_1 = X_1 − X_2, d_2 = X_1 − X_3: R X_1 + t = λ_1 y_1,
    R X_2 + t − λ_2 y_2 = −(R d_1 − e_1) and R X_3 + t − λ_3 y_3 = −(R d_2 − e_2); with
    |unit(v) − y| ≤ 2|v − λy|/λ for a unit y, the reprojection part is at most
    2√3 max(|R d_1 − e_1|_∞ / λ_2, |R d_2 − e_2|_∞ / λ_3) (which also keeps every point in front when
    < 1). det R > 0 by construction (det R = |e_1 × e_2|² / |d_1 × d_2|²), so ‖RᵀR − I‖_max ≤ ε gives
    |det R − 1| ≤ 4.5ε + O(ε²): the orthogonality part counts 5ε.

    Returns rot (9, M) row-major, t (3, M), bound (M,) (NaN where anything is not finite)."""
    m = dist.shape[1]
    y = g[_Y].reshape(3, 3, m)
    xinv = g[_XINV].reshape(3, 3, m)
    with np.errstate(all="ignore"):
        cam = dist[:, None] * y  # λ_k y_k
        e = np.empty((3, 3, m))  # columns of the camera-side matrix: e1, e2, e1 × e2
        np.subtract(cam[0], cam[1], out=e[0])
        np.subtract(cam[0], cam[2], out=e[1])
        _cross_into(e[0], e[1], e[2])
        rot = e[0][:, None] * xinv[0]  # (3, 3, M): R_ij = Σ_k e_k,i (X⁻¹)_kj
        tmp = np.empty_like(rot)
        for k in (1, 2):
            rot += np.multiply(e[k][:, None], xinv[k], out=tmp)
        col = rot.transpose(1, 0, 2)  # col[j] = column j of R, (3, M)
        x1, d = g[_X1], g[_D].reshape(2, 3, m)
        t = col[0] * x1[0]
        t += col[1] * x1[1]
        t += col[2] * x1[2]
        np.subtract(cam[0], t, out=t)
        worst = np.zeros(m)
        for j in range(2):
            w = col[0] * d[j, 0]
            w += col[1] * d[j, 1]
            w += col[2] * d[j, 2]
            w -= e[j]
            np.abs(w, out=w)
            np.maximum(worst, np.maximum(np.maximum(w[0], w[1]), w[2]) / dist[j + 1], out=worst)
        worst *= 2 * np.sqrt(3.0)
        orth = np.zeros(m)
        for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)):
            gram = col[i] * col[j]
            gram = gram[0] + gram[1] + gram[2] - (i == j)
            np.maximum(orth, np.abs(gram, out=gram), out=orth)  # NaN propagates: it fails the test
        np.maximum(worst, 5 * orth, out=worst)
    return rot.reshape(9, m), t, worst


def _rounding_bound(dist, g, t):
    """The rounding of R X_i + t, which :func:`pose_residuals` evaluates, as a violation (M,).

    Each component of R X_i + t is within 3ε (|X_i|₂ + |t|_∞), so |unit(R X_i + t) − y_i| is within
    2√3 · 3ε (√3 |X_i|_∞ + |t|_∞) / λ_i. It matters only for world points far from their origin
    (|X| ≫ depth), where it can exceed the tolerance: the pose is then as good as float64 holds it but
    cannot be checked to it (found by tests/property/test_p3p.py).
    """
    m = dist.shape[1]
    with np.errstate(all="ignore"):
        size = np.abs(g[_X1]).max(axis=0) + np.abs(g[_D].reshape(2, 3, m)).max(axis=(0, 1))
        size += np.abs(t).max(axis=0)
        size *= ROUNDING_FACTOR * EPS / dist.min(axis=0)
    return size


def _dot_into(u, v, out):
    np.multiply(u[0], v[0], out=out)
    out += u[1] * v[1]
    out += u[2] * v[2]


def _retry(dist, g, inst, tol):
    """The full polish for candidates that failed the quick check: three Newton steps kept where they
    lower the residual, the (2.1) residual test, R with a polar step, and the exact constraint check.
    Returns the accepted (inst, rot, t, violation) and the instances of the candidates that failed the
    residual test (for :func:`_solve_lost`)."""
    l1, l2, l3, res = _polish(*dist, *g[_PAR], steps=3)
    with np.errstate(invalid="ignore"):
        keep = (res <= 1e-8) & (l1 > 0) & (l2 > 0) & (l3 > 0)
        lost = np.unique(inst[~(res <= 1e-8)])
    g, inst = g[:, keep], inst[keep]
    d, x1 = g[_D].reshape(2, 3, -1), g[_X1]
    X = [tuple(x1), tuple(x1[i] - d[0, i] for i in range(3)), tuple(x1[i] - d[1, i] for i in range(3))]
    Y = [tuple(g[_Y].reshape(3, 3, -1)[k]) for k in range(3)]
    rot, t = _align((l1[keep], l2[keep], l3[keep]), X, Y)
    viol = _violation(rot, t, X, Y, behind_check=not tol < 1)
    with np.errstate(invalid="ignore"):
        good = viol <= tol
    rot = np.array([rot[i][j][good] for i in range(3) for j in range(3)])
    return (inst[good], rot, np.array([c[good] for c in t]), viol[good]), lost


def _align(lam, X, Y):
    """R = Y X⁻¹ (Lambda Twist), one Newton step of the polar decomposition, t = mean(λ_i y_i − R X_i).

    Matrices are lists of rows; vectors tuples of components; every component an array (M,)."""
    cam = [tuple(lam[i] * c for c in Y[i]) for i in range(3)]
    d12, d13 = _sub(X[0], X[1]), _sub(X[0], X[2])
    e1, e2 = _sub(cam[0], cam[1]), _sub(cam[0], cam[2])
    cols_x = (d12, d13, _cross(d12, d13))
    cols_y = (e1, e2, _cross(e1, e2))
    # X⁻¹ = cofactor(X)ᵀ / det X; with X given by its columns, the rows of X⁻¹ are the cofactor rows.
    cof = _cofactors(cols_x)
    det_x = _dot(cols_x[0], cof[0])
    with np.errstate(all="ignore"):
        xinv = [tuple(c / det_x for c in row) for row in cof]
        rot = [[sum(cols_y[k][i] * xinv[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
        cof_r = _cofactors(rot)
        det_r = _dot(rot[0], cof_r[0])
        rot = [[0.5 * (rot[i][j] + cof_r[i][j] / det_r) for j in range(3)] for i in range(3)]
    t = [
        sum(cam[k][i] - (rot[i][0] * X[k][0] + rot[i][1] * X[k][1] + rot[i][2] * X[k][2]) for k in range(3))
        / 3
        for i in range(3)
    ]
    return rot, t


def _violation(rot, t, X, Y, behind_check=True):
    """max over the points of |unit(R X_i + t) − y_i|, ‖RᵀR − I‖_max and |det R − 1|; 1 if a point is
    behind the camera. Without `behind_check` a point behind counts |unit(R X_i + t) − y_i| ≥ √2 instead
    (enough for any tolerance < √2)."""
    worst = np.zeros_like(t[0])
    behind = np.zeros(t[0].shape, dtype=bool)
    with np.errstate(all="ignore"):
        for k in range(3):
            cam = [rot[i][0] * X[k][0] + rot[i][1] * X[k][1] + rot[i][2] * X[k][2] + t[i] for i in range(3)]
            inv = 1 / np.sqrt(_dot(cam, cam))
            for i in range(3):
                worst = np.maximum(worst, np.abs(cam[i] * inv - Y[k][i]))
            if behind_check:
                behind |= _dot(cam, Y[k]) <= 0
        for i in range(3):
            for j in range(i, 3):
                g = rot[0][i] * rot[0][j] + rot[1][i] * rot[1][j] + rot[2][i] * rot[2][j]
                worst = np.maximum(worst, np.abs(g - (i == j)))
        worst = np.maximum(worst, np.abs(_dot(rot[0], _cross(rot[1], rot[2])) - 1))
    return np.where(behind | ~np.isfinite(worst), 1.0, worst)


def pose_residuals(R, t, world_points, bearings):
    """Largest violation of the P3P constraints by a pose: |unit(R X_i + t) − y_i|, ‖RᵀR − I‖, det R − 1,
    and a point behind the camera counts as a violation of 1. The bearings may have any length (they are
    normalised); exact entries (SymPy, Fraction) are read as floats.

    Examples
    --------
    >>> X = np.array([[0.0, 0, 5], [1, 0, 6], [0, 1, 4]])
    >>> float(pose_residuals(np.eye(3), np.zeros(3), X, X / np.linalg.norm(X, axis=1, keepdims=True)))
    0.0
    """
    R, t = np.asarray(R, dtype=float), np.asarray(t, dtype=float)
    world, y = np.asarray(world_points, dtype=float), np.asarray(bearings, dtype=float)
    with np.errstate(all="ignore"):
        y = y / np.linalg.norm(y, axis=-1, keepdims=True)
    rot = [[R[..., i, j] for j in range(3)] for i in range(3)]
    X = [tuple(world[..., k, i] for i in range(3)) for k in range(3)]
    Y = [tuple(y[..., k, i] for i in range(3)) for k in range(3)]
    return _violation(rot, [t[..., i] for i in range(3)], X, Y)
