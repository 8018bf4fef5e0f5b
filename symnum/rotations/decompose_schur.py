"""Algorithm 4 of Richard 2011 (Part I ch. 2): the planes and angles of an nD rotation from its real Schur
form (2×2 blocks), by SciPy one matrix at a time or batched (chunks of :data:`SCHUR_CHUNK` matrices,
Krylov bases and symmetric eigenproblems in NumPy)."""

import numpy as np
import scipy.linalg

from ._validate import orthogonality_distance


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


# --- Algorithm 4 (real Schur) ----------------------------------------------------------------------------
def schur_angle(t, a, b, rule="atan2"):
    """Angle of the 2×2 block of ``T`` at rows/columns ``(a, b)`` (Richard 2011 Alg. 4, spec §6).

    ``"thesis"``: ``sign(T_ba − T_ab) · arccos(round((T_aa + T_bb)/2, 3))``, the rule that reproduces every
    printed Schur angle; ``"atan2"``: ``atan2(T_ba − T_ab, T_aa + T_bb)``, robust near 0 and π.

    The thesis writes ``sign(T(j+1,j)) · arccos(round(T(j,j), 3))`` on LAPACK's (Matlab's) real Schur form,
    whose 2×2 blocks are standardised (``dlanv2``: ``T_aa = T_bb``, ``T_ab T_ba < 0``); on such a block the
    two writings are the same number. Ours reads the half-trace and the skew part, which do not depend on
    the orthonormal basis chosen in the plane, so the batched engine (whose basis is not standardised) gives
    the thesis's angle too. ``T_aa`` alone does depend on it when the input is not exactly orthogonal:
    turning the basis by ``φ`` moves ``T_aa`` by ``ν cos(2φ − φ₀)``, ``ν`` the size of the block's symmetric
    traceless part, ``O(‖MᵀM − I‖)`` (up to 1.1e-2 rad between the engines on the printed B6).

    Examples
    --------
    A rotation by 40° plus a symmetric traceless error of 0.01 (not normal), read in two bases of its
    plane: ``T_aa`` moves (0.776, then 0.766, the standardised block's), the angle does not.

    >>> c, s = np.cos(np.radians(40)), np.sin(np.radians(40))
    >>> t = np.array([[c + 0.01, -s], [s, c - 0.01]])
    >>> g = np.array([[1, -1], [1, 1]]) / np.sqrt(2)
    >>> [round(float(x[0, 0]), 3) for x in (t, g.T @ t @ g)]
    [0.776, 0.766]
    >>> [round(float(np.degrees(schur_angle(x, 0, 1, "thesis"))), 3) for x in (t, g.T @ t @ g)]
    [40.004, 40.004]
    """
    if rule == "thesis":
        sign = np.where(t[..., b, a] - t[..., a, b] < 0, -1.0, 1.0)
        half_trace = (t[..., a, a] + t[..., b, b]) / 2
        return sign * np.arccos(np.clip(np.round(half_trace, 3), -1.0, 1.0))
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
