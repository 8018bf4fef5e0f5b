"""The experiments of Richard 2011 ch. 3 (spec §9): noise models, error criteria, sweep tasks.

Tasks are module-level functions ``task(rng, **params) -> dict`` so that
:func:`symnum.experiments.sweep` can send them to a process pool or a Dask cluster.
"""

import numpy as np

from symnum._compat import deprecated_alias

from .decompose import decompose
from .generate import random_rotations

NOISE_MODELS = ("digit", "uniform", "gaussian")


def add_noise(a, p, rng, model="digit"):
    """Noisy copies ``B_k`` of rotations ``A_k`` at precision ``10^-p`` (spec §9.1).

    ``"digit"`` [R] (default, the model the printed examples reveal): ``round(A, p) + k·10^-p`` with ``k``
    uniform in ``{−9, …, 9}`` (carries and sign changes included). ``"uniform"``: ``A + U(−10^-p, 10^-p)``,
    the literal reading ("change the p-th decimal"), about 10× less noisy. ``"gaussian"``:
    ``A + N(0, (4.5·10^-p)²)``, the rms of the thesis's 77 printed perturbations (spec §13).

    Examples
    --------
    >>> b = add_noise(np.eye(3), 2, np.random.default_rng(0))
    >>> bool(np.abs(b - np.eye(3)).max() <= 0.09 + 1e-12)
    True
    """
    a = np.asarray(a, float)
    step = 10.0**-p
    if model == "digit":
        return np.round(a, p) + step * rng.integers(-9, 10, size=a.shape)
    if model == "uniform":
        return a + rng.uniform(-step, step, size=a.shape)
    if model == "gaussian":
        return a + rng.normal(0.0, 4.5 * step, size=a.shape)
    raise ValueError(f"add_noise: model must be one of {NOISE_MODELS}, got {model!r}")


def positive_unit_vectors(n, count, rng):
    """``count`` random unit vectors with non-negative coordinates, as columns ``(n, count)`` (spec §9.2).

    The thesis rejection-samples ``U(0, 1)^n`` points inside the unit ball and normalises them; those
    points are uniform in the ball's positive orthant, so their directions are uniform on the sphere's
    positive orthant — exactly the law of ``|g| / ‖g‖`` for a Gaussian ``g``, which is drawn here (the
    rejection rate would be 1 − 1.2·10⁻⁵ at n = 15).

    Examples
    --------
    >>> v = positive_unit_vectors(15, 500, np.random.default_rng(0))
    >>> v.shape, bool(np.allclose(np.linalg.norm(v, axis=0), 1)), bool((v >= 0).all())
    ((15, 500), True, True)
    """
    g = np.abs(rng.normal(size=(n, count)))
    return g / np.linalg.norm(g, axis=0)


def frobenius_error(a, decomposition):
    """``‖A_k − E_k‖_F``, ``E_k`` the reconstructed rotation (Richard 2011, criterion 1; spec §9.2)."""
    return np.linalg.norm(np.asarray(a) - decomposition.reconstruct(), axis=(-2, -1))


def mean_vector_error(a, decomposition, vectors):
    """Mean over the columns ``v`` of ``‖A_k v − R v R^{-1}‖``, per rotation (Richard 2011, criterion 2)."""
    diff = (np.asarray(a) - decomposition.reconstruct()) @ vectors
    return np.linalg.norm(diff, axis=-2).mean(axis=-1)


def ga_schur_task(rng, n, p, count=500, vectors=500, beta=15.0, model="digit", angles=None):
    """Mean error of Alg. 3 (GA) and Alg. 4 (Schur) on the same noisy rotations (Richard 2011, Fig. 3.3).

    One cell of Fig. 3.3, the error being criterion 2 (:func:`mean_vector_error`).

    ``count`` rotations (Haar by default, see :func:`random_rotations`), noise :func:`add_noise`, GA with
    ``β`` and ``tol(p)``, Schur with the robust atan2 angle rule; the same ``vectors`` unit vectors serve
    both methods and every rotation.
    """
    a = random_rotations(n, count, rng, angles=angles)
    b = add_noise(a, p, rng, model)
    v = positive_unit_vectors(n, vectors, rng)
    ga = decompose(b, "ga", beta, p, max_distance=np.inf)
    schur = decompose(b, "schur", max_distance=np.inf)
    ga_errors, schur_errors = mean_vector_error(a, ga, v), mean_vector_error(a, schur, v)
    return {
        "ga": float(ga_errors.mean()),
        "schur": float(schur_errors.mean()),
        # the spread over the rotations: a confidence band for the mean (symnum reproduce)
        "ga_std": float(ga_errors.std(ddof=1)),
        "schur_std": float(schur_errors.std(ddof=1)),
        "ga_frobenius": float(frobenius_error(a, ga).mean()),
        "schur_frobenius": float(frobenius_error(a, schur).mean()),
    }


def beta_task(rng, n, p, betas, count=500, vectors=500, model="digit", angles="uniform"):
    """Fig. 3.1: the GA error (criterion 2) for every ``β`` of ``betas`` on one set of noisy rotations.

    Default generator: ``⌊n/2⌋`` angles ~ U(0, 2π) in Haar planes (spec §9.1 [R]); Haar rotations repel
    equal angles, so with them β = 0 is nearly always best and the thesis's U-shape flattens.
    """
    a = random_rotations(n, count, rng, angles=angles)
    b = add_noise(a, p, rng, model)
    v = positive_unit_vectors(n, vectors, rng)
    out = {}
    for beta in betas:
        errors = mean_vector_error(a, decompose(b, "ga", beta, p, max_distance=np.inf), v)
        out[f"beta_{beta:g}"] = float(errors.mean())
        out[f"beta_{beta:g}_std"] = float(errors.std(ddof=1))  # spread over the rotations
    return out


def beta_optimum(betas, errors):
    """Fig. 3.2 columns: the smallest ``β`` minimising the error, the degree-2 fit's minimiser, the error.

    Examples
    --------
    >>> beta_optimum([0, 10, 20, 30], [3.0, 1.0, 1.0, 3.0])
    (10.0, 15.0, 1.0)
    """
    betas, errors = np.asarray(betas, float), np.asarray(errors, float)
    best = float(betas[np.flatnonzero(errors <= errors.min() * (1 + 1e-9))[0]])
    c2, c1, _ = np.polyfit(betas, errors, 2)
    fitted = float(-c1 / (2 * c2)) if c2 > 0 else float(betas[-1])
    fitted = float(np.clip(fitted, betas[0], betas[-1]))
    return best, round(fitted, 6), float(errors.min())


def beta_cell_task(rng, cell, betas, count=500, vectors=500):
    """:func:`beta_task` for one ``cell = (n, p)``: the figure panels are not a full grid."""
    n, p = cell
    return beta_task(rng, n, p, list(betas), count=count, vectors=vectors)


# The thesis-numbered names (issue 18, item 5), importable where they were documented, with a warning.
criterion_1 = deprecated_alias(frobenius_error, "criterion_1")
criterion_2 = deprecated_alias(mean_vector_error, "criterion_2")
fig_3_3_task = deprecated_alias(ga_schur_task, "fig_3_3_task")
