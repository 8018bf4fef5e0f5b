"""The distances PA, PB, PC: every real positive solution of system (2.1), batched (Bondyfalat 2000, §2.1).

The roots come from Lambda Twist (``method="fast"``) or the Macaulay matrix (``"macaulay"``); the closed-form
Newton step of (2.1) polishes them and the relative residual decides which are kept.
"""

import numpy as np

from symnum.polys.newton import newton

from ._p3p_common import CHUNK, ILL_POSED, METHODS, NO_MORE, NOT_FINITE, Distances
from ._p3p_lambda_twist import _lambda_twist
from ._p3p_macaulay import _macaulay

POLISHED = 1e-13  # relative residual of (2.1) after which "fast" roots get no further Newton step
LOST = 1e-10  # a "fast" candidate still above it (and above tol) after three Newton steps was lost

# ---------------------------------------------------------------------------------------------------
# Polish and checks, on the compressed list of candidate roots (one entry per candidate)


def _equations(l1, l2, l3, a2, b2, c2, p, q, r):
    return (
        l1 * l1 + l2 * l2 - 2 * p * l1 * l2 - c2,
        l1 * l1 + l3 * l3 - 2 * q * l1 * l3 - b2,
        l2 * l2 + l3 * l3 - 2 * r * l2 * l3 - a2,
    )


def _newton_increments(l1, l2, l3, a2, b2, c2, p, q, r, f=None):
    """The Newton step J⁻¹ f of (2.1) at (PA, PB, PC) = (l1, l2, l3), the 3×3 Jacobian solved in closed
    form; arrays or Python floats alike (the single-instance path uses it too: one text, the same bits).

    Jacobian rows ∂f1 = (j11, j12, 0), ∂f2 = (j21, 0, j23), ∂f3 = (0, j32, j33), written by halves. `f`:
    the values of (2.1) there if the caller has them (:func:`_equations`), else they are computed from
    the Jacobian's products."""
    j11, j12 = l1 - p * l2, l2 - p * l1  # halves of the Jacobian entries
    j21, j23 = l1 - q * l3, l3 - q * l1
    j32, j33 = l2 - r * l3, l3 - r * l2
    if f is None:  # (2.1) through the same products: f1 = l1 (l1 − p l2) + l2 (l2 − p l1) − c², ...
        f = l1 * j11 + l2 * j12 - c2, l1 * j21 + l3 * j23 - b2, l2 * j32 + l3 * j33 - a2
    f1, f2, f3 = f
    inv = 0.5 / (-j11 * j23 * j32 - j12 * j21 * j33)
    return (
        (-j23 * j32 * f1 - j12 * j33 * f2 + j12 * j23 * f3) * inv,
        (-j21 * j33 * f1 + j11 * j33 * f2 - j11 * j23 * f3) * inv,
        (j21 * j32 * f1 - j11 * j32 * f2 - j12 * j21 * f3) * inv,
    )


def _newton_correction(dist, par, f=None):
    """:func:`_newton_increments` at dist = (PA, PB, PC) (3, M), as one array (3, M)."""
    with np.errstate(all="ignore"):  # candidates may hold inf/NaN: they fail the residual test later
        return np.array(_newton_increments(*dist, *par, f))


def _newton_step(dist, par):
    """One Newton step on (2.1), in place on dist = (PA, PB, PC) of shape (3, M)."""
    dist -= _newton_correction(dist, par)


def _polish(l1, l2, l3, a2, b2, c2, p, q, r, steps=3):
    """`steps` Newton steps on (2.1) (:func:`symnum.polys.newton.newton`, closed-form step); the end point
    is kept only where it lowers the residual of the start, so a polished root never gets worse. Returns
    (l1, l2, l3, relative residual)."""
    par = (a2, b2, c2, p, q, r)

    def evaluate(dist):
        f = np.array(_equations(*dist, *par))
        return np.abs(f[0]) + np.abs(f[1]) + np.abs(f[2]), f

    start = np.array(np.broadcast_arrays(l1, l2, l3), dtype=np.result_type(l1, l2, l3, float))
    dist, _, _, (f1, f2, f3) = newton(
        start, lambda d, f: _newton_correction(d, par, f), evaluate, steps, keep="last", axis=0
    )
    with np.errstate(all="ignore"):
        res = np.maximum(np.maximum(np.abs(f1) / c2, np.abs(f2) / b2), np.abs(f3) / a2)
    return dist[0], dist[1], dist[2], res


