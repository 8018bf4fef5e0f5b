"""Baselines of Richard 2011 ch. 1 §2 (spec §3): the methods the thesis compares against.

- :func:`aragon`: constructive Cartan–Dieudonné, incremental reflections (Aragón et al. 2009, (1.23)).
- :func:`fontijne`: reflections from point correspondences, by perpendicular bisectors (Fontijne 2010).
- :func:`perwass`: the versor as a null vector of ``G_R(a) − G_L(b)`` (Perwass 2002, (1.24)–(1.27)).
- :func:`dorst`: the versor from exact data by the binomial system (Dorst 2009, (1.28)).
- :func:`kabsch`: the SVD (Watson's initialisation, Kabsch form), the least-squares rotation.
- :func:`cheng1`, :func:`cheng2`: the two 3D clinical methods of Cheng (2000, 2004): swing and twist,
  longitude and latitude changes.
"""

from math import comb

import numpy as np

from symnum.algebra import Algebra


def householder(axis):
    """Matrix of the reflection in ``axis^⊥``: ``I − 2 a aᵀ / ‖a‖²`` (spec §3.4, φ_v)."""
    a = np.asarray(axis, float)
    return np.eye(len(a)) - 2 * np.outer(a, a) / (a @ a)


def aragon(y, decimals=None, atol=1e-12):
    """Cartan–Dieudonné reflections of the rotation with images ``y`` (columns), Aragón's construction.

    Step ``k``: ``a = e_k``, ``b = φ_{k−1} ∘ … ∘ φ_1 (y_k)``; ``φ_k`` is the identity when ``b = a``, the
    reflection in ``a^⊥`` when ``b = −a``, else the reflection with axis ``a − b`` (1.23).
    ``R = φ_1 ∘ φ_2 ∘ … ∘ φ_n``.

    Parameters
    ----------
    y : array_like (n, n)
    decimals : int, optional
        Round ``b`` to this many decimals at every step (the thesis's precision study, §8.3).

    Returns
    -------
    axes : list of ndarray or None
        The axis of each step as printed in the thesis (``a_k = b − a``), None for an identity step.
    product : ndarray (n, n)
        ``φ_1 ∘ … ∘ φ_n``.

    Examples
    --------
    >>> from symnum.rotations.examples import ARAGON
    >>> axes, r = aragon(ARAGON)
    >>> [None if a is None else a.round(4) + 0.0 for a in axes]
    [array([-0.134,  0.   , -0.5  ]), array([ 0.    , -0.2929, -0.7071]), None]
    >>> bool(np.allclose(r, ARAGON))
    True
    """
    y = np.asarray(y, float)
    n = y.shape[0]
    steps, axes = [], []
    for k in range(n):
        a = np.eye(n)[k]
        b = y[:, k]
        for phi in steps:
            b = phi @ b
        if decimals is not None:
            b = np.round(b, decimals)
        if np.allclose(a, b, atol=atol):
            axes.append(None)
            continue
        axis = a if np.allclose(a, -b, atol=atol) else a - b
        axes.append(b - a)  # printed as a_k = b − a (spec §8.3)
        steps.append(householder(axis))
    product = np.eye(n)
    for phi in steps:
        product = product @ phi
    return axes, product


def fontijne(points, images):
    """Fontijne's reconstruction from point correspondences (spec §3.5), with reflections.

    Reflection ``k`` is in the perpendicular bisector hyperplane of ``(R_{k−1}…R_1(p_k), p'_k)``; later
    reflections keep the already aligned points fixed. Returns the rotation (product) and the axes.

    Examples
    --------
    >>> from symnum.rotations import random_rotations
    >>> r = random_rotations(4, 1, np.random.default_rng(0))[0]
    >>> p = np.eye(4)
    >>> est, _ = fontijne(p, r @ p)
    >>> bool(np.allclose(est, r))
    True
    """
    p, q = np.asarray(points, float), np.asarray(images, float)
    n = p.shape[0]
    current = np.eye(n)
    axes = []
    for k in range(p.shape[1]):
        moved = current @ p[:, k]
        d = q[:, k] - moved
        if np.linalg.norm(d) <= 1e-12 * max(1.0, np.linalg.norm(q[:, k])):
            continue
        axes.append(d)
        current = householder(d) @ current
    return current, axes


