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
import scipy.linalg

from ._validate import as_matrices, as_rotations, check_reconstruction, orthogonality_distance

EPS = np.finfo(float).eps
GROUP_ATOL = 1e-5  # degrees
REFINE_GAP = 0.1  # singular values of Y − I, see _ga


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
        ``sign(T21) · arccos(round(T11, 3))`` (reproduces its printed values; spec §6).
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


# --- Algorithm 3 (geometric algebra) ---------------------------------------------------------------------
def svd_angles(s, r):
    """Angles in degrees from the singular pairs of ``Y − I``: ``θ_j = 2 arcsin(s̄_j / 2)`` (Prop. 8).

    ``s̄_j`` is the mean of the pair ``(s_{2j−1}, s_{2j})`` (the pair rule is unspecified, spec §5 step 4);
    footnote 24's ``s = 2 − 2cos θ`` lacks the square root (spec §12 item 8).
    """
    pair = (s[..., 0 : 2 * r : 2] + s[..., 1 : 2 * r : 2]) / 2
    return np.degrees(2 * np.arcsin(np.clip(pair / 2, 0.0, 1.0)))


def noise_beta(s, r, distance):
    """The data-driven LQI margin in degrees: the widest angle interval the input's noise leaves open.

    A perturbation ``E`` of ``Y`` moves each singular value of ``Y − I`` by at most ``‖E‖₂``. The input's
    distance ``η = ‖YᵀY − I‖_F / 2`` from O(n) measures the symmetric part of ``E`` (in the frame of the
    rotation); counting as much again for the skew part, which no orthogonality test sees, gives
    ``δs = √2 η``, plus ``8 n ε`` for the SVD's own rounding. The angle ``θ_j = 2 arcsin(s̄_j / 2)`` of a
    singular pair is then known only within ``[2 arcsin((s̄_j − δs)/2), 2 arcsin((s̄_j + δs)/2)]``; two
    angles whose intervals overlap cannot be told apart by the SVD, so ``β`` is the widest interval
    (near ``π`` it widens as ``√δs``: arcsin is flat there).

    Parameters
    ----------
    s : ndarray ``(b, n)``
        Singular values of ``Y − I``, decreasing.
    r : ndarray of int ``(b,)``
        Number of rotation planes (singular pairs above the rank threshold).
    distance : ndarray ``(b,)``

    Examples
    --------
    >>> s = np.array([[1.0, 1.0, 0.5, 0.5]])
    >>> noise_beta(s, np.array([2]), np.array([1e-3])).round(3)  # degrees
    array([0.187])
    """
    n = s.shape[-1]
    k = n // 2
    delta = np.sqrt(2) * np.asarray(distance, float)[:, None] + 8 * n * EPS
    pair = (s[:, 0 : 2 * k : 2] + s[:, 1 : 2 * k : 2]) / 2
    hi = np.arcsin(np.clip((pair + delta) / 2, 0.0, 1.0))
    lo = np.arcsin(np.clip((pair - delta) / 2, 0.0, 1.0))
    width = np.where(np.arange(k) < np.asarray(r)[:, None], 2 * (hi - lo), 0.0)
    return np.degrees(width.max(axis=-1, initial=0.0))