def residuals(x, a, b, c, alpha, beta, gamma):
    """Relative residuals max_i |f_i(x)| / (side²) of system (2.1) (Bondyfalat 2000, (2.1)).

    NaN for an instance with a side <= 0: it is ill-posed, as in :func:`distances` (a residual relative to a
    zero side would be 0/0 or inf).

    Examples
    --------
    >>> angles = np.radians([30, 30, 45])
    >>> x, mask = distances(150, 140, 170, *angles)
    >>> bool((residuals(x, 150, 140, 170, *angles)[mask] < 1e-12).all())
    True
    """
    a2, b2, c2, p, q, r = (v[..., None] for v in _params(a, b, c, alpha, beta, gamma))
    # a side <= 0 is ill-posed (as in distances): no residual, NaN as for a masked slot
    a2, b2, c2 = (np.where(v <= 0, np.nan, v) for v in (a2, b2, c2))
    x = np.asarray(x)
    f1, f2, f3 = _equations(x[..., 0], x[..., 1], x[..., 2], a2, b2, c2, p, q, r)
    return np.maximum(np.maximum(np.abs(f1) / c2, np.abs(f2) / b2), np.abs(f3) / a2)


def _params(a, b, c, alpha, beta, gamma):
    """(a², b², c², p, q, r) of (2.1), broadcast; a negative side keeps its sign on its square.

    A side is a length: (2.1) reads only its square, so −150 would be solved as 150, though
    :func:`distances` calls a non-positive side ill-posed. The signed square (the same bits as a·a for a
    side ≥ 0) fails ``a2 > 0`` in :func:`_solve_flat`; the régionnement rejects it explicitly."""
    values = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (a, b, c, alpha, beta, gamma)))
    a, b, c, alpha, beta, gamma = values
    a2, b2, c2 = (np.copysign(s * s, s) for s in (a, b, c))
    return a2, b2, c2, np.cos(gamma), np.cos(beta), np.cos(alpha)


