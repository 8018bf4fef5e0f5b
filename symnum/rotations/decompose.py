"""nD rotations as products of planar rotations: geometric algebra (Alg. 1–3) and real Schur (Alg. 4).

Richard 2011 Part I ch. 2. A rotation ``R ∈ SO(n)`` (images of ``e_1..e_n`` as **columns**) is written
``R = R_{P_1}(θ_1) ∘ … ∘ R_{P_k}(θ_k)`` with pairwise completely orthogonal planes, ``k = ⌊n/2⌋``. A plane is
an orthonormal pair ``(u, v)``; the rotation by ``θ`` in it is *active*: ``u ↦ cos θ u + sin θ v`` (the
rotor ``cos(θ/2) − (u∧v) sin(θ/2)``). Planes with no rotation found are padded with angle 0, so every
result has ``k = ⌊n/2⌋`` planes; ``count`` says how many were found.

The geometric-algebra steps of Algorithm 3 act on vectors and 2-blades only, so they are evaluated with
their linear-algebra identities (for a unit blade ``P = u∧v``: ``x ⌋ P = (x·u) v − (x·v) u``,
``(x ⌋ P) ⌋ P = −x_∥``, ``x_∥ ∧ y_∥ = det[[x·u, y·u], [x·v, y·v]] P``); ``tests/rotations`` checks them
against :mod:`symnum.algebra`. The results expose the planes as 2-blades of :mod:`symnum.algebra` too.
"""

from dataclasses import dataclass, field

import numpy as np

from ._validate import as_matrices, as_rotations, check_reconstruction, orthogonality_distance
from .decompose_ga import _ga, _ga_redo, contraction_angles, noise_beta, svd_angles  # noqa: F401
from .decompose_schur import SCHUR_CHUNK, _schur_chunks, _schur_scipy, schur_angle, schur_one  # noqa: F401

# Algorithms 3 and 4 and the accuracy figures were defined here: their names are importable from here still
from .planar import (  # noqa: F401
    EPS,
    GROUP_ATOL,
    NOISE_FACTOR,
    REFINE_GAP,
    ROUNDING,
    _within,
    plane_error,
    plane_rotation,
    tolerance,
)


def lqi(angles, beta=15.0, atol=1e-11):
    """Quasi-isogonal list of an angle list (Richard 2011, Alg. 1, Def. 5–6).

    Greedy: take the largest remaining angle ``Θ`` and group every remaining ``α`` with
    ``Θ − β ≤ α ≤ Θ``.

    Parameters
    ----------
    angles : sequence of float
        Angles in degrees (sorted here in decreasing order, as Remark 6 requires).
    beta : float
        The margin ``β`` in degrees; ``β = 0`` groups equal angles only.
    atol : float
        Slack in degrees added to ``β`` so that angles equal up to rounding are grouped.

    Returns
    -------
    list of lists
        The components ``C_1, …, C_J``, each in decreasing order.

    Examples
    --------
    Example 3 and Remark 8 of the thesis:

    >>> lqi([130, 128, 76, 68, 60], beta=15)
    [[130, 128], [76, 68], [60]]
    >>> lqi([120, 110, 100, 90], beta=15)
    [[120, 110], [100, 90]]
    >>> lqi([90, 90, 45, 45, 45, 36, 30], beta=0)
    [[90, 90], [45, 45, 45], [36], [30]]
    """
    rest = sorted(angles, reverse=True)
    out = []
    while rest:
        top = rest[0]
        group = [a for a in rest if top - beta - atol <= a]
        out.append(group)
        rest = rest[len(group) :]
    return out


