"""Baselines of Richard 2011 ch. 1 §2 (spec §3): the methods the thesis compares against.

- :func:`aragon`: constructive Cartan–Dieudonné, incremental reflections (Aragón et al. 2009, (1.23)).
- :func:`fontijne`: reflections from point correspondences, by perpendicular bisectors (Fontijne 2010).
- :func:`perwass`: the versor as a null vector of ``G_R(a) − G_L(b)`` (Perwass 2002, (1.24)–(1.27)).
- :func:`dorst`: the versor from exact data by the binomial system (Dorst 2009, (1.28)).
- :func:`kabsch`: the SVD (Watson's initialisation, Kabsch form), the least-squares rotation.
- :func:`cheng_swing_twist`, :func:`cheng_longitude_latitude`: the two 3D clinical methods of Cheng
  (2000, 2004; the thesis's "Cheng 1" and "Cheng 2"): swing and twist, longitude and latitude changes.
- :func:`invariant_split_rotation`: the invariant decomposition by rotor split (Roelfs & De Keninck), a
  re-implementation of ``clifford.invariant_decomposition.rotor_split``, which no PyPI release contains.
"""

from dataclasses import dataclass
from math import comb

import numpy as np

from symnum._compat import deprecated_alias, deprecated_attribute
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


def cheng_swing_twist(n1, n2, x1, x3):
    """Swing and twist, Cheng's first method (Cheng, Nicol, Paul 2000; Richard 2011 ch. 1 §2, spec §3.1).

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
    >>> theta, axis, phi, m = cheng_swing_twist([0, 0, 1.0], [1.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0])
    >>> np.degrees([theta, phi]).round(6), axis
    (array([90., 90.]), array([0., 1., 0.]))
    >>> bool(np.allclose(m @ [0, 0, 1], [1, 0, 0]) and np.allclose(m @ [1, 0, 0], [0, 1, 0]))
    True
    """
    n1, n2, x1, x3 = (np.asarray(a, float) for a in (n1, n2, x1, x3))
    cross = np.cross(n1, n2)
    norm = np.linalg.norm(cross, axis=-1, keepdims=True)
    if np.any(norm < 1e-12):
        raise ValueError("cheng_swing_twist: n1 and n2 are parallel, the swing axis n1 × n2 is undefined")
    axis = cross / norm
    theta = np.arccos(np.clip(np.sum(n1 * n2, -1), -1.0, 1.0))
    swing = rodrigues(axis, theta)
    x2 = (swing @ x1[..., None])[..., 0]
    phi = _signed_angle(x2, x3, n2)
    return theta, axis, phi, rodrigues(n2, phi) @ swing


