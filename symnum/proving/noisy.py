"""Noisy instances: conclusion drift, detection of inconsistent constraints (Bondyfalat 2000, III §1.3).

Vision data never satisfy a description exactly. Two questions, both answered on whole batches through
compiled kernels (:mod:`symnum.kernels`: symbolic once, numeric many times):

* :func:`conclusion_drift` — how far a true theorem's conclusion moves away from 0 when the constructed
  points are perturbed by noise of size σ (it should grow like σ: a first-order effect);
* :func:`project` and :func:`inconsistency` — Gauss–Newton projection of noisy configurations onto the
  constraint variety, with the residuals before/after and the values of non-degeneracy polynomials at the
  projection: when every nearby configuration satisfying the constraints is degenerate (Fig. 1.8: a finely
  segmented circle whose consecutive segments pass the thresholded test "parallel"), the description is
  inconsistent; :func:`constraint_rank` gives the numerical rank of the constraints' Jacobian per instance
  (over-constrained descriptions show a rank deficit).

Examples
--------
>>> from symnum.proving import corpus_statement
>>> st = corpus_statement("midline")
>>> drift = conclusion_drift(st, sigmas=(1e-6, 1e-3), n=200)
>>> bool(0.8 < drift["slope"] < 1.2)      # |conclusion| ∝ σ (Bondyfalat 2000, III §1.3)
True
"""

import numpy as np
import sympy

from symnum import kernels
from symnum._compat import renamed_keywords

from .methods import random_instances
from .model import coordinate_model


@renamed_keywords(seed="rng")
def conclusion_drift(statement, sigmas=(1e-8, 1e-6, 1e-4, 1e-2), n=1000, rng=0):
    """Relative value of the conclusions on ``n`` noisy random instances, for every noise level σ.

    Parameters
    ----------
    statement : Statement
        A constructive statement (true theorems give 0 at σ = 0).
    sigmas : sequence of float
        Standard deviations of the Gaussian noise added to the constructed coordinates.
    n : int
        Instances per σ (one batch through the compiled construction and conclusion kernels).
    rng : int or numpy.random.Generator, default 0
        Seed or generator of the instances, the same at every σ (``seed=`` is its deprecated alias).

    Returns
    -------
    dict
        ``sigma`` (array), ``median`` and ``p95`` (arrays: median and 95th percentile over instances of the
        largest relative conclusion value), ``slope`` (log-log slope of the median against σ).
    """
    m = coordinate_model(statement)
    if isinstance(rng, np.random.Generator):  # one draw, so that every σ perturbs the same instances
        rng = int(rng.integers(2**63))
    median, p95 = [], []
    for sigma in sigmas:
        _, concl, scale, _ = random_instances(m, n, rng, noise=sigma)
        with np.errstate(all="ignore"):
            rel = np.max(np.abs(concl) / np.maximum(scale, 1e-300), axis=1)
        rel = rel[np.isfinite(rel)]
        median.append(np.median(rel))
        p95.append(np.percentile(rel, 95))
    s = np.asarray(sigmas, dtype=float)
    slope = np.polyfit(np.log(s), np.log(np.maximum(median, 1e-300)), 1)[0] if len(s) > 1 else np.nan
    return {"sigma": s, "median": np.array(median), "p95": np.array(p95), "slope": float(slope)}


def _kernels(hyps, variables):
    """Residual and Jacobian kernels of the constraints, compiled once."""
    J = sympy.Matrix(hyps).jacobian(list(variables))
    return kernels.compile(list(hyps), list(variables)), kernels.compile(J, list(variables))


def _batch(kernel, X, shape):
    return np.broadcast_to(np.asarray(kernel(*X.T), dtype=float), (X.shape[0],) + shape)


def constraint_rank(hyps, variables, X, tol=1e-8):
    """Numerical rank of the constraints' Jacobian at every configuration of a batch.

    Parameters
    ----------
    hyps : list of sympy.Expr
    variables : list of sympy.Symbol
    X : ndarray, shape (n, len(variables))
    tol : float
        Relative singular-value threshold.

    Returns
    -------
    ndarray of int, shape (n,)

    Examples
    --------
    >>> import sympy, numpy as np
    >>> x, y = sympy.symbols("x y")
    >>> constraint_rank([x - y, 2 * x - 2 * y], [x, y], np.ones((3, 2)))   # redundant pair: rank 1
    array([1, 1, 1])
    """
    _, jac = _kernels(hyps, variables)
    s = np.linalg.svd(_batch(jac, X, (len(hyps), len(variables))), compute_uv=False)
    return np.sum(s > tol * np.maximum(s[:, :1], 1e-300), axis=1)