@dataclass
class Decomposition:
    """Planes and angles of a batch of rotations (Richard 2011 Prop. 2, Theorem 6), with their accuracy.

    Every result carries its own accuracy (the validity convention of symnum's batched results): ``error``
    is the reconstruction error of each matrix, ``mask`` is True where that error is within
    ``tolerance`` and ``reason`` says, for the others, by how much it is not.

    Attributes
    ----------
    angles : ndarray, shape ``batch + (k,)``
        Radians, signed for the orientation ``u → v`` of each plane; ``k = ⌊n/2⌋``.
    planes : ndarray, shape ``batch + (k, 2, n)``
        Orthonormal pairs ``(u, v)``; all planes of one rotation are completely orthogonal.
    matrix : ndarray, shape ``batch + (n, n)``
        The input.
    distance : ndarray, shape ``batch``
        Frobenius distance of the input from the orthogonal group (0 for exact rotations),
        ``‖MᵀM − I‖_F / 2`` (computed on first access when the method did not need it).
    count : ndarray of int, shape ``batch``
        Number of rotation planes found (the rest are padding with angle 0).
    method : str
    fallbacks : int
        Schur: results redone with LAPACK's real Schur because the fast path failed its check. GA with
        the adaptive grouping: matrices whose blocks were redone by a Schur step (see :func:`decompose`).
    error : ndarray, shape ``batch``
        Reconstruction error ``‖M − Π R_{P_i}(θ_i)‖_F`` (Richard 2011 ch. 3 criterion 1).
    mask : ndarray of bool, shape ``batch``
        ``error ≤ tolerance``: the planes and angles reproduce the input as well as its noise allows.
    tolerance : ndarray, shape ``batch``
        ``NOISE_FACTOR · distance + ROUNDING · n``: what the input's own distance from SO(n) and the
        floating-point rounding explain.
    reason : ndarray of str, shape ``batch``
        ``""`` where ``mask`` is True, else the error, the tolerance and what to try.
    beta : ndarray, shape ``batch``
        The LQI margin used, in degrees (the given ``β``, or the data-driven one; 0 for Schur).
    """

    angles: np.ndarray
    planes: np.ndarray
    matrix: np.ndarray
    _distance: np.ndarray | None
    count: np.ndarray
    method: str
    fallbacks: int = 0
    extra: dict = field(default_factory=dict)
    _error: np.ndarray | None = None
    mask: np.ndarray | None = None
    reason: np.ndarray | None = None
    beta: np.ndarray | None = None

    @property
    def distance(self):
        if self._distance is None:
            self._distance = orthogonality_distance(self.matrix)
        elif np.isnan(self._distance).any():
            # rows the check did not need to measure (within the rounding floor, planar._within) beside
            # rows it did: measured now (they read NaN, and so did their tolerance); the array is ours
            rows = np.isnan(self._distance)
            self._distance[rows] = orthogonality_distance(self.matrix[rows])
        return self._distance

    @property
    def tolerance(self):
        return tolerance(self.distance, self.matrix.shape[-1])

    @property
    def degrees(self):
        """The angles in degrees."""
        return np.degrees(self.angles)

    def factors(self):
        """The planar rotations ``R_{P_i}(θ_i)``, shape ``batch + (k, n, n)``; they commute."""
        return plane_rotation(self.planes[..., 0, :], self.planes[..., 1, :], self.angles)

    def reconstruct(self):
        """The product of the planar rotations, shape ``batch + (n, n)``."""
        f = self.factors()
        out = f[..., 0, :, :]
        for i in range(1, f.shape[-3]):
            out = out @ f[..., i, :, :]
        return out

    @property
    def error(self):
        """Reconstruction error ``‖R − Π R_{P_i}(θ_i)‖_F`` per matrix (Richard 2011 §3 criterion 1)."""
        if self._error is None:
            self._error = np.linalg.norm(self.matrix - self.reconstruct(), axis=(-2, -1))
        return self._error

    def commutator_error(self):
        """``max_{i<j} ‖R_i R_j − R_j R_i‖_F`` per matrix (0 when the planes are completely orthogonal)."""
        f = self.factors()
        k = f.shape[-3]
        worst = np.zeros(f.shape[:-3])
        for i in range(k):
            for j in range(i + 1, k):
                a, b = f[..., i, :, :], f[..., j, :, :]
                worst = np.maximum(worst, np.linalg.norm(a @ b - b @ a, axis=(-2, -1)))
        return worst

    def blades(self):
        """The planes as unit 2-blades ``u ∧ v`` of ``symnum.algebra.Algebra(n)`` (batch ``batch + (k,)``)."""
        from symnum.algebra import Algebra

        return Algebra(self.matrix.shape[-1]).multivector(bivector_coefficients(self.planes), grade=2)

    def rotor(self):
        """The rotor ``Π (cos(θ_i/2) − P_i sin(θ_i/2))`` (Richard 2011 eq. 1.11), a batched multivector.

        The even multivector has up to ``2^{n−1}`` blades: practical for ``n ≤ 8``.
        """
        from symnum.algebra import rotor

        blades = self.blades()
        k = self.angles.shape[-1]
        out = None
        for i in range(k):
            b = blades.map(lambda c, i=i: c[..., i])
            r = rotor(b, self.angles[..., i])
            out = r if out is None else out * r
        return out


