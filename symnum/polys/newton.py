"""Newton's method on a batch of points, written once: x ← x − step(x), each point guarded by its residual.

The callers bring the step (a batched least-squares solve for :func:`symnum.polys.newton_polish`, the
closed-form 3×3 solve of the P3P system (2.1) in :mod:`symnum.vision.p3p`) and the residual; the loop,
the guard that keeps a point from getting worse, the step sizes and the early stop live here.
"""

import numpy as np

KEEPS = ("each", "last")


def newton(x, step, residual, iterations, *, keep="each", xtol=None, axis=-1):
    """Batched Newton iterations with a residual guard (Bondyfalat 2000, §1.2.4: the roots read on the
    eigenvectors are refined by Newton's method on the system).

    Parameters
    ----------
    x : ndarray
        The points: their coordinates along `axis`, any batch shape on the other axes; not modified.
    step : callable
        ``step(x) -> dx`` of the shape of `x`: the Newton correction J(x)⁺ F(x). A
        ``numpy.linalg.LinAlgError`` stops the iterations (the points reached so far are returned).
    residual : callable
        ``residual(x) -> batch``: the size of F(x) that guards the points (NaN or inf where broken).
    iterations : int
        Number of steps (at most, with ``keep="each"`` and `xtol`).
    keep : {"each", "last"}
        ``"each"``: a step is kept where it does not raise the residual, so a root cannot jump to a
        neighbour's basin. ``"last"``: `iterations` steps without looking, and the end point is kept
        where its residual is below the start's (Newton may climb before it converges from a loose start,
        and a polished point never gets worse).
    xtol : float, optional
        With ``keep="each"``: stop once every point's step is ≤ xtol (1 + |x|) or was refused.
    axis : int
        The axis of `x` holding a point's coordinates (the last by default: points (k, n)).

    Returns
    -------
    x : ndarray
        The points reached, same shape as the input.
    residual : ndarray, batch shape
        Their residuals.
    step : ndarray, batch shape
        The size of each point's last step (with ``keep="each"``, a refused step still counts when it is
        smaller: at a root accurate to rounding every step of size ~ε raises the residual a little).

    Examples
    --------
    √2 and √3 at once (two points with one coordinate), from 1: x ← x − (x² − a) / 2x.

    >>> a = np.array([[2.0], [3.0]])
    >>> def step(x):
    ...     return (x * x - a) / (2 * x)
    >>> def residual(x):
    ...     return np.abs(x * x - a)[:, 0]
    >>> x, res, size = newton(np.ones((2, 1)), step, residual, 8, xtol=1e-15)
    >>> bool(np.abs(x - np.sqrt(a)).max() < 1e-15), bool(res.max() < 1e-15), res.shape
    (True, True, (2,))
    """
    if keep not in KEEPS:
        raise ValueError(f"keep must be one of {KEEPS}, got {keep!r}")
    with np.errstate(all="ignore"):  # broken points (inf, NaN) are refused by the guard, not raised
        res = residual(x)
        size = np.full(res.shape, np.inf)
        start = x
        for _ in range(iterations):
            try:
                dx = step(x)
            except np.linalg.LinAlgError:
                break
            trial = x - dx
            new_size = _norms(dx, axis)
            if keep == "last":
                x, size = trial, new_size
                continue
            new_res = residual(trial)
            ok = np.isfinite(new_res) & (new_res <= res)
            x, res = np.where(_spread(ok, x, axis), trial, x), np.where(ok, new_res, res)
            size = np.where(ok, new_size, np.fmin(size, new_size))
            if xtol is not None and np.all(~ok | (size <= xtol * (1 + _norms(x, axis)))):
                break
        if keep == "last":
            end = residual(x)
            better = end < res
            x, res = np.where(_spread(better, x, axis), x, start), np.where(better, end, res)
    return x, res, size


def _spread(mask, x, axis):
    """`mask` (batch shape) made to broadcast against the points `x` (coordinates along `axis`)."""
    return np.expand_dims(mask, axis)


def _norms(v, axis):
    """Euclidean norm of each point of `v`."""
    return np.linalg.norm(v, axis=axis)