def _solve_flat(a2, b2, c2, p, q, r, method, tol, sort=True):
    """Solve flat arrays of parameters.

    Returns
    -------
    inst, slot : int arrays (M,)
        Instance and solution slot of each accepted root; slots 0, 1, ... in increasing PA.
    l1, l2, l3 : float arrays (M,)
        PA, PB, PC, polished.
    res : float array (M,)
        Their relative residuals of (2.1).
    code : int array (N,)
        Per instance: ``NO_MORE`` for well-posed input, else why it is ill-posed (see :data:`REASONS`).
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    with np.errstate(invalid="ignore"):
        finite = np.isfinite(a2 + b2 + c2 + p + q + r)
        ok = finite & (a2 > 0) & (b2 > 0) & (c2 > 0)
        ok &= (np.abs(p) < 1) & (np.abs(q) < 1) & (np.abs(r) < 1)  # parallel rays: ill-posed
    code = np.where(ok, NO_MORE, np.where(finite, ILL_POSED, NOT_FINITE))
    defaults = (1.0, 1.0, 1.0, 0.5, 0.5, 0.5)
    vals = [np.where(ok, v, w) for v, w in zip((a2, b2, c2, p, q, r), defaults, strict=True)]
    if method == "fast":
        roots = _fast_roots(vals, ok)
        # A candidate the polish cannot take to `tol` (or to LOST, for a stricter tol) is a root Lambda
        # Twist lost (a double root: the camera on the danger cylinder, where the degenerate conic's two
        # lines coincide): such an instance takes the Macaulay route's roots where that route verifies
        # more of them (every root kept by either passes the same residual test).
        with np.errstate(invalid="ignore"):
            lost = np.unique(roots[0][~(roots[4] <= max(tol, LOST))])
        roots = _accepted(roots, tol)
        if len(lost):
            roots = _rescue(roots, lost, vals, ok, tol)
    else:
        roots = _accepted(_macaulay_roots(vals, ok), tol)
    inst, l1, l2, l3, res = roots
    if not sort:  # poses: the order of the solutions is free; slots are the caller's (after its checks)
        return inst, None, l1, l2, l3, res, code
    # Sort by (instance, PA) and drop repeated copies of one root (a double root on two lines).
    order = np.lexsort((l1, inst))
    inst, l1, l2, l3, res = inst[order], l1[order], l2[order], l3[order], res[order]
    scale = 1e-9 * np.maximum(np.maximum(l1, l2), l3)
    same = np.abs(np.diff(l1)) + np.abs(np.diff(l2)) + np.abs(np.diff(l3)) <= scale[1:]
    first = np.ones(len(inst), dtype=bool)
    first[1:] = ~(same & (inst[1:] == inst[:-1]))
    inst, l1, l2, l3, res = inst[first], l1[first], l2[first], l3[first], res[first]
    return inst, _slots(inst), l1, l2, l3, res, code


def _fast_roots(vals, ok):
    """Lambda Twist's candidates of the instances `ok`, polished: (inst, l1, l2, l3, res) per candidate."""
    lam = _lambda_twist(*vals)
    flat = np.flatnonzero((np.isfinite(lam.sum(axis=0)) & ok).T)
    inst, slot = flat >> 2, flat & 3
    l1, l2, l3 = lam[:, slot, inst]
    par = [v[inst] for v in vals]
    # Lambda Twist's roots are already close: one Newton step, then two more only where the residual
    # is not yet at rounding level (a residual just under `tol` can still fail the pose check)
    l1, l2, l3, res = _polish(l1, l2, l3, *par, steps=1)
    with np.errstate(invalid="ignore"):
        again = np.nonzero(~(res <= POLISHED))[0]
    if len(again):
        sub = _polish(l1[again], l2[again], l3[again], *(v[again] for v in par), steps=2)
        l1[again], l2[again], l3[again], res[again] = sub
    return inst, l1, l2, l3, res


def _accepted(roots, tol):
    """The roots (inst, l1, l2, l3, res) that are real positive with a residual <= tol."""
    inst, l1, l2, l3, res = roots
    with np.errstate(invalid="ignore"):
        keep = (res <= tol) & (l1 > 0) & (l2 > 0) & (l3 > 0)
    return inst[keep], l1[keep], l2[keep], l3[keep], res[keep]


def _rescue(roots, lost, vals, ok, tol):
    """`roots` (accepted, :func:`_accepted`) with those of each instance in `lost` replaced by the
    Macaulay route's where it verifies more of them."""
    other = _accepted(_macaulay_roots([v[lost] for v in vals], ok[lost]), tol)
    other = (lost[other[0]], *other[1:])
    better = [k for k in lost if np.sum(other[0] == k) > np.sum(roots[0] == k)]
    drop, take = np.isin(roots[0], better), np.isin(other[0], better)
    return tuple(np.concatenate([u[~drop], w[take]]) for u, w in zip(roots, other, strict=True))


def _macaulay_roots(vals, ok):
    """The Macaulay route's real eigen-solutions of the instances `ok`, polished: as :func:`_fast_roots`."""
    lam, mask = _macaulay(*vals)
    inst, slot = np.nonzero(mask & ok[:, None])
    lam = lam[inst, slot].real
    par = [v[inst] for v in vals]
    return inst, *_polish(lam[:, 0], lam[:, 1], lam[:, 2], *par, steps=3)


def _slots(inst):
    """Rank of each entry within its instance, for a sorted instance array."""
    return np.arange(len(inst)) - np.searchsorted(inst, inst)