def bivector_coefficients(planes):
    """Coefficients of ``u ∧ v`` on ``e_ij`` (``i < j``, lexicographic), shape ``… + (n(n−1)/2,)``."""
    u, v = planes[..., 0, :], planes[..., 1, :]
    n = u.shape[-1]
    i, j = np.triu_indices(n, 1)
    return u[..., i] * v[..., j] - u[..., j] * v[..., i]


def decompose(
    matrix,
    method="ga",
    beta=None,
    precision=None,
    *,
    engine="batched",
    angle_rule="atan2",
    pair_rule="threshold",
    sort=True,
    max_distance=1.0,
    refine=None,
):
    """Decompose (near-)rotations into planar rotations in completely orthogonal planes.

    Parameters
    ----------
    matrix : array_like, shape ``batch + (n, n)``, ``2 ≤ n ≤ 15``
        Columns are the images ``y_i`` of ``e_i`` (possibly noisy).
    method : {"ga", "schur"}
        ``"ga"``: Richard 2011 Alg. 3 (SVD of ``Y − I``, rank with ``tol(p)``, LQI by ``β`` (Alg. 1), planes
        by Alg. 2, angles by contraction). ``"schur"``: Alg. 4 (real Schur form).
    beta : float, optional
        LQI margin in degrees (GA only): angles whose SVD estimates differ by at most ``β`` are grouped
        into one quasi-isogonal subspace, whose planes Alg. 2 builds as ``x̄ ∧ R x̄``. What it trades:
        the SVD cannot separate the planes of angles closer than the noise (its singular vectors mix
        them), so grouping them is robust; but the literal Alg. 2 leaves an ``O(δ)`` error for grouped
        angles ``δ`` apart (spec §5), so a large ``β`` is wrong on accurate data — the thesis's
        ``β = 15°`` fails on two thirds of exact 8-D rotations with angles uniform in (−π, π).
        **Default (None): the margin follows the data** (:func:`noise_beta`): the width of the angle
        interval that the input's own distance from SO(n) and the rounding of the SVD leave uncertain;
        the refined Alg. 2 (``refine``) splits each group exactly, and every matrix whose reconstruction
        error exceeds its ``tolerance`` has its blocks redone by a Schur step on the block's subspace
        (Alg. 4 restricted to it; the whole matrix if a block is not invariant). An explicit ``beta``
        runs the thesis's algorithm as it is, with no redo (the experiments of Figs 3.1–3.4 pass it); its
        results still carry ``mask`` and ``reason``.
    precision : int, optional
        Noise decimal ``p`` (GA): ``tol = n · s_1 · 10^-p``; default ``n · s_1 · eps`` (Matlab ``orth``).
    engine : {"batched", "scipy"}
        Schur only: ``"batched"`` is a vectorised real Schur form for normal matrices (a Krylov basis
        of ``(M + Mᵀ)/2``, then its eigenvectors, paired by ``(M − Mᵀ)/2``; every result is checked and
        redone by the next tier, LAPACK last, when the check fails; see ``_schur_batched``). Its check
        also certifies the input: no ``MᵀM`` or determinant is computed for exact rotations (see
        :func:`~symnum.rotations._validate.check_reconstruction`). ``"scipy"`` is
        ``scipy.linalg.schur`` per matrix, as in the thesis.
    angle_rule : {"atan2", "thesis"}
        Schur angles: ``atan2(T21 − T12, T11 + T22)``, or the thesis's
        ``sign(T21) · arccos(round(T11, 3))`` (reproduces its printed values; spec §6), read on the
        half-trace ``(T11 + T22)/2`` so that both engines give it (see :func:`schur_angle`). On a matrix
        that is not exactly orthogonal the engines' planes differ (eigenplanes of ``(M + Mᵀ)/2`` against
        LAPACK's invariant ones): their half-traces differ by ``O(‖MᵀM − I‖²/gap)``, which the rounding
        to 3 decimals makes 0 or a step of ``10⁻³`` in ``cos θ`` (on the printed matrices: B6 and Y4_P1).
    pair_rule : {"threshold", "max", "index"}
        Alg. 2 pair choice: the first pair (index order) whose projected norms reach half the best one;
        the best one; the first nonzero one (the thesis's literal "≠ 0").
    sort : bool
        Order the planes by decreasing ``|θ|``.
    max_distance : float
        Accepted ``‖MᵀM − I‖_F / 2``; ``numpy.inf`` for very noisy data (see :func:`as_rotations`).
    refine : bool, optional
        GA only; default True with the data-driven ``β``, else ``beta == 0 and precision is None``. A
        refinement of ours, not in the thesis: components whose singular pairs are closer than ``0.1``
        are merged (the SVD mixes them by ``≈ 30ε/gap``), and Alg. 2 takes each ``x̄`` as an eigenvector
        of the symmetric part of ``R`` on the quasi-isogonal subspace instead of a projected basis vector
        (:func:`_alg2_ritz`), so that ``x̄ ∧ ȳ`` is invariant (Lemma 1's criterion) even for angles
        ``10⁻¹²`` apart. Off by default for an explicit ``β > 0`` or a noise decimal ``p``: the thesis's
        experiments (Figs 3.1–3.4) study the literal Alg. 2, whose ``O(δ)`` bias for grouped unequal
        angles makes the β trade-off.

    Returns
    -------
    Decomposition
        With ``error``, ``mask`` (True where ``error ≤ tolerance``), ``tolerance`` and ``reason``.

    Examples
    --------
    The 6D test rotation of Richard 2011 ch. 3 §3: 33° in e1∧e5, 34° in e3∧e6, 60° in e2∧e4.

    >>> e = np.eye(6)
    >>> R = plane_rotation(e[0], e[4], np.radians(33)) @ plane_rotation(e[2], e[5], np.radians(34))
    >>> R = R @ plane_rotation(e[1], e[3], np.radians(60))
    >>> d = decompose(R, "schur")
    >>> np.abs(d.degrees).round(6)
    array([60., 34., 33.])
    >>> bool(d.error < 1e-13), bool(d.mask)
    (True, True)
    >>> d = decompose(R)  # GA, β from the data
    >>> np.abs(d.degrees).round(6), bool(d.error < 1e-13), bool(d.mask)
    (array([60., 34., 33.]), True, True)

    The same angles in planes of a random basis: the thesis's β = 15° groups 33° and 34°, and the
    literal Alg. 2 then misses by O(1°). The result says so.

    >>> from symnum.rotations import haar_rotations, rotations_from_angles
    >>> R = rotations_from_angles(np.radians([60, 34, 33]), haar_rotations(6, 1, np.random.default_rng(0))[0])
    >>> d = decompose(R, beta=15)
    >>> bool(d.mask), float(d.error.round(3))
    (False, 0.023)
    >>> print(d.reason)  # doctest: +ELLIPSIS
    reconstruction error 0.023 > tolerance 2.4e-13 (10 x distance ... try beta=None
    >>> d = decompose(R)
    >>> bool(d.mask), bool(d.error < 1e-13), np.abs(d.degrees).round(6)
    (True, True, array([60., 34., 33.]))
    """
    if method not in ("ga", "schur"):
        raise ValueError(f"decompose: method must be 'ga' or 'schur', got {method!r}")
    if method == "schur" and engine == "batched":
        # the reconstruction check certifies most rows: no MᵀM, no determinant (see check_reconstruction)
        m, distance = as_matrices(matrix), None
    else:
        m, distance = as_rotations(matrix, max_distance)
    batch, n = m.shape[:-2], m.shape[-1]
    flat = m.reshape(-1, n, n)
    flat_distance = None if distance is None else np.reshape(distance, -1)
    fallbacks, err, used_beta = 0, None, np.zeros(flat.shape[0])
    if method == "ga":
        adaptive = beta is None
        if refine is None:
            refine = adaptive or (beta == 0 and precision is None)
        angles, planes, count, used_beta, blocks = _ga(
            flat, beta, precision, pair_rule, bool(refine), flat_distance
        )
        err = plane_error(flat, angles, planes)
        if adaptive:
            angles, planes, err, fallbacks = _ga_redo(flat, angles, planes, err, flat_distance, blocks)
    elif engine == "batched":
        angles, planes, count, fallbacks, err = _schur_chunks(flat, angle_rule)
        check_reconstruction(m, err.reshape(batch), max_distance)
        lapack = ~np.isfinite(err)  # tier 3 reports no error of its own
        if lapack.any():
            err[lapack] = plane_error(flat[lapack], angles[lapack], planes[lapack])
    elif engine == "scipy":
        angles, planes, count = _schur_scipy(flat, angle_rule)
        err = plane_error(flat, angles, planes)
    else:
        raise ValueError(f"decompose: engine must be 'batched' or 'scipy', got {engine!r}")
    if sort:
        angles, planes = _sort_planes(angles, planes)
    mask, flat_distance = _within(flat, err, flat_distance)
    reason = _reasons(mask, err, flat_distance, n, method, beta)
    k = n // 2
    return Decomposition(
        angles.reshape(batch + (k,)),
        planes.reshape(batch + (k, 2, n)),
        m,
        None if flat_distance is None else flat_distance.reshape(batch),
        count.reshape(batch),
        method,
        fallbacks,
        _error=err.reshape(batch),
        mask=mask.reshape(batch),
        reason=reason.reshape(batch),
        beta=used_beta.reshape(batch),
    )