def _ga(m, beta, precision, pair_rule, refine, distance):
    """Alg. 3 on a flat batch: angles, planes, plane count, the β used, and the blocks (LQI components)."""
    big, n = m.shape[0], m.shape[-1]
    k = n // 2
    u_svd, s, _ = np.linalg.svd(m - np.eye(n))
    factor = EPS if precision is None else 10.0 ** (-precision)
    tol = n * s[:, :1] * factor  # Matlab orth-style threshold (Alg. 3 step 3)
    rank = np.sum(s > tol, axis=-1)
    r = np.minimum(rank // 2, k)  # [R] an odd noisy rank is rounded down to even (spec §5 step 3)
    used = noise_beta(s, r, distance) if beta is None else np.full(big, float(beta))
    starts = _lqi_starts(svd_angles(s, k), used, r)
    if refine:
        # merge consecutive components whose singular pairs are closer than REFINE_GAP: singular vectors
        # of Y − I for pairs a gap g apart are mixed by ≈ 30 ε / g (measured: 7·10⁻¹³ at g = 10⁻²), so
        # such components do not span invariant planes to 10⁻¹³; their union does, and the refined
        # Alg. 2 (_alg2_ritz) splits it exactly
        starts[:, 1:] &= ~(s[:, 1 : 2 * k - 1 : 2] - s[:, 2 : 2 * k : 2] < REFINE_GAP)
    # one integer per LQI pattern: r in the high bits, the component starts (below r) in the low bits
    live = np.arange(k) < r[:, None]
    key = (r << k) | np.sum((starts & live) << np.arange(k), axis=-1)
    angles = np.zeros((big, k))
    planes = np.zeros((big, k, 2, n))
    keys, inverse = np.unique(key, return_inverse=True)
    groups = []
    for g, code in enumerate(keys):
        idx = np.flatnonzero(inverse == g)
        pattern = _pattern(int(code), k)
        a, p = _ga_group(u_svd[idx], m[idx], pattern, pair_rule, refine)
        angles[idx], planes[idx] = a, p
        groups.append((idx, pattern))
    return angles, planes, r, used, (u_svd, groups)


def _lqi_starts(angles, beta, r):
    """Alg. 1 vectorised over the batch: ``starts[b, j]`` is True where pair ``j`` opens a new component.

    The same greedy rule as :func:`lqi` (with its ``GROUP_ATOL`` slack): ``α`` joins the component of the
    current top ``Θ`` when ``Θ − β − atol ≤ α``. GROUP_ATOL also groups angles the SVD cannot tell apart
    (near π its angles carry ~1e-6° errors): their separate singular-vector pairs would not span
    invariant planes.
    """
    big, k = angles.shape
    starts = np.zeros((big, k), bool)
    if k == 0:
        return starts
    starts[:, 0] = True
    top = angles[:, 0].copy()
    for j in range(1, k):
        new = angles[:, j] < top - beta - GROUP_ATOL
        starts[:, j] = new
        top = np.where(new, angles[:, j], top)
    return starts


def _pattern(code, k):
    """Component lengths ``[α_1, …]`` of a pattern key of :func:`_ga`."""
    r = code >> k
    cuts = [j for j in range(r) if j == 0 or code >> j & 1] + [r]
    return [b - a for a, b in zip(cuts[:-1], cuts[1:], strict=True)] if r else []


def _ga_redo(m, angles, planes, err, distance, blocks):
    """Matrices over their tolerance: a Schur step on each block's subspace, then on the whole matrix.

    A block (an LQI component, or a pair the SVD split off) spans ``W = U[:, c0 : c0 + 2α]``; when ``W``
    is invariant, the real Schur form of ``B = Wᵀ M W`` (:func:`_schur_batched`, size ``2α``) gives
    planes ``W · (its planes)`` that are exact whatever the angles inside the block. A block that is not
    invariant (the SVD mixed it with a neighbour) is fixed only by a Schur step on a larger subspace: the
    whole matrix. The better of the old and the new result is kept for each matrix.
    """
    n = m.shape[-1]
    bad = np.flatnonzero(~(err <= tolerance(distance, n)))
    if not bad.size:
        return angles, planes, err, 0
    u_svd, groups = blocks
    angles, planes, err = angles.copy(), planes.copy(), err.copy()
    for idx, pattern in groups:
        rows = np.intersect1d(idx, bad)
        if rows.size:
            a, p = _block_schur(u_svd[rows], m[rows], pattern)
            _keep_better(m, rows, a, p, angles, planes, err)
    still = bad[~(err[bad] <= tolerance(distance[bad], n))]
    if still.size:
        a, p, _, _, _ = _schur_batched(m[still], "atan2")
        _keep_better(m, still, a, p, angles, planes, err)
    return angles, planes, err, int(bad.size)


def _keep_better(m, rows, a, p, angles, planes, err):
    """Take the redone planes where they reconstruct better and are a decomposition (orthonormal)."""
    e = plane_error(m[rows], a, p)
    better = (e < err[rows]) & (
        _gram_defect(np.swapaxes(p.reshape(len(rows), -1, m.shape[-1]), 1, 2)) <= 1e-12
    )
    rows = rows[better]
    angles[rows], planes[rows], err[rows] = a[better], p[better], e[better]


def _block_schur(w, y, pattern):
    """Planes and angles from a real Schur step on each block ``Wᵀ Y W`` of ``pattern`` (see _ga_redo)."""
    n = w.shape[-1]
    k = n // 2
    us, vs, angles, c0 = [], [], [], 0
    for alpha in pattern + [1] * (k - sum(pattern)):
        sub = w[:, :, c0 : c0 + 2 * alpha]
        b = np.swapaxes(sub, 1, 2) @ y @ sub
        a, p, _, _, _ = _schur_batched(b, "atan2")
        us.append(np.einsum("gnc,gkc->gkn", sub, p[:, :, 0]))
        vs.append(np.einsum("gnc,gkc->gkn", sub, p[:, :, 1]))
        angles.append(a)
        c0 += 2 * alpha
    u, v = np.concatenate(us, axis=1), np.concatenate(vs, axis=1)
    return np.concatenate(angles, axis=1), np.stack([u, v], axis=2)


def _ga_group(w, y, pattern, pair_rule, refine):
    """Alg. 3 steps 5–7 for matrices sharing one LQI pattern (vectorised over them)."""
    n = w.shape[-1]
    pairs, c0 = [], 0
    for alpha in pattern:
        # [R] cumulative column ranges (spec §12 item 7; the thesis's (2.5) writes 2α_{k−1}+1 … 2α_k)
        sub = w[:, :, c0 : c0 + 2 * alpha]
        if alpha == 1:
            pairs.append((sub[:, :, 0], sub[:, :, 1]))
        else:
            pairs += _alg2_ritz(sub, y, alpha) if refine else _alg2(sub, y, alpha, pair_rule)
        c0 += 2 * alpha
    found = len(pairs)
    pairs += [(w[:, :, j], w[:, :, j + 1]) for j in range(c0, 2 * (n // 2), 2)]
    u = np.stack([p[0] for p in pairs], axis=1)
    v = np.stack([p[1] for p in pairs], axis=1)
    angles = np.zeros(u.shape[:2])
    if found:
        angles[:, :found] = contraction_angles(u[:, :found], v[:, :found], y)
    return angles, np.stack([u, v], axis=2)


def _alg2_ritz(sub, y, alpha):
    """Alg. 2 with a refined choice of ``x̄``: eigenvectors of the symmetric part of ``R`` on the subspace.

    Alg. 2 builds each plane as ``x̄ ∧ ȳ`` (``ȳ = R x̄``); by Lemma 1's criterion that plane is invariant
    when ``(R + R⁻¹) x̄ = 2 cos θ x̄``. Taking ``x̄`` among the projected basis vectors satisfies this only
    when the grouped angles are exactly equal (error ``O(δ)`` for angles ``δ`` apart, spec §5). Here
    ``x̄`` is an eigenvector (Ritz vector) of ``S = (B + Bᵀ)/2``, ``B`` the restriction of ``R`` to the
    quasi-isogonal subspace (of ``KᵀK``, ``K = (B − Bᵀ)/2``, when the angles are near 0 or π): its
    residual is at rounding level whatever ``δ``, so ``x̄ ∧ ȳ`` is invariant to ``ε / |sin θ|`` and the
    angles inside the group come out distinct and exact. When ``|sin θ|`` is too small for ``ȳ`` to fix
    the plane, the partner is the Ritz vector of the nearest eigenvalue if that plane is more invariant.
    The rest of Alg. 2 (Gram–Schmidt on planes) is unchanged. Not in the thesis; see ``refine``.
    """
    dim = 2 * alpha
    b = np.swapaxes(sub, 1, 2) @ y @ sub  # R on the subspace, in the coordinates of ``sub``
    sym, skew = (b + np.swapaxes(b, 1, 2)) / 2, (b - np.swapaxes(b, 1, 2)) / 2
    # near θ = 0 or π the cosines of the grouped angles agree to rounding (cos(π − ε) = −1 + ε²/2) and
    # cannot order the planes, while the sines still can: there use KᵀK (eigenvalues sin²θ), which has the
    # same eigenvectors for a rotation (KᵀK = I − S²)
    flat = np.abs(np.trace(sym, axis1=1, axis2=2)) / dim > 0.5
    lam, ritz = np.linalg.eigh(np.where(flat[:, None, None], np.swapaxes(skew, 1, 2) @ skew, sym))
    basis = np.zeros(sub.shape[:1] + (dim, 0))
    pick = np.arange(len(sub))
    out = []
    for _ in range(alpha):
        cand = _reject(np.swapaxes(ritz, 1, 2), basis)  # rows: Ritz vectors outside the planes built
        i = np.argmax(np.linalg.norm(cand, axis=-1), axis=-1)
        x = _unit(cand[pick, i])
        z = (b @ x[:, :, None])[:, :, 0]  # ȳ = R x̄
        done = np.concatenate([basis, x[:, :, None]], axis=-1)
        # two candidates for the partner: ȳ − (ȳ·x̄) x̄ = K x̄ = sin θ v̄, which has an absolute error ≈ ε
        # and fails as sin θ → 0, and the Ritz vector of the nearest eigenvalue, which fails when that
        # eigenvalue is not isolated (an isoclinic cluster); keep the one whose plane is more invariant
        with np.errstate(invalid="ignore", divide="ignore"):
            first = _unit(_reject(z[:, None, :], done)[:, 0])
        second = _nearest_ritz(basis, x, ritz, lam, i)
        vv = np.where((_defect(b, x, first) <= _defect(b, x, second))[:, None], first, second)
        # a second Gram–Schmidt pass ("twice is enough"): near θ = 0 or π, ȳ − (ȳ·x̄) x̄ is tiny and one
        # rejection leaves it ε / |sin θ| off the planes built (measured 1.5e-9 on noisy near-π input)
        vv = _unit(_reject(vv[:, None, :], done)[:, 0])
        basis = np.concatenate([basis, x[:, :, None], vv[:, :, None]], axis=-1)
        out.append((np.einsum("gnc,gc->gn", sub, x), np.einsum("gnc,gc->gn", sub, vv)))
    return out


def _alg2(sub, y, alpha, pair_rule):
    """Alg. 2: planes x̄_i ∧ ȳ_i inside a quasi-isogonal subspace, by Gram–Schmidt on planes.

    Works in the coordinates of the orthonormal basis ``sub`` of the subspace: ``x̄_i = sub subᵀ e_i`` has
    coordinates ``sub[i]`` and ``ȳ_i`` has ``subᵀ y_i``.
    """
    dim = 2 * alpha
    a = sub  # (g, n, dim): row i = coordinates of x̄_i
    b = np.einsum("gri,grc->gic", y, sub)  # row i = coordinates of ȳ_i
    basis = np.zeros(sub.shape[:1] + (dim, 0))
    out = []
    for _ in range(alpha):
        ar, br = _reject(a, basis), _reject(b, basis)  # footnote 25: the part outside P_1 ⊕ … ⊕ P_{m−1}
        score = np.minimum(np.linalg.norm(ar, axis=-1), np.linalg.norm(br, axis=-1))
        i = _choose(score, pair_rule)
        pick = np.arange(len(i))
        x, z = ar[pick, i], br[pick, i]
        uu = x / np.linalg.norm(x, axis=-1, keepdims=True)
        vv = z - np.sum(z * uu, -1, keepdims=True) * uu
        nv = np.linalg.norm(vv, axis=-1, keepdims=True)
        # θ = 0 or π: x̄ ∧ ȳ vanishes and any completing direction spans an invariant plane
        spare = _spare(np.concatenate([basis, uu[:, :, None]], axis=-1))
        vv = np.where(
            nv > 1e-12 * np.linalg.norm(z, axis=-1, keepdims=True), vv / np.maximum(nv, 1e-300), spare
        )
        vv = _unit(_reject(vv[:, None, :], np.concatenate([basis, uu[:, :, None]], axis=-1))[:, 0])
        basis = np.concatenate([basis, uu[:, :, None], vv[:, :, None]], axis=-1)
        out.append((np.einsum("gnc,gc->gn", sub, uu), np.einsum("gnc,gc->gn", sub, vv)))
    return out


def _defect(b, x, v):
    """``‖B P − P (Pᵀ B P)‖_F`` for ``P = [x v]``: how far the plane of ``x, v`` is from invariant."""
    p = np.stack([x, v], axis=-1)
    bp = b @ p
    res = bp - p @ (np.swapaxes(p, 1, 2) @ bp)
    out = np.sqrt(np.einsum("gij,gij->g", res, res))
    # a zero v (K x̄ = 0 exactly) would give a zero defect
    return np.where(np.isfinite(out) & (np.linalg.norm(v, axis=-1) > 0.5), out, np.inf)


def _nearest_ritz(basis, x, ritz, lam, i):
    """The Ritz vector of the eigenvalue nearest ``lam[i]`` that is mostly outside ``basis`` and ``x``
    (rejected from them and normalised): the partner of ``x`` in its eigenspace when ``K x ≈ 0``."""
    cand = _reject(np.swapaxes(ritz, 1, 2), np.concatenate([basis, x[:, :, None]], axis=-1))
    norms = np.linalg.norm(cand, axis=-1)
    gap = np.abs(lam - np.take_along_axis(lam, i[:, None], 1))
    best = np.argmin(np.where(norms > 0.5, gap, np.inf), axis=-1)
    return _unit(cand[np.arange(len(best)), best])


def _unit(x):
    return x / np.maximum(np.linalg.norm(x, axis=-1, keepdims=True), 1e-300)


def _reject(rows, basis):
    """Rows minus their projection on the span of the orthonormal columns of ``basis``."""
    if basis.shape[-1] == 0:
        return rows
    return rows - (rows @ basis) @ np.swapaxes(basis, -1, -2)


def _spare(basis):
    """A unit vector orthogonal to the orthonormal columns of ``basis`` (the best coordinate axis)."""
    dim = basis.shape[1]
    axes = _reject(np.broadcast_to(np.eye(dim), basis.shape[:1] + (dim, dim)), basis)
    norms = np.linalg.norm(axes, axis=-1)
    best = np.argmax(norms, axis=-1)
    pick = np.arange(len(best))
    return axes[pick, best] / norms[pick, best][:, None]


def _choose(score, rule):
    top = score.max(axis=-1, keepdims=True)
    if rule == "max":
        return np.argmax(score, axis=-1)
    if rule == "threshold":
        return np.argmax(score >= 0.5 * top, axis=-1)
    if rule == "index":
        return np.argmax(score > 1e-8 * top, axis=-1)
    raise ValueError(f"decompose: pair_rule must be 'threshold', 'max' or 'index', got {rule!r}")


def contraction_angles(u, v, y, x=None):
    """Signed angle of each plane from the pair ``(x_j∥, y_j∥)`` of largest ``min(‖x_j∥‖, ‖y_j∥‖)``.

    Richard 2011 Alg. 3 (angles by left contraction): ``cos θ = x∥·y∥ / (‖x∥‖‖y∥‖)`` and
    ``sin θ = ⟨(x∥ ∧ y∥) P^{-1}⟩_0 / (‖x∥‖‖y∥‖)``, ``θ = atan2``; the pair rule is the spec's §5
    reconstruction (it reproduces the 3D and 4D examples). ``u, v`` have shape ``(g, k, n)``, ``y`` (and
    ``x``, default the identity) ``(g, n, n)`` with the vectors as columns.
    """
    x = np.broadcast_to(np.eye(y.shape[-1]), y.shape) if x is None else x
    xu, xv = np.einsum("gkr,grj->gkj", u, x), np.einsum("gkr,grj->gkj", v, x)
    yu, yv = np.einsum("gkr,grj->gkj", u, y), np.einsum("gkr,grj->gkj", v, y)
    nx, ny = np.hypot(xu, xv), np.hypot(yu, yv)
    j = np.argmax(np.minimum(nx, ny), axis=-1)[..., None]

    def at(a):
        return np.take_along_axis(a, j, -1)[..., 0]

    cos = at(xu) * at(yu) + at(xv) * at(yv)
    sin = at(xu) * at(yv) - at(xv) * at(yu)  # the coefficient λ in x∥ ∧ y∥ = λ P
    return np.arctan2(sin, cos)


# --- Algorithm 4 (real Schur) ----------------------------------------------------------------------------
def schur_angle(t, a, b, rule="atan2"):
    """Angle of the 2×2 block of ``T`` at rows/columns ``(a, b)`` (Richard 2011 Alg. 4, spec §6).

    ``"thesis"``: ``sign(T_ba) · arccos(round(T_aa, 3))``, the rule that reproduces every printed Schur
    angle; ``"atan2"``: ``atan2(T_ba − T_ab, T_aa + T_bb)``, robust near 0 and π.
    """
    if rule == "thesis":
        sign = np.where(t[..., b, a] < 0, -1.0, 1.0)
        return sign * np.arccos(np.clip(np.round(t[..., a, a], 3), -1.0, 1.0))
    if rule == "atan2":
        return np.arctan2(t[..., b, a] - t[..., a, b], t[..., a, a] + t[..., b, b])
    raise ValueError(f"decompose: angle_rule must be 'atan2' or 'thesis', got {rule!r}")


def _schur_scipy(m, rule):
    big, n = m.shape[0], m.shape[-1]
    k = n // 2
    angles, planes = np.zeros((big, k)), np.zeros((big, k, 2, n))
    count = np.zeros(big, int)
    for b in range(big):
        angles[b], planes[b], count[b] = schur_one(m[b], rule)
    return angles, planes, count


def schur_one(m, rule="atan2"):
    """Alg. 4 on one matrix with LAPACK's real Schur form; pairs of real negative eigenvalues are merged.

    [R] A noisy block for an angle near π can split into two real 1×1 blocks ≈ −1: merging them into a
    π-rotation plane keeps that rotation (spec §6).
    """
    n = m.shape[-1]
    t, z = scipy.linalg.schur(m, output="real")
    blocks, negative, fixed, j = [], [], [], 0
    while j < n:
        if j + 1 < n and t[j + 1, j] != 0:
            blocks.append((j, j + 1))
            j += 2
            continue
        (negative if t[j, j] < 0 else fixed).append(j)
        j += 1
    blocks += list(zip(negative[0::2], negative[1::2], strict=False))
    fixed += negative[len(negative) - len(negative) % 2 :]
    found = len(blocks)
    blocks += list(zip(fixed[0::2], fixed[1::2], strict=False))
    angles = [float(schur_angle(t, a, b, rule)) if i < found else 0.0 for i, (a, b) in enumerate(blocks)]
    planes = [np.stack([z[:, a], z[:, b]]) for a, b in blocks]
    return np.array(angles[: n // 2]), np.array(planes[: n // 2]), found


SCHUR_CHUNK = 1024  # matrices per pass: the (chunk, n, n) work arrays stay in cache (~1 MB at n = 12)


def _schur_chunks(m, rule):
    """:func:`_schur_batched` over chunks of ``SCHUR_CHUNK`` matrices, concatenated."""
    if len(m) <= SCHUR_CHUNK:
        return _schur_batched(m, rule)
    parts = [_schur_batched(m[i : i + SCHUR_CHUNK], rule) for i in range(0, len(m), SCHUR_CHUNK)]
    angles, planes, count, err = (np.concatenate([p[j] for p in parts]) for j in (0, 1, 2, 4))
    return angles, planes, count, sum(p[3] for p in parts), err


def _schur_batched(m, rule):
    """A real Schur form of normal matrices, vectorised over the batch (four tiers, each checked).

    The symmetric part ``S = (M + Mᵀ)/2`` has the eigenvalues ``cos θ_i``, each twice, and its eigenspaces
    (the planes) are invariant under ``M``; ``K = (M − Mᵀ)/2`` maps a unit ``u`` of the plane of ``θ`` to
    ``sin θ`` times its partner ``v``. (0) A Krylov basis of ``S`` from one start vector holds one vector
    per eigenspace (``⌈n/2⌉`` of them): a Rayleigh–Ritz step (``eigh`` of size ``⌈n/2⌉``, a quarter of the
    work of size ``n``) gives the ``u_i``, and ``v_i = K u_i / ‖K u_i‖``
    (:func:`_krylov_basis`). It loses accuracy as ``ε / |sin θ_i|`` and fails on equal angles, so every
    row is checked. (1) The rows that fail: consecutive eigenvectors of ``S`` span the planes when the
    ``|θ_i|`` are distinct. (2) Equal or opposite angles (an isoclinic cluster): an eigenvector ``u`` is
    paired with ``K u``, deflating the planes already built (Lemma 1: ``span(u, M u)`` is invariant on such
    a cluster). (3) What still fails is redone with LAPACK's real Schur form (:func:`schur_one`).

    The check: ``‖M − Q T_rot Qᵀ‖_F ≤ 10⁻¹⁴ n`` and ``‖VVᵀ − I‖_F ≤ 10⁻¹⁴ n`` for tier 0,
    ``‖M − Q T_rot Qᵀ‖_F ≤ 10·distance + 2·10⁻¹⁴ n`` for tiers 1–2, where the distance from O(n) is
    computed only for the rows that miss ``2·10⁻¹⁴ n``. Returns the error per row (``inf`` for tier 3) for
    :func:`~symnum.rotations._validate.check_reconstruction`.
    """
    n = m.shape[-1]
    base = 2e-14 * n
    q, orth = _krylov_basis(m)
    angles, planes, err = _from_basis(m, q, rule)
    # tier 0 is held to half the tolerance, so that its results are as accurate as LAPACK's; that redoes
    # ~5 % of Haar rotations at n = 12, mostly those with an angle near 0 or π (small |sin θ|)
    err[~(orth <= base / 2)] = np.inf  # NaN (a Krylov breakdown) fails too
    redo = np.flatnonzero(~(err <= base / 2))
    fallbacks = 0
    if redo.size:
        a, p, e, fallbacks = _schur_eigh(m[redo], rule, base)
        angles[redo], planes[redo], err[redo] = a, p, e
    count = np.sum(np.abs(angles) > 1e-12, axis=-1)
    return angles, planes, count, fallbacks, err


def _krylov_basis(m):
    """Tier (0) of :func:`_schur_batched`: Lanczos on ``S`` (full reorthogonalisation), Ritz vectors
    ``u_i``, partners ``v_i ∝ K u_i``. Returns the basis as columns ``(u_1, v_1, …, u_k, v_k[, axis])`` and
    ``‖VVᵀ − I‖_F``."""
    big, n = m.shape[0], m.shape[-1]
    k = n // 2
    dim = k + n % 2  # one vector per eigenvalue of S: the k cosines and, for odd n, the fixed axis
    two_s = m + np.swapaxes(m, 1, 2)
    q = np.empty((big, dim, n))  # Krylov vectors as rows
    sq = np.empty((big, dim, n))  # their images by 2S, reused for the Rayleigh quotient
    # any fixed start vector is generic for Haar rotations; this one has no zero or repeated entry
    x = np.cos(1.2345 * np.arange(1, n + 1))
    q[:, 0] = x / np.linalg.norm(x)
    broken = np.zeros(big, bool)
    with np.errstate(invalid="ignore", divide="ignore"):
        for j in range(1, dim + 1):
            w = q[:, j - 1 : j] @ two_s
            sq[:, j - 1] = w[:, 0]
            if j == dim:
                break
            # the three-term recurrence, then one full Gram–Schmidt pass ("twice is enough", Kahan–Parlett)
            for i in range(max(0, j - 2), j):
                w[:, 0] -= np.einsum("bi,bi->b", w[:, 0], q[:, i])[:, None] * q[:, i]
            done = q[:, :j]
            w -= (w @ np.swapaxes(done, 1, 2)) @ done
            norm = np.sqrt(np.einsum("bij,bij->b", w, w))
            # breakdown: the Krylov space closed early (equal angles, or a plane the start vector misses)
            broken |= ~(norm > 1e-8)
            q[:, j] = np.where(broken[:, None], 0.0, w[:, 0] / norm[:, None])
        h = sq @ np.swapaxes(q, 1, 2)
        _, y = np.linalg.eigh((h + np.swapaxes(h, 1, 2)) / 2)
        u = np.swapaxes(y, 1, 2) @ q  # Ritz vectors as rows, cos θ ascending (|θ| descending)
        v = u[:, :k] @ (np.swapaxes(m, 1, 2) - m)  # rows (K u_i)ᵀ = −u_iᵀ K, times 2
        v -= (v @ np.swapaxes(u, 1, 2)) @ u
        v /= np.sqrt(np.einsum("bkn,bkn->bk", v, v))[:, :, None]
        gram = v @ np.swapaxes(v, 1, 2) - np.eye(k)
        orth = np.sqrt(np.einsum("bij,bij->b", gram, gram))
    orth[broken] = np.inf
    rows = np.empty((big, n, n))
    rows[:, 0 : 2 * k : 2] = u[:, :k]
    rows[:, 1 : 2 * k : 2] = v
    if n % 2:
        rows[:, -1] = u[:, -1]  # eigenvalue 1 of S, the largest
    return np.swapaxes(rows, 1, 2), orth


def _schur_eigh(m, rule, base):
    """Tiers (1)–(3) of :func:`_schur_batched` from the eigenvectors of ``S``."""
    n = m.shape[-1]
    k = n // 2
    lam, vec = np.linalg.eigh(m + np.swapaxes(m, -1, -2))
    lam = lam / 2
    angles, planes, err = _from_basis(m, vec, rule)
    bad = np.flatnonzero(~(err <= base))
    fallbacks = 0
    if bad.size:
        # noisy input: accept errors up to 10 × the distance from O(n)
        tol = 10 * orthogonality_distance(m[bad]) + base
        keep = err[bad] <= tol
        bad, tol = bad[~keep], tol[~keep]
    if bad.size:
        q, filled = _deflated_basis(m[bad], lam[bad], vec[bad])
        a2, p2, e2 = _from_basis(m[bad], _complete(q), rule)
        # _from_basis measures the error in the basis, which is right only for an orthonormal one: an
        # unpaired eigenvalue −1 (a reflection block, fed by GA's Schur step on a block that is not
        # invariant) left a zero partner vector, accepted with a wrong error (found by
        # tests/property/test_validity.py)
        ok = (filled == 2 * k) & (e2 <= tol) & (_gram_defect(q) <= base)
        angles[bad[ok]], planes[bad[ok]], err[bad[ok]] = a2[ok], p2[ok], e2[ok]
        for j in bad[~ok]:
            angles[j], planes[j], _ = schur_one(m[j], rule)
            err[j] = np.inf
        fallbacks = int((~ok).sum())
    return angles, planes, err, fallbacks


def _from_basis(m, full, rule):
    """Angles, planes and reconstruction error in the orthonormal basis ``full`` (``n × n``).

    Columns ``2i, 2i + 1`` span plane ``i``; for odd ``n`` the last column is the fixed axis. The error is
    measured in that basis, ``‖Qᵀ M Q − T_rot‖_F = ‖M − Q T_rot Qᵀ‖_F``: two batched products, then the
    2×2 blocks are read and corrected in place on the flattened ``T`` (no fancy-indexed copies of ``T``).
    """
    big, n = m.shape[0], m.shape[-1]
    k = n // 2
    full_t = np.swapaxes(full, 1, 2)
    flat = (full_t @ m @ full).reshape(big, n * n)  # T = Qᵀ M Q, row-major
    aa, ab, ba, bb, fixed = _block_indices(n)
    taa, tab, tba, tbb = flat[:, aa], flat[:, ab], flat[:, ba], flat[:, bb]
    if rule == "atan2":
        y, x = tba - tab, taa + tbb
        angles = np.arctan2(y, x)
        h = np.hypot(x, y)
        zero = h == 0
        c = np.where(zero, 1.0, x / np.where(zero, 1.0, h))
        s = np.where(zero, 0.0, y / np.where(zero, 1.0, h))
    else:
        t = np.stack([np.stack([taa, tab], -1), np.stack([tba, tbb], -1)], -2)
        angles = schur_angle(t, 0, 1, rule)
        c, s = np.cos(angles), np.sin(angles)
    flat[:, aa] = taa - c
    flat[:, bb] = tbb - c
    flat[:, ba] = tba - s
    flat[:, ab] = tab + s
    if fixed.size:
        flat[:, fixed] -= 1.0
    err = np.sqrt(np.einsum("bi,bi->b", flat, flat))
    planes = np.ascontiguousarray(full_t[:, : 2 * k]).reshape(big, k, 2, n)
    return angles, planes, err


_BLOCKS = {}


def _block_indices(n):
    """Flat indices (row-major ``n × n``) of the 2×2 diagonal blocks' entries and of the fixed axis."""
    if n not in _BLOCKS:
        a = np.arange(0, 2 * (n // 2), 2)
        b = a + 1
        fixed = np.arange(2 * (n // 2), n)
        _BLOCKS[n] = (a * n + a, a * n + b, b * n + a, b * n + b, fixed * n + fixed)
    return _BLOCKS[n]


def _complete(q):
    """Append a unit vector orthogonal to the ``n − 1`` orthonormal columns of ``q`` when ``n`` is odd."""
    if q.shape[1] == q.shape[2]:
        return q
    return np.concatenate([q, _spare(q)[:, :, None]], axis=-1)


def _deflated_basis(m, lam, vec):
    """Tier (2) of :func:`_schur_batched`: eigenvectors of S paired by K, deflated one after the other."""
    big, n = m.shape[0], m.shape[-1]
    k = n // 2
    skew = (m - np.swapaxes(m, -1, -2)) / 2
    q = np.zeros((big, n, 2 * k))
    filled = np.zeros(big, int)
    pick = np.arange(big)
    for i in range(n):
        r = vec[:, :, i] - _project(q, vec[:, :, i])
        nr = np.linalg.norm(r, axis=-1)
        # a cluster of dimension 2α keeps one eigenvector with residual ≥ α^-1/2 ≥ 0.37 until it is covered
        take = (nr > 0.3) & (filled < 2 * k)
        if not take.any():
            continue
        u = r / np.maximum(nr, 1e-300)[:, None]
        w = (skew @ u[:, :, None])[:, :, 0]
        w -= _project(q, w) + np.sum(w * u, -1, keepdims=True) * u
        nw = np.linalg.norm(w, axis=-1)
        v = w / np.maximum(nw, 1e-300)[:, None]
        weak = nw <= 1e-14
        if weak.any():
            v[weak] = _partner(q[weak], u[weak], vec[weak], lam[weak], i)
        # a second Gram–Schmidt pass: K u is small near θ = 0, π and loses orthogonality to rounding
        v -= _project(q, v) + np.sum(v * u, -1, keepdims=True) * u
        v = _unit(v)
        slot = np.minimum(filled, 2 * k - 2)
        q[pick[take], :, slot[take]] = u[take]
        q[pick[take], :, slot[take] + 1] = v[take]
        filled += 2 * take
    return q, filled


def _gram_defect(q):
    """``‖QᵀQ − I‖_F`` of the columns of ``q`` (b, n, c)."""
    gram = np.swapaxes(q, 1, 2) @ q - np.eye(q.shape[-1])
    return np.sqrt(np.einsum("bij,bij->b", gram, gram))


def _project(q, x):
    """``Q Qᵀ x`` for orthonormal (or zero) columns ``q`` and a batch of vectors ``x``."""
    return (q @ (np.swapaxes(q, 1, 2) @ x[:, :, None]))[:, :, 0]


def _partner(q, u, vec, lam, i):
    """A unit vector orthogonal to ``q`` and ``u`` for K u ≈ 0 (θ ≈ 0 or π): the nearest eigenvector's."""
    cand = vec - np.einsum("gnc,gcj->gnj", q, np.einsum("gnc,gnj->gcj", q, vec))
    cand -= u[:, :, None] * np.einsum("gn,gnj->gj", u, cand)[:, None, :]
    norms = np.linalg.norm(cand, axis=1)
    idx = np.broadcast_to(np.asarray(i), lam.shape[:1])[:, None]
    score = norms - np.abs(lam - np.take_along_axis(lam, idx, 1))
    best = np.argmax(score, axis=-1)
    pick = np.arange(len(best))
    return cand[pick, :, best] / np.maximum(norms[pick, best], 1e-300)[:, None]


def _product(f):
    out = f[..., 0, :, :]
    for i in range(1, f.shape[-3]):
        out = out @ f[..., i, :, :]
    return out
