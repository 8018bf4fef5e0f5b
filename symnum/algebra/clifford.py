"""Clifford operations on top of the multivector core: rotors, reflections, projections, exp, matrices.

Conventions (Richard 2011 Part I §0–§1, the *active* rotation): the rotor of the plane rotation by ``θ`` in
the unit 2-blade ``P = e_i ∧ e_j`` is ``R = cos(θ/2) − P sin(θ/2)``; ``x ↦ R x R^{-1}`` turns ``e_i``
towards ``e_j``. Every function works for exact, symbolic and batched float coefficients alike.
"""

import numpy as np
import sympy

from .multivector import (
    Multivector,
    _is_zero,
    _reciprocal,
    _scalar_value,
    describe,
    isqrt_exact,
    value_context,
)


def _cos(x):
    return value_context(x).cos(x)


def _sin(x):
    return value_context(x).sin(x)


def _square_scalar(b, what):
    """``B²`` as a scalar value; ``ValueError`` when ``B²`` has other grades (``B`` not simple)."""
    square = b * b
    s = _scalar_value(square)
    scale = np.max(np.abs(s)) if not square.exact else 1
    if any(
        not _is_zero(v, square.exact, scale) for m, v in zip(square.masks, square.values, strict=True) if m
    ):
        raise ValueError(f"{what}: the square of the {describe(b)} is not a scalar (not a simple blade)")
    return s


def _sign(s, what):
    """The sign of the scalar `s` from its number context (exact contexts decide it, or say they cannot)."""
    try:
        return value_context(s).sign(s)
    except ValueError as exc:
        raise ValueError(f"{what}: {exc}") from None


def exp(bivector):
    """Exponential of a simple multivector ``B`` (``B²`` a scalar), e.g. a 2-blade.

    ``exp(B) = cos α + B sin(α)/α`` when ``B² = −α² < 0``, ``cosh α + B sinh(α)/α`` when ``B² = α² > 0``
    and ``1 + B`` when ``B² = 0`` (Richard 2011 §1: ``e^{−Pθ/2} = cos(θ/2) − P sin(θ/2)``).

    Examples
    --------
    >>> import sympy
    >>> from symnum.algebra import Algebra
    >>> alg = Algebra(3)
    >>> exp(-sympy.pi / 4 * alg.e12)
    Multivector(Algebra(3): sqrt(2)/2 - sqrt(2)/2*e12)
    """
    s = _square_scalar(bivector, "exp")
    if isinstance(s, (np.ndarray, float)):
        a = np.sqrt(np.abs(s))
        safe = np.where(a == 0, 1.0, a)
        c = np.where(s < 0, np.cos(a), np.cosh(a))
        f = np.where(a == 0, 1.0, np.where(s < 0, np.sin(a), np.sinh(a)) / safe)
        return c + bivector * f
    sign = _sign(s, "exp")
    if sign == 0:
        return 1 + bivector
    a = isqrt_exact(-s if sign < 0 else s)
    if sign < 0:
        return sympy.cos(a) + bivector * (sympy.sin(a) / a)
    return sympy.cosh(a) + bivector * (sympy.sinh(a) / a)


def rotor(plane, angle):
    """Rotor ``R = cos(θ/2) − P̂ sin(θ/2)`` of the rotation by ``angle`` in ``plane`` (Richard 2011 eq. 1.11).

    Parameters
    ----------
    plane : Multivector
        A 2-blade (normalised here: ``P̂ = P / sqrt(−P²)``); may be a batch.
    angle : number, sympy expression or array
        Exact angles give exact rotors (``sympy.pi/3`` → ``sqrt(3)/2 − e13/2``).

    Examples
    --------
    >>> import sympy
    >>> from symnum.algebra import Algebra
    >>> alg = Algebra(3)
    >>> R = rotor(alg.e13, sympy.pi / 3)
    >>> R
    Multivector(Algebra(3): sqrt(3)/2 - 1/2*e13)
    >>> (R >> alg.e3).coefficients()
    [-sqrt(3)/2, 0, 1/2]
    """
    s = _square_scalar(plane, "rotor")
    half = angle / 2 if not isinstance(angle, int) else sympy.Rational(angle, 2)
    sign = _sign(s, "rotor")
    if np.all(sign == -1):
        unit = plane * _reciprocal(isqrt_exact(-s)) if not _is_zero(s + 1, plane.exact) else plane
        return _cos(half) - unit * _sin(half)
    return exp(plane * (-half) * _reciprocal(isqrt_exact(np.abs(s) if not plane.exact else sympy.Abs(s))))


def rotor_between(a, b):
    """The rotor turning the direction of vector ``a`` onto that of ``b`` in the plane ``a ∧ b``.

    ``R ∝ |a||b| + b a`` (half of the reflection pair ``b a`` of Richard 2011 §1), normalised so that
    ``R R̃ = 1``; undefined for opposite vectors.

    Examples
    --------
    >>> from symnum.algebra import Algebra
    >>> alg = Algebra(3)
    >>> R = rotor_between(alg.e1, alg.e2)
    >>> (R >> alg.e1).coefficients()
    [0, 1, 0]
    """
    psi = a.norm() * b.norm() + b * a
    n2 = psi.norm2()
    if _is_zero(n2, psi.exact, 1.0, elementwise=True):
        raise ValueError("rotor_between: the vectors are opposite (or zero); the rotation plane is undefined")
    return (psi * _reciprocal(isqrt_exact(n2))).expand()


