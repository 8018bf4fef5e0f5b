"""Newton's method on a batch of points, written once: x ← x − J(x)⁺F(x), each point guarded by its residual.

The callers bring the evaluation of F (with the residual that guards a point) and the step (a batched
least-squares solve for :func:`symnum.polys.newton_polish`, the closed-form 3×3 solve of the P3P system
(2.1) in :mod:`symnum.vision.p3p`); the loop, the guard that keeps a point from getting worse, the step
sizes and the early stop live here. F is evaluated once per point and step: the guard and the next step
share it.
"""

from typing import NamedTuple

import numpy as np

KEEPS = ("each", "last")


class NewtonResult(NamedTuple):
    """What :func:`newton` returns: the points, their residuals, the size of their last step and F there."""

    x: np.ndarray
    residual: np.ndarray
    step: np.ndarray
    values: np.ndarray


def newton(x, step, evaluate, iterations, *, keep="each", xtol=None, axis=-1):
    """Batched Newton iterations with a residual guard (Bondyfalat 2000, §1.2.4: the roots read on the
    eigenvectors are refined by Newton's method on the system).

    Parameters
    ----------
    x : ndarray
        The points: their coordinates along `axis`, any batch shape on the other axes; not modified.
    step : callable
        ``step(x, values) -> dx`` of the shape of `x`: the Newton correction J(x)⁺ F(x), given F(x). A
        ``numpy.linalg.LinAlgError`` stops the iterations (the points reached so far are returned).
    evaluate : callable
        ``evaluate(x) -> (residual, values)``: the size of F(x) that guards each point (batch shape; NaN
        or inf where broken) and F(x) itself, laid out as `x` (its components along `axis`).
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
    NewtonResult
        ``(x, residual, step, values)``: the points reached (shape of `x`), their residuals, the size of
        each point's last step (with ``keep="each"`` a refused step still counts when it is smaller: at a
        root accurate to rounding every step of size ~ε raises the residual a little) and F there.

    Examples
    --------
    √2 and √3 at once (two points with one coordinate), from 1: x ← x − (x² − a) / 2x.

    >>> a = np.array([[2.0], [3.0]])
    >>> def evaluate(x):
    ...     f = x * x - a
    ...     return np.abs(f)[:, 0], f
    >>> x, res, size, f = newton(np.ones((2, 1)), lambda x, f: f / (2 * x), evaluate, 8, xtol=1e-15)
    >>> bool(np.abs(x - np.sqrt(a)).max() < 1e-15), bool(res.max() < 1e-15), res.shape
    (True, True, (2,))
    """
    if keep not in KEEPS:
        raise ValueError(f"keep must be one of {KEEPS}, got {keep!r}")
    with np.errstate(all="ignore"):  # broken points (inf, NaN) are refused by the guard, not raised
        res, val = evaluate(x)
        size = np.full(np.shape(res), np.inf)
        if keep == "last":
            return _unguarded(x, res, val, size, step, evaluate, iterations, axis)
        for _ in range(iterations):
            try:
                dx = step(x, val)
            except np.linalg.LinAlgError:
                break
            trial = x - dx
            new_size = np.linalg.norm(dx, axis=axis)
            new_res, new_val = evaluate(trial)
            ok = np.isfinite(new_res) & (new_res <= res)
            spread = np.expand_dims(ok, axis)
            x, val, res = (
                np.where(spread, trial, x),
                np.where(spread, new_val, val),
                np.where(ok, new_res, res),
            )
            size = np.where(ok, new_size, np.fmin(size, new_size))
            if xtol is not None and np.all(~ok | (size <= xtol * (1 + np.linalg.norm(x, axis=axis)))):
                break
    return NewtonResult(x, res, size, val)


def _unguarded(x0, res0, val0, size, step, evaluate, iterations, axis):
    """``keep="last"``: the steps without looking, then the end point where it beats the start."""
    x, res, val = x0, res0, val0
    for _ in range(iterations):
        try:
            dx = step(x, val)
        except np.linalg.LinAlgError:
            break
        x, size = x - dx, np.linalg.norm(dx, axis=axis)
        res, val = evaluate(x)
    better = res < res0
    spread = np.expand_dims(better, axis)
    return NewtonResult(
        np.where(spread, x, x0), np.where(better, res, res0), size, np.where(spread, val, val0)
    )
