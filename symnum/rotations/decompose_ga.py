"""Algorithm 3 of Richard 2011 (Part I ch. 2): the planes and angles of an nD rotation by geometric algebra —
the angles from the singular values of R − I (:func:`svd_angles`), the planes by contractions, groups of equal
angles by Algorithm 2's Ritz vectors. The blade identities used are those of :mod:`.decompose`'s docstring."""

import numpy as np

from .decompose_schur import _gram_defect, _reject, _schur_batched, _spare, _unit
from .planar import EPS, GROUP_ATOL, REFINE_GAP, plane_error, tolerance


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