def project(hyps, variables, X0, iterations=60, tol=1e-13):
    """Batched Gauss–Newton projection of configurations onto ``hyps = 0`` (minimal-norm steps).

    Returns
    -------
    X : ndarray
        Projected configurations (same shape as ``X0``).
    residual : ndarray, shape (n,)
        ``max |h_i(X)|`` after the projection.
    """
    res, jac = _kernels(hyps, variables)
    X = np.array(X0, dtype=float)
    shape_r, shape_j = (len(hyps),), (len(hyps), len(variables))
    for _ in range(iterations):
        r = _batch(res, X, shape_r)
        if np.max(np.abs(r)) < tol:
            break
        step = np.einsum("nij,nj->ni", np.linalg.pinv(_batch(jac, X, shape_j)), r)
        X = X - step
    return X, np.max(np.abs(_batch(res, X, shape_r)), axis=1)


def inconsistency(hyps, variables, X0, nonzero, eps=1e-2, degenerate=1e-6):
    """Does a noisy configuration admit a non-degenerate exact neighbour? (Bondyfalat 2000, III §1.3)

    Parameters
    ----------
    hyps : list of sympy.Expr
        The constraints (e.g. the four polynomials of Fig. 1.8).
    variables : list of sympy.Symbol
    X0 : ndarray, shape (n, len(variables))
        Noisy / approximate configurations.
    nonzero : list of sympy.Expr
        Quantities that must not vanish in a generic configuration (e.g. squared segment lengths).
    eps : float
        Threshold of the per-constraint tests ``|h_i(X0)| < eps`` (what a naive checker would accept).
    degenerate : float
        A projected non-zero quantity below ``degenerate`` × its value at ``X0`` counts as vanished.

    Returns
    -------
    dict
        ``accepted`` (n, m) bool: each thresholded test on the data; ``residual``: max |h_i| after
        projection; ``nonzero`` (n, k): the quantities at the projection relative to their data value;
        ``inconsistent`` (n,) bool: the projection reached the constraints only by degenerating.
    """
    res, _ = _kernels(hyps, variables)
    accepted = np.abs(_batch(res, np.asarray(X0, dtype=float), (len(hyps),))) < eps
    X, residual = project(hyps, variables, X0)
    nz = kernels.compile(list(nonzero), list(variables))
    before = _batch(nz, np.asarray(X0, dtype=float), (len(nonzero),))
    after = _batch(nz, X, (len(nonzero),)) / np.maximum(np.abs(before), 1e-300)
    bad = np.any(np.abs(after) < degenerate, axis=1) & (residual < 1e-9)
    return {"accepted": accepted, "residual": residual, "nonzero": after, "inconsistent": bad, "X": X}


@renamed_keywords(seed="rng")
def segments_on_circle(n=100, k=5, step=0.02, sigma=0.0, rng=0):
    """Vertices of ``k - 1`` consecutive chords of a unit circle, angular step ``step`` (Fig. 1.8 data).

    Returns the batch (n, 2k) of coordinates (x_1, x_2, …) with random start angles and noise σ, drawn
    from ``rng`` (a seed or a numpy Generator; ``seed=`` is its deprecated alias).
    """
    rng = np.random.default_rng(rng)
    t = rng.uniform(0, 2 * np.pi, (n, 1)) + step * np.arange(k)
    X = np.stack([np.cos(t), np.sin(t)], axis=-1).reshape(n, 2 * k)
    return X + sigma * rng.standard_normal(X.shape)


def segment_constraints():
    """The four polynomials of Fig. 1.8 (S_i ∥ S_{i+1}, S_1 ⊥ S_4) and the squared lengths L_1..L_4."""
    x = sympy.symbols("x1:11")
    seg = [(x[2 * i + 2] - x[2 * i], x[2 * i + 3] - x[2 * i + 1]) for i in range(4)]
    par = [seg[i][0] * seg[i + 1][1] - seg[i][1] * seg[i + 1][0] for i in range(3)]
    perp = seg[0][0] * seg[3][0] + seg[0][1] * seg[3][1]
    return par + [perp], [a * a + b * b for a, b in seg], list(x)