def distances(a, b, c, alpha, beta, gamma, *, method="fast", tol=1e-10):
    """Every real positive solution (PA, PB, PC) of the P3P system (Bondyfalat 2000, (2.1)).

    Parameters
    ----------
    a, b, c : array_like
        |BC|, |AC|, |AB| (broadcast together with the angles).
    alpha, beta, gamma : array_like
        The viewing angles ∠BPC, ∠APC, ∠APB in radians.
    method : {"fast", "macaulay"}
        Lambda Twist in closed form, or the thesis's Macaulay matrix (Alg. 2, f_0 = x_1).
    tol : float
        Largest relative residual of (2.1) accepted after the Gauss–Newton polish.

    Returns
    -------
    Distances
        A tuple ``(x, mask)`` (unpack it as before) that also carries ``residual`` and ``reason``:

        x : ndarray, shape ``batch + (4, 3)``
            (PA, PB, PC) per solution, valid ones first sorted by PA; NaN where masked.
        mask : ndarray of bool, shape ``batch + (4,)``
            True where the slot holds a real positive root whose relative residual of (2.1) is ≤ `tol`.
        residual : ndarray, shape ``batch + (4,)``
            That residual (:func:`residuals`); NaN where masked.
        reason : ndarray of str, shape ``batch + (4,)``
            "" where valid, else why not (:data:`REASONS`): no further real positive root, ill-posed
            input (parallel rays, a non-positive side), non-finite input.

    Examples
    --------
    Table 2.1, first parameter set: two real positive solutions.

    >>> x, mask = distances(150, 140, 170, *np.radians([30, 30, 45]))
    >>> np.round(x[mask], 4)
    array([[216.4272, 227.0617,  98.6068],
           [238.8186, 188.4363, 279.908 ]])
    >>> x, mask = distances(150, 140, 170, *np.radians([40, 39, 45]), method="macaulay")
    >>> int(mask.sum()), float(np.round(x[0, 0], 4))
    (4, 107.786)
    >>> out = distances(150, 140, 170, *np.radians([30, 30, 45]))
    >>> bool(out.residual[0].max() < 1e-12), out.reason.tolist()[2:]
    (True, ['no further real positive solution', 'no further real positive solution'])

    A side is a length: a negative one is ill-posed, not solved as its absolute value.

    >>> out = distances(-150, 140, 170, *np.radians([30, 30, 45]))
    >>> bool(out.mask.any()), str(out.reason[0])
    (False, 'ill-posed: parallel rays or a side of length <= 0')
    """
    a2, b2, c2, p, q, r = _params(a, b, c, alpha, beta, gamma)
    shape = a2.shape
    flat = [v.reshape(-1) for v in (a2, b2, c2, p, q, r)]
    x = np.full((a2.size, 4, 3), np.nan)
    res = np.full((a2.size, 4), np.nan)
    mask = np.zeros((a2.size, 4), dtype=bool)
    code = np.zeros(a2.size, dtype=np.int8)
    for start in range(0, a2.size, CHUNK):
        inst, slot, l1, l2, l3, r_, c_ = _solve_flat(*(v[start : start + CHUNK] for v in flat), method, tol)
        x[start + inst, slot] = np.stack([l1, l2, l3], axis=-1)
        res[start + inst, slot] = r_
        code[start : start + len(c_)] = c_
        mask[start + inst, slot] = True
    return Distances(
        (x.reshape(shape + (4, 3)), mask.reshape(shape + (4,))),
        res.reshape(shape + (4,)),
        code.reshape(shape),
    )


def solution_count(a, b, c, alpha, beta, gamma, *, method="fast"):
    """Number of real positive solutions of (2.1) (the map of the régionnement, §2.1.2).

    Examples
    --------
    >>> solution_count(150, 140, 170, *np.radians([[30, 40, 90], [30, 39, 90], [45, 45, 45]]))
    array([2, 4, 0])
    """
    return distances(a, b, c, alpha, beta, gamma, method=method)[1].sum(axis=-1)