def _reasons(mask, err, distance, n, method, beta):
    """``""`` where valid, else the error against the tolerance and what to try."""
    bad = np.flatnonzero(~mask)
    if not bad.size:
        return np.zeros(mask.shape, dtype="<U1")
    text = []
    for i in bad:
        e, d = err[i], distance[i]
        line = (
            f"reconstruction error {e:.2g} > tolerance {tolerance(d, n):.2g}"
            f" ({NOISE_FACTOR:g} x distance from SO(n) {d:.2g} + rounding {ROUNDING * n:.2g})"
        )
        if not np.isfinite(e):
            line = "the decomposition is not finite"
        elif method == "ga" and beta is not None and beta > 0:
            line += f"; beta = {beta:g} deg grouped unequal angles: try beta=None"
        elif method == "ga" and beta is not None:
            line += "; try beta=None"
        text.append(line)
    out = np.zeros(mask.shape, dtype=f"<U{max(len(t) for t in text)}")
    out[bad] = text
    return out


def _sort_planes(angles, planes):
    """Planes by decreasing ``|θ|`` (stable). The batched Schur planes come out of ``eigh`` (ascending
    ``cos θ``) almost always in that order already: only the rows that are not are permuted."""
    mag = np.abs(angles)
    rows = np.flatnonzero(np.any(mag[:, 1:] > mag[:, :-1], axis=-1))
    if rows.size:
        order = np.argsort(-mag[rows], axis=-1, kind="stable")
        angles, planes = angles.copy(), planes.copy()
        angles[rows] = np.take_along_axis(angles[rows], order, -1)
        planes[rows] = np.take_along_axis(planes[rows], order[..., None, None], -3)
    return angles, planes