def _product_matrices(alg):
    """``g[i, j, k]``: coefficient of ``e_k`` in ``e_i e_j`` over all ``2^n`` basis blades (spec §3.7)."""
    masks = alg.blade_masks
    size = len(masks)
    g = np.zeros((size, size, size))
    index = {m: i for i, m in enumerate(masks)}
    for i, a in enumerate(masks):
        for j, b in enumerate(masks):
            prod = alg.multivector({a: 1}) * alg.multivector({b: 1})
            for m, v in zip(prod.masks, prod.values, strict=True):
                g[i, j, index[m]] = float(v)
    return g


def perwass(x, y, even=True):
    """Perwass's versor estimation: ``V`` with ``V x_i − y_i V = 0`` as a null vector (1.24)–(1.27).

    Stacks ``(G_R(x_i) − G_L(y_i)) v = 0`` for every pair and takes the last right singular vector;
    ``even=True`` restricts ``v`` to the even subalgebra, where the exact-data null space is the rotor's
    line ([C] in 3D the full null space is 2-dimensional: ``R`` and ``R I``; spec §3.7).

    Returns a unit multivector of ``Algebra(n)`` (sign free).

    Examples
    --------
    >>> from symnum.algebra import Algebra, rotor, rotor_to_matrix
    >>> alg = Algebra(3)
    >>> m = rotor_to_matrix(rotor(alg.e12 + alg.e23, 0.9))   # an exact plane, a float angle: floats
    >>> v = perwass(np.eye(3), m)
    >>> bool(np.allclose(rotor_to_matrix(v), m))
    True
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    n = x.shape[0]
    alg = Algebra(n)
    g = _product_matrices(alg)
    grade1 = [i for i, m in enumerate(alg.blade_masks) if bin(m).count("1") == 1]
    rows = []
    for i in range(x.shape[1]):
        a = np.zeros(len(alg.blade_masks))
        b = np.zeros(len(alg.blade_masks))
        a[grade1], b[grade1] = x[:, i], y[:, i]
        right = np.einsum("j,ijk->ki", a, g)  # V ↦ V a
        left = np.einsum("i,ijk->kj", b, g)  # V ↦ b V
        rows.append(right - left)
    system = np.vstack(rows)
    keep = [i for i, m in enumerate(alg.blade_masks) if not even or bin(m).count("1") % 2 == 0]
    _, _, vt = np.linalg.svd(system[:, keep])
    full = np.zeros(len(alg.blade_masks))
    full[keep] = vt[-1]
    return alg.multivector(full)  # the zero odd blades do not make the sandwich reject it


def dorst(y):
    """Dorst's versor of a rotation from exact images ``y`` (columns of ``e_i``), (1.28).

    ``D_k = Σ_{grade-k X} X̃ (X ⌋ V) V^{-1} = Σ_K C(K, k) V_K V^{-1}``; each ``(X ⌋ V) V^{-1}`` is computed
    from the data by ``(x ⌋ W) V^{-1} = ½ (x Y − Ŷ x')`` with ``Y = W V^{-1}`` (even ``V``), the upper
    triangular system is solved for the ``V_K V^{-1}``, and ``V ∝ (V_0 V^{-1})~``. Needs ``V_0 ≠ 0``
    (not for rotations with a π-angle). Not usable with noise (spec §3.8).

    Examples
    --------
    >>> from symnum.algebra import Algebra, rotor, rotor_to_matrix
    >>> alg = Algebra(4)
    >>> r = rotor(alg.e12, 0.7) * rotor(alg.e34, 0.3)
    >>> v = dorst(rotor_to_matrix(r))
    >>> bool(np.allclose(rotor_to_matrix(v), rotor_to_matrix(r)))
    True
    """
    y = np.asarray(y, float)
    n = y.shape[0]
    alg = Algebra(n)
    images = [alg.vector(y[:, i].tolist()) for i in range(n)]
    basis = [alg.blade(i + 1) for i in range(n)]
    d = {}
    for k in range(2, n + 1, 2):
        total = alg.scalar(0)
        for mask in alg.masks(k):
            idx = [i for i in range(n) if mask >> i & 1]
            part = alg.scalar(1)
            for i in reversed(idx):  # X ⌋ V = x_1 ⌋ (x_2 ⌋ (… (x_k ⌋ V)))
                part = (basis[i] * part - part.involute() * images[i]) * 0.5
            total = total + alg.multivector({mask: 1}).reverse() * part
        d[k] = total
    grades = sorted(d)
    parts = {}
    for k in reversed(grades):  # back-substitution of D_k = Σ_{K ≥ k} C(K, k) V_K V^{-1}
        parts[k] = d[k] - sum((parts[K] * comb(K, k) for K in grades if K > k), alg.scalar(0))
    v0_vinv = 1 - sum(parts.values(), alg.scalar(0))
    v = v0_vinv.reverse()
    return v * (1 / v.norm())


def kabsch(x, y):
    """Least-squares rotation ``R`` minimising ``Σ ‖y_i − R x_i‖²`` by the SVD (Watson's initialisation).

    ``H = Σ y_i x_iᵀ = U S Vᵀ``, ``R = U diag(1, …, 1, det(U Vᵀ)) Vᵀ`` ([R] Kabsch form; the thesis's
    matrix is transposed, errata 12). Batched over leading axes.

    Examples
    --------
    >>> from symnum.rotations import random_rotations
    >>> r = random_rotations(5, 2, np.random.default_rng(0))
    >>> bool(np.allclose(kabsch(np.eye(5), r), r))
    True
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    h = y @ np.swapaxes(np.broadcast_to(x, y.shape), -1, -2)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(u @ vt))
    u = u.copy()
    u[..., :, -1] *= d[..., None]
    return u @ vt


def rodrigues(axis, angle):
    """Rotation matrix of ``angle`` about the unit ``axis`` (Richard 2011 eq. 1.20, active), batched.

    ``R(θ, n) = cos θ I + (1 − cos θ) n nᵀ + sin θ [ñ]``, ``[ñ] x = n × x``.

    Examples
    --------
    >>> rodrigues([0, 0, 1], np.pi / 2).round(12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    n = np.asarray(axis, float)
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    c, s = np.cos(angle)[..., None, None], np.sin(angle)[..., None, None]
    l1, l2, l3 = n[..., 0], n[..., 1], n[..., 2]
    zero = np.zeros_like(l1)
    cross = np.stack(
        [np.stack([zero, -l3, l2], -1), np.stack([l3, zero, -l1], -1), np.stack([-l2, l1, zero], -1)], -2
    )
    return c * np.eye(3) + (1 - c) * n[..., :, None] * n[..., None, :] + s * cross


def _signed_angle(u, v, axis):
    """Angle from ``u`` to ``v`` about ``axis`` (right hand), from the dot and the triple product."""
    return np.arctan2(np.sum(np.cross(u, v) * axis, -1), np.sum(u * v, -1))


def cheng1(n1, n2, x1, x3):
    """Cheng's first method (Cheng, Nicol, Paul 2000; Richard 2011 ch. 1 §2, spec §3.1): swing and twist.

    A limb moves from the unit direction ``n1`` to ``n2``: a swing by ``θ = arccos(n1·n2)`` about
    ``n = n1 × n2 / ‖n1 × n2‖``, then an axial rotation (twist) by ``φ`` about ``n2``. ``φ`` is the angle
    from ``x2 = R(θ, n) x1`` (Rodrigues, eq. 1.20) to ``x3``, the images of a body axis ``x1 ⟂ n1``; the
    thesis takes it from the dot product, here it is signed about ``n2`` (atan2 with the triple product).
    3D only.

    The thesis calls the two rotations independent "in the sense that they commute". With the axes fixed
    they do not (``R(θ, n)`` and ``R(φ, n2)`` have different axes); what holds is
    ``R(φ, n2) R(θ, n) = R(θ, n) R(φ, n1)``: the twist can be applied before the swing about the limb's
    initial axis (ERRATA, "Cheng's commuting rotations").

    Returns
    -------
    theta, axis, phi, matrix
        ``matrix = R(φ, n2) R(θ, n)`` maps ``n1 → n2`` and ``x1 → x3``.

    Examples
    --------
    >>> theta, axis, phi, m = cheng1([0, 0, 1.0], [1.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0])
    >>> np.degrees([theta, phi]).round(6), axis
    (array([90., 90.]), array([0., 1., 0.]))
    >>> bool(np.allclose(m @ [0, 0, 1], [1, 0, 0]) and np.allclose(m @ [1, 0, 0], [0, 1, 0]))
    True
    """
    n1, n2, x1, x3 = (np.asarray(a, float) for a in (n1, n2, x1, x3))
    cross = np.cross(n1, n2)
    norm = np.linalg.norm(cross, axis=-1, keepdims=True)
    if np.any(norm < 1e-12):
        raise ValueError("cheng1: n1 and n2 are parallel, the swing axis n1 × n2 is undefined")
    axis = cross / norm
    theta = np.arccos(np.clip(np.sum(n1 * n2, -1), -1.0, 1.0))
    swing = rodrigues(axis, theta)
    x2 = (swing @ x1[..., None])[..., 0]
    phi = _signed_angle(x2, x3, n2)
    return theta, axis, phi, rodrigues(n2, phi) @ swing


def cheng2(a, b):
    """Cheng's second method (Cheng 2004; Richard 2011 ch. 1 §2, spec §3.2): spherical coordinates.

    ``a = (cos β1, sin β1 cos α1, sin β1 sin α1)`` and ``b`` likewise: longitudes ``α_i`` about the X axis,
    latitudes ``β_i`` (polar angle from X). The motion ``a → b`` is a longitude change ``α = α2 − α1``
    (rotation about X) and a latitude change ``β = β2 − β1`` (rotation in the meridian plane, about
    ``m(α) = (0, −sin α, cos α)``), in either order: ``R1`` (α then β, through
    ``c = (cos β1, sin β1 cos α2, sin β1 sin α2)``) and ``R2`` (β then α, through
    ``d = (cos β2, sin β2 cos α1, sin β2 sin α1)``). The two are the same rotation:
    ``R_m(α2)(β) R_X(α) = R_X(α) R_m(α1)(β)``. 3D only.

    Returns
    -------
    alpha, beta, r1, r2

    Examples
    --------
    >>> a = np.array([np.cos(0.4), np.sin(0.4) * np.cos(0.3), np.sin(0.4) * np.sin(0.3)])
    >>> b = np.array([np.cos(1.1), np.sin(1.1) * np.cos(1.0), np.sin(1.1) * np.sin(1.0)])
    >>> alpha, beta, r1, r2 = cheng2(a, b)
    >>> round(float(alpha), 6), round(float(beta), 6), bool(np.allclose(r1 @ a, b) and np.allclose(r1, r2))
    (0.7, 0.7, True)
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    (alpha1, beta1), (alpha2, beta2) = _spherical(a), _spherical(b)
    alpha, beta = alpha2 - alpha1, beta2 - beta1
    x = np.broadcast_to([1.0, 0.0, 0.0], a.shape)

    def meridian(lon):
        return np.stack([np.zeros_like(lon), -np.sin(lon), np.cos(lon)], -1)

    r1 = rodrigues(meridian(alpha2), beta) @ rodrigues(x, alpha)
    r2 = rodrigues(x, alpha) @ rodrigues(meridian(alpha1), beta)
    return alpha, beta, r1, r2


def _spherical(v):
    """Longitude about X and polar angle from X of unit vectors (Cheng 2004's coordinates)."""
    return np.arctan2(v[..., 2], v[..., 1]), np.arccos(np.clip(v[..., 0], -1.0, 1.0))