def reflect(x, a, through="hyperplane"):
    """Reflection of the multivector ``x`` in the hyperplane ``a^⊥`` or in the line of the vector ``a``.

    Hyperplane: ``a x̂ a^{-1}`` (for a vector ``x − 2 (x·a) a / a²``, a Householder map); line: ``a x a^{-1}``
    (in 3D the rotation by π about ``a``), both as outermorphisms (Richard 2011 §1).

    Examples
    --------
    >>> from symnum.algebra import Algebra
    >>> alg = Algebra(3)
    >>> reflect(alg.vector([1, 2, 3]), alg.e1)
    Multivector(Algebra(3): -e1 + 2*e2 + 3*e3)
    >>> reflect(alg.vector([1, 2, 3]), alg.e1, through="line")
    Multivector(Algebra(3): e1 - 2*e2 - 3*e3)
    """
    if through == "hyperplane":
        return a * x.involute() * a.inverse()
    if through in ("line", "vector"):
        return a * x * a.inverse()
    raise ValueError(f"reflect: through must be 'hyperplane' or 'line', got {through!r}")


def project(x, blade):
    """Projection ``(X ⌋ A) A^{-1}`` of ``x`` onto the blade ``A`` (Richard 2011 §1)."""
    return x.left_contraction(blade) * blade.inverse()


def reject(x, blade):
    """Rejection ``x − (x ⌋ A) A^{-1}`` of ``x`` from the blade ``A``."""
    return x - project(x, blade)


def rotor_to_matrix(r):
    """The rotation matrix of a rotor: column ``i`` is ``R e_i R^{-1}`` (Richard 2011 §1).

    Returns a ``sympy.Matrix`` for exact rotors and an array of shape ``batch + (n, n)`` otherwise.

    Examples
    --------
    >>> import sympy
    >>> from symnum.algebra import Algebra
    >>> alg = Algebra(3)
    >>> rotor_to_matrix(rotor(alg.e13, sympy.pi / 3))
    Matrix([
    [      1/2, 0, -sqrt(3)/2],
    [        0, 1,          0],
    [sqrt(3)/2, 0,        1/2]])
    """
    alg = r.algebra
    scale = _reciprocal(r.norm2())
    columns = []
    for i in range(alg.n):
        e = alg.blade(i + alg.start)
        columns.append(((r >> e) * scale).grade(1).coefficients())
    if r.exact:
        return sympy.Matrix(columns).T.applyfunc(sympy.simplify)
    return np.stack(columns, axis=-1)


def matrix_to_rotor(matrix, algebra):
    """A rotor of a rotation matrix (orthogonal basis, any ``n``): ``R ∝ Σ_A f(e_A) Y e_A^{-1}``.

    ``f`` is the outermorphism of the matrix; for any ``Y`` the sum equals ``2^n ⟨R̃ Y⟩_0 R``, so the first
    even basis blade ``Y`` giving a nonzero sum yields ``R`` after normalisation (the overall sign of a
    rotor is free). Exact matrices give exact rotors; a float batch ``batch + (n, n)`` gives a batch.

    Examples
    --------
    >>> import sympy
    >>> from symnum.algebra import Algebra
    >>> alg = Algebra(3)
    >>> M = rotor_to_matrix(rotor(alg.e12, sympy.pi / 2))
    >>> rotor_to_matrix(matrix_to_rotor(M, alg)) == M
    True
    """
    if not algebra.tables.diagonal:
        raise ValueError(f"matrix_to_rotor needs an orthogonal basis; {algebra!r} has a non-diagonal metric")
    exact = isinstance(matrix, sympy.MatrixBase) or not isinstance(matrix, np.ndarray)
    m = sympy.Matrix(matrix) if exact else np.asarray(matrix, dtype=float)
    n = algebra.n
    if (m.shape if exact else m.shape[-2:]) != (n, n):
        raise ValueError(f"matrix_to_rotor: {algebra!r} needs a {n}x{n} matrix, got shape {tuple(m.shape)}")
    cols = [algebra.vector(list(m[:, j]) if exact else m[..., :, j]) for j in range(n)]
    images = {0: algebra.scalar(1)}
    for mask in algebra.blade_masks[1:]:
        low = (mask & -mask).bit_length() - 1
        images[mask] = cols[low] ^ images[mask ^ (1 << low)]
    basis = {mask: Multivector._new(algebra, (mask,), (1,), (), True) for mask in algebra.blade_masks}
    inverses = {mask: blade.inverse() for mask, blade in basis.items()}
    best, best_n2 = None, None
    for y in (mask for mask in algebra.blade_masks if bin(mask).count("1") % 2 == 0):
        psi = sum((images[a] * basis[y] * inverses[a] for a in algebra.blade_masks), algebra.scalar(0))
        psi = psi.expand() if exact else psi
        n2 = psi.norm2()
        if exact:
            if sympy.simplify(n2) != 0:
                return (psi * _reciprocal(isqrt_exact(sympy.simplify(n2)))).map(sympy.simplify)
            continue
        best, best_n2 = (psi, n2) if best is None else _pick(best, best_n2, psi, n2)
        if np.all(best_n2 > 1e-6 * 4**n):
            break
    if best is None:
        raise ValueError("matrix_to_rotor: not a rotation matrix")
    return best * (1 / np.sqrt(best_n2))


def _pick(best, best_n2, psi, n2):
    take = np.asarray(n2 > best_n2)
    values = tuple(
        np.where(take, p, b) for p, b in zip((psi - 0 * best).values, (best - 0 * psi).values, strict=True)
    )
    joint = (psi - 0 * best).masks
    return Multivector._from_values(psi.algebra, joint, values), np.where(take, n2, best_n2)


__all__ = [
    "exp",
    "rotor",
    "rotor_between",
    "reflect",
    "project",
    "reject",
    "rotor_to_matrix",
    "matrix_to_rotor",
]