def cheng_longitude_latitude(a, b):
    """Longitude and latitude changes, Cheng's second method (Cheng 2004; Richard 2011 ch. 1 §2, spec §3.2).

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
    >>> alpha, beta, r1, r2 = cheng_longitude_latitude(a, b)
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


# The literature-numbered names (issue 18, item 5), importable where they were documented, with a warning.
cheng1 = deprecated_alias(cheng_swing_twist, "cheng1")
cheng2 = deprecated_alias(cheng_longitude_latitude, "cheng2")


def _spherical(v):
    """Longitude about X and polar angle from X of unit vectors (Cheng 2004's coordinates)."""
    return np.arctan2(v[..., 2], v[..., 1]), np.arccos(np.clip(v[..., 0], -1.0, 1.0))


# --- the invariant decomposition of a rotor, as the `clifford` package implements it ----------------------
CLIFFORD_EPS = 1e-12  # clifford._settings._eps: its zero test for W_m and its singularity test for D


@dataclass
class InvariantSplit:
    """Result of :func:`invariant_split_rotation` for a batch of rotation matrices.

    Attributes
    ----------
    angles : ndarray, shape ``batch + (k,)``
        Angle of each factor, ``2 atan2(‖⟨R_i⟩_2‖, ⟨R_i⟩_0)`` (NaN where the split failed); zero for the
        factors lost when trailing ``W_m`` vanish.
    planes : ndarray, shape ``batch + (k, 2, n)``
        Orthonormal pair ``(u, v)`` of each factor (its bivector's dominant plane, rotating ``u → v``).
    factors : list
        Per rotation, the list of rotor factors ``R_i`` as complex arrays over the even blades
        (``even_masks``), or None where the split failed.
    rotor_error : ndarray, shape ``batch``
        ``‖R − M(Π R_i)‖_F``: the rotor product back to a matrix, clifford's reconstruction path.
    error : ndarray, shape ``batch``
        ``‖R − Π plane_rotation(u_i, v_i, θ_i)‖_F``: each factor taken as one planar rotation, as
        :meth:`symnum.rotations.Decomposition.reconstruct` does (it also sees non-simple factors).
    rotor_input_error : ndarray, shape ``batch``
        ``‖R − M(rotor)‖_F`` for the input rotor built by :func:`symnum.algebra.matrix_to_rotor`, to tell
        the split's error from the rotor construction's.
    mask : ndarray of bool, shape ``batch``
        True where the split ran, False where clifford's code raises (``ValueError: multivector has no
        left-inverse``): the house's validity word. ``failed`` is its deprecated alias (``~mask``).
    even_masks : ndarray
    """

    angles: np.ndarray
    planes: np.ndarray
    factors: list
    rotor_error: np.ndarray
    error: np.ndarray
    rotor_input_error: np.ndarray
    mask: np.ndarray
    even_masks: np.ndarray

    failed = deprecated_attribute("mask", negate=True)

    def reconstruct(self):
        """``Π plane_rotation(u_i, v_i, θ_i)``, shape ``batch + (n, n)`` (NaN where the split failed)."""
        from .decompose import plane_rotation

        f = plane_rotation(self.planes[..., 0, :], self.planes[..., 1, :], self.angles)
        out = np.broadcast_to(np.eye(f.shape[-1]), f.shape[:-3] + f.shape[-2:]).copy()
        for i in range(f.shape[-3]):
            out = out @ f[..., i, :, :]
        return out


class _DenseAlgebra:
    """Dense Euclidean ``Cl(n)``: coefficient arrays indexed by blade bitmask, products by sign tables."""

    def __init__(self, n):
        size = 1 << n
        masks = np.arange(size)
        self.n, self.size = n, size
        self.grade = np.array([bin(m).count("1") for m in range(size)])
        # e_A e_B = sign(A, B) e_{A xor B} (Euclidean: repeated factors square to +1)
        self.sign = np.array([[_reorder_sign(a, b) for b in range(size)] for a in range(size)], float)
        self.xor = masks[:, None] ^ masks[None, :]
        self.left_sign = self.sign[self.xor, masks[None, :]]  # L_x[C, B] = sign(C^B, B) x[C^B]
        self.even = masks[self.grade % 2 == 0]
        self.even_pos = {int(m): i for i, m in enumerate(self.even)}
        exor = self.even[:, None] ^ self.even[None, :]
        self.even_index = np.array([[self.even_pos[int(c)] for c in row] for row in exor])
        self.even_sign = self.sign[exor, self.even[None, :]]
        self.reverse_sign = (-1.0) ** (self.grade * (self.grade - 1) // 2)

    def left(self, x):
        """Matrix of ``y ↦ x y`` on the even subalgebra (``x`` even, shape ``(2^{n−1},)``)."""
        return self.even_sign * x[self.even_index]

    def mul(self, x, y):
        return self.left(x) @ y

    def full(self, x):
        out = np.zeros(self.size, dtype=x.dtype)
        out[self.even] = x
        return out

    def to_matrix(self, rotor):
        """``M_ij = ⟨R e_j R̃⟩_{e_i}``, clifford's ``(R*e_j*~R | e_i)`` (no division by ``R R̃``)."""
        r = self.full(rotor)
        left_r = self.left_sign * r[self.xor]
        rev = self.reverse_sign * r
        cols = []
        for j in range(self.n):
            r_ej = left_r[:, 1 << j]  # R e_j: the column of e_j in R's left-multiplication matrix
            image = (self.left_sign * r_ej[self.xor]) @ rev
            cols.append(image[[1 << i for i in range(self.n)]])
        return np.stack(cols, -1)


def _reorder_sign(a, b):
    """Sign of ``e_A e_B`` in Euclidean ``Cl(n)``: ``(−1)^{#{(x, y): x ∈ A, y ∈ B, x > y}}``."""
    a >>= 1
    count = 0
    while a:
        count += bin(a & b).count("1")
        a >>= 1
    return -1 if count & 1 else 1


_DENSE = {}


def _dense(n):
    if n not in _DENSE:
        _DENSE[n] = _DenseAlgebra(n)
    return _DENSE[n]


def _split_one(alg, rotor, det_check):
    """clifford's ``rotor_split(R)`` on one even coefficient array; raises ValueError as clifford does."""
    grade = alg.grade[alg.even]
    k = alg.n // 2
    w = [np.where(grade == 2 * m, rotor, 0).astype(complex) for m in range(k + 1)]  # W_m = ⟨R⟩_{2m}
    while len(w) > 1 and np.linalg.norm(w[-1]) <= CLIFFORD_EPS:  # trailing zero W_m: k drops
        w.pop()
    k = len(w) - 1
    r = k // 2
    # ⟨W_m²⟩_0 (−1)^{k−m}, highest power first: the polynomial whose roots are λ_i = t_i² (t_i = R_i's part)
    coeffs = np.array([alg.mul(wm, wm)[0] * (-1) ** (k - m) for m, wm in enumerate(w)])
    roots = np.roots(coeffs)
    order = sorted(roots, key=lambda v: -v)  # numpy's complex order: by real part, then imaginary part
    ts = [_single_split(alg, w, lam, r, k, det_check) for lam in order[:-1]]
    factors = []
    for t in ts:
        f = t.copy()
        f[0] += 1  # 1 + t_i
        n2 = alg.mul(f, alg.reverse_sign[alg.even] * f)[0]
        f = f / np.sqrt(abs(n2)) if np.isreal(n2) else f / np.sqrt(n2)
        factors.append(f)
    product = np.zeros_like(rotor, dtype=complex)
    product[0] = 1
    for f in factors:
        product = alg.mul(product, f)
    factors.append(alg.mul(rotor.astype(complex), _left_inverse(alg, product, det_check)))  # R P^{-1}
    return factors, order


def _single_split(alg, w, lam, r, k, det_check):
    """``t_i = N D^{-1}`` (Roelfs & De Keninck's split formula, ``r = ⌊k/2⌋``).

    Even ``k``: ``N = Σ_j W_{2j} λ^{r−j}``, ``D = Σ_j W_{2j+1} λ^{r−j−1}``; odd ``k``:
    ``N = Σ_j W_{2j+1} λ^{r−j}``, ``D = Σ_j W_{2j} λ^{r−j}``. E.g. ``k = 2``: ``N = λ_1 + t_1 t_2 = t_1 D``.
    """
    if k % 2 == 0:
        num = sum(w[2 * j] * lam ** (r - j) for j in range(len(w[::2])))
        den = sum(w[2 * j + 1] * lam ** (r - j - 1) for j in range(len(w[1::2])))
    else:
        num = sum(w[2 * j + 1] * lam ** (r - j) for j in range(len(w[1::2])))
        den = sum(w[2 * j] * lam ** (r - j) for j in range(len(w[::2])))
    return alg.mul(num, _left_inverse(alg, den, det_check))


def _left_inverse(alg, x, det_check):
    """clifford's ``leftLaInv``: solve ``L_x y = 1``; ValueError when ``|det L_x| < 1e-12``.

    clifford builds ``L_x`` on all ``2^n`` blades. For an even ``x`` it is block diagonal (even, odd) and
    the odd block is the even one conjugated by ``y ↦ y e_1``, so ``det L_x = det(L_even)²`` and the
    solution is even: the same test and the same inverse on ``2^{n−1}`` blades. (For the even elements
    built here the right-multiplication matrix has the same determinant, so the test does not depend on
    which of the two clifford's product table yields; checked in the tests.)
    """
    left = alg.left(x)
    if det_check and abs(np.linalg.det(left)) ** 2 < CLIFFORD_EPS:
        raise ValueError("multivector has no left-inverse")
    rhs = np.zeros(len(alg.even), dtype=left.dtype)
    rhs[0] = 1
    return np.linalg.solve(left, rhs)


def _factor_plane(alg, factor):
    """Angle and plane ``(u, v)`` of a rotor factor ``c − (u ∧ v) s``: the dominant pair of its bivector."""
    n = alg.n
    f = alg.full(np.real(factor))
    i, j = np.triu_indices(n, 1)
    skew = np.zeros((n, n))
    skew[i, j] = f[(1 << i) | (1 << j)]
    skew[j, i] = -skew[i, j]
    u, s, vt = np.linalg.svd(skew)
    # ⟨R_i⟩_2 = s_0 (p ∧ q) with p = U[:, 0], q = V[:, 0]; the rotor c − (u ∧ v) sin(θ/2) has u = q, v = p
    return 2 * np.arctan2(s[0], f[0]), np.stack([vt[0], u[:, 0]])


def invariant_split_rotation(matrix, det_check=True):
    """The invariant decomposition of a rotation by rotor split, as ``clifford.invariant_decomposition``.

    A float64 re-implementation of the algorithm of Roelfs & De Keninck, "Graded Symmetry Groups: Plane and
    Simple" (2021, Adv. Appl. Clifford Algebras 2023; M. Roelfs's thesis ch. 6) *as the* `clifford` *package
    implements it* in ``clifford.invariant_decomposition.rotor_split`` (pygae/clifford repository code, the
    revision with ``N*D.leftLaInv()`` and last factor ``R*P.leftLaInv()``; an earlier one used ``D.inv()``
    and ``R/P``). That module is in no PyPI release up to 1.5.1, so this stands in for it in the benchmark
    and tests. It is re-implemented on dense numpy arrays, not copied. For a rotor
    ``R = Π (c_i + s_i P_i) = c Π (1 + t_i)`` with commuting bivectors ``t_i = tan(θ_i/2) P_i``:

    1. ``W_m = ⟨R⟩_{2m}`` (``m = 0..⌊n/2⌋``) are ``c`` times the elementary symmetric functions of the
       ``t_i``; trailing ``W_m`` with ``‖W_m‖ ≤ 1e-12`` are dropped (``k`` = the last index kept).
    2. ``λ_i = t_i²`` are the roots (``numpy.roots``) of ``Σ_m (−1)^{k−m} ⟨W_m²⟩_0 λ^{k−m}``, sorted by
       decreasing value (numpy's complex order).
    3. For all but the last root, ``t_i = N D^{-1}`` with ``N, D`` the even/odd sums of ``W_m λ_i^p``
       (:func:`_single_split`), ``D^{-1}`` by clifford's ``leftLaInv`` (a linear solve on the
       left-multiplication matrix, refused when its determinant is below 1e-12); ``R_i = (1 + t_i)``
       normalised by ``sqrt(|R_i R̃_i|)`` (complex ``sqrt`` if that is not real).
    4. The last factor is ``R P^{-1}``, ``P = Π R_i``.

    The closed form divides by ``D``, which is singular when two ``λ_i`` coincide (equal or isoclinic
    angles) and ill-conditioned when they are close; the roots of a polynomial with a near-double root are
    only ``sqrt(eps)`` accurate. Complex arithmetic is kept throughout, as in clifford. clifford's refusal
    threshold is absolute (``|det L_D| < 1e-12`` for a ``2^n × 2^n`` matrix whose determinant scales like
    ``|D|^{2^n}``), so from ``n = 6`` on it also refuses most generic rotations (measured on Haar rotations:
    none refused in 4D–5D, 40–70 % in 6D, 90 % in 7D, all in 8D); ``det_check=False`` shows the formulas
    themselves reconstruct those to ~1e-14 (tests/rotations/test_invariant_baseline.py). With an exact
    ``θ = π`` (``W_0 = ⟨R⟩_0 ≈ 1e-16``, so ``λ ≈ −10^{32}``) some factors come out non-simple (planes error
    up to O(1)) while their product is still ``R``: only :attr:`InvariantSplit.error` sees it.

    Choices differing from clifford's code: the rotor of a matrix comes from
    :func:`symnum.algebra.matrix_to_rotor` (clifford's module starts from a rotor; the benchmark's clifford
    path used the same construction); the left inverse is solved on the even subalgebra, which gives the
    same inverse and the same determinant test (``det L = det(L_even)²``, see :func:`_left_inverse`);
    ``det_check=False`` skips that test (clifford has no such switch); angles and planes of each factor
    (its dominant plane, ``2 atan2(‖⟨R_i⟩_2‖, ⟨R_i⟩_0)``, real parts) are ours — clifford returns only the
    rotor factors. The matrix of a rotor is ``⟨R e_j R̃⟩_{e_i}`` as ``(R*e_j*~R | e_i)`` in clifford.

    Parameters
    ----------
    matrix : array_like, shape ``batch + (n, n)``
        Rotations (images of ``e_i`` as columns); dense ``2^n`` tables limit this to about ``n ≤ 10``.
    det_check : bool
        clifford's ``|det| < 1e-12`` refusal of the left inverse (default True, as clifford).

    Returns
    -------
    InvariantSplit

    Examples
    --------
    >>> from symnum.rotations import rotations_from_angles
    >>> r = rotations_from_angles([0.4, 1.3], np.eye(4))
    >>> s = invariant_split_rotation(r)
    >>> np.sort(np.abs(s.angles)).round(12), bool(s.error < 1e-12), bool(s.rotor_error < 1e-12)
    (array([0.4, 1.3]), True, True)
    >>> bool(invariant_split_rotation(rotations_from_angles([0.7, 0.7], np.eye(4))).mask)  # isoclinic
    False
    """
    from symnum.algebra import matrix_to_rotor, rotor_to_matrix

    from ._validate import as_rotations

    m, _ = as_rotations(matrix, what="invariant_split_rotation")
    batch, n = m.shape[:-2], m.shape[-1]
    flat = m.reshape((-1, n, n))
    alg, k = _dense(n), n // 2
    rotors = matrix_to_rotor(flat, Algebra(n))
    present = dict(zip(rotors.masks, rotors.values, strict=True))
    coeffs = np.stack([np.broadcast_to(present.get(int(e), 0.0), len(flat)) for e in alg.even], -1)
    rotor_input_error = np.linalg.norm(rotor_to_matrix(rotors) - flat, axis=(-2, -1))
    angles = np.full((len(flat), k), np.nan)
    planes = np.full((len(flat), k, 2, n), np.nan)
    rotor_error = np.full(len(flat), np.nan)
    failed = np.zeros(len(flat), bool)
    factors = []
    for b in range(len(flat)):
        try:
            parts, _ = _split_one(alg, coeffs[b].astype(float), det_check)
        except (ValueError, np.linalg.LinAlgError):
            failed[b] = True
            factors.append(None)
            continue
        factors.append(parts)
        angles[b], planes[b] = 0.0, np.eye(n)[:2]  # factors lost to vanishing W_m: identity
        for i, part in enumerate(parts[:k]):
            angles[b, i], planes[b, i] = _factor_plane(alg, part)
        product = parts[0]
        for part in parts[1:]:
            product = alg.mul(product, part)
        rotor_error[b] = np.linalg.norm(flat[b] - alg.to_matrix(product))
    out = InvariantSplit(
        angles.reshape(batch + (k,)),
        planes.reshape(batch + (k, 2, n)),
        factors,
        rotor_error.reshape(batch),
        np.full(batch, np.nan),
        rotor_input_error.reshape(batch),
        ~failed.reshape(batch),
        alg.even,
    )
    out.error = np.linalg.norm(m - out.reconstruct(), axis=(-2, -1))
    return out
