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
REFINE_GAP = 0.1  # singular values of Y − I, see _merge_close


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
    """Planes and angles of a batch of rotations (Richard 2011 Prop. 2, Theorem 6).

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
        Batched-Schur results redone with LAPACK's real Schur because the fast path failed its check.
    """

    angles: np.ndarray
    planes: np.ndarray
    matrix: np.ndarray
    _distance: np.ndarray | None
    count: np.ndarray
    method: str
    fallbacks: int = 0
    extra: dict = field(default_factory=dict)

    @property
    def distance(self):
        if self._distance is None:
            self._distance = orthogonality_distance(self.matrix)
        return self._distance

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
        return np.linalg.norm(self.matrix - self.reconstruct(), axis=(-2, -1))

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
    beta=15.0,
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
    beta : float
        LQI margin in degrees (GA only). ``β > 0`` groups unequal angles and so has an ``O(δ)`` bias for
        angles differing by ``δ ≤ β`` (spec §5); use ``beta=0`` on exact data.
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
        GA only; default ``beta == 0 and precision is None`` (exact data). A refinement of ours, not
        in the thesis: components whose singular pairs are closer than ``0.1`` are merged (the SVD
        mixes them by ``≈ 30ε/gap``), and Alg. 2 takes each ``x̄`` as an eigenvector of the symmetric
        part of ``R`` on the quasi-isogonal subspace instead of a projected basis vector
        (:func:`_alg2_ritz`), so that ``x̄ ∧ ȳ`` is invariant (Lemma 1's criterion) even for angles
        ``10⁻¹²`` apart. Off by
        default for ``β > 0`` or a noise decimal ``p``: the thesis's experiments (Figs 3.1–3.4) study
        the literal Alg. 2, whose ``O(δ)`` bias for grouped unequal angles makes the β trade-off.

    Returns
    -------
    Decomposition

    Examples
    --------
    The 6D test rotation of Richard 2011 ch. 3 §3: 33° in e1∧e5, 34° in e3∧e6, 60° in e2∧e4.

    >>> e = np.eye(6)
    >>> R = plane_rotation(e[0], e[4], np.radians(33)) @ plane_rotation(e[2], e[5], np.radians(34))
    >>> R = R @ plane_rotation(e[1], e[3], np.radians(60))
    >>> d = decompose(R, "schur")
    >>> np.abs(d.degrees).round(6)
    array([60., 34., 33.])
    >>> bool(d.error < 1e-13)
    True
    >>> d = decompose(R, "ga", beta=0)
    >>> np.abs(d.degrees).round(6), bool(d.error < 1e-13)
    (array([60., 34., 33.]), True)
    """
    if method == "schur" and engine == "batched":
        # the reconstruction check certifies most rows: no MᵀM, no determinant (see check_reconstruction)
        m, distance = as_matrices(matrix), None
    else:
        m, distance = as_rotations(matrix, max_distance)
    batch, n = m.shape[:-2], m.shape[-1]
    flat = m.reshape(-1, n, n)
    fallbacks = 0
    if method == "ga":
        refine = (beta == 0 and precision is None) if refine is None else bool(refine)
        angles, planes, count = _ga(flat, beta, precision, pair_rule, refine)
    elif method == "schur":
        if engine == "batched":
            angles, planes, count, fallbacks, err = _schur_chunks(flat, angle_rule)
            check_reconstruction(m, err.reshape(batch), max_distance)
        elif engine == "scipy":
            angles, planes, count = _schur_scipy(flat, angle_rule)
        else:
            raise ValueError(f"decompose: engine must be 'batched' or 'scipy', got {engine!r}")
    else:
        raise ValueError(f"decompose: method must be 'ga' or 'schur', got {method!r}")
    if sort:
        angles, planes = _sort_planes(angles, planes)
    k = n // 2
    return Decomposition(
        angles.reshape(batch + (k,)),
        planes.reshape(batch + (k, 2, n)),
        m,
        distance,
        count.reshape(batch),
        method,
        fallbacks,
    )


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


def _ga(m, beta, precision, pair_rule, refine):
    big, n = m.shape[0], m.shape[-1]
    k = n // 2
    u_svd, s, _ = np.linalg.svd(m - np.eye(n))
    factor = EPS if precision is None else 10.0 ** (-precision)
    tol = n * s[:, :1] * factor  # Matlab orth-style threshold (Alg. 3 step 3)
    rank = np.sum(s > tol, axis=-1)
    r = np.minimum(rank // 2, k)  # [R] an odd noisy rank is rounded down to even (spec §5 step 3)
    angles = np.zeros((big, k))
    planes = np.zeros((big, k, 2, n))
    patterns = {}
    for b in range(big):
        # GROUP_ATOL also groups angles the SVD cannot tell apart (near π its angles carry ~1e-6° errors):
        # their separate singular-vector pairs would not span invariant planes
        pattern = [len(c) for c in lqi(svd_angles(s[b], r[b]).tolist(), beta, GROUP_ATOL)]
        if refine:
            pattern = _merge_close(pattern, s[b, 0 : 2 * r[b] : 2], s[b, 1 : 2 * r[b] : 2])
        patterns.setdefault(tuple(pattern), []).append(b)
    for pattern, idx in patterns.items():
        idx = np.asarray(idx)
        a, p = _ga_group(u_svd[idx], m[idx], pattern, pair_rule, refine)
        angles[idx], planes[idx] = a, p
    return angles, planes, r


def _merge_close(pattern, first, second):
    """Merge consecutive LQI components whose singular pairs are closer than ``REFINE_GAP``.

    Singular vectors of ``Y − I`` for pairs a gap ``g`` apart are mixed by ``≈ 30 ε / g`` (measured:
    7·10⁻¹³ at ``g = 10⁻²``), so components closer than ``REFINE_GAP = 0.1`` do not span invariant
    planes to ``10⁻¹³``; their union does, and the refined Alg. 2 (:func:`_alg2_ritz`) splits it exactly.
    """
    out, c0 = [pattern[0]], pattern[0]
    for alpha in pattern[1:]:
        # the last singular value of the previous component against the first of this one
        if second[c0 - 1] - first[c0] < REFINE_GAP:
            out[-1] += alpha
        else:
            out.append(alpha)
        c0 += alpha
    return out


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
        ok = (filled == 2 * k) & (e2 <= tol)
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
